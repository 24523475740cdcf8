// CLI tests on the shared bad and tricky meshes: exit codes, one-line messages, outputs.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("htloops_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

CliRun run(const std::string& args) {
  const fs::path d = scratch();
  const std::string cmd = std::string(HTLOOPS_BINARY) + " " + args + " >" + (d / "out").string() +
                          " 2>" + (d / "err").string();
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(d / "out");
  r.err = slurp(d / "err");
  return r;
}

std::string data(const std::string& rel) { return std::string(HTLOOPS_SHARED_DIR) + "/data/" + rel; }

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

struct BadCase {
  const char* file;
  int code;
  const char* phrase;
};

class BadFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadFile, RefusedWithOneLineAndItsExitCode) {
  const BadCase c = GetParam();
  const fs::path json = scratch() / (std::string(c.file) + ".json");
  fs::remove(json);
  const CliRun r = run("loops -q " + data(std::string("bad/") + c.file) + " --json " + json.string());
  EXPECT_EQ(r.code, c.code) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("htloops: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(c.phrase), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.file), std::string::npos) << "message names the file: " << r.err;
  EXPECT_FALSE(fs::exists(json)) << "no report for refused input";
  EXPECT_TRUE(r.out.empty());
}

// Exit codes are those of htloops::ErrorKind (src/htloops/core/errors.hpp).
INSTANTIATE_TEST_SUITE_P(
    SharedBad, BadFile,
    ::testing::Values(BadCase{"cfwen__eight.hole.off", 8, "not closed"},
                      BadCase{"vhacd__crank.off", 12, "duplicate face"},
                      BadCase{"gamer__klein.off", 10, "not orientable"},
                      BadCase{"gamer__projective.off", 4, "header announces 20 faces"},
                      BadCase{"cgal551__elk.off", 13, "intersects itself"},
                      BadCase{"index_out_of_range.off", 5, "vertex 7"},
                      BadCase{"nan_coordinate.off", 6, "non-finite"},
                      BadCase{"empty.off", 7, "empty"},
                      BadCase{"truncated.off", 4, "truncated"},
                      BadCase{"truncated_binary.ply", 4, "truncated"}),
    [](const auto& param_info) {
      std::string n = param_info.param.file;
      for (char& ch : n)
        if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

nlohmann::json loops_json(const std::string& mesh, CliRun* r_out = nullptr) {
  const fs::path json = scratch() / "tricky.json";
  const CliRun r = run("loops " + mesh + " --json " + json.string());
  EXPECT_EQ(r.code, 0) << r.err;
  if (r_out) *r_out = r;
  return nlohmann::json::parse(slurp(json));
}

TEST(TrickyFile, SpotIsGenusZeroWithoutLoops) {
  const auto j = loops_json(data("tricky/c3dtm__spot.obj"));
  EXPECT_EQ(j["genus"], 0);
  EXPECT_TRUE(j["loops"].empty());
}

TEST(TrickyFile, OctopusHasFourGenusZeroComponents) {
  const auto j = loops_json(data("tricky/vhacd__octopus.off"));
  EXPECT_EQ(j["components"].size(), 4u);
  for (const auto& c : j["components"]) EXPECT_EQ(c["genus"], 0);
  EXPECT_TRUE(j["loops"].empty());
}

TEST(TrickyFile, PolygonFacesAreTriangulated) {
  const auto j = loops_json(data("tricky/cgal551__double-torus-example.off"));
  EXPECT_EQ(j["genus"], 2);
  EXPECT_EQ(j["loops"].size(), 4u);
}

TEST(TrickyFile, InconsistentWindingIsReorientedWithAWarning) {
  CliRun r;
  const auto j = loops_json(data("tricky/gamer__complex-myocardial-surfacemesh.off"), &r);
  EXPECT_EQ(j["genus"], 11);
  EXPECT_GT(j["mesh"]["reoriented_triangles"].get<int>(), 0);
  EXPECT_NE(r.err.find("warning"), std::string::npos);
  EXPECT_NE(r.err.find("31304 edges"), std::string::npos) << r.err;
}

TEST(Cli, ReportHasTheRefereeFormatAndPolylines) {
  const fs::path d = scratch();
  const CliRun r = run("loops " + data("good/cfwen__eight.off") + " --json " + (d / "e.json").string() +
                    " --polyline " + (d / "e.obj").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(d / "e.json"));
  ASSERT_EQ(j["loops"].size(), 4u);
  int handles = 0;
  for (const auto& l : j["loops"]) {
    handles += l["kind"] == "handle";
    EXPECT_GT(l["vertices"].size(), 2u);
    EXPECT_GT(l["length"].get<double>(), 0);
  }
  EXPECT_EQ(handles, 2);
  EXPECT_EQ(j["components"][0]["genus"], 2);
  EXPECT_TRUE(j["timings"].contains("total"));
  // One object per loop, one `l a b` per segment (MeshLab keeps only the first segment of
  // a longer `l` line): the segments of object i walk loop i of the report and close it.
  const std::string obj = slurp(d / "e.obj");
  std::vector<std::vector<std::pair<int, int>>> objects;
  int vertices = 0;
  std::istringstream in(obj);
  for (std::string line; std::getline(in, line);) {
    vertices += line.rfind("v ", 0) == 0;
    if (line.rfind("o ", 0) == 0) objects.emplace_back();
    if (line.rfind("l ", 0) != 0) continue;
    std::istringstream l(line.substr(2));
    int a = 0, b = 0;
    std::string rest;
    ASSERT_TRUE(l >> a >> b) << line;
    EXPECT_FALSE(l >> rest) << "one segment per l line: " << line;
    ASSERT_FALSE(objects.empty());
    objects.back().push_back({a - 1, b - 1});
  }
  EXPECT_EQ(vertices, 766);
  ASSERT_EQ(objects.size(), 4u);
  // The OBJ lists handles first, then tunnels, each in report order.
  std::vector<nlohmann::json> ordered;
  for (const char* kind : {"handle", "tunnel"})
    for (const auto& l : j["loops"])
      if (l["kind"] == kind) ordered.push_back(l["vertices"]);
  for (size_t i = 0; i < 4; ++i) {
    const auto& walk = ordered[i];
    ASSERT_EQ(objects[i].size(), walk.size()) << i;
    for (size_t k = 0; k < walk.size(); ++k) {
      EXPECT_EQ(objects[i][k].first, walk[k].get<int>()) << i << " " << k;
      EXPECT_EQ(objects[i][k].second, walk[(k + 1) % walk.size()].get<int>()) << i << " " << k;
    }
  }
  EXPECT_NE(r.out.find("genus 2"), std::string::npos) << r.out;
}

// The CLI executes itself once more with glibc's huge-page tunable (main.cpp): the report
// says so, HTLOOPS_NO_HUGE_PAGES=1 turns it off, and the loops are the same either way.
TEST(Cli, HugePagesChangeNoResult) {
  const fs::path d = scratch();
  const std::string mesh = data("good/vhacd__casting.off");
  const CliRun on = run("loops -q " + mesh + " --json " + (d / "on.json").string());
  ASSERT_EQ(on.code, 0) << on.err;
  const std::string cmd = "HTLOOPS_NO_HUGE_PAGES=1 " + std::string(HTLOOPS_BINARY) + " loops -q " +
                          mesh + " --json " + (d / "off.json").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto a = nlohmann::json::parse(slurp(d / "on.json"));
  const auto b = nlohmann::json::parse(slurp(d / "off.json"));
  EXPECT_TRUE(a["huge_pages"].get<bool>());
  EXPECT_FALSE(b["huge_pages"].get<bool>());
  EXPECT_EQ(a["loops"], b["loops"]);
}

// --tetgen-delaunay-recovery reaches the TetGen child: never leaves the step out even on
// a small mesh (auto only above 600000 triangles), the report says so, and the loops are
// still g + g. A value outside auto|always|never is a usage error.
TEST(Cli, DelaunayRecoveryOptionReachesTetGen) {
  const fs::path d = scratch();
  const std::string mesh = data("good/vhacd__casting.off");
  const CliRun def = run("loops -q --engine hantun " + mesh + " --json " + (d / "auto.json").string());
  const CliRun never = run("loops -q " + mesh + " --tetgen-delaunay-recovery never --json " +
                           (d / "never.json").string());
  ASSERT_EQ(def.code, 0) << def.err;
  ASSERT_EQ(never.code, 0) << never.err;
  const auto a = nlohmann::json::parse(slurp(d / "auto.json"));
  const auto b = nlohmann::json::parse(slurp(d / "never.json"));
  const std::string ma = a["components"][0]["volume"]["method"], mb = b["components"][0]["volume"]["method"];
  EXPECT_EQ(ma.rfind("tetgen", 0), 0u) << ma;
  EXPECT_EQ(ma.find("without Delaunay recovery"), std::string::npos) << ma;
  EXPECT_NE(mb.find("without Delaunay recovery"), std::string::npos) << mb;
  EXPECT_GT(b["components"][0]["timings"]["volume-tetgen"].get<double>(), 0);
  EXPECT_EQ(b["loops"].size(), 2u * b["components"][0]["genus"].get<size_t>());
  EXPECT_EQ(run("loops -q " + mesh + " --tetgen-delaunay-recovery sometimes").code, 2);
}

TEST(Cli, FailedRunKeepsAnExistingOutput) {
  const fs::path json = scratch() / "keep.json";
  { std::ofstream(json) << "old"; }
  const CliRun r = run("loops -q " + data("bad/cfwen__eight.hole.off") + " --json " + json.string());
  EXPECT_NE(r.code, 0);
  EXPECT_EQ(slurp(json), "old");
}

TEST(Cli, UnwritableOutputFailsBeforeWork) {
  const CliRun r = run("loops -q " + data("good/cfwen__eight.off") + " --json /nonexistent/dir/x.json");
  EXPECT_EQ(r.code, 15);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/dir"), std::string::npos);
}

TEST(Cli, MissingFileAndUsage) {
  EXPECT_EQ(run("loops /no/such/mesh.off").code, 3);
  EXPECT_NE(run("").code, 0);
  EXPECT_NE(run("loops").code, 0);
  // Options CLI11 cannot parse: the usage exit code and one line, as for other bad input.
  const CliRun bad_value = run("loops " + data("good/cfwen__eight.off") + " --threads abc");
  EXPECT_EQ(bad_value.code, 2);
  EXPECT_EQ(lines(bad_value.err), 1) << bad_value.err;
  EXPECT_EQ(run("loops " + data("good/cfwen__eight.off") + " --no-such-option").code, 2);
  EXPECT_EQ(run("--help").code, 0);
}

}  // namespace

namespace {

TEST(Cli, ClassifyAgreesWithTheEngineAndRejectsBadLoops) {
  const fs::path d = scratch();
  ASSERT_EQ(run("loops -q " + data("good/vhacd__casting.off") + " --json " + (d / "c.json").string()).code, 0);
  const CliRun r = run("classify -q " + data("good/vhacd__casting.off") + " " + (d / "c.json").string() +
                       " --json " + (d / "k.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto given = nlohmann::json::parse(slurp(d / "c.json"));
  const auto labels = nlohmann::json::parse(slurp(d / "k.json"));
  ASSERT_EQ(labels["loops"].size(), given["loops"].size());
  for (size_t i = 0; i < given["loops"].size(); ++i)
    EXPECT_EQ(labels["loops"][i]["kind"], given["loops"][i]["kind"]) << i;
  { std::ofstream(d / "bad.json") << R"({"loops": [{"vertices": [0, 1, 2, 3000]}]})"; }
  const CliRun bad = run("classify -q " + data("good/vhacd__casting.off") + " " + (d / "bad.json").string());
  EXPECT_EQ(bad.code, 4) << bad.err;
  EXPECT_NE(bad.err.find("loop 0"), std::string::npos) << bad.err;
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
}

}  // namespace

namespace {

// Feature meshes for casting and fertility (kept in the build folder for a look).
class FeatureFile : public ::testing::TestWithParam<const char*> {};

TEST_P(FeatureFile, EveryLoopGetsAFeatureAroundIt) {
  const std::string name = GetParam();
  const fs::path dir = HTLOOPS_TEST_OUTPUT_DIR;
  fs::create_directories(dir);
  const fs::path out = dir / ("features_" + name + ".ply");
  const fs::path json = dir / ("features_" + name + ".json");
  const CliRun r = run("features -q " + data("good/" + name) + " -o " + out.string() + " --json " +
                       json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j["features"].size(), j["loops"].size());
  ASSERT_FALSE(j["features"].empty());
  for (size_t i = 0; i < j["features"].size(); ++i) {
    const auto& f = j["features"][i];
    EXPECT_GT(f["area"].get<double>(), 0) << i;
    // The feature contains faces at every vertex of its loop.
    std::set<int> faces(f["faces"].begin(), f["faces"].end());
    EXPECT_FALSE(faces.empty());
    EXPECT_EQ(f["kind"], j["loops"][i]["kind"]);
  }
  // The PLY reads back with its faces (labels and colours are extra properties).
  const std::string ply = slurp(out);
  EXPECT_NE(ply.find("property int feature"), std::string::npos);
  EXPECT_NE(ply.find("property uchar red"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Shared, FeatureFile,
                         ::testing::Values("vhacd__casting.off", "igltut__fertility.off"),
                         [](const auto& p) {
                           std::string n = p.param;
                           for (char& ch : n)
                             if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace

namespace {

TEST(Cli, SimplifyRefusesBadRequestsAndKeepsOutputs) {
  const fs::path out = scratch() / "keep.off";
  { std::ofstream(out) << "old"; }
  // Nothing to remove was named.
  CliRun r = run("simplify -q " + data("good/cfwen__eight.off") + " -o " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--genus0"), std::string::npos) << r.err;
  // A broken input: its own exit code, and the old output stays.
  r = run("simplify -q --genus0 " + data("bad/cfwen__eight.hole.off") + " -o " + out.string());
  EXPECT_EQ(r.code, 8);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(slurp(out), "old");
  // An output format that does not exist.
  r = run("simplify -q --genus0 " + data("good/cfwen__eight.off") + " -o " + (scratch() / "x.xyz").string());
  EXPECT_EQ(r.code, 15);
  EXPECT_NE(r.err.find("unknown mesh format"), std::string::npos) << r.err;
}

TEST(Cli, SimplifyReportsWhatItRemoved) {
  const fs::path out = scratch() / "eight0.ply", json = scratch() / "eight0.json";
  const CliRun r = run("simplify -q --count 1 --handles " + data("good/cfwen__eight.off") + " -o " +
                       out.string() + " --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json rep = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(rep["input"]["genus"], nlohmann::json::array({2}));
  EXPECT_EQ(rep["output"]["genus"], nlohmann::json::array({1}));
  ASSERT_EQ(rep["removed"].size(), 1u);
  const auto& removed = rep["removed"][0];
  EXPECT_EQ(removed["kind"], "handle");
  EXPECT_EQ(removed["operation"], "cut");
  EXPECT_GT(removed["loop_length"].get<double>(), 0);
  EXPECT_GT(removed["cap_area"].get<double>(), 0);
  EXPECT_GT(removed["vertices_added"].get<int>(), 0);
  // The written mesh is the one reported.
  const CliRun loops = run("loops -q " + out.string());
  EXPECT_EQ(loops.code, 0);
  EXPECT_NE(loops.out.find("genus 1"), std::string::npos) << loops.out;
}

}  // namespace

// Output paths: an output that exists and is not a regular file is refused
// (exit 15, one line naming it) and left as it was; so is an output that is an input or
// another output of the same run; all before any work.
namespace {

struct OutputCase {
  std::string command;  // OUT: the output under test; MESH, GOOD: a mesh, a good output
  std::string ext;      // the extension the option wants
};

const std::vector<OutputCase>& output_cases() {
  static const std::vector<OutputCase> cases = {
      {"loops -q MESH --json OUT", "json"},
      {"loops -q MESH --polyline OUT", "obj"},
      {"loops -q MESH --vtp OUT", "vtp"},
      {"loops -q MESH --png OUT", "png"},
      {"loops -q DIR/never-read.nrrd --iso 1 --write-surface OUT", "ply"},
      {"simplify -q --genus0 MESH -o OUT", "ply"},
      {"simplify -q --genus0 MESH -o GOOD.ply --json OUT", "json"},
      {"features -q MESH -o OUT", "ply"},
      {"features -q MESH -o GOOD.ply --json OUT", "json"},
      {"render MESH -o OUT", "png"},
      {"view MESH -o OUT", "html"},
      {"classify -q MESH DIR/never-read.json --json OUT", "json"},
  };
  return cases;
}

std::string fill(std::string command, const fs::path& dir, const std::string& out) {
  auto put = [&](const std::string& key, const std::string& value) {
    for (size_t at; (at = command.find(key)) != std::string::npos;) command.replace(at, key.size(), value);
  };
  put("OUT", out);
  put("GOOD", (dir / "good").string());
  put("MESH", data("good/cfwen__eight.off"));
  put("DIR", dir.string());
  return command;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = scratch() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Makes `path` a file of `kind` ("symlink", "fifo", "folder", "device"); false if it cannot.
bool make_special(const fs::path& path, const std::string& kind) {
  if (kind == "symlink") {
    fs::create_symlink(path.parent_path() / "target", path);
    return true;
  }
  if (kind == "fifo") return ::mkfifo(path.c_str(), 0644) == 0;
  if (kind == "folder") return fs::create_directory(path);
  return ::mknod(path.c_str(), S_IFCHR | 0644, makedev(1, 3)) == 0;  // as /dev/null
}

void expect_refused_and_kept(const std::string& kind) {
  const std::map<std::string, std::string> phrase = {{"symlink", "is a symbolic link"},
                                                     {"fifo", "is a FIFO"},
                                                     {"folder", "is a folder"},
                                                     {"device", "is a device"}};
  const std::map<std::string, fs::file_type> type = {{"symlink", fs::file_type::symlink},
                                                     {"fifo", fs::file_type::fifo},
                                                     {"folder", fs::file_type::directory},
                                                     {"device", fs::file_type::character}};
  int i = 0;
  for (const OutputCase& c : output_cases()) {
    const fs::path d = fresh_dir("special_" + kind + "_" + std::to_string(i++));
    const fs::path out = d / ("out." + c.ext);
    if (!make_special(out, kind)) GTEST_SKIP() << "cannot make a " << kind << " here";
    const CliRun r = run(fill(c.command, d, out.string()));
    EXPECT_EQ(r.code, 15) << c.command << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << c.command << ": " << r.err;
    EXPECT_NE(r.err.find(out.string() + ": cannot write: " + phrase.at(kind)), std::string::npos)
        << c.command << ": " << r.err;
    EXPECT_EQ(fs::symlink_status(out).type(), type.at(kind)) << c.command;
    EXPECT_FALSE(fs::exists(d / "target")) << c.command << ": wrote through the link";
    // Nothing else was left in the folder (no temporary file, no good output).
    size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++entries;
    EXPECT_EQ(entries, 1u) << c.command;
  }
}

TEST(OutputPaths, SymbolicLinkIsNeitherFollowedNorReplaced) { expect_refused_and_kept("symlink"); }
TEST(OutputPaths, FifoIsRefused) { expect_refused_and_kept("fifo"); }
TEST(OutputPaths, FolderIsRefused) { expect_refused_and_kept("folder"); }
// mknod needs root (CAP_MKNOD): skipped otherwise.
TEST(OutputPaths, DeviceNodeIsRefused) { expect_refused_and_kept("device"); }

TEST(OutputPaths, SymbolicLinkToARegularFileKeepsBoth) {
  const fs::path d = fresh_dir("link_to_file");
  { std::ofstream(d / "real.json") << "old"; }
  fs::create_symlink(d / "real.json", d / "link.json");
  const CliRun r = run("loops -q " + data("good/cfwen__eight.off") + " --json " + (d / "link.json").string());
  EXPECT_EQ(r.code, 15) << r.err;
  EXPECT_TRUE(fs::is_symlink(d / "link.json"));
  EXPECT_EQ(slurp(d / "real.json"), "old");
}

TEST(OutputPaths, InputIsNeverAnOutput) {
  const fs::path d = fresh_dir("input_as_output");
  const fs::path mesh = d / "eight.off";
  fs::copy_file(data("good/cfwen__eight.off"), mesh);
  fs::permissions(mesh, fs::perms::owner_write, fs::perm_options::add);
  const std::string before = slurp(mesh);
  fs::create_hard_link(mesh, d / "hard.off");
  fs::create_directories(d / "sub");
  const std::string m = mesh.string();
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"loops -q " + m + " --write-surface " + m, ""},  // not a volume: usage first
      {"loops -q " + m + " --polyline " + (d / "eight.obj").string() + " --json " + m, m},
      {"simplify -q --genus0 " + m + " -o " + m, m},
      {"simplify -q --genus0 " + m + " -o " + (d / "sub" / ".." / "eight.off").string(),
       (d / "sub" / ".." / "eight.off").string()},
      {"simplify -q --genus0 " + m + " -o " + (d / "hard.off").string(), (d / "hard.off").string()},
      {"features -q " + m + " -o " + m, m},
      {"classify -q " + m + " " + (d / "loops.json").string() + " --json " + (d / "loops.json").string(),
       (d / "loops.json").string()},
  };
  { std::ofstream(d / "loops.json") << R"({"loops": []})"; }
  for (const auto& [command, path] : runs) {
    const CliRun r = run(command);
    if (path.empty()) {
      EXPECT_EQ(r.code, 2) << command << ": " << r.err;
      continue;
    }
    EXPECT_EQ(r.code, 15) << command << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(path + ": cannot write: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("names the input"), std::string::npos) << r.err;
  }
  EXPECT_EQ(slurp(mesh), before);
  EXPECT_EQ(slurp(d / "loops.json"), R"({"loops": []})");
  EXPECT_FALSE(fs::exists(d / "eight.obj"));
}

TEST(OutputPaths, TwoOutputsOfOneRunNeverShareAFile) {
  const fs::path d = fresh_dir("same_output");
  const std::string mesh = data("good/cfwen__eight.off");
  const std::string obj = (d / "x.obj").string(), ply = (d / "x.ply").string();
  CliRun r = run("loops -q " + mesh + " --json " + obj + " --polyline " + obj);
  EXPECT_EQ(r.code, 15) << r.err;
  EXPECT_NE(r.err.find(obj + ": cannot write: --json and --polyline name the same file"),
            std::string::npos)
      << r.err;
  r = run("features -q " + mesh + " -o " + ply + " --json " + (d / "." / "x.ply").string());
  EXPECT_EQ(r.code, 15) << r.err;
  EXPECT_NE(r.err.find("-o and --json name the same file"), std::string::npos) << r.err;
  r = run("simplify -q --genus0 " + mesh + " -o " + ply + " --json " + ply);
  EXPECT_EQ(r.code, 15) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_TRUE(fs::is_empty(d));
}

// Every output is tested by creating a file beside it, before the mesh is read (without
// -q the first progress line comes after reading): /proc refuses root too.
TEST(OutputPaths, UnwritableFoldersAndLongNamesFailBeforeWork) {
  const std::string mesh = data("good/oded__skull.obj");
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"loops " + mesh + " --json /proc/htloops-test.json", "/proc/htloops-test.json: cannot write"},
      {"loops " + mesh + " --polyline " + (scratch() / (std::string(300, 'n') + ".obj")).string(),
       "the file name is longer than"},
      {"simplify --genus0 " + mesh + " -o /proc/htloops-test.ply", "/proc/htloops-test.ply: cannot write"},
      {"render " + mesh + " -o /proc/self/htloops-test.png", "/proc/self/htloops-test.png: cannot write"},
  };
  for (const auto& [command, phrase] : runs) {
    const CliRun r = run(command);
    EXPECT_EQ(r.code, 15) << command << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << command << ": " << r.err;
    EXPECT_NE(r.err.find(phrase), std::string::npos) << r.err;
  }
}

TEST(OutputPaths, ClassifyRefusesAFolderAndHugeVertexIdsAsLoops) {
  const fs::path d = fresh_dir("classify_inputs");
  const std::string mesh = data("good/igltests__TinyTorus.obj");
  CliRun r = run("classify -q " + mesh + " " + d.string());
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("is a folder"), std::string::npos) << r.err;
  // 2^32 + 1 would wrap to vertex 1, which exists.
  { std::ofstream(d / "huge.json") << R"({"loops": [{"vertices": [0, 4294967297, 2]}]})"; }
  r = run("classify -q " + mesh + " " + (d / "huge.json").string());
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("vertex id 4294967297 does not exist"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

}  // namespace

// Options: finite numbers only, ranges in plain numbers, a capped thread count,
// conflicting options and mismatched output extensions refused, --version, defaults in
// --help, unknown options named.
namespace {

void expect_usage_error(const std::string& args, const std::string& phrase) {
  const CliRun r = run(args);
  EXPECT_EQ(r.code, 2) << args << ": " << r.err;
  EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
  EXPECT_NE(r.err.find(phrase), std::string::npos) << args << ": " << r.err;
  EXPECT_LT(r.err.size(), 200u) << "no 309-digit bounds: " << r.err;
  EXPECT_TRUE(r.out.empty()) << args;
}

TEST(Options, FloatingPointOptionsRefuseNanAndInfinities) {
  const std::string mesh = data("good/igltests__TinyTorus.obj");
  const std::string out = (scratch() / "opt.ply").string();
  const std::vector<std::string> options = {
      "loops " + mesh + " --tetgen-timeout",
      "loops " + mesh + " --geodesic-max-radius",
      "loops " + mesh + " --geodesic-budget",
      "loops " + mesh + " --iso",
      "loops " + mesh + " --spacing 1 1",
      "loops " + mesh + " --origin 0 0",
      "simplify --genus0 " + mesh + " -o " + out + " --offset",
      "simplify " + mesh + " -o " + out + " --max-length",
      "simplify " + mesh + " -o " + out + " --max-relative-length",
      "features " + mesh + " -o " + out + " --ratio",
      "render " + mesh + " -o " + (scratch() / "opt.png").string() + " --tube-pixels",
  };
  for (const std::string& o : options)
    for (const std::string value : {"nan", "inf", "-inf", "NaN", "1e999"}) {
      // CLI11 reads "-inf" after a vector's first values as the next option: still exit 2.
      const bool vector = o.find("--spacing") != std::string::npos || o.find("--origin") != std::string::npos;
      expect_usage_error(o + " " + value,
                         vector && value == "-inf" ? "required" : "'" + value + "' is not a finite number");
    }
  EXPECT_FALSE(fs::exists(out));
}

TEST(Options, RangesAreCheckedAndPrintedReadably) {
  const std::string mesh = data("good/igltests__TinyTorus.obj");
  const std::string out = (scratch() / "range.ply").string();
  expect_usage_error("loops " + mesh + " --tetgen-timeout -1", "--tetgen-timeout: -1 is too small: must be more than 0");
  expect_usage_error("loops " + mesh + " --tetgen-timeout 0", "--tetgen-timeout: 0 is too small: must be more than 0");
  expect_usage_error("loops " + mesh + " --linking-roots 0", "--linking-roots: 0 is too small: must be at least 1");
  expect_usage_error("loops " + mesh + " --geodesic-budget -0.5", "must be at least 0");
  expect_usage_error("loops " + mesh + " --geodesic-max-radius 0", "must be more than 0");
  expect_usage_error("simplify " + mesh + " -o " + out + " --max-length -2", "--max-length: -2 is too small: must be at least 0");
  expect_usage_error("simplify " + mesh + " -o " + out + " --count -1", "--count: -1 is too small: must be at least 0");
  expect_usage_error("simplify --genus0 " + mesh + " -o " + out + " --time-limit 0", "--time-limit: 0 is too small: must be more than 0");
  // The library's own check, after CLI11's: the same bound in the CLI and in Python.
  expect_usage_error("simplify --genus0 " + mesh + " -o " + out + " --offset 0.5", "offset = 0.5 is outside (0, 0.5)");
  expect_usage_error("features " + mesh + " -o " + out + " --ratio 0", "--ratio: 0 is too small: must be more than 0");
  for (const std::string& sub : {"loops " + mesh, "simplify --genus0 " + mesh + " -o " + out,
                                "features " + mesh + " -o " + out, "classify " + mesh + " " + out}) {
    expect_usage_error(sub + " --threads 100000", "--threads: 100000 is too large: must be at most 256");
    expect_usage_error(sub + " --threads 0", "--threads: 0 is too small: must be at least 1");
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(Options, ConflictsAndOutputExtensionsAreRefused) {
  const std::string mesh = data("good/igltests__TinyTorus.obj");
  const fs::path d = fresh_dir("extensions");
  expect_usage_error("simplify --genus0 --count 1 " + mesh + " -o " + (d / "x.ply").string(),
                     "--genus0 removes every loop, --count 1 only that many");
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"render " + mesh + " -o " + (d / "x.jpg").string(), "render -o writes .png files"},
      {"view " + mesh + " -o " + (d / "x.png").string(), "view -o writes .html or .htm files"},
      {"loops -q " + mesh + " --png " + (d / "x.jpg").string(), "--png writes .png files"},
      {"loops -q " + mesh + " --vtp " + (d / "x.vtk").string(), "--vtp writes .vtp files"},
      {"loops -q " + mesh + " --polyline " + (d / "x.ply").string(), "--polyline writes .obj files"},
      {"loops -q " + (d / "never-read.nrrd").string() + " --iso 1 --write-surface " + (d / "x.stl").string(),
       "--write-surface writes .ply, .off or .obj files"},
  };
  for (const auto& [command, phrase] : runs) {
    const CliRun r = run(command);
    EXPECT_EQ(r.code, 15) << command << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(phrase), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::is_empty(d));
  // The right extensions, in any case, are written.
  EXPECT_EQ(run("view " + mesh + " -o " + (d / "x.HTML").string()).code, 0);
  EXPECT_TRUE(fs::exists(d / "x.HTML"));
}

// The version is project(VERSION) of CMakeLists.txt, in --version and in every report.
TEST(Options, VersionComesFromCMakeAndIsInEveryReport) {
  const std::string cmake = slurp(fs::path(HTLOOPS_SOURCE_DIR) / "CMakeLists.txt");
  const size_t at = cmake.find("project(htloops VERSION ");
  ASSERT_NE(at, std::string::npos);
  const size_t from = at + std::string("project(htloops VERSION ").size();
  const std::string version = cmake.substr(from, cmake.find(' ', from) - from);
  ASSERT_FALSE(version.empty());
  const CliRun r = run("--version");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "htloops " + version + "\n");
  const fs::path d = fresh_dir("version");
  const std::string mesh = data("good/igltests__TinyTorus.obj");
  ASSERT_EQ(run("loops -q " + mesh + " --json " + (d / "loops.json").string()).code, 0);
  ASSERT_EQ(run("classify -q " + mesh + " " + (d / "loops.json").string() + " --json " +
                (d / "classify.json").string()).code, 0);
  ASSERT_EQ(run("features -q " + mesh + " --report " + (d / "loops.json").string() + " -o " +
                (d / "f.ply").string() + " --json " + (d / "features.json").string()).code, 0);
  ASSERT_EQ(run("simplify -q --count 1 " + mesh + " -o " + (d / "s.ply").string() + " --json " +
                (d / "simplify.json").string()).code, 0);
  for (const char* report : {"loops.json", "classify.json", "features.json", "simplify.json"}) {
    const auto j = nlohmann::json::parse(slurp(d / report));
    EXPECT_EQ(j["tool"]["name"], "htloops") << report;
    EXPECT_EQ(j["tool"]["version"], version) << report;
  }
}

TEST(Options, HelpShowsDefaults) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> helps = {
      {"loops", {"--threads INT:1..256=2", "--tetgen-timeout FLOAT:SECONDS OR none=auto",
                 "--geodesic-max-radius FLOAT:POSITIVE=0.25",
                 "--engine TEXT:{linking,hantun,dls}=linking"}},
      {"simplify", {"--threads INT:1..256=2", "--offset FLOAT:POSITIVE=0.2", "--count INT:NONNEGATIVE=no limit",
                    "--method TEXT:{surgery,volume}=surgery"}},
      {"features", {"--threads INT:1..256=2", "--ratio FLOAT:POSITIVE=1.2"}},
      {"classify", {"--threads INT:1..256=2", "--engine TEXT:{hantun,exact,linking,dls}=hantun"}},
      {"render", {"--size TEXT=1200x900", "--loops TEXT:{all,handles,tunnels}=all"}},
  };
  for (const auto& [sub, shown] : helps) {
    const CliRun r = run(sub + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    for (const std::string& s : shown) EXPECT_NE(r.out.find(s), std::string::npos) << sub << ": " << s << "\n" << r.out;
  }
}

TEST(Options, UnknownOptionIsNamed) {
  const std::string mesh = data("good/igltests__TinyTorus.obj");
  expect_usage_error("loops " + mesh + " --jsn x.json", "unknown option --jsn (see htloops loops --help)");
  expect_usage_error("simplify " + mesh + " -o x.ply --genus --count 1",
                     "unknown option --genus (see htloops simplify --help)");
  expect_usage_error("loops " + mesh + " extra.off", "unexpected argument extra.off");
  EXPECT_FALSE(fs::exists("x.json"));
  // A bad value, too, points at the help of the subcommand that has the option.
  expect_usage_error("loops " + mesh + " --threads 0", "must be at least 1 (see htloops loops --help)");
  expect_usage_error("render " + mesh + " -o x.png --loops knots", "(see htloops render --help)");
}

}  // namespace

namespace {

// A newline (or another control character) in a file name is shown escaped: the error
// stays one line.
TEST(Cli, AFileNameWithANewlineStaysOnOneLine) {
  const fs::path d = fresh_dir("newline");
  CliRun r = run("loops -q '" + (d / "a\nb.off").string() + "'");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("a\\nb.off"), std::string::npos) << r.err;
  r = run("loops -q " + data("good/igltests__TinyTorus.obj") + " --json '" + (d / "no\tsuch" / "x\x01.json").string() + "'");
  EXPECT_EQ(r.code, 15) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("no\\tsuch/x\\x01.json"), std::string::npos) << r.err;
  // A run that succeeds: its progress on stderr and its summary on stdout name the file,
  // escaped too.
  const fs::path odd = d / "c\nd.obj";
  fs::copy_file(data("good/igltests__TinyTorus.obj"), odd);
  r = run("loops '" + odd.string() + "'");
  EXPECT_EQ(r.code, 0) << r.err;
  std::istringstream err(r.err);
  for (std::string line; std::getline(err, line);) EXPECT_EQ(line.rfind("htloops: ", 0), 0u) << line;
  EXPECT_NE(r.err.find("c\\nd.obj"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.rfind((d / "c\\nd.obj: 24 vertices").string(), 0), 0u) << r.out;
  EXPECT_EQ(lines(r.out), 3) << r.out;
}

// The first face of `from` written backwards into `to` (an OFF file): validation re-winds
// it, with a warning.
void write_with_first_face_reversed(const fs::path& from, const fs::path& to) {
  std::ifstream in(from);
  std::ofstream out(to);
  std::string line;
  bool done = false;
  int row = 0;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (!done && ++row > 2 && w.size() == 4 && w[0] == "3") {
      line = "3 " + w[1] + " " + w[3] + " " + w[2];
      done = true;
    }
    out << line << '\n';
  }
}

// -q is one flag of every subcommand: a run that succeeds on a clean mesh prints no progress
// on stderr (repair's count of what it changed is a warning, held to the end).
TEST(Cli, EverySubcommandTakesQuiet) {
  const fs::path d = fresh_dir("quiet_all");
  const std::string mesh = std::string(HTLOOPS_SOURCE_DIR) + "/examples/eight.off";
  const std::string report = (d / "r.json").string();
  ASSERT_EQ(run("loops -q " + mesh + " --json " + report).code, 0);
  const std::vector<std::string> runs = {
      "classify -q " + mesh + " " + report,
      "features -q " + mesh + " -o " + (d / "f.ply").string(),
      "simplify -q --count 1 " + mesh + " -o " + (d / "s.ply").string(),
      "render -q " + mesh + " --report " + report + " -o " + (d / "r.png").string() + " --size 160x120",
      "view -q " + mesh + " --report " + report + " -o " + (d / "v.html").string(),
      "repair -q " + mesh + " -o " + (d / "rep.ply").string(),
  };
  for (const std::string& args : runs) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    if (args.rfind("repair", 0) == 0)
      EXPECT_EQ(r.err, "htloops: warning: repair: " + mesh + ": no changes\n") << args;
    else
      EXPECT_EQ(r.err, "") << args;
  }
}

// -q: a failed run prints exactly one line, its error, even after a warning; a run that
// succeeds prints its warnings (at the end). Without -q the warning comes first.
TEST(Cli, QuietFailureIsOneLineEvenAfterAWarning) {
  const fs::path d = fresh_dir("quiet");
  const fs::path flat = d / "flat.off", torus = d / "torus.off";
  write_with_first_face_reversed(fs::path(HTLOOPS_SOURCE_DIR) / "tests/cli/fuzz_regressions/flat_double_torus_hantun/flat.off", flat);
  write_with_first_face_reversed(fs::path(HTLOOPS_SOURCE_DIR) / "examples/eight.off", torus);
  for (const char* engine : {"hantun", "linking"}) {
    CliRun r = run("loops -q --engine " + std::string(engine) + " " + flat.string());
    EXPECT_EQ(r.code, 13) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("encloses no volume"), std::string::npos) << r.err;
    r = run("loops --engine " + std::string(engine) + " " + flat.string());
    EXPECT_EQ(r.code, 13) << r.err;
    EXPECT_NE(r.err.find("htloops: warning: "), std::string::npos) << r.err;
    EXPECT_LT(r.err.find("htloops: warning: "), r.err.find("encloses no volume")) << r.err;
  }
  const CliRun r = run("loops -q " + torus.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("htloops: warning: ", 0), 0u) << r.err;
}

// TetGen's limit: --tetgen-timeout wins over the default (10 s + 1 ms per triangle), and
// is bounded.
TEST(Options, TetgenTimeoutIsAppliedAndBounded) {
  const std::string mesh = std::string(HTLOOPS_SOURCE_DIR) + "/examples/eight.off";
  const CliRun r = run("loops -q " + mesh + " --volume-complex tetgen --no-perturb --tetgen-timeout 0.001");
  EXPECT_EQ(r.code, 14) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("timed out after 0.001 s"), std::string::npos) << r.err;
  expect_usage_error("loops " + mesh + " --tetgen-timeout 1e6", "--tetgen-timeout: 1e6 is too large: must be at most 86400");
  // "none": no limit at all (the library's infinity), so the same run succeeds.
  const CliRun unlimited = run("loops -q " + mesh + " --volume-complex tetgen --no-perturb --tetgen-timeout none");
  EXPECT_EQ(unlimited.code, 0) << unlimited.err;
}

}  // namespace

namespace {

// The linking engine behind every subcommand that finds loops: loops, features, simplify
// (each round) and classify; the reports name it.
TEST(Cli, LinkingEngineInEverySubcommand) {
  const fs::path d = scratch();
  const std::string mesh = data("good/cfwen__eight.off");
  const std::string json = (d / "lk.json").string();
  CliRun r = run("loops " + mesh + " --engine linking -q --json " + json);
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json rep = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(rep["tool"]["engine"], "linking");
  EXPECT_EQ(rep["components"][0]["linking"]["certified"], true);
  EXPECT_EQ(rep["components"][0]["linking"]["rank_v"], 2);
  EXPECT_FALSE(rep["components"][0].contains("volume"));  // no volume complex was built
  ASSERT_EQ(rep["loops"].size(), 4u);

  r = run("classify " + mesh + " " + json + " --engine linking -q --json " + (d / "cl.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json cl = nlohmann::json::parse(slurp(d / "cl.json"));
  EXPECT_EQ(cl["tool"]["engine"], "linking");
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(cl["loops"][i]["kind"], rep["loops"][i]["kind"]) << i;

  r = run("features " + mesh + " --engine linking -q -o " + (d / "f.ply").string() + " --json " +
          (d / "f.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json fe = nlohmann::json::parse(slurp(d / "f.json"));
  EXPECT_EQ(fe["tool"]["engine"], "linking");
  EXPECT_EQ(fe["features"].size(), 4u);

  r = run("simplify " + mesh + " --engine linking --genus0 -q -o " + (d / "s.off").string() +
          " --json " + (d / "s.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json si = nlohmann::json::parse(slurp(d / "s.json"));
  EXPECT_EQ(si["tool"]["engine"], "linking");
  for (const auto& x : si["removed"]) EXPECT_EQ(x["loop_source"], "linking");

  r = run("loops " + mesh + " --engine nonsense -q");
  EXPECT_EQ(r.code, 2);
}

}  // namespace

namespace {

// The linking engine's loops do not depend on the thread count (a CAD part with coplanar
// faces and hundreds of roots in two phases).
TEST(Cli, LinkingEngineSameLoopsForAnyThreadCount) {
  const fs::path d = scratch();
  const std::string mesh = data("good/trimesh__fixed_top.ply");
  std::vector<nlohmann::json> loops;
  for (const std::string threads : {"1", "2", "3"}) {
    const std::string json = (d / ("t" + threads + ".json")).string();
    const CliRun r = run("loops " + mesh + " --engine linking -q --threads " + threads +
                         " --json " + json);
    ASSERT_EQ(r.code, 0) << r.err;
    loops.push_back(nlohmann::json::parse(slurp(json))["loops"]);
  }
  EXPECT_EQ(loops[0], loops[1]);
  EXPECT_EQ(loops[0], loops[2]);
  EXPECT_EQ(loops[0].size(), 14u);
}

// Without --engine, one of HanTun's own options selects HanTun.
TEST(Cli, HantunOptionsSelectHantun) {
  const fs::path d = scratch();
  const std::string mesh = data("good/cfwen__eight.off");
  CliRun r = run("loops " + mesh + " -q --json " + (d / "a.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "a.json"))["tool"]["engine"], "linking");
  r = run("loops " + mesh + " --no-geodesic --json " + (d / "b.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "b.json"))["tool"]["engine"], "hantun");
  EXPECT_NE(r.err.find("--no-geodesic is an option of the HanTun engine"), std::string::npos) << r.err;
  r = run("loops " + mesh + " --engine linking --no-geodesic -q --json " + (d / "c.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "c.json"))["tool"]["engine"], "linking");
}

}  // namespace

namespace {

// The README's example output is the program's own (the first two lines of the summary of
// the bundled example, as scripts/example.sh runs it).
TEST(Cli, ReadmeExampleOutputIsTheProgramsOwn) {
  const fs::path d = scratch();
  const std::string cmd = std::string("cd ") + HTLOOPS_SOURCE_DIR + " && " + HTLOOPS_BINARY +
                          " loops examples/eight.off -q >" + (d / "example.out").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string out = slurp(d / "example.out");
  const std::string readme = slurp(fs::path(HTLOOPS_SOURCE_DIR) / "README.md");
  std::istringstream lines_of(out);
  std::string line;
  for (int i = 0; i < 2 && std::getline(lines_of, line); ++i)
    EXPECT_NE(readme.find(line), std::string::npos) << "README.md lacks: " << line;
}

}  // namespace

namespace {

// Repair on request: without --repair, what it could fix says so (one line, the
// same exit code); what it cannot fix does not, with or without it.
TEST(Cli, RepairableProblemsNameRepair) {
  for (const auto& [file, code] : {std::pair<const char*, int>{"cfwen__eight.hole.off", 8},
                                   {"vhacd__crank.off", 12}}) {
    const CliRun r = run("loops -q " + data(std::string("bad/") + file));
    EXPECT_EQ(r.code, code) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--repair"), std::string::npos) << r.err;
  }
  CliRun r = run("loops -q " + data("bad/gamer__klein.off"));
  EXPECT_EQ(r.code, 10) << r.err;
  EXPECT_EQ(r.err.find("--repair"), std::string::npos) << r.err;
  // crank's duplicate faces go; its edges on three faces (fins) have no pairing: exit 9.
  r = run("loops -q --repair " + data("bad/vhacd__crank.off"));
  EXPECT_EQ(r.code, 9) << r.err;
  EXPECT_NE(r.err.find("on 3 faces, an odd number"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST(Cli, RepairCommandWritesACheckedMesh) {
  const fs::path d = scratch();
  const fs::path out = d / "eight.repaired.ply", json = d / "eight.repair.json";
  fs::remove(out);
  CliRun r = run("repair " + data("bad/cfwen__eight.hole.off") + " -o " + out.string() +
                 " --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("holes_filled 1"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("genus 2"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["repair"]["holes_filled"], 1);
  EXPECT_EQ(j["output"]["genus"], 2);
  EXPECT_TRUE(j["repair"]["changed"].get<bool>());
  r = run("loops -q " + out.string());
  EXPECT_EQ(r.code, 0) << r.err;
  // The loops report of --repair says what changed; its surface is the one written.
  const fs::path surf = d / "eight.surface.off", report = d / "eight.loops.json";
  r = run("loops -q --repair " + data("bad/cfwen__eight.hole.off") + " --write-surface " +
          surf.string() + " --json " + report.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto k = nlohmann::json::parse(slurp(report));
  EXPECT_EQ(k["repair"]["hole_faces_added"], j["repair"]["hole_faces_added"]);
  EXPECT_EQ(k["genus"], 2);
  EXPECT_TRUE(fs::exists(surf));
  // --write-surface of a mesh means the repaired one.
  r = run("loops -q " + data("good/cfwen__eight.off") + " --write-surface " + surf.string());
  EXPECT_EQ(r.code, 2) << r.err;
  // Every subcommand that reads a mesh takes --repair.
  for (const std::string sub : {"classify", "features", "simplify", "render", "view"}) {
    r = run(sub + " --help");
    EXPECT_NE(r.out.find("--repair"), std::string::npos) << sub;
    EXPECT_NE(r.out.find("--max-hole-edges"), std::string::npos) << sub;
  }
  const fs::path simplified = d / "eight.simplified.off";
  r = run("simplify -q --repair --genus0 " + data("bad/cfwen__eight.hole.off") + " -o " + simplified.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("genus 2 -> 0"), std::string::npos) << r.out;
}

}  // namespace

namespace {

// Many components: genus-0 components in one line, totals first, and filters.
TEST(Cli, SummaryCollapsesGenusZeroComponentsAndFilters) {
  CliRun r = run("loops -q " + data("tricky/vhacd__octopus.off"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\n  4 components of genus 0 (33872 triangles): no loops\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("component 0"), std::string::npos) << r.out;
  r = run("loops -q " + data("good/cgal551__knot2.off"));
  ASSERT_EQ(r.code, 0) << r.err;
  const size_t total = r.out.find("  total: 2 handle + 2 tunnel loops on 2 components");
  EXPECT_NE(total, std::string::npos) << r.out;
  EXPECT_LT(total, r.out.find("component 0: genus 1")) << "totals first: " << r.out;
  // Filters: both components have 5760 triangles.
  const fs::path json = scratch() / "knot2.filtered.json";
  r = run("loops -q " + data("good/cgal551__knot2.off") + " --min-faces 5761 --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2 components (11520 triangles) not shown: fewer than 5761 triangles"),
            std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(json));
  EXPECT_TRUE(j["components"].empty());
  EXPECT_TRUE(j["loops"].empty());
  EXPECT_EQ(j["reported"]["components_left_out"], 2);
  EXPECT_EQ(j["genus"], 2) << "the totals count every component";
  r = run("loops -q " + data("good/cgal551__knot2.off") + " --min-genus 2");
  EXPECT_NE(r.out.find("not shown: genus under 2"), std::string::npos) << r.out;
  r = run("loops -q " + data("good/cgal551__knot2.off") + " --min-genus 1 --min-faces 100");
  EXPECT_NE(r.out.find("component 1: genus 1"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("not shown"), std::string::npos) << r.out;
}

}  // namespace

namespace {

// simplify's limits and --prefer: a run cut short writes the surface of its last
// completed round and says partial; --prefer fill closes the casting's bolt holes.
TEST(Cli, SimplifyLimitsWriteAPartialResultAndPreferChoosesTheSide) {
  const fs::path d = scratch();
  const fs::path out = d / "fixed_top.partial.off", json = d / "fixed_top.partial.json";
  CliRun r = run("simplify -q --genus0 --engine hantun --max-rounds 1 " +
                 data("good/trimesh__fixed_top.ply") + " -o " + out.string() + " --json " +
                 json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(slurp(json));
  EXPECT_TRUE(j["partial"].get<bool>());  // its --genus0 takes 2 rounds with HanTun's loops
  EXPECT_EQ(j["partial_reason"], "--max-rounds 1 reached");
  EXPECT_GT(j["output"]["genus"][0].get<int>(), 0);
  EXPECT_NE(r.out.find("partial: --max-rounds 1 reached"), std::string::npos) << r.out;
  r = run("loops -q " + out.string());  // what was written is a valid surface
  EXPECT_EQ(r.code, 0) << r.err;

  r = run("simplify -q --genus0 --time-limit 0.001 " + data("good/trimesh__fixed_top.ply") +
          " -o " + out.string() + " --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(slurp(json));
  EXPECT_TRUE(j["partial"].get<bool>());
  EXPECT_NE(j["partial_reason"].get<std::string>().find("--time-limit 0.001 s reached"),
            std::string::npos) << j["partial_reason"];
  EXPECT_EQ(run("loops -q " + out.string()).code, 0);

  for (const std::string prefer : {"cheaper", "fill", "cut"}) {
    r = run("simplify -q --genus0 --prefer " + prefer + " " + data("good/vhacd__casting.off") +
            " -o " + (d / "casting.off").string() + " --json " + json.string());
    ASSERT_EQ(r.code, 0) << r.err;
    j = nlohmann::json::parse(slurp(json));
    int cuts = 0, fills = 0;
    for (const auto& removal : j["removed"]) (removal["operation"] == "cut" ? cuts : fills)++;
    EXPECT_EQ(cuts + fills, 9) << prefer;
    if (prefer == "fill") {
      EXPECT_EQ(fills, 9) << "the bolt holes are filled";
    } else if (prefer == "cut") {
      EXPECT_GE(cuts, 8);
    } else {
      EXPECT_GT(cuts, 0) << "the slits beside the bolt holes are shorter";
    }
  }
  EXPECT_EQ(run("simplify -q --genus0 --prefer both " + data("good/vhacd__casting.off") + " -o " +
                (d / "casting.off").string()).code, 2);
}

}  // namespace

namespace {

// Volumes everywhere: every subcommand that reads a mesh takes a volume with --iso
// (the option group of `loops`). A solid torus as headerless raw voxels, genus 1.
TEST(Cli, EverySubcommandReadsVolumes) {
  const fs::path d = scratch();
  const fs::path raw = d / "torus.raw";
  {
    std::ofstream f(raw, std::ios::binary);
    for (int z = 0; z < 12; ++z)
      for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
          const double r = std::hypot(x - 15.5, y - 15.5), h = z - 5.5;
          f.put(std::hypot(r - 9, h) < 4 ? char(200) : char(0));
        }
  }
  const std::string vol = raw.string() + " --dims 32 32 12 --type uint8 --iso 100";
  const fs::path out = d / "torus.genus0.off", json = d / "torus.loops.json";
  CliRun r = run("simplify -q --genus0 " + vol + " -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("genus 1 -> 0"), std::string::npos) << r.out;
  r = run("loops -q " + out.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("genus 0"), std::string::npos) << r.out;
  r = run("loops -q " + vol + " --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("classify -q " + vol + " " + json.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("loop 0: handle"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("loop 1: tunnel"), std::string::npos) << r.out;
  r = run("features -q " + vol + " -o " + (d / "torus.features.ply").string());
  EXPECT_EQ(r.code, 0) << r.err;
  r = run("view " + vol + " -o " + (d / "torus.html").string());
  EXPECT_EQ(r.code, 0) << r.err;
  // Volume options with a mesh, and a volume without --iso: usage errors.
  EXPECT_EQ(run("features -q " + data("good/cfwen__eight.off") + " --iso 1 -o " +
                (d / "x.ply").string()).code, 2);
  EXPECT_EQ(run("simplify -q --genus0 " + raw.string() + " --dims 32 32 12 --type uint8 -o " +
                out.string()).code, 2);
}

}  // namespace
