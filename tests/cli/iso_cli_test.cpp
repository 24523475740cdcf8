// The CLI on scalar volumes of known genus (NRRD, MetaImage, NIfTI, raw), judged by the
// referee (../shared/tools), and bad volume files refused in one line.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli_run.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/complex/grid_complex.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/io/scalar_volume.hpp"
#include "htloops/mesh/surface.hpp"
#include "scalar_fields.hpp"

namespace {

namespace fs = std::filesystem;
using namespace htloops;
using namespace htloops::testing_fields;

fs::path scratch() {
  const fs::path d = fs::path(HTLOOPS_TEST_OUTPUT_DIR) / ("iso_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// ---- CLI ---------------------------------------------------------------------------

using testing_cli::CliRun;
CliRun run(const std::string& args) { return testing_cli::run_htloops(args, scratch()); }

int referee(const std::string& surface, const std::string& report) {
  const std::string cmd = "/usr/bin/python3 " + std::string(HTLOOPS_SHARED_DIR) +
                          "/tools/verify_loops.py " + surface + " " + report + " --quiet >" +
                          surface + ".verify 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs `htloops loops` on a volume and the referee on the written surface and report;
// returns the report.
nlohmann::json loops_on(const std::string& volume, const std::string& options) {
  const std::string surf = volume + ".surf.ply", json = volume + ".json";
  const CliRun r = run("loops " + volume + " " + options + " -q --json " + json +
                    " --write-surface " + surf);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(referee(surf, json), 0) << "referee failed, see " << surf << ".verify";
  std::ifstream f(json);
  return nlohmann::json::parse(f);
}

std::multiset<int> report_genera(const nlohmann::json& report) {
  std::multiset<int> g;
  for (const auto& c : report["components"]) g.insert(c["genus"].get<int>());
  return g;
}

TEST(IsoCli, TorusNrrdPassesTheReferee) {
  const std::string p = (scratch() / "torus.nrrd").string();
  write_volume(sample({40, 40, 20}, 0.1, {-2, -2, -1}, torus(1.2, 0.45)), p, VoxelType::Float32, true);
  const nlohmann::json report = loops_on(p, "--iso 0");
  EXPECT_EQ(report_genera(report), (std::multiset<int>{1}));
  EXPECT_EQ(report["loops"].size(), 2u);
  // The report's vertex ids index into the written surface.
  const TriangleMesh m = read_mesh(p + ".surf.ply");
  for (const auto& l : report["loops"])
    for (const auto& id : l["vertices"]) EXPECT_LT(id.get<std::size_t>(), m.vertices.size());
}

TEST(IsoCli, GenusSixSlabMhaAndTwoToriNiftiPassTheReferee) {
  const fs::path d = scratch();
  const std::string slab = (d / "slab.mha").string();
  write_volume(sample({70, 50, 16}, 0.05, {-1.75, -1.25, -0.4}, holey_slab(1.5, 1.0, 0.2, 3, 2, 0.2)),
               slab, VoxelType::Float32);
  EXPECT_EQ(report_genera(loops_on(slab, "--iso 0")), (std::multiset<int>{6}));
  // Two linked-free tori and a few small balls, as uint8 0/1 at iso 1 (equal values).
  const std::string tori = (d / "tori.nii.gz").string();
  ScalarVolume v = sample({60, 30, 16}, 0.1, {-3, -1.5, -0.8},
                          unite({torus(1.0, 0.35, {-1.4, 0, 0}), torus(1.0, 0.35, {1.4, 0, 0}),
                                 ball(0.15, {0, 1.1, 0}), ball(0.15, {0, -1.1, 0})}));
  for (double& x : v.values) x = x >= 0 ? 1 : 0;
  write_volume(v, tori, VoxelType::UInt8);
  EXPECT_EQ(report_genera(loops_on(tori, "--iso 1")), (std::multiset<int>{0, 0, 1, 1}));
}

TEST(IsoCli, GridAndTetgenComplexesGiveTheSameCounts) {
  const std::string p = (scratch() / "slab_both.nrrd").string();
  write_volume(sample({70, 50, 16}, 0.05, {-1.75, -1.25, -0.4}, holey_slab(1.5, 1.0, 0.2, 2, 2, 0.2)),
               p, VoxelType::Float32);
  const nlohmann::json grid = loops_on(p, "--iso 0 --volume-complex grid");
  const nlohmann::json tetgen = loops_on(p, "--iso 0 --volume-complex tetgen");
  EXPECT_EQ(grid["components"][0]["volume"]["method"], "grid (Kuhn tets)");
  EXPECT_NE(tetgen["components"][0]["volume"]["method"], "grid (Kuhn tets)");
  EXPECT_EQ(report_genera(grid), (std::multiset<int>{4}));
  EXPECT_EQ(report_genera(tetgen), (std::multiset<int>{4}));
  EXPECT_EQ(grid["loops"].size(), tetgen["loops"].size());
}

TEST(IsoCli, TorusCavityInABlockOnBothPaths) {
  // A block with a torus-shaped hole inside: the cavity's surface is a genus-1 component
  // whose bounded side is outside by the values; both complexes label it by flooding.
  const std::string p = (scratch() / "cavity.mha").string();
  const Field t = torus(1.0, 0.35);
  write_volume(sample({40, 40, 40}, 0.1, {-1.95, -1.95, -1.95},
                      [&](double x, double y, double z) {
                        const double block = std::min({1.8 - std::abs(x), 1.8 - std::abs(y),
                                                       1.8 - std::abs(z)});
                        return std::min(block, -t(x, y, z));
                      }),
               p, VoxelType::Float32);
  for (const char* path : {"grid", "tetgen"}) {
    SCOPED_TRACE(path);
    const nlohmann::json r = loops_on(p, std::string("--iso 0 --volume-complex ") + path);
    EXPECT_EQ(report_genera(r), (std::multiset<int>{0, 1}));
    EXPECT_EQ(r["loops"].size(), 2u);
  }
}

TEST(IsoCli, RawVolumeBelowIso) {
  // The complement of a torus at --inside below: the box (closed at the boundary) and the torus.
  const ScalarVolume v = sample({30, 30, 14}, 0.14, {-2.1, -2.1, -0.98}, torus(1.2, 0.45));
  const std::string p = (scratch() / "torus.raw").string();
  {
    std::ofstream f(p, std::ios::binary);
    for (double x : v.values) {
      const float y = static_cast<float>(x);
      f.write(reinterpret_cast<const char*>(&y), 4);
    }
  }
  const nlohmann::json report =
      loops_on(p, "--iso 0 --inside below --dims 30 30 14 --spacing 0.14 0.14 0.14 --type float32");
  EXPECT_EQ(report_genera(report), (std::multiset<int>{0, 1}));
}

struct BadVolume {
  const char* name;
  const char* content;  // written as is
  const char* options;
  int code;
  const char* phrase;
};

class BadVolumeFile : public ::testing::TestWithParam<BadVolume> {};

TEST_P(BadVolumeFile, IsRefusedWithOneLine) {
  const BadVolume& b = GetParam();
  const fs::path p = scratch() / b.name;
  if (b.content) {
    std::ofstream f(p, std::ios::binary);
    f << b.content;
  }
  const CliRun r = run("loops " + p.string() + " " + b.options);
  EXPECT_EQ(r.code, b.code) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("htloops: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(b.phrase), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Volumes, BadVolumeFile,
    ::testing::Values(
        BadVolume{"missing.nrrd", nullptr, "--iso 1", 3, "no such file"},
        BadVolume{"garbage.nrrd", "hello world\n", "--iso 1", 4, "garbage.nrrd"},
        BadVolume{"badtype.nrrd", "NRRD0004\ntype: quaternion\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n12345678", "--iso 1", 4, "badtype.nrrd"},
        BadVolume{"short.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n\n12345678", "--iso 1", 4, "short.nrrd"},
        BadVolume{"flat.nrrd", "NRRD0004\ntype: uint8\ndimension: 2\nsizes: 2 2\nencoding: raw\n\n1234", "--iso 1", 4, "2-dimensional"},
        BadVolume{"vector.nrrd", "NRRD0004\ntype: uint8\ndimension: 4\nsizes: 3 2 2 2\nkinds: vector domain domain domain\nencoding: raw\n\n123456789012345678901234", "--iso 1", 3, "components per voxel"},
        BadVolume{"short.mha", "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n12345678", "--iso 1", 4, "short.mha"},
        BadVolume{"badheader.mha", "ObjectType = Image\nNDims = 3\nDimSize = 4 4\nElementType = MET_NOPE\nElementDataFile = LOCAL\n12345678", "--iso 1", 4, "badheader.mha"},
        BadVolume{"short.nii", "not a nifti header", "--iso 1", 4, "short.nii"},
        BadVolume{"image.vti", "<VTKFile type=\"ImageData\"></VTKFile>", "--iso 1", 3, ".vti"},
        BadVolume{"wrongsize.raw", "1234567", "--iso 1 --dims 2 2 2 --type uint8", 4, "need 8"},
        BadVolume{"notype.raw", "12345678", "--iso 1 --dims 2 2 2", 2, "--type"},
        BadVolume{"noiso.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n12345678", "", 2, "--iso"},
        BadVolume{"uniform.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n00000000", "--iso 100", 7, "no iso-surface"},
        BadVolume{"nan.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 1\nencoding: ascii\n\nnan\n", "--iso 1", 6, "NaN"}),
    [](const auto& param_info) {
      std::string n = param_info.param.name;
      for (char& c : n) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

}  // namespace
