// Scalar volumes through ITK's ImageIO classes (no templates over pixel types: the buffer
// is read as the file's type and converted here), and headerless raw files.
#include "htloops/io/volume.hpp"

#include <itkImageIOBase.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>
#include <itkVTKImageIO.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <sys/stat.h>

#include "htloops/core/errors.hpp"

namespace htloops {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The volume extension of a path ("nii.gz" counts as one), lower case, or "".
std::string volume_extension(const std::string& path) {
  const std::string p = lower(path);
  for (const char* e : {".nii.gz", ".nrrd", ".nhdr", ".mha", ".mhd", ".nii", ".hdr", ".vtk",
                        ".vti", ".raw"})
    if (ends_with(p, e)) return std::string(e + 1);
  return "";
}

// ITK's messages span several lines and start with "ITK ERROR: Class(0x...): ": keep the
// description, on one line.
std::string one_line(std::string s) {
  if (s.rfind("ITK ERROR: ", 0) == 0 || s.rfind("itk::ERROR: ", 0) == 0) {
    const std::size_t colon = s.find("): ");
    if (colon != std::string::npos) s = s.substr(colon + 3);
  }
  // Teem's NrrdIO chains its messages, outermost first: the innermost says what is wrong.
  const std::size_t last = s.rfind("[nrrd] ");
  if (last != std::string::npos) s = s.substr(last + 7);
  std::string out;
  bool space = false;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

std::size_t type_size(VoxelType t) {
  switch (t) {
    case VoxelType::UInt8: case VoxelType::Int8: return 1;
    case VoxelType::UInt16: case VoxelType::Int16: return 2;
    case VoxelType::UInt32: case VoxelType::Int32: case VoxelType::Float32: return 4;
    case VoxelType::UInt64: case VoxelType::Int64: case VoxelType::Float64: return 8;
  }
  return 0;
}

template <typename T>
void convert_typed(const unsigned char* bytes, std::size_t n, bool swap, std::vector<double>& out) {
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, bytes + i * sizeof(T), sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    out[i] = static_cast<double>(v);
  }
}

void convert(const unsigned char* bytes, std::size_t n, VoxelType t, bool swap,
             std::vector<double>& out) {
  switch (t) {
    case VoxelType::UInt8: return convert_typed<std::uint8_t>(bytes, n, swap, out);
    case VoxelType::Int8: return convert_typed<std::int8_t>(bytes, n, swap, out);
    case VoxelType::UInt16: return convert_typed<std::uint16_t>(bytes, n, swap, out);
    case VoxelType::Int16: return convert_typed<std::int16_t>(bytes, n, swap, out);
    case VoxelType::UInt32: return convert_typed<std::uint32_t>(bytes, n, swap, out);
    case VoxelType::Int32: return convert_typed<std::int32_t>(bytes, n, swap, out);
    case VoxelType::UInt64: return convert_typed<std::uint64_t>(bytes, n, swap, out);
    case VoxelType::Int64: return convert_typed<std::int64_t>(bytes, n, swap, out);
    case VoxelType::Float32: return convert_typed<float>(bytes, n, swap, out);
    case VoxelType::Float64: return convert_typed<double>(bytes, n, swap, out);
  }
}

bool from_itk(itk::IOComponentEnum c, VoxelType& t) {
  using C = itk::IOComponentEnum;
  switch (c) {
    case C::UCHAR: t = VoxelType::UInt8; return true;
    case C::CHAR: t = VoxelType::Int8; return true;
    case C::USHORT: t = VoxelType::UInt16; return true;
    case C::SHORT: t = VoxelType::Int16; return true;
    case C::UINT: t = VoxelType::UInt32; return true;
    case C::INT: t = VoxelType::Int32; return true;
    case C::ULONG: case C::ULONGLONG: t = VoxelType::UInt64; return true;
    case C::LONG: case C::LONGLONG: t = VoxelType::Int64; return true;
    case C::FLOAT: t = VoxelType::Float32; return true;
    case C::DOUBLE: t = VoxelType::Float64; return true;
    default: return false;
  }
}

itk::IOComponentEnum to_itk(VoxelType t) {
  using C = itk::IOComponentEnum;
  switch (t) {
    case VoxelType::UInt8: return C::UCHAR;
    case VoxelType::Int8: return C::CHAR;
    case VoxelType::UInt16: return C::USHORT;
    case VoxelType::Int16: return C::SHORT;
    case VoxelType::UInt32: return C::UINT;
    case VoxelType::Int32: return C::INT;
    case VoxelType::UInt64: return C::ULONGLONG;
    case VoxelType::Int64: return C::LONGLONG;
    case VoxelType::Float32: return C::FLOAT;
    case VoxelType::Float64: return C::DOUBLE;
  }
  return C::UNKNOWNCOMPONENTTYPE;
}

itk::ImageIOBase::Pointer make_io(const std::string& ext) {
  if (ext == "nrrd" || ext == "nhdr") return itk::NrrdImageIO::New().GetPointer();
  if (ext == "mha" || ext == "mhd") return itk::MetaImageIO::New().GetPointer();
  if (ext == "nii" || ext == "nii.gz" || ext == "hdr") return itk::NiftiImageIO::New().GetPointer();
  if (ext == "vtk") return itk::VTKImageIO::New().GetPointer();
  return nullptr;
}

const char* format_name(const std::string& ext) {
  if (ext == "nrrd" || ext == "nhdr") return "nrrd";
  if (ext == "mha" || ext == "mhd") return "metaimage";
  if (ext == "nii" || ext == "nii.gz" || ext == "hdr") return "nifti";
  if (ext == "vtk") return "vtk";
  return "raw";
}

// MetaIO (inside ITK) reports some problems only by printing to std::cerr / std::cout
// (e.g. truncated data): capture both while ITK runs, so that nothing reaches the terminal,
// and treat anything printed as an error.
class CaptureStreams {
 public:
  CaptureStreams() : err_(std::cerr.rdbuf(buffer_.rdbuf())), out_(std::cout.rdbuf(buffer_.rdbuf())) {}
  ~CaptureStreams() {
    std::cerr.rdbuf(err_);
    std::cout.rdbuf(out_);
  }
  CaptureStreams(const CaptureStreams&) = delete;
  CaptureStreams& operator=(const CaptureStreams&) = delete;
  // The captured text on one line ("" if nothing was printed).
  std::string text() const { return one_line(buffer_.str()); }

 private:
  std::stringstream buffer_;
  std::streambuf* err_;
  std::streambuf* out_;
};

void check_readable(const std::string& path) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) throw Error(ErrorKind::Unreadable, path + ": no such file");
  if (S_ISDIR(st.st_mode)) throw Error(ErrorKind::Unreadable, path + ": is a directory");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(ErrorKind::Unreadable, path + ": cannot be opened for reading");
}

void check_values(const ScalarVolume& v, const std::string& path) {
  for (std::size_t i = 0; i < v.values.size(); ++i)
    if (!std::isfinite(v.values[i])) {
      const auto n = static_cast<std::int64_t>(i);
      const std::int64_t x = n % v.dims[0], y = (n / v.dims[0]) % v.dims[1],
                         z = n / (v.dims[0] * v.dims[1]);
      throw Error(ErrorKind::NonFinite, path + ": voxel (" + std::to_string(x) + ", " +
                                            std::to_string(y) + ", " + std::to_string(z) +
                                            ") is " + (std::isnan(v.values[i]) ? "NaN" : "infinite"));
    }
}

ScalarVolume read_raw(const std::string& path, const RawVolumeSpec* raw) {
  if (raw == nullptr || raw->dims[0] <= 0 || raw->dims[1] <= 0 || raw->dims[2] <= 0)
    throw Error(ErrorKind::Usage, path + ": a .raw volume needs --dims X Y Z (positive) and --type");
  for (double s : raw->spacing)
    if (!(s > 0) || !std::isfinite(s))
      throw Error(ErrorKind::Usage, path + ": --spacing must be three positive numbers");
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) throw Error(ErrorKind::Unreadable, path + ": cannot be opened for reading");
  const auto size = static_cast<std::uint64_t>(f.tellg());
  const auto n = static_cast<std::uint64_t>(raw->dims[0]) * static_cast<std::uint64_t>(raw->dims[1]) *
                 static_cast<std::uint64_t>(raw->dims[2]);
  const std::uint64_t want = n * type_size(raw->type);
  if (size != want)
    throw Error(ErrorKind::Malformed,
                path + ": file has " + std::to_string(size) + " bytes, but --dims " +
                    std::to_string(raw->dims[0]) + " " + std::to_string(raw->dims[1]) + " " +
                    std::to_string(raw->dims[2]) + " of " + voxel_type_name(raw->type) + " need " +
                    std::to_string(want));
  std::vector<unsigned char> bytes(static_cast<std::size_t>(want));
  f.seekg(0);
  f.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(want));
  if (!f) throw Error(ErrorKind::Unreadable, path + ": read error");
  ScalarVolume v;
  v.dims = raw->dims;
  v.spacing = raw->spacing;
  v.origin = raw->origin;
  v.format = "raw";
  v.file_type = raw->type;
  const bool swap = raw->big_endian != (std::endian::native == std::endian::big);
  convert(bytes.data(), static_cast<std::size_t>(n), raw->type, swap, v.values);
  return v;
}

}  // namespace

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
  const std::string n = lower(name);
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

ScalarVolume read_volume(const std::string& path, const RawVolumeSpec* raw) {
  const std::string ext = volume_extension(path);
  if (ext.empty()) throw Error(ErrorKind::Unreadable, path + ": not a volume file extension");
  check_readable(path);
  if (ext == "vti")
    throw Error(ErrorKind::Unreadable,
                path + ": VTK XML image data (.vti) is not supported (ITK has no reader for it); "
                       "convert it to .nrrd, .mha or .vtk");
  ScalarVolume v;
  if (ext == "raw") {
    v = read_raw(path, raw);
  } else {
    itk::Object::GlobalWarningDisplayOff();
    itk::ImageIOBase::Pointer io = make_io(ext);
    {
      CaptureStreams capture;
      try {
        if (!io->CanReadFile(path.c_str())) {
          const std::string why = capture.text();
          throw Error(ErrorKind::Malformed, path + ": not a valid " + format_name(ext) + " file" +
                                                (why.empty() ? "" : ": " + why));
        }
        io->SetFileName(path);
        io->ReadImageInformation();
      } catch (const itk::ExceptionObject& e) {
        const std::string why = capture.text();
        throw Error(ErrorKind::Malformed,
                    path + ": bad header: " + (why.empty() ? one_line(e.GetDescription()) : why));
      }
      if (!capture.text().empty())
        throw Error(ErrorKind::Malformed, path + ": bad header: " + capture.text());
    }
    const unsigned dim = io->GetNumberOfDimensions();
    for (unsigned d = 3; d < dim; ++d)
      if (io->GetDimensions(d) != 1)
        throw Error(ErrorKind::Malformed, path + ": a " + std::to_string(dim) +
                                              "-dimensional image; need a 3D volume");
    if (dim < 3)
      throw Error(ErrorKind::Malformed,
                  path + ": a " + std::to_string(dim) + "-dimensional image; need a 3D volume");
    if (io->GetNumberOfComponents() != 1)
      throw Error(ErrorKind::Unreadable, path + ": " + std::to_string(io->GetNumberOfComponents()) +
                                             " components per voxel; need a scalar volume");
    if (!from_itk(io->GetComponentType(), v.file_type))
      throw Error(ErrorKind::Unreadable,
                  path + ": unsupported voxel type " +
                      itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType()));
    for (unsigned d = 0; d < 3; ++d) {
      v.dims[d] = static_cast<std::int64_t>(io->GetDimensions(d));
      v.spacing[d] = io->GetSpacing(d);
      v.origin[d] = io->GetOrigin(d);
      const std::vector<double> col = io->GetDirection(d);
      for (unsigned r = 0; r < 3; ++r) v.direction[3 * r + d] = r < col.size() ? col[r] : 0.0;
    }
    if (v.dims[0] <= 0 || v.dims[1] <= 0 || v.dims[2] <= 0)
      throw Error(ErrorKind::Empty, path + ": a dimension has size 0");
    for (double s : v.spacing)
      if (!(s > 0) || !std::isfinite(s))
        throw Error(ErrorKind::Malformed, path + ": bad header: spacing must be positive");
    const std::size_t n = static_cast<std::size_t>(v.dims[0] * v.dims[1] * v.dims[2]);
    const std::size_t bytes = n * type_size(v.file_type);
    if (static_cast<std::size_t>(io->GetImageSizeInBytes()) != bytes)
      throw Error(ErrorKind::Malformed, path + ": bad header: inconsistent image size");
    std::vector<unsigned char> buffer(bytes);
    itk::ImageIORegion region(dim);
    for (unsigned d = 0; d < dim; ++d) {
      region.SetIndex(d, 0);
      region.SetSize(d, io->GetDimensions(d));
    }
    io->SetIORegion(region);
    {
      CaptureStreams capture;
      try {
        io->Read(buffer.data());
      } catch (const itk::ExceptionObject& e) {
        const std::string why = capture.text();
        throw Error(ErrorKind::Malformed,
                    path + ": bad data: " + (why.empty() ? one_line(e.GetDescription()) : why));
      }
      if (!capture.text().empty())
        throw Error(ErrorKind::Malformed, path + ": bad data: " + capture.text());
    }
    v.format = format_name(ext);
    convert(buffer.data(), n, v.file_type, false, v.values);  // ITK swaps to native order
  }
  check_values(v, path);
  return v;
}

void write_volume(const ScalarVolume& volume, const std::string& path, VoxelType type,
                  bool compress) {
  const std::string ext = volume_extension(path);
  itk::ImageIOBase::Pointer io = make_io(ext);
  if (!io) throw Error(ErrorKind::Output, path + ": cannot write volumes of this extension");
  const std::size_t n = volume.values.size();
  std::vector<unsigned char> buffer(n * type_size(type));
  const bool integer = type != VoxelType::Float32 && type != VoxelType::Float64;
  auto put = [&](std::size_t i, auto tag) {
    using T = decltype(tag);
    const double x = integer ? std::round(volume.values[i]) : volume.values[i];
    const T value = static_cast<T>(x);
    std::memcpy(buffer.data() + i * sizeof(T), &value, sizeof(T));
  };
  for (std::size_t i = 0; i < n; ++i) switch (type) {
      case VoxelType::UInt8: put(i, std::uint8_t{}); break;
      case VoxelType::Int8: put(i, std::int8_t{}); break;
      case VoxelType::UInt16: put(i, std::uint16_t{}); break;
      case VoxelType::Int16: put(i, std::int16_t{}); break;
      case VoxelType::UInt32: put(i, std::uint32_t{}); break;
      case VoxelType::Int32: put(i, std::int32_t{}); break;
      case VoxelType::UInt64: put(i, std::uint64_t{}); break;
      case VoxelType::Int64: put(i, std::int64_t{}); break;
      case VoxelType::Float32: put(i, float{}); break;
      case VoxelType::Float64: put(i, double{}); break;
    }
  try {
    io->SetNumberOfDimensions(3);
    itk::ImageIORegion region(3);
    for (unsigned d = 0; d < 3; ++d) {
      io->SetDimensions(d, static_cast<itk::SizeValueType>(volume.dims[d]));
      io->SetSpacing(d, volume.spacing[d]);
      io->SetOrigin(d, volume.origin[d]);
      std::vector<double> col(3);
      for (unsigned r = 0; r < 3; ++r) col[r] = volume.direction[3 * r + d];
      io->SetDirection(d, col);
      region.SetIndex(d, 0);
      region.SetSize(d, static_cast<itk::SizeValueType>(volume.dims[d]));
    }
    io->SetIORegion(region);
    io->SetNumberOfComponents(1);
    io->SetPixelType(itk::IOPixelEnum::SCALAR);
    io->SetComponentType(to_itk(type));
    io->SetUseCompression(compress);
    io->SetFileName(path);
    io->WriteImageInformation();
    io->Write(buffer.data());
  } catch (const itk::ExceptionObject& e) {
    throw Error(ErrorKind::Output, path + ": " + one_line(e.GetDescription()));
  }
}

}  // namespace htloops
