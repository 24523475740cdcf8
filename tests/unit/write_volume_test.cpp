// `simplify VOLUME --iso T --write-volume OUT`: 0/1 label maps of a solid
// torus and of a double torus beside a ball, simplified; the written volume is read back by
// `htloops loops` and read_volume, and must have the simplified genus, the input's grid and
// header, and few changed voxels. Also grid/label_repair's refusals.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/grid/iso_surface.hpp"
#include "htloops/grid/label_repair.hpp"
#include "htloops/io/scalar_volume.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/util/keep_passing.hpp"
#include "test_data.hpp"

namespace {

namespace fs = std::filesystem;
using namespace htloops;
using Field = std::function<double(double, double, double)>;

fs::path scratch() {
  const fs::path d = fs::path(HTLOOPS_TEST_OUTPUT_DIR) / ("write_volume_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A uint8 label map: 1 where f > 0 at the point's index (i, j, k), 0 elsewhere; on a grid
// with a spacing, origin and direction of its own (y reversed), which the output must keep.
ScalarVolume label_map(std::array<std::int64_t, 3> dims, const Field& f) {
  ScalarVolume v;
  v.dims = dims;
  v.spacing = {0.5, 0.75, 1.25};
  v.origin = {10, -3, 2};
  v.direction = {1, 0, 0, 0, -1, 0, 0, 0, 1};
  v.file_type = VoxelType::UInt8;
  v.values.resize(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  for (std::int64_t k = 0; k < dims[2]; ++k)
    for (std::int64_t j = 0; j < dims[1]; ++j)
      for (std::int64_t i = 0; i < dims[0]; ++i)
        v.values[v.index(i, j, k)] =
            f(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)) > 0 ? 1 : 0;
  return v;
}

// Positive inside a torus around the z axis through c (radii R, r), in index units.
Field torus(double R, double r, Point c) {
  return [=](double x, double y, double z) {
    const double q = std::hypot(x - c[0], y - c[1]) - R;
    return r * r - q * q - (z - c[2]) * (z - c[2]);
  };
}

ScalarVolume solid_torus() { return label_map({24, 24, 11}, torus(6.5, 2.6, {11.5, 11.5, 5})); }

// Two tori joined (genus 2) and a ball apart (genus 0).
ScalarVolume double_torus_and_ball() {
  const Field a = torus(5.5, 2.3, {9, 10.5, 5}), b = torus(5.5, 2.3, {19.5, 10.5, 5});
  return label_map({36, 22, 11}, [=](double x, double y, double z) {
    const double ball = 4 - (x - 32) * (x - 32) - (y - 10.5) * (y - 10.5) - (z - 5) * (z - 5);
    return std::max({a(x, y, z), b(x, y, z), ball});
  });
}

using testing_cli::CliRun;
CliRun run(const std::string& args) { return testing_cli::run_htloops(args, scratch()); }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

std::vector<int> loops_genera(const fs::path& volume, const std::string& options = "--iso 0.5") {
  const fs::path json = volume.string() + ".loops.json";
  const CliRun r = run("loops " + volume.string() + " " + options + " -q --json " + json.string());
  EXPECT_EQ(r.code, 0) << r.err;
  std::vector<int> g;
  if (r.code != 0) return g;
  const nlohmann::json report = read_json(json);
  for (const auto& c : report["components"]) g.push_back(c["genus"].get<int>());
  std::sort(g.begin(), g.end());
  return g;
}

int sum(const std::vector<int>& g) {
  int s = 0;
  for (const int x : g) s += x;
  return s;
}

// The written volume has the input's grid, header and voxel type; returns how many values
// differ from the input's.
std::int64_t expect_same_grid(const ScalarVolume& in, const fs::path& out) {
  const ScalarVolume r = read_volume(out.string());
  EXPECT_EQ(r.dims, in.dims);
  EXPECT_EQ(r.file_type, in.file_type);
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(r.spacing[d], in.spacing[d], 1e-6);
    EXPECT_NEAR(r.origin[d], in.origin[d], 1e-5);
  }
  for (int e = 0; e < 9; ++e) EXPECT_NEAR(r.direction[e], in.direction[e], 1e-6);
  std::int64_t changed = 0;
  if (r.values.size() != in.values.size()) return -1;
  for (size_t p = 0; p < r.values.size(); ++p) {
    EXPECT_TRUE(r.values[p] == 0 || r.values[p] == 1) << "value " << r.values[p] << " at " << p;
    changed += r.values[p] != in.values[p];
  }
  return changed;
}

// Runs simplify with --write-volume and --json; checks the report's volume counts against
// the written file and returns the report.
nlohmann::json simplify_to_volume(const ScalarVolume& in, const std::string& stem,
                                  const std::string& options, const std::string& out_ext = "nrrd",
                                  const std::string& loops_options = "--iso 0.5") {
  const fs::path d = scratch();
  const fs::path vol = d / (stem + ".nrrd"), out = d / (stem + ".out." + out_ext),
                 json = d / (stem + ".json");
  write_volume(in, vol.string(), in.file_type);
  // Surgery's caps (the voxel pass, tested below, would remove these handles first).
  const CliRun r = run("simplify --no-voxel-pass " + vol.string() + " " + options + " -o " +
                       (d / (stem + ".ply")).string() + " --write-volume " + out.string() +
                       " --json " + json.string());
  EXPECT_EQ(r.code, 0) << r.err;
  if (r.code != 0) return {};
  EXPECT_NE(r.err.find("--write-volume " + out.string() + ": flipped"), std::string::npos) << r.err;
  const nlohmann::json report = read_json(json);
  const nlohmann::json& v = report["volume"];
  EXPECT_EQ(v["path"], out.string());
  EXPECT_EQ(v["removals"].size(), report["removed"].size());
  std::int64_t per_removal = 0;
  for (const auto& x : v["removals"]) {
    EXPECT_GT(x["flipped"].get<std::int64_t>(), 0);
    per_removal += x["flipped"].get<std::int64_t>();
  }
  const auto flipped = v["flipped_to_outside"].get<std::int64_t>() + v["flipped_to_inside"].get<std::int64_t>();
  EXPECT_EQ(per_removal, flipped);
  // Few voxels: a slab across each removed loop, not a region.
  EXPECT_GT(flipped, 0);
  EXPECT_LT(flipped, static_cast<std::int64_t>(in.values.size()) / 20);
  EXPECT_EQ(expect_same_grid(in, out), flipped);
  // The report's genus is the written volume's, as htloops loops reads it.
  std::vector<int> reported = v["genus"].get<std::vector<int>>();
  std::sort(reported.begin(), reported.end());
  EXPECT_EQ(loops_genera(out, loops_options), reported);
  return report;
}

TEST(WriteVolume, TorusGoesToGenusZero) {
  const ScalarVolume in = solid_torus();
  const fs::path d = scratch();
  write_volume(in, (d / "torus_in.nrrd").string(), in.file_type);
  ASSERT_EQ(loops_genera(d / "torus_in.nrrd"), std::vector<int>{1});
  const nlohmann::json report = simplify_to_volume(in, "torus", "--iso 0.5 --genus0");
  ASSERT_FALSE(report.empty());
  EXPECT_EQ(report["volume"]["genus"], std::vector<int>{0});
  EXPECT_EQ(report["volume"]["outside_value"], 0);
  EXPECT_EQ(report["volume"]["inside_value"], 1);
}

TEST(WriteVolume, CutFlipsToOutsideAndFillToInside) {
  const ScalarVolume in = solid_torus();
  const nlohmann::json cut = simplify_to_volume(in, "cut", "--iso 0.5 --genus0 --prefer cut");
  ASSERT_FALSE(cut.empty());
  EXPECT_EQ(cut["removed"][0]["operation"], "cut");
  EXPECT_GT(cut["volume"]["flipped_to_outside"].get<int>(), 0);
  EXPECT_EQ(cut["volume"]["flipped_to_inside"].get<int>(), 0);
  const nlohmann::json fill = simplify_to_volume(in, "fill", "--iso 0.5 --genus0 --prefer fill");
  ASSERT_FALSE(fill.empty());
  EXPECT_EQ(fill["removed"][0]["operation"], "fill");
  EXPECT_EQ(fill["volume"]["flipped_to_outside"].get<int>(), 0);
  EXPECT_GT(fill["volume"]["flipped_to_inside"].get<int>(), 0);
  EXPECT_EQ(sum(fill["volume"]["genus"].get<std::vector<int>>()), 0);
}

TEST(WriteVolume, DoubleTorusCountOneLowersTheGenusByOne) {
  const ScalarVolume in = double_torus_and_ball();
  const fs::path d = scratch();
  write_volume(in, (d / "dt_in.nrrd").string(), in.file_type);
  ASSERT_EQ(loops_genera(d / "dt_in.nrrd"), (std::vector<int>{0, 2}));
  const nlohmann::json one = simplify_to_volume(in, "dt1", "--iso 0.5 --count 1");
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(one["removed"].size(), 1u);
  std::vector<int> g = one["volume"]["genus"].get<std::vector<int>>();
  std::sort(g.begin(), g.end());
  EXPECT_EQ(g, (std::vector<int>{0, 1}));
  const nlohmann::json all = simplify_to_volume(in, "dt0", "--iso 0.5 --genus0");
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all["volume"]["genus"], (std::vector<int>{0, 0}));
}

TEST(WriteVolume, NiftiAndMetaImageOutputsReadBack) {
  const ScalarVolume in = solid_torus();
  for (const char* ext : {"nii.gz", "mha", "nhdr"}) {
    SCOPED_TRACE(ext);
    const nlohmann::json report = simplify_to_volume(in, std::string("fmt_") + (ext[0] == 'n' && ext[1] == 'i' ? "nii" : ext),
                                                     "--iso 0.5 --genus0", ext);
    ASSERT_FALSE(report.empty());
    EXPECT_EQ(report["volume"]["genus"], std::vector<int>{0});
  }
  // No staging folder is left behind.
  for (const auto& e : fs::directory_iterator(scratch()))
    EXPECT_EQ(e.path().filename().string().rfind(".htloops", 0), std::string::npos) << e.path();
}

TEST(WriteVolume, InsideBelowFlipsTheOtherWay) {
  ScalarVolume in = solid_torus();
  for (double& x : in.values) x = 1 - x;  // the torus is where the value is 0
  const nlohmann::json report =
      simplify_to_volume(in, "below", "--iso 0.5 --inside below --genus0 --prefer cut", "nrrd",
                         "--iso 0.5 --inside below");
  ASSERT_FALSE(report.empty());
  EXPECT_EQ(report["volume"]["outside_value"], 1);
  EXPECT_EQ(report["volume"]["inside_value"], 0);
  EXPECT_GT(report["volume"]["flipped_to_outside"].get<int>(), 0);
  EXPECT_EQ(loops_genera(scratch() / "below.out.nrrd", "--iso 0.5 --inside below"), std::vector<int>{0});
}

// The voxel pass (algorithms/voxel_pass.hpp, on by default for volumes): the handles and tunnels
// of these label maps are thin enough to go by flipping grid points alone; surgery then has
// nothing left, and the written volume holds exactly the pass's flips.
nlohmann::json voxel_pass_run(const ScalarVolume& in, const std::string& stem, const std::string& options,
                              std::string* err = nullptr) {
  const fs::path d = scratch();
  const fs::path vol = d / (stem + ".nrrd"), out = d / (stem + ".out.nrrd"), json = d / (stem + ".json"),
                 mesh = d / (stem + ".ply");
  write_volume(in, vol.string(), in.file_type);
  const CliRun r = run("simplify " + vol.string() + " " + options + " -o " + mesh.string() +
                       " --write-volume " + out.string() + " --json " + json.string());
  EXPECT_EQ(r.code, 0) << r.err;
  if (err) *err = r.err;
  if (r.code != 0) return {};
  EXPECT_NE(r.err.find("voxel pass round 1: removed"), std::string::npos) << r.err;
  const nlohmann::json report = read_json(json);
  const nlohmann::json& p = report["voxel_pass"];
  EXPECT_FALSE(p.is_null());
  const auto flipped = p["flipped_to_outside"].get<std::int64_t>() + p["flipped_to_inside"].get<std::int64_t>();
  EXPECT_GT(flipped, 0);
  EXPECT_LT(flipped, static_cast<std::int64_t>(in.values.size()) / 20);  // as for surgery's caps
  // The written volume differs from the input in exactly the pass's flips (and surgery's).
  EXPECT_EQ(expect_same_grid(in, out),
            flipped + report["volume"]["flipped_to_outside"].get<std::int64_t>() +
                report["volume"]["flipped_to_inside"].get<std::int64_t>());
  // The mesh written is the written volume's iso-surface (same genera), as htloops reads both.
  EXPECT_EQ(loops_genera(out), loops_genera(mesh, ""));
  return report;
}

TEST(WriteVolume, TheVoxelPassRemovesThinHandlesByFlippingGridPoints) {
  const ScalarVolume in = double_torus_and_ball();
  const nlohmann::json all = voxel_pass_run(in, "vp0", "--iso 0.5 --genus0");
  ASSERT_FALSE(all.empty());
  const nlohmann::json& p = all["voxel_pass"];
  EXPECT_EQ(p["cuts"].get<int>() + p["fills"].get<int>() + static_cast<int>(all["removed"].size()), 2);
  EXPECT_EQ(sum(p["genus_before"].get<std::vector<int>>()), 2);
  EXPECT_EQ(loops_genera(scratch() / "vp0.out.nrrd"), (std::vector<int>{0, 0}));

  const nlohmann::json one = voxel_pass_run(in, "vp1", "--iso 0.5 --count 1");
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(one["voxel_pass"]["cuts"].get<int>() + one["voxel_pass"]["fills"].get<int>(), 1);
  EXPECT_TRUE(one["removed"].empty());  // --count 1 was used up by the pass
  EXPECT_EQ(loops_genera(scratch() / "vp1.out.nrrd"), (std::vector<int>{0, 1}));

  const nlohmann::json cut = voxel_pass_run(solid_torus(), "vpcut", "--iso 0.5 --genus0 --prefer cut");
  ASSERT_FALSE(cut.empty());
  EXPECT_EQ(cut["voxel_pass"]["cuts"], 1);
  EXPECT_EQ(cut["voxel_pass"]["fills"], 0);
  EXPECT_EQ(cut["voxel_pass"]["flipped_to_inside"], 0);
  const nlohmann::json fill = voxel_pass_run(solid_torus(), "vpfill", "--iso 0.5 --genus0 --prefer fill");
  ASSERT_FALSE(fill.empty());
  EXPECT_EQ(fill["voxel_pass"]["fills"], 1);
  EXPECT_EQ(fill["voxel_pass"]["flipped_to_outside"], 0);
  EXPECT_EQ(loops_genera(scratch() / "vpfill.out.nrrd"), std::vector<int>{0});
}

// The voxel pass's rollback (util/keep_passing.hpp) on changes of which some fail the
// check: it keeps all the others, toggles a change only when its state changes (one that
// undid changes it did not hold once left the pass's labels wrong), and stops rolling back
// after max_rollbacks, undoing what is left unchecked.
TEST(KeepPassing, RollsBackEachFailingChangeAndKeepsTheOthers) {
  for (const std::vector<size_t>& bad : std::vector<std::vector<size_t>>{{}, {0}, {5}, {9}, {1, 2, 8}, {0, 3, 4, 9}}) {
    SCOPED_TRACE(testing::PrintToString(bad));
    std::vector<char> held(10, 1);
    int checks = 0;
    auto set = [&](size_t j, bool on) {
      EXPECT_NE(static_cast<bool>(held[j]), on) << "change " << j << " set to the state it has";
      held[j] = on ? 1 : 0;
    };
    auto passes = [&] {
      ++checks;
      for (const size_t j : bad)
        if (held[j]) return false;
      return true;
    };
    std::vector<size_t> rolled_back;
    const std::vector<char> kept = keep_passing(10, 8, set, passes, &rolled_back);
    EXPECT_EQ(kept, held);
    EXPECT_EQ(rolled_back, bad);
    for (size_t j = 0; j < 10; ++j)
      EXPECT_EQ(kept[j], std::find(bad.begin(), bad.end(), j) == bad.end() ? 1 : 0) << j;
    EXPECT_LE(checks, 1 + static_cast<int>(bad.size()) * 5);  // a bisection of 10 per rollback
  }
  // With room for one rollback, the second failing change and everything after the first
  // are undone unchecked.
  std::vector<char> held(6, 1);
  const std::vector<char> kept = keep_passing(
      6, 1, [&](size_t j, bool on) { held[j] = on ? 1 : 0; }, [&] { return !held[2] && !held[4]; });
  EXPECT_EQ(kept, (std::vector<char>{1, 1, 0, 0, 0, 0}));
  EXPECT_EQ(held, kept);
}

// A thin torus, which the pass cuts in round 1, beside a thick one, which it leaves to
// surgery (its flips would carve grooves): in round 2 the thick torus is the same component
// as in round 1, and its loops are kept, not computed again.
TEST(WriteVolume, TheVoxelPassKeepsTheLoopsOfComponentsNoFlipTouched) {
  const Field thin = torus(5.5, 2.3, {9, 20, 7.5}), thick = torus(13, 6.2, {38.5, 20, 7.5});
  const ScalarVolume in = label_map({59, 41, 16}, [=](double x, double y, double z) {
    return std::max(thin(x, y, z), thick(x, y, z));
  });
  std::string err;
  const nlohmann::json report = voxel_pass_run(in, "vpkeep", "--iso 0.5 --genus0", &err);
  ASSERT_FALSE(report.empty());
  EXPECT_NE(err.find("loops recomputed on 0 changed component(s), kept on 1 unchanged"), std::string::npos)
      << err;
  const nlohmann::json& p = report["voxel_pass"];
  EXPECT_EQ(p["genus_before"].get<std::vector<int>>(), (std::vector<int>{1, 1}));
  EXPECT_EQ(p["cuts"].get<int>() + p["fills"].get<int>(), 1);
  EXPECT_EQ(p["rounds"].get<int>(), 1);  // round 2 flips nothing
  EXPECT_EQ(report["removed"].size(), 1u);  // surgery removes the thick torus's loop
  EXPECT_EQ(loops_genera(scratch() / "vpkeep.out.nrrd"), (std::vector<int>{0, 0}));
}

// The papers' volume method (`--method volume`, which the voxel pass does not precede):
// HanTun's tunnel loop of the torus, filled by moving the tets of its feature and those
// around them; the written volume carries the fill.
TEST(WriteVolume, TheVolumeMethodsRemovalIsWrittenToo) {
  const ScalarVolume in = solid_torus();
  const fs::path d = scratch();
  const fs::path vol = d / "vm.nrrd", out = d / "vm.out.nrrd", json = d / "vm.json";
  write_volume(in, vol.string(), in.file_type);
  const CliRun r = run("simplify " + vol.string() + " --iso 0.5 --genus0 --method volume --engine hantun -o " +
                       (d / "vm.ply").string() + " --write-volume " + out.string() + " --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json report = read_json(json);
  EXPECT_TRUE(report["voxel_pass"].is_null());
  ASSERT_EQ(report["removed"].size(), 1u);
  EXPECT_EQ(report["removed"][0]["method"], "volume");
  const nlohmann::json& v = report["volume"];
  const auto flipped = v["flipped_to_outside"].get<std::int64_t>() + v["flipped_to_inside"].get<std::int64_t>();
  EXPECT_GT(flipped, 0);
  EXPECT_EQ(expect_same_grid(in, out), flipped);
  EXPECT_EQ(loops_genera(out), std::vector<int>{0});
  EXPECT_EQ(loops_genera(d / "vm.ply", ""), std::vector<int>{0});
}

TEST(WriteVolume, BadExtensionIsAnOutputErrorAndWritesNothing) {
  const ScalarVolume in = solid_torus();
  const fs::path d = scratch();
  write_volume(in, (d / "bad_in.nrrd").string(), in.file_type);
  for (const char* name : {"bad_out.vtk", "bad_out.png", "bad_out"}) {
    SCOPED_TRACE(name);
    const CliRun r = run("simplify " + (d / "bad_in.nrrd").string() + " --iso 0.5 --genus0 -o " +
                         (d / "bad_out.ply").string() + " --write-volume " + (d / name).string());
    EXPECT_EQ(r.code, static_cast<int>(ErrorKind::Output)) << r.err;
    EXPECT_NE(r.err.find("--write-volume"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(d / name));
    EXPECT_FALSE(fs::exists(d / "bad_out.ply"));
  }
}

TEST(WriteVolume, MeshInputIsAUsageError) {
  const fs::path d = scratch();
  const std::string mesh = testing_data::example("eight.off");
  const CliRun r = run("simplify " + mesh + " --genus0 -o " + (d / "m.ply").string() +
                       " --write-volume " + (d / "m.nrrd").string());
  EXPECT_EQ(r.code, static_cast<int>(ErrorKind::Usage)) << r.err;
  EXPECT_NE(r.err.find("--write-volume needs a volume input"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "m.nrrd"));
  EXPECT_FALSE(fs::exists(d / "m.ply"));
}

// ---- the library --------------------------------------------------------------------

int extracted_genus(const ScalarVolume& v, const IsoOptions& iso) {
  const Surface s = validate_surface(extract_iso_surface(v, iso), "t");
  int g = 0;
  for (const SurfaceComponent& c : s.components) g += c.genus;
  return g;
}

// A disk across the torus's tube at angle 0 (the plane y = centre, x > centre), in world
// coordinates of the label map's grid.
Point world_of(const ScalarVolume& v, double i, double j, double k) {
  Point p{};
  const Point idx = {i * v.spacing[0], j * v.spacing[1], k * v.spacing[2]};
  for (int r = 0; r < 3; ++r)
    p[r] = v.origin[r] + v.direction[3 * r] * idx[0] + v.direction[3 * r + 1] * idx[1] +
           v.direction[3 * r + 2] * idx[2];
  return p;
}

std::vector<std::array<Point, 3>> meridian_disk(const ScalarVolume& v, double radius) {
  auto world = [&](double i, double j, double k) { return world_of(v, i, j, k); };
  std::vector<std::array<Point, 3>> out;
  const int n = 24;
  for (int s = 0; s < n; ++s) {
    const double a = 2 * M_PI * s / n, b = 2 * M_PI * (s + 1) / n;
    out.push_back({world(11.5 + 6.5, 11.5, 5),
                   world(11.5 + 6.5 + radius * std::cos(a), 11.5, 5 + radius * std::sin(a)),
                   world(11.5 + 6.5 + radius * std::cos(b), 11.5, 5 + radius * std::sin(b))});
  }
  return out;
}

TEST(LabelRepair, AMeridianDiskCutsTheTorus) {
  const ScalarVolume in = solid_torus();
  const IsoOptions iso;
  ASSERT_EQ(extracted_genus(in, iso), 1);
  const auto disk = meridian_disk(in, 3.5);
  const LabelRepairResult r = repair_labels(in, iso, {{true, &disk, 0}}, {1}, "t");
  EXPECT_EQ(r.genus, std::vector<int>{0});
  EXPECT_GT(r.flipped_to_outside, 0);
  EXPECT_EQ(r.flipped_to_inside, 0);
  EXPECT_EQ(extracted_genus(r.volume, iso), 0);
}

TEST(LabelRepair, RetriesOrRefusesWhatItCannotMakeRight) {
  const ScalarVolume in = solid_torus();
  const IsoOptions iso;
  auto error_of = [&](const std::vector<std::array<Point, 3>>& cap, bool cut, int before) {
    try {
      repair_labels(in, iso, {{cut, &cap, 0}}, {before}, "t.nrrd");
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Output);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // A cut across no inside point: no slab at all.
  const std::vector<std::array<Point, 3>> away = {
      {world_of(in, -20, -20, -20), world_of(in, -16, -20, -20), world_of(in, -20, -16, -20)}};
  EXPECT_NE(error_of(away, true, 1).find("t.nrrd: --write-volume: the grid points along removal 0 (a cut "
                                         "handle) do not make a clean slab"),
            std::string::npos);
  // A small disk inside the tube: its own voxels hollow a cavity (the Euler characteristic
  // rises by one as for a cut), the check after re-extraction refuses that, and the next
  // clean choice, grown layers, cuts the tube.
  const auto small = meridian_disk(in, 0.7);
  const LabelRepairResult r = repair_labels(in, iso, {{true, &small, 0}}, {1}, "t.nrrd");
  EXPECT_EQ(r.genus, std::vector<int>{0});
  ASSERT_EQ(r.caps.size(), 1u);
  EXPECT_TRUE(r.caps[0].layers > 0 || r.caps[0].nearby_point);
  EXPECT_EQ(extracted_genus(r.volume, iso), 0);
  // A genus that is not the volume's.
  EXPECT_NE(error_of(meridian_disk(in, 3.5), true, 2).find("the volume's own iso-surface does not have"),
            std::string::npos);
  // With drop_failing (what simplify uses) the cap without a slab is left out and the other
  // carried (the genus given is the volume's; the two caps claim one handle each).
  LabelRepairOptions drop;
  drop.drop_failing = true;
  const auto disk = meridian_disk(in, 3.5);
  const LabelRepairResult partial =
      repair_labels(in, iso, {{true, &away, 0}, {true, &disk, 0}}, {1}, "t.nrrd", drop);
  EXPECT_EQ(partial.dropped, std::vector<size_t>{0});
  EXPECT_NE(partial.dropped_reason.find("removal 0 (a cut handle) do not make a clean slab"), std::string::npos)
      << partial.dropped_reason;
  ASSERT_EQ(partial.caps.size(), 2u);
  EXPECT_EQ(partial.caps[0].flipped, 0);
  EXPECT_GT(partial.caps[1].flipped, 0);
  EXPECT_EQ(partial.genus, std::vector<int>{0});  // the torus, cut by the disk
  EXPECT_EQ(extracted_genus(partial.volume, iso), 0);
}

}  // namespace
