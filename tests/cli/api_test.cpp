// The facade (htloops/htloops.hpp): the same loops as `htloops loops` on the shared meshes,
// and its own checks of arrays and in-memory meshes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "htloops/htloops.hpp"
#include "htloops/io/read_mesh.hpp"

namespace {

namespace fs = std::filesystem;
using namespace htloops;

std::string data(const std::string& rel) { return std::string(HTLOOPS_SHARED_DIR) + "/data/" + rel; }

// The loops of `htloops loops MESH ARGS --json` as the report gives them.
nlohmann::json cli_report(const std::string& mesh, const std::string& args) {
  const fs::path dir = fs::temp_directory_path() / ("htloops_api_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path json = dir / "r.json";
  const std::string cmd = std::string(HTLOOPS_BINARY) + " loops -q " + mesh + " " + args +
                          " --json " + json.string() + " >/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  std::ifstream f(json);
  nlohmann::json j;
  f >> j;
  fs::remove_all(dir);
  return j;
}

void expect_same_loops(const nlohmann::json& report, const LoopsResult& api, const std::string& what) {
  ASSERT_EQ(report["loops"].size(), api.loops.size()) << what;
  for (size_t i = 0; i < api.loops.size(); ++i) {
    const nlohmann::json& l = report["loops"][i];
    EXPECT_EQ(l["kind"].get<std::string>(), loop_kind_name(api.loops[i].kind)) << what << " loop " << i;
    EXPECT_EQ(l["component"].get<Index>(), api.loops[i].component) << what << " loop " << i;
    EXPECT_EQ(l["vertices"].get<std::vector<Index>>(), api.loops[i].vertices) << what << " loop " << i;
    EXPECT_NEAR(l["length"].get<double>(), api.loops[i].length,
                1e-12 * std::max(1.0, api.loops[i].length)) << what << " loop " << i;
  }
  int genus = 0;
  for (const ComponentInfo& c : api.components) genus += c.genus;
  EXPECT_EQ(static_cast<int>(api.loops.size()), 2 * genus) << what;
}

class ApiVsCli : public ::testing::TestWithParam<const char*> {};

TEST_P(ApiVsCli, SameLoopsAsTheCommand) {
  const std::string mesh = data(GetParam());
  LoopsOptions options;  // the library's defaults are the command's
  options.name = mesh;
  Diagnostics d;
  const LoopsResult api = compute_loops(read_mesh(mesh), options, &d);
  EXPECT_EQ(d.engine, engine_name(kDefaultEngine));
  expect_same_loops(cli_report(mesh, ""), api, mesh);
}

INSTANTIATE_TEST_SUITE_P(
    SharedMeshes, ApiVsCli,
    ::testing::Values("good/igltests__TinyTorus.obj", "good/cfwen__eight.off", "good/avax__Kitten.off",
                      "good/trimesh__1002_tray_bottom.STL", "good/trimesh__fixed_top.ply",
                      "good/igltut__fertility.off", "good/vhacd__casting.off", "good/cgal551__knot2.off",
                      "good/cgal551__cheese.off", "good/cgal551__turbine.off", "good/c3dtm__rocker-arm.obj",
                      "good/oded__skull.obj", "good/derived__cheese_subdiv2.ply",
                      "good/derived__Teapot_subdiv2.ply", "tricky/cgal551__double-torus-example.off",
                      "tricky/gamer__complex-myocardial-surfacemesh.off", "tricky/c3dtm__spot.obj",
                      "tricky/vhacd__octopus.off"),
    [](const ::testing::TestParamInfo<const char*>& p) {
      std::string n = fs::path(p.param).stem().string();
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

// Every bad mesh: the library throws the Error whose kind is the command's exit code.
TEST(Api, BadMeshesThrowTheCommandsErrorKind) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(data("bad"))) {
    const std::string mesh = entry.path().string();
    if (entry.path().extension() == ".md" || entry.path().extension() == ".txt") continue;
    const std::string cmd = std::string(HTLOOPS_BINARY) + " loops -q " + mesh + " >/dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << mesh;
    const int code = WEXITSTATUS(status);
    EXPECT_NE(code, 0) << mesh;
    int kind = 0;
    try {
      LoopsOptions options;
      options.name = mesh;
      compute_loops(read_mesh(mesh), options);
    } catch (const Error& e) {
      kind = e.exit_code();
    }
    EXPECT_EQ(kind, code) << mesh;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(Api, EveryEngineAsTheCommand) {
  const std::string mesh = data("good/vhacd__casting.off");
  for (const Engine e : {Engine::Hantun, Engine::Dls}) {
    LoopsOptions options;
    options.name = mesh;
    options.engine = e;
    expect_same_loops(cli_report(mesh, std::string("--engine ") + engine_name(e)),
                      compute_loops(read_mesh(mesh), options), engine_name(e));
  }
  // A HanTun option without --engine selects HanTun in the command; in the library the
  // engine is always what the options say.
  LoopsOptions paper;
  paper.name = mesh;
  paper.engine = Engine::Hantun;
  paper.hantun.geodesic_order = false;
  expect_same_loops(cli_report(mesh, "--no-geodesic"), compute_loops(read_mesh(mesh), paper), "--no-geodesic");
}

TEST(Api, ArraysGiveTheMeshesLoops) {
  const TriangleMesh m = read_mesh(data("good/cfwen__eight.off"));
  std::vector<double> v;
  for (const Point& p : m.vertices) v.insert(v.end(), p.begin(), p.end());
  std::vector<std::int64_t> f;
  for (const Triangle& t : m.triangles) f.insert(f.end(), t.begin(), t.end());
  const LoopsResult a = compute_loops(v, f);
  const LoopsResult b = compute_loops(m);
  ASSERT_EQ(a.loops.size(), 4u);
  ASSERT_EQ(a.loops.size(), b.loops.size());
  for (size_t i = 0; i < a.loops.size(); ++i) EXPECT_EQ(a.loops[i].vertices, b.loops[i].vertices);
  ASSERT_EQ(a.components.size(), 1u);
  EXPECT_EQ(a.components[0].genus, 2);
  EXPECT_EQ(a.components[0].triangles, static_cast<Index>(m.triangles.size()));
}

ErrorKind error_of(const std::vector<double>& v, const std::vector<std::int64_t>& f, std::string* message = nullptr) {
  try {
    compute_loops(v, f);
  } catch (const Error& e) {
    if (message) *message = e.what();
    return e.kind();
  }
  return ErrorKind::Internal;  // not thrown: the test fails on it
}

TEST(Api, BadArraysAreNamed) {
  const std::vector<double> tet = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const std::vector<std::int64_t> faces = {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2};
  EXPECT_NO_THROW(compute_loops(tet, faces));
  std::string message;
  EXPECT_EQ(error_of({0, 0, 0, 1}, faces, &message), ErrorKind::Malformed);
  EXPECT_NE(message.find("not 3 per vertex"), std::string::npos) << message;
  EXPECT_EQ(error_of(tet, {0, 1}), ErrorKind::Malformed);
  EXPECT_EQ(error_of(tet, {0, 1, 4, 0, 1, 3, 1, 2, 3, 0, 3, 2}, &message), ErrorKind::IndexOutOfRange);
  EXPECT_NE(message.find("face 0 refers to vertex 4"), std::string::npos) << message;
  EXPECT_EQ(error_of(tet, {0, 1, -1, 0, 1, 3, 1, 2, 3, 0, 3, 2}), ErrorKind::IndexOutOfRange);
  std::vector<double> nan = tet;
  nan[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of(nan, faces, &message), ErrorKind::NonFinite);
  EXPECT_NE(message.find("vertex 1"), std::string::npos) << message;
  std::vector<std::int64_t> repeated = faces;
  repeated[2] = 0;
  EXPECT_EQ(error_of(tet, repeated, &message), ErrorKind::DegenerateFaces);
  EXPECT_NE(message.find("face 0 uses a vertex twice"), std::string::npos) << message;
  // A TriangleMesh built in memory has no file records: its faces are named as triangles.
  TriangleMesh bare;
  bare.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  bare.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 0}};
  try {
    compute_loops(bare);
    ADD_FAILURE() << "a repeated vertex was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DegenerateFaces);
    EXPECT_NE(std::string(e.what()).find("triangle 3"), std::string::npos) << e.what();
  }
}

TEST(Api, ClassifyAndFeaturesAndSimplify) {
  const TriangleMesh m = read_mesh(data("good/cfwen__eight.off"));
  const LoopsResult r = compute_loops(m);
  std::vector<std::vector<Index>> walks;
  for (const Loop& l : r.loops) walks.push_back(l.vertices);
  for (const Engine e : {Engine::Hantun, Engine::Linking}) {
    ClassifyOptions co;
    co.engine = e;
    const std::vector<LoopClass> classes = classify_loops(m, walks, co);
    ASSERT_EQ(classes.size(), r.loops.size());
    for (size_t i = 0; i < classes.size(); ++i)
      EXPECT_STREQ(loop_class_name(classes[i].kind), loop_kind_name(r.loops[i].kind)) << engine_name(e) << " loop " << i;
  }
  const FeaturesResult f = compute_features(m);
  EXPECT_EQ(f.features.features.size(), r.loops.size());
  EXPECT_EQ(f.features.face_label.size(), m.triangles.size());
  SimplifyOptions so;
  so.genus0 = true;
  Diagnostics d;
  const SimplifyResult s = simplify_topology(m, so, &d);
  ASSERT_EQ(s.genus_after.size(), 1u);
  EXPECT_EQ(s.genus_before[0], 2);
  EXPECT_EQ(s.genus_after[0], 0);
  EXPECT_EQ(compute_loops(s.mesh).loops.size(), 0u);
  EXPECT_EQ(d.engine, "linking");  // simplify's default, as loops'
}

}  // namespace
