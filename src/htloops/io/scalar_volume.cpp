// Scalar volumes through ITK's ImageIO classes (no templates over pixel types: the buffer
// is read as the file's type and converted here), and headerless raw files.
#include "htloops/io/scalar_volume.hpp"

#include <itkImageIOBase.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>
#include <itkVTKImageIO.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <sys/stat.h>
#include <zlib.h>
#include <unistd.h>

#include "htloops/core/errors.hpp"
#include "htloops/io/input_file.hpp"
#include "htloops/io/parse_util.hpp"

namespace htloops {
namespace fs = std::filesystem;
using io_detail::to_lower;
namespace {

// ITK's messages span several lines and start with "ITK ERROR: Class(0x...): ": keep the
// description, on one line.
std::string one_line(std::string s) {
  if (s.rfind("ITK ERROR: ", 0) == 0 || s.rfind("itk::ERROR: ", 0) == 0) {
    const std::size_t colon = s.find("): ");
    if (colon != std::string::npos) s = s.substr(colon + 3);
  }
  if (s.rfind("** ERROR: ", 0) == 0) s = s.substr(10);  // NIfTI's C library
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
// and treat anything printed as an error. NIfTI's C library prints to the C stderr
// ("** ERROR: nifti_convert_nhdr2nim: bad dim[0]") and then fails: file descriptor 2 goes
// to a temporary file meanwhile, and what it got is the reason given when ITK fails.
class CaptureStreams {
 public:
  CaptureStreams() : err_(std::cerr.rdbuf(buffer_.rdbuf())), out_(std::cout.rdbuf(buffer_.rdbuf())) {
    std::fflush(stderr);
    c_file_ = std::tmpfile();
    saved_fd_ = c_file_ ? ::dup(2) : -1;
    if (saved_fd_ >= 0) ::dup2(::fileno(c_file_), 2);
  }
  ~CaptureStreams() {
    std::cerr.rdbuf(err_);
    std::cout.rdbuf(out_);
    if (saved_fd_ >= 0) {
      std::fflush(stderr);
      ::dup2(saved_fd_, 2);
      ::close(saved_fd_);
    }
    if (c_file_) std::fclose(c_file_);
  }
  CaptureStreams(const CaptureStreams&) = delete;
  CaptureStreams& operator=(const CaptureStreams&) = delete;
  // The text printed to the C++ streams, on one line ("" if nothing was printed).
  std::string text() const { return one_line(buffer_.str()); }
  // Also what the C stderr got: the reason when ITK failed.
  std::string reason() const {
    std::string c;
    if (saved_fd_ >= 0) {
      std::fflush(stderr);
      char chunk[512];
      const long end = std::ftell(c_file_);
      std::rewind(c_file_);
      for (long left = std::min(end, 4096L); left > 0;) {
        const size_t got = std::fread(chunk, 1, std::min<size_t>(sizeof chunk, static_cast<size_t>(left)), c_file_);
        if (got == 0) break;
        c.append(chunk, got);
        left -= static_cast<long>(got);
      }
      std::fseek(c_file_, 0, SEEK_END);
    }
    const std::string streams = text(), from_c = one_line(c);
    return streams.empty() ? from_c : from_c.empty() ? streams : streams + "; " + from_c;
  }

 private:
  std::stringstream buffer_;
  std::streambuf* err_;
  std::streambuf* out_;
  std::FILE* c_file_ = nullptr;
  int saved_fd_ = -1;
};

// "2000 x 2000 x 2000"
std::string dims_text(const std::array<std::int64_t, 3>& dims) {
  return std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]);
}

// The number of voxels; Error(Malformed) above kMaxVolumeVoxels (checked without overflow).
std::uint64_t checked_voxels(const std::array<std::int64_t, 3>& dims, const std::string& path) {
  std::uint64_t n = 1;
  for (const std::int64_t d : dims) {
    const auto u = static_cast<std::uint64_t>(d);
    if (u != 0 && n > kMaxVolumeVoxels / u) {
      n = kMaxVolumeVoxels + 1;
      break;
    }
    n *= u;
  }
  if (n > kMaxVolumeVoxels)
    throw Error(ErrorKind::Malformed,
                path + ": bad header: " + dims_text(dims) + " voxels, more than the " +
                    std::to_string(kMaxVolumeVoxels) + " (2^31) htloops reads");
  return n;
}

// Where a NRRD or MetaImage header says its data are and how they are encoded, from a scan
// of the header's text (after ITK read it, so only the few fields below matter). Anything
// not understood leaves `file` empty: no check, ITK's reader decides.
struct DataLayout {
  enum class Encoding { Raw, Text, Hex, Deflate, Bzip2, Other };
  std::string file;           // the file holding the data ("" = unknown)
  std::uint64_t offset = 0;   // where they begin in it
  bool at_end = false;        // "byte skip: -1", "HeaderSize = -1": the file's last bytes
  Encoding encoding = Encoding::Raw;
  // MetaImage's CompressedDataSize, the bytes MetaIO allocates and reads (0 = not given;
  // the largest if given twice); `bad_compressed_size` the text of one that is no size.
  std::uint64_t compressed_size = 0;
  std::string bad_compressed_size;
};

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// A detached data file named in a header: relative to the header's folder. "" for lists
// and patterns (several files).
std::string data_file_path(const std::string& header, const std::string& name) {
  if (name.empty() || to_lower(name).rfind("list", 0) == 0 || name.find('%') != std::string::npos ||
      name.find(' ') != std::string::npos)
    return "";
  if (name[0] == '/') return name;
  const size_t slash = header.find_last_of('/');
  return slash == std::string::npos ? name : header.substr(0, slash + 1) + name;
}

bool parse_int(const std::string& s, long long& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(s.c_str(), &end, 10);
  return errno == 0 && end != s.c_str() && trim(end).empty();
}

constexpr int kMaxHeaderLines = 10000;

// A header's data in several files (a LIST of names on the lines that follow, or a
// printf-like pattern): ITK's NRRD and MetaImage readers crashed on malformed lists
// (found by the fuzzer), and htloops reads one data file: Error(Malformed) naming the field.
void refuse_data_file_list(const std::string& path, const std::string& field,
                           const std::string& value) {
  if (to_lower(value).rfind("list", 0) == 0 || value.find('%') != std::string::npos)
    throw Error(ErrorKind::Malformed,
                path + ": bad header: " + field + " " + value +
                    ": slices in several files are not read; join them into one data file");
}

DataLayout nrrd_layout(const std::string& path) {
  DataLayout layout;
  std::ifstream f(path, std::ios::binary);
  std::string line;
  if (!std::getline(f, line) || line.rfind("NRRD", 0) != 0) return {};
  std::string data_file;
  long long byte_skip = 0;
  bool attached = false;
  for (int i = 0; i < kMaxHeaderLines && std::getline(f, line); ++i) {
    if (trim(line).empty()) {
      attached = true;
      break;
    }
    if (line[0] == '#') continue;
    const size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = to_lower(trim(line.substr(0, colon)));
    std::string value = line.substr(colon + 1);
    if (!value.empty() && value[0] == '=') continue;  // key/value pair, not a field
    value = trim(value);
    if (key == "encoding") {
      const std::string e = to_lower(value);
      if (e == "raw") layout.encoding = DataLayout::Encoding::Raw;
      else if (e == "txt" || e == "text" || e == "ascii") layout.encoding = DataLayout::Encoding::Text;
      else if (e == "hex") layout.encoding = DataLayout::Encoding::Hex;
      else if (e == "gz" || e == "gzip") layout.encoding = DataLayout::Encoding::Deflate;
      else if (e == "bz2" || e == "bzip2") layout.encoding = DataLayout::Encoding::Bzip2;
      else layout.encoding = DataLayout::Encoding::Other;
    } else if (key == "data file" || key == "datafile") {
      data_file = value;
      refuse_data_file_list(path, "data file:", value);
      if (data_file_path(path, value).empty()) return {};
    } else if (key == "byte skip" || key == "byteskip") {
      if (!parse_int(value, byte_skip) || byte_skip < -1) return {};
    }
  }
  if (!data_file.empty()) {
    layout.file = data_file_path(path, data_file);
  } else if (attached) {
    layout.file = path;
    const std::streamoff at = f.tellg();
    if (at < 0) return {};
    layout.offset = static_cast<std::uint64_t>(at);
  } else {
    return {};
  }
  if (byte_skip == -1) layout.at_end = true;
  else layout.offset += static_cast<std::uint64_t>(byte_skip);
  return layout;
}

DataLayout metaimage_layout(const std::string& path) {
  DataLayout layout;
  std::ifstream f(path, std::ios::binary);
  std::string line;
  long long header_size = 0;
  for (int i = 0; i < kMaxHeaderLines && std::getline(f, line); ++i) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = to_lower(trim(line.substr(0, eq)));
    const std::string value = trim(line.substr(eq + 1));
    if (key == "compresseddata") {
      if (to_lower(value) == "true") layout.encoding = DataLayout::Encoding::Deflate;
    } else if (key == "binarydata") {
      if (to_lower(value) == "false" && layout.encoding == DataLayout::Encoding::Raw)
        layout.encoding = DataLayout::Encoding::Text;
    } else if (key == "compresseddatasize") {
      long long size = 0;
      if (!parse_int(value, size) || size < 0) layout.bad_compressed_size = value;
      else layout.compressed_size = std::max(layout.compressed_size, static_cast<std::uint64_t>(size));
    } else if (key == "headersize") {
      if (!parse_int(value, header_size) || header_size < -1) return {};
    } else if (key == "elementdatafile") {  // always the last field
      if (to_lower(value) == "local") {
        const std::streamoff at = f.tellg();
        if (at < 0) return {};
        layout.file = path;
        layout.offset = static_cast<std::uint64_t>(at);
      } else {
        refuse_data_file_list(path, "ElementDataFile =", value);
        layout.file = data_file_path(path, value);
        if (layout.file.empty()) return {};
        if (header_size == -1) layout.at_end = true;
        else layout.offset = static_cast<std::uint64_t>(header_size);
      }
      return layout;
    }
  }
  return {};
}

DataLayout data_layout(const std::string& path, const std::string& ext) {
  if (ext == "nrrd" || ext == "nhdr") return nrrd_layout(path);
  if (ext == "mha" || ext == "mhd") return metaimage_layout(path);
  // NIfTI: a .nii holds its data after the 348-byte header (vox_offset >= 352); a .nii.gz
  // is one gzip stream of both, so the whole file bounds the data by deflate's ratio (a
  // header claiming 14 x 14 x 32767 voxels in a few hundred bytes ran out of memory; found
  // by the fuzzer).
  DataLayout layout;
  if (ext == "nii") {
    layout.file = path;
    layout.offset = 348;
  } else if (ext == "nii.gz") {
    layout.file = path;
    layout.encoding = DataLayout::Encoding::Deflate;
  }
  return layout;
}

// MetaIO reads NDims numbers for each array field: an NDims it cannot use (-1 is read as
// 2^64 - 1) made it read past the header for ever. Error(Malformed) unless it is 1 to 10,
// MetaIO's limit.
void check_metaimage_ndims(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string line;
  for (int i = 0; i < kMaxHeaderLines && std::getline(f, line); ++i) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = to_lower(trim(line.substr(0, eq)));
    if (key == "elementdatafile") return;  // the header's last field
    if (key != "ndims") continue;
    const std::string value = trim(line.substr(eq + 1));
    long long n = 0;
    if (!parse_int(value, n) || n < 1 || n > 10)
      throw Error(ErrorKind::Malformed,
                  path + ": bad header: NDims = " + value + " (must be 1 to 10)");
  }
}

// NrrdIO formats its message about a header line it cannot parse into a fixed buffer:
// a 4.9 KB line (found by the fuzzer: a line of text data inside the header) overflowed it
// and glibc aborted the process. Error(Malformed) for a header line longer than
// kMaxNrrdLine bytes that is not a "key:=value" pair (those are stored, not parsed).
constexpr size_t kMaxNrrdLine = 1000;

void check_nrrd_line_lengths(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string line;
  for (int i = 0; i < kMaxHeaderLines && std::getline(f, line); ++i) {
    if (trim(line).empty()) return;  // the end of the header
    if (line.size() > kMaxNrrdLine && line.find(":=") == std::string::npos)
      throw Error(ErrorKind::Malformed, path + ":" + std::to_string(i + 1) + ": bad header: a line of " +
                                            std::to_string(line.size()) + " bytes, more than " +
                                            std::to_string(kMaxNrrdLine) + " (not a NRRD field)");
  }
}

// Before ITK opens the header: NDims (MetaImage), and a detached data file that is a FIFO
// would block its reader (already when NrrdIO reads the header) or a device that never
// ends; NIfTI's .img beside a .hdr likewise.
void check_header_before_itk(const std::string& path, const std::string& ext) {
  if (ext == "mha" || ext == "mhd") check_metaimage_ndims(path);
  if (ext == "nrrd" || ext == "nhdr") check_nrrd_line_lengths(path);
  std::string data = data_layout(path, ext).file;
  if (ext == "hdr") data = path.substr(0, path.size() - 3) + (path.back() == 'R' ? "IMG" : "img");
  struct stat st{};
  if (!data.empty() && data != path && ::stat(data.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    require_regular_data_file(path, data);
}

// Error(Malformed) when the data file is too short for `n` voxels of `bytes` bytes in all,
// before anything that size is allocated.
void check_data_size(const std::string& path, const std::string& ext, std::uint64_t n,
                     std::uint64_t bytes, const std::array<std::int64_t, 3>& dims,
                     const std::string& type) {
  const DataLayout layout = data_layout(path, ext);
  // NrrdIO says so only after touching the whole buffer.
  if (layout.encoding == DataLayout::Encoding::Bzip2)
    throw Error(ErrorKind::Unreadable, path + ": bzip2-compressed NRRD data are not supported "
                                              "(raw, text, hex and gzip are)");
  // MetaIO reads it as an unsigned size: -1 would be 2^64 - 1 bytes.
  if (!layout.bad_compressed_size.empty())
    throw Error(ErrorKind::Malformed, path + ": bad header: CompressedDataSize '" +
                                          layout.bad_compressed_size + "' is not a size in bytes");
  if (layout.file.empty() || layout.encoding == DataLayout::Encoding::Other) return;
  struct stat st{};
  if (::stat(layout.file.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;  // ITK will say
  const auto size = static_cast<std::uint64_t>(st.st_size);
  const std::uint64_t available = layout.at_end ? size : (size > layout.offset ? size - layout.offset : 0);
  // MetaIO allocates CompressedDataSize bytes before it reads them.
  if (layout.compressed_size > available)
    throw Error(ErrorKind::Malformed,
                path + ": bad header: CompressedDataSize is " + std::to_string(layout.compressed_size) +
                    " bytes, but " + (layout.file == path ? "the file" : layout.file) + " holds " +
                    std::to_string(available) + " bytes of data");
  // The fewest bytes that can hold the data: deflate's largest ratio is 1032:1, a text
  // value takes a character at least, hex two per byte.
  std::uint64_t needed = bytes;
  std::string how = "";
  switch (layout.encoding) {
    case DataLayout::Encoding::Raw: break;
    case DataLayout::Encoding::Hex: needed = 2 * bytes; how = " as hex"; break;
    case DataLayout::Encoding::Text: needed = n; how = " as text"; break;
    case DataLayout::Encoding::Deflate: needed = bytes / 1032; how = " compressed"; break;
    case DataLayout::Encoding::Bzip2: case DataLayout::Encoding::Other: return;
  }
  if (available >= needed) return;
  throw Error(ErrorKind::Malformed,
              path + ": bad header: " + dims_text(dims) + " voxels of " + type + " need " + std::to_string(needed) + (layout.encoding == DataLayout::Encoding::Deflate ? " or more" : "") +
                  " bytes" + how + ", but " + (layout.file == path ? "the file" : layout.file) +
                  " holds " + std::to_string(available) + " bytes of data");
}

// Error(NonFinite) for a NaN or infinite origin, spacing or direction.
void check_geometry(const ScalarVolume& v, const std::string& path) {
  auto refuse = [&](const char* what, double x) {
    throw Error(ErrorKind::NonFinite, path + ": bad header: " + what + " is " +
                                          (std::isnan(x) ? "NaN" : "infinite"));
  };
  for (const double x : v.origin)
    if (!std::isfinite(x)) refuse("the origin", x);
  for (const double x : v.spacing)
    if (!std::isfinite(x)) refuse("the spacing", x);
  for (const double x : v.direction)
    if (!std::isfinite(x)) refuse("the direction", x);
}

// ITK's NIfTI reader aborts the process (vnl's assert_finite in an SVD) on a NaN or
// infinite quaternion, offset or affine row: check the NIfTI-1 header's geometry first
// (the first 348 bytes, through zlib for .nii.gz). Error(NonFinite) for one; headers that
// are not NIfTI-1 are left to ITK.
constexpr double kMaxNiftiGeometry = 1e15;

// The first 348 bytes of a NIfTI-1 file (through zlib for .nii.gz) and its byte order.
struct Nifti1Header {
  unsigned char h[348];
  bool swap = false;
  double number(int at) const {
    unsigned char b[4];
    std::memcpy(b, h + at, 4);
    if (swap) std::reverse(b, b + 4);
    float x;
    std::memcpy(&x, b, 4);
    return static_cast<double>(x);
  }
  std::int16_t code(int at) const {
    unsigned char b[2];
    std::memcpy(b, h + at, 2);
    if (swap) std::swap(b[0], b[1]);
    std::int16_t x;
    std::memcpy(&x, b, 2);
    return x;
  }
};

// Nothing when the file does not start with a NIfTI-1 header.
std::optional<Nifti1Header> read_nifti1_header(const std::string& path) {
  Nifti1Header n;
  unsigned char* h = n.h;
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files as they are
  if (!f) return std::nullopt;
  const int got = gzread(f, h, sizeof n.h);
  gzclose(f);
  if (got != static_cast<int>(sizeof n.h)) return std::nullopt;
  std::int32_t size = 0, swapped = 0;
  std::memcpy(&size, h, 4);
  unsigned char r[4] = {h[3], h[2], h[1], h[0]};
  std::memcpy(&swapped, r, 4);
  // NIfTI's library also takes a header whose sizeof_hdr is wrong when its magic is
  // right (found by the fuzzer: sizeof_hdr 256 or 768 got past this check, and a NaN in
  // the sform aborted ITK); the byte order is then dim[0]'s, as that library decides it.
  const bool magic = std::memcmp(h + 344, "n+1", 4) == 0 || std::memcmp(h + 344, "ni1", 4) == 0;
  if (size != 348 && swapped != 348 && !magic) return std::nullopt;
  std::int16_t dim0 = 0;
  std::memcpy(&dim0, h + 40, 2);
  n.swap = size == 348 ? false : swapped == 348 ? true : !(dim0 >= 1 && dim0 <= 7);
  return n;
}

// Bytes per voxel as a NIfTI-1 file stores them (bitpix / 8), or 0 if unknown. ITK reports
// the type it returns, which is float for integer data with a scale (scl_slope not 0 or 1,
// or scl_inter not 0): it applies the scale as it reads.
std::uint64_t nifti_stored_voxel_bytes(const std::string& path) {
  const std::optional<Nifti1Header> n = read_nifti1_header(path);
  if (!n) return 0;
  const std::int16_t bitpix = n->code(72);
  return bitpix >= 8 && bitpix % 8 == 0 ? static_cast<std::uint64_t>(bitpix / 8) : 0;
}

void check_nifti_geometry(const std::string& path) {
  const std::optional<Nifti1Header> header = read_nifti1_header(path);
  if (!header) return;
  auto number = [&](int at) { return header->number(at); };
  auto code = [&](int at) { return header->code(at); };
  // A finite but huge entry (3.4e38) overflows the float SVD ITK orients the image with,
  // which then never ends; a huge offset (the sform's translation) hangs ITK's reader too:
  // every entry is bounded by kMaxNiftiGeometry (Malformed).
  auto check = [&](const std::string& what, int at) {
    const double x = number(at);
    if (!std::isfinite(x))
      throw Error(ErrorKind::NonFinite, path + ": bad header: " + what + " is " +
                                            (std::isnan(x) ? "NaN" : "infinite"));
    if (std::abs(x) > kMaxNiftiGeometry) {
      char text[64];
      std::snprintf(text, sizeof text, "%g, more than %g in magnitude", x, kMaxNiftiGeometry);
      throw Error(ErrorKind::Malformed, path + ": bad header: " + what + " is " + text);
    }
  };
  for (int i = 0; i <= 3; ++i)  // pixdim[0] is qfac, then the spacing
    check(i == 0 ? "pixdim[0] (qfac)" : "the spacing", 76 + 4 * i);
  if (code(252) > 0) {
    for (int at = 256; at < 268; at += 4) check("the direction (qform quaternion)", at);
    for (int at = 268; at < 280; at += 4) check("the origin (qform offset)", at);
  }
  if (code(254) > 0)
    for (int at = 280; at < 328; at += 4) check("the sform affine", at);
}

void check_readable(const std::string& path) {
  require_regular_input(path, "a volume file");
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
  for (double o : raw->origin)
    if (!std::isfinite(o)) throw Error(ErrorKind::Usage, path + ": --origin must be three finite numbers");
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) throw Error(ErrorKind::Unreadable, path + ": cannot be opened for reading");
  const auto size = static_cast<std::uint64_t>(f.tellg());
  const std::uint64_t n = checked_voxels(raw->dims, path);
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
    check_header_before_itk(path, ext);
    itk::Object::GlobalWarningDisplayOff();
    itk::ImageIOBase::Pointer io = make_io(ext);
    {
      CaptureStreams capture;
      try {
        if (!io->CanReadFile(path.c_str())) {
          const std::string why = capture.reason();
          throw Error(ErrorKind::Malformed, path + ": not a valid " + format_name(ext) + " file" +
                                                (why.empty() ? "" : ": " + why));
        }
        io->SetFileName(path);
        if (ext == "nii" || ext == "nii.gz" || ext == "hdr") check_nifti_geometry(path);
        io->ReadImageInformation();
      } catch (const itk::ExceptionObject& e) {
        const std::string why = capture.reason();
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
    check_geometry(v, path);
    for (double s : v.spacing)
      if (!(s > 0))
        throw Error(ErrorKind::Malformed, path + ": bad header: spacing must be positive");
    // Before allocating: the header's size against the limit and against the file.
    const std::size_t n = checked_voxels(v.dims, path);
    const std::size_t bytes = n * type_size(v.file_type);
    std::uint64_t stored = bytes;  // in the file (NIfTI: before ITK applies the scale)
    std::string stored_type = voxel_type_name(v.file_type);
    if (ext == "nii" || ext == "nii.gz")
      if (const std::uint64_t b = nifti_stored_voxel_bytes(path); b > 0 && n * b != bytes) {
        stored = n * b;
        stored_type = std::to_string(8 * b) + " bits (read as " + stored_type + ", scaled)";
      }
    check_data_size(path, ext, n, stored, v.dims, stored_type);
    if (static_cast<std::size_t>(io->GetImageSizeInBytes()) != bytes)
      throw Error(ErrorKind::Malformed, path + ": bad header: inconsistent image size");
    // The file's buffer and the values as doubles must fit in memory: NrrdIO touches the
    // whole buffer even when gzip data end early (MetaIO does not).
    const std::uint64_t memory = bytes + n * sizeof(double);
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
    if (pages > 0 && page > 0 &&
        memory > static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page))
      throw Error(ErrorKind::Unreadable,
                  path + ": " + dims_text(v.dims) + " voxels need " +
                      std::to_string(memory >> 20) + " MB of memory, more than this machine's " +
                      std::to_string((static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page)) >> 20) +
                      " MB");
    // Not value-initialised: pages the reader never fills (compressed data that end early)
    // are never touched, so a header that lies costs address space, not memory.
    std::unique_ptr<unsigned char[]> buffer;
    try {
      buffer.reset(new unsigned char[bytes]);
    } catch (const std::bad_alloc&) {
      throw Error(ErrorKind::Unreadable, path + ": " + dims_text(v.dims) + " voxels of " +
                                             voxel_type_name(v.file_type) + " (" +
                                             std::to_string(bytes) + " bytes): not enough memory");
    }
    itk::ImageIORegion region(dim);
    for (unsigned d = 0; d < dim; ++d) {
      region.SetIndex(d, 0);
      region.SetSize(d, io->GetDimensions(d));
    }
    io->SetIORegion(region);
    {
      CaptureStreams capture;
      try {
        io->Read(buffer.get());
      } catch (const itk::ExceptionObject& e) {
        const std::string why = capture.reason();
        throw Error(ErrorKind::Malformed,
                    path + ": bad data: " + (why.empty() ? one_line(e.GetDescription()) : why));
      }
      if (!capture.text().empty())
        throw Error(ErrorKind::Malformed, path + ": bad data: " + capture.text());
    }
    v.format = format_name(ext);
    convert(buffer.get(), n, v.file_type, false, v.values);  // ITK swaps to native order
  }
  check_values(v, path);
  return v;
}

namespace {

// A new folder beside `target` in which ITK writes the file under its final name (ITK picks
// the writer by extension, and a detached header (.nhdr, .mhd) names its data file by
// name), then each file moves into `target`'s folder, the header last: a failed write
// leaves no partial file and keeps an older one.
class StagingFolder {
 public:
  StagingFolder(const fs::path& target, const std::string& path) {
    const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string pattern = (parent / ".htloops.volume.XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw Error(ErrorKind::Output, path + ": cannot write: cannot create a folder in " +
                                         parent.string() + ": " + std::strerror(errno));
    folder = pattern;
  }
  ~StagingFolder() {
    std::error_code ec;
    fs::remove_all(folder, ec);
  }
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  void publish(const fs::path& target, const std::string& path) const {
    const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.path().filename() != target.filename()) files.push_back(entry.path());
    files.push_back(folder / target.filename());
    for (const fs::path& f : files) {
      std::error_code ec;
      fs::rename(f, parent / f.filename(), ec);
      if (ec) throw Error(ErrorKind::Output, path + ": cannot write: " + ec.message());
    }
  }

  fs::path folder;
};

}  // namespace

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
  const fs::path target(path);
  StagingFolder staging(target, path);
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
    io->SetFileName((staging.folder / target.filename()).string());
    io->WriteImageInformation();
    io->Write(buffer.data());
  } catch (const itk::ExceptionObject& e) {
    throw Error(ErrorKind::Output, path + ": " + one_line(e.GetDescription()));
  }
  staging.publish(target, path);
}

}  // namespace htloops
