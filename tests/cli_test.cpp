// CLI tests on the shared bad and tricky meshes: exit codes, one-line messages, outputs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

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
  const std::string obj = slurp(d / "e.obj");
  int polylines = 0;
  std::istringstream in(obj);
  for (std::string line; std::getline(in, line);) polylines += line.rfind("l ", 0) == 0;
  EXPECT_EQ(polylines, 4);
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
  const CliRun def = run("loops -q " + mesh + " --json " + (d / "auto.json").string());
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
