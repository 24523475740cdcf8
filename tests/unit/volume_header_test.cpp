// Volume headers that lie: a claimed size is checked against a limit and against
// the data in the file before anything is allocated (exit 4, peak memory small), NaN or
// infinite geometry is exit 6. Each header is written by the test: a few hundred bytes.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "htloops/core/errors.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/io/scalar_volume.hpp"
#include "htloops/mesh/surface.hpp"

namespace {

namespace fs = std::filesystem;
using namespace htloops;

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("htloops_volume_header_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

fs::path write(const std::string& name, const std::string& content) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

std::string nrrd(const std::string& sizes, const std::string& fields, const std::string& data) {
  return "NRRD0004\ntype: uint8\ndimension: 3\nsizes: " + sizes + "\n" + fields + "\n" + data;
}

std::string metaimage(const std::string& sizes, const std::string& fields, const std::string& type,
                      const std::string& file, const std::string& data) {
  return "ObjectType = Image\nNDims = 3\nDimSize = " + sizes + "\n" + fields + "ElementType = " + type +
         "\nElementDataFile = " + file + "\n" + data;
}

struct Measured {
  int code = -1;
  std::string err;
  long max_rss_kb = 0;
};

// Runs `htloops loops -q VOLUME --iso 0.5` as a child of its own and measures its peak
// memory (wait4's rusage covers that child alone).
Measured loops_on(const fs::path& volume) {
  const fs::path err = scratch() / "err";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::execl(HTLOOPS_BINARY, HTLOOPS_BINARY, "loops", "-q", volume.c_str(), "--iso", "0.5",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  Measured m;
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  m.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  m.max_rss_kb = usage.ru_maxrss;
  std::ifstream f(err);
  std::stringstream s;
  s << f.rdbuf();
  m.err = s.str();
  return m;
}

void expect_refused(const fs::path& volume, int code, const std::string& phrase) {
  const Measured m = loops_on(volume);
  EXPECT_EQ(m.code, code) << volume << ": " << m.err;
  EXPECT_NE(m.err.find(phrase), std::string::npos) << volume << ": " << m.err;
  EXPECT_NE(m.err.find(volume.filename().string()), std::string::npos) << m.err;
  EXPECT_EQ(std::count(m.err.begin(), m.err.end(), '\n'), 1) << m.err;
  EXPECT_LT(m.max_rss_kb, 100 * 1024) << volume << ": peak memory " << m.max_rss_kb << " KB";
}

TEST(VolumeHeader, MoreVoxelsThanTheLimitIsRefusedBeforeAllocating) {
  expect_refused(write("2000.nrrd", nrrd("2000 2000 2000", "encoding: raw\n", "abcdefgh")), 4,
                 "2000 x 2000 x 2000 voxels, more than the 2147483648 (2^31) htloops reads");
  expect_refused(write("100000.nrrd", nrrd("100000 100000 100000", "encoding: raw\n", "abcdefgh")), 4,
                 "more than the 2147483648");
  expect_refused(write("100000.mha", metaimage("100000 100000 100000", "", "MET_UCHAR", "LOCAL", "abcdefgh")),
                 4, "100000 x 100000 x 100000 voxels, more than");
  expect_refused(write("2000.mha", metaimage("2000 2000 2000", "CompressedData = True\n", "MET_FLOAT",
                                             "LOCAL", "abcdefgh")),
                 4, "more than the 2147483648");
}

TEST(VolumeHeader, ClaimedSizeIsCheckedAgainstTheData) {
  // Each 1000^3 (10^9 bytes at least), with a few bytes of data.
  expect_refused(write("raw.nrrd", nrrd("1000 1000 1000", "encoding: raw\n", "abcdefgh")), 4,
                 "1000 x 1000 x 1000 voxels of uint8 need 1000000000 bytes, but the file holds 8 bytes");
  expect_refused(write("gzip.nrrd", nrrd("1000 1000 1000", "encoding: gzip\n", "abcdefgh")), 4,
                 "need 968992 or more bytes compressed, but the file holds 8 bytes");
  expect_refused(write("hex.nrrd", nrrd("1000 1000 1000", "encoding: hex\n", "abcdefgh")), 4,
                 "need 2000000000 bytes as hex");
  expect_refused(write("text.nrrd", nrrd("1000 1000 1000", "encoding: ascii\n", "1 2 3 4")), 4,
                 "need 1000000000 bytes as text");
  write("short.raw", std::string(100, '\0'));
  expect_refused(write("detached.nhdr", "NRRD0004\ntype: float\ndimension: 3\nsizes: 1000 1000 1000\n"
                                        "endian: little\nencoding: raw\ndata file: short.raw\n"),
                 4, "need 4000000000 bytes, but " + (scratch() / "short.raw").string() + " holds 100 bytes");
  expect_refused(write("skip.nrrd", nrrd("2 2 2", "encoding: raw\nbyte skip: 4\n", "abcdefgh")), 4,
                 "need 8 bytes, but the file holds 4 bytes");
  expect_refused(write("local.mha", metaimage("1000 1000 1000", "", "MET_UCHAR", "LOCAL", "abcdefgh")), 4,
                 "need 1000000000 bytes, but the file holds 8 bytes");
  expect_refused(write("zlib.mha", metaimage("1000 1000 1000", "CompressedData = True\n", "MET_UCHAR", "LOCAL",
                                             "abcdefgh")),
                 4, "or more bytes compressed, but the file holds 8 bytes");
  expect_refused(write("detached.mhd", metaimage("1000 1000 1000", "", "MET_SHORT", "short.raw", "")), 4,
                 "need 2000000000 bytes, but " + (scratch() / "short.raw").string() + " holds 100 bytes");
  expect_refused(write("bzip2.nrrd", nrrd("1000 1000 1000", "encoding: bzip2\n", "abcdefgh")), 3,
                 "bzip2-compressed NRRD data are not supported");
}

// The checks refuse only what cannot be read: exact sizes in every encoding still are.
TEST(VolumeHeader, ExactDataInEveryEncodingIsRead) {
  const std::string ones(8, '\1');
  for (const auto& [name, content] : std::vector<std::pair<std::string, std::string>>{
           {"ok_raw.nrrd", nrrd("2 2 2", "encoding: raw\n", ones)},
           {"ok_skip.nrrd", nrrd("2 2 2", "encoding: raw\nbyte skip: 3\n", "xyz" + ones)},
           {"ok_end.nrrd", nrrd("2 2 2", "encoding: raw\nbyte skip: -1\n", "padding" + ones)},
           {"ok_text.nrrd", nrrd("2 2 2", "encoding: ascii\n", "1 1 1 1 1 1 1 1\n")},
           {"ok_hex.nrrd", nrrd("2 2 2", "encoding: hex\n", "0101010101010101\n")},
           {"ok_local.mha", metaimage("2 2 2", "", "MET_UCHAR", "LOCAL", ones)},
       }) {
    SCOPED_TRACE(name);
    const ScalarVolume v = read_volume(write(name, content).string());
    EXPECT_EQ(v.values, std::vector<double>(8, 1.0));
  }
}

TEST(VolumeHeader, RawDimsThatOverflowAreRefused) {
  // 2^22 cubed is 2^66, which wrapped to 4 in 64 bits: a 4-byte file matched it.
  const fs::path p = write("wrap.raw", "abcd");
  RawVolumeSpec spec;
  spec.dims = {4194304, 4194304, 4194304};
  try {
    read_volume(p.string(), &spec);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Malformed);
    EXPECT_NE(std::string(e.what()).find("more than the 2147483648"), std::string::npos) << e.what();
  }
}

std::string vtk(const std::string& geometry) {
  return "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n" + geometry +
         "POINT_DATA 8\nSCALARS s unsigned_char 1\nLOOKUP_TABLE default\n0 0 0 0 0 0 0 9\n";
}

TEST(VolumeHeader, NonFiniteGeometryIsExitSix) {
  expect_refused(write("nan_origin.vtk", vtk("ORIGIN nan 0 0\nSPACING 1 1 1\n")), 6, "the origin is NaN");
  expect_refused(write("inf_spacing.vtk", vtk("ORIGIN 0 0 0\nSPACING 1 inf 1\n")), 6, "the spacing is infinite");
  expect_refused(write("nan_spacing.vtk", vtk("ORIGIN 0 0 0\nSPACING 1 1 nan\n")), 6, "the spacing is NaN");
  // ITK's NIfTI reader aborted (SIGABRT in vnl) on these: written by ITK's writer from a
  // NaN origin and an infinite direction, plain and gzipped.
  for (const auto& [name, phrase] : std::vector<std::pair<std::string, std::string>>{
           {"nan_origin.nii", "the origin (qform offset) is NaN"},
           {"nan_direction.nii", "the direction (qform quaternion) is NaN"},
           {"nan_origin.nii.gz", "the origin (qform offset) is NaN"}}) {
    SCOPED_TRACE(name);
    ScalarVolume v;
    v.dims = {2, 2, 2};
    v.values.assign(8, 0.0);
    v.values[7] = 9;
    if (name.find("origin") != std::string::npos) v.origin[1] = std::nan("");
    else v.direction[4] = std::numeric_limits<double>::infinity();
    const fs::path p = scratch() / name;
    write_volume(v, p.string(), VoxelType::UInt8);
    expect_refused(p, 6, phrase);
  }
}

// A NIfTI-1 file of int16 values `raw` (i fastest) scaled by slope and intercept, as
// scanners write them: a value is raw * slope + intercept.
std::string scaled_nifti(const std::array<std::int16_t, 3>& dims, const std::vector<std::int16_t>& raw,
                         float slope, float intercept) {
  std::string h(352, '\0');
  auto put = [&h](size_t at, const auto& x) { std::memcpy(h.data() + at, &x, sizeof x); };
  put(0, std::int32_t{348});
  const std::int16_t dim[8] = {3, dims[0], dims[1], dims[2], 1, 1, 1, 1};
  for (int i = 0; i < 8; ++i) put(40 + 2 * i, dim[i]);
  put(70, std::int16_t{4});   // DT_INT16
  put(72, std::int16_t{16});  // bitpix
  for (int i = 0; i < 8; ++i) put(76 + 4 * i, 1.0f);  // qfac, spacing
  put(108, 352.0f);           // vox_offset
  put(112, slope);
  put(116, intercept);
  put(254, std::int16_t{1});  // sform: the identity
  put(280, 1.0f);
  put(300, 1.0f);
  put(320, 1.0f);
  std::memcpy(h.data() + 344, "n+1", 4);
  h.append(reinterpret_cast<const char*>(raw.data()), raw.size() * sizeof(std::int16_t));
  return h;
}

// A scale turns ITK's type into float32 (it scales as it reads); the data in the file are
// still int16 and their size is checked as such.
TEST(VolumeHeader, ScaledNiftiIsReadScaledAndItsDataSizeIsTheStoredOne) {
  const std::array<std::int16_t, 3> dims = {24, 24, 11};
  std::vector<std::int16_t> raw(24 * 24 * 11, 0);
  for (int k = 0; k < 11; ++k)
    for (int j = 0; j < 24; ++j)
      for (int i = 0; i < 24; ++i) {
        const double q = std::hypot(i - 11.5, j - 11.5) - 6.5;
        if (q * q + (k - 5) * (k - 5) < 2.6 * 2.6) raw[static_cast<size_t>(i + 24 * (j + 24 * k))] = 50;
      }
  const fs::path p = write("scaled.nii", scaled_nifti(dims, raw, 2.0f, -1.0f));
  const ScalarVolume v = read_volume(p.string());
  EXPECT_EQ(v.file_type, VoxelType::Float32);
  std::set<double> values(v.values.begin(), v.values.end());
  EXPECT_EQ(values, (std::set<double>{-1.0, 99.0}));
  IsoOptions iso;
  iso.iso = 0.5;
  const Surface s = validate_surface(extract_iso_surface(v, iso), "scaled.nii");
  ASSERT_EQ(s.components.size(), 1u);
  EXPECT_EQ(s.components[0].genus, 1);
  const Measured m = loops_on(p);
  EXPECT_EQ(m.code, 0) << m.err;
  // Half its int16 data: refused, and the message names what the file stores.
  std::string cut = scaled_nifti(dims, raw, 2.0f, -1.0f);
  cut.resize(352 + raw.size());
  expect_refused(write("scaled_short.nii", cut), 4, "voxels of 16 bits (read as float32, scaled) need");
}

}  // namespace
