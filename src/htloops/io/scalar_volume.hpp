// Scalar volumes: a regular 3D grid of values, read with ITK's image readers (NRRD,
// MetaImage, NIfTI, legacy VTK structured points) or as headerless raw data.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

// Voxel component types of files (read and written).
enum class VoxelType { UInt8, Int8, UInt16, Int16, UInt32, Int32, UInt64, Int64, Float32, Float64 };

// "uint8", "int16", "float32", ...; parse_voxel_type also accepts uchar char ushort short
// uint int float double and throws Error(Usage) for anything else.
const char* voxel_type_name(VoxelType type);
VoxelType parse_voxel_type(const std::string& name);

struct ScalarVolume {
  std::array<std::int64_t, 3> dims{0, 0, 0};  // points along x, y, z
  Point spacing{1, 1, 1};
  Point origin{0, 0, 0};
  // Direction cosines, row-major: world = origin + direction * (index .* spacing).
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<double> values;  // x fastest, then y, then z; every value finite
  std::string format;          // "nrrd", "metaimage", "nifti", "vtk", "raw"
  VoxelType file_type = VoxelType::Float32;

  std::size_t index(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k));
  }
};

// How to read a headerless .raw file: all fields but origin are needed.
struct RawVolumeSpec {
  std::array<std::int64_t, 3> dims{0, 0, 0};
  Point spacing{1, 1, 1};
  Point origin{0, 0, 0};
  VoxelType type = VoxelType::UInt8;
  bool big_endian = false;
};

// The most voxels read_volume accepts (2^31: 16 GB as doubles). A header that claims more
// is refused before anything is allocated.
constexpr std::uint64_t kMaxVolumeVoxels = std::uint64_t{1} << 31;

// True when the extension names a volume (case-insensitive): .nrrd .nhdr .mha .mhd .nii
// .nii.gz .hdr .vtk .vti .raw.
bool is_volume_path(const std::string& path);
// The volume extension of a path ("nii.gz" counts as one), lower case, or "".
std::string volume_extension(const std::string& path);

// Reads a scalar volume. `raw` is required for .raw files and ignored otherwise.
// Throws htloops::Error with one line `<path>: <what>`:
//   Unreadable  missing or unreadable file, unsupported format (.vti) or voxel type
//               (vectors, complex numbers, long double)
//   Malformed   bad header, data shorter or longer than the header says, not 3D, more
//               than kMaxVolumeVoxels voxels; for NRRD and MetaImage the data's size in
//               the file is checked against the header before anything is allocated
//               (raw, text and hex data exactly; gzip/zlib data by deflate's largest
//               ratio, 1032:1)
//   Empty       a dimension of size 0
//   NonFinite   a NaN or infinite voxel (with its index), origin, spacing or direction
//   Usage       a .raw file without dims/type
ScalarVolume read_volume(const std::string& path, const RawVolumeSpec* raw = nullptr);

// Writes `volume` with ITK's writer chosen by the extension (.nrrd .nhdr .mha .mhd .nii
// .nii.gz .vtk), values converted to `type` (rounded, for integer types). Atomic: the file
// (and a detached header's data file) is written in a new folder beside `path` and then
// renamed into place, so a failed write leaves no partial file. Throws Error(Output).
void write_volume(const ScalarVolume& volume, const std::string& path, VoxelType type,
                  bool compress = false);

}  // namespace htloops
