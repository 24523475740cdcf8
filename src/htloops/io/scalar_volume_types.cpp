// The parts of io/scalar_volume.hpp that need no image library: voxel type names and which paths
// are volumes (the core library's; the readers themselves, on ITK, are io/scalar_volume.cpp).
#include <cctype>
#include <string>

#include "htloops/core/errors.hpp"
#include "htloops/io/parse_util.hpp"
#include "htloops/io/scalar_volume.hpp"

namespace htloops {
using io_detail::to_lower;
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string volume_extension(const std::string& path) {
  const std::string p = to_lower(path);
  for (const char* e : {".nii.gz", ".nrrd", ".nhdr", ".mha", ".mhd", ".nii", ".hdr", ".vtk",
                        ".vti", ".raw"})
    if (ends_with(p, e)) return std::string(e + 1);
  return "";
}

const char* voxel_type_name(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8: return "uint8";
    case VoxelType::Int8: return "int8";
    case VoxelType::UInt16: return "uint16";
    case VoxelType::Int16: return "int16";
    case VoxelType::UInt32: return "uint32";
    case VoxelType::Int32: return "int32";
    case VoxelType::UInt64: return "uint64";
    case VoxelType::Int64: return "int64";
    case VoxelType::Float32: return "float32";
    case VoxelType::Float64: return "float64";
  }
  return "?";
}

VoxelType parse_voxel_type(const std::string& name) {
  const std::string n = to_lower(name);
  if (n == "uint8" || n == "uchar") return VoxelType::UInt8;
  if (n == "int8" || n == "char") return VoxelType::Int8;
  if (n == "uint16" || n == "ushort") return VoxelType::UInt16;
  if (n == "int16" || n == "short") return VoxelType::Int16;
  if (n == "uint32" || n == "uint") return VoxelType::UInt32;
  if (n == "int32" || n == "int") return VoxelType::Int32;
  if (n == "uint64") return VoxelType::UInt64;
  if (n == "int64") return VoxelType::Int64;
  if (n == "float32" || n == "float") return VoxelType::Float32;
  if (n == "float64" || n == "double") return VoxelType::Float64;
  throw Error(ErrorKind::Usage, "unknown voxel type '" + name +
                                    "' (uint8 int8 uint16 int16 uint32 int32 uint64 int64 "
                                    "float32 float64)");
}

bool is_volume_path(const std::string& path) { return !volume_extension(path).empty(); }

}  // namespace htloops
