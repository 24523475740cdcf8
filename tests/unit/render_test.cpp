// Pictures: the PNG renderer on real meshes (loop colours present in plausible proportion,
// none on a genus-0 mesh), report validation, the render / view / loops --png commands,
// and the pieces (tubes, views, colours, PNG round trip).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "htloops/core/errors.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/mesh/surface.hpp"
#include "htloops/render/camera.hpp"
#include "htloops/render/image.hpp"
#include "htloops/render/picture.hpp"
#include "htloops/render/render_image.hpp"
#include "htloops/render/tubes.hpp"
#include "htloops/render/viewer_html.hpp"
#include "synthetic.hpp"
#include "test_data.hpp"

namespace {

namespace fs = std::filesystem;
using namespace htloops;

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("htloops_render_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}


struct CliRun {
  int code = -1;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

CliRun run(const std::string& args) {
  const fs::path err = scratch() / "err";
  const std::string cmd = std::string(HTLOOPS_BINARY) + " " + args + " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
}

// The report of `htloops loops --json` on a mesh, computed once per mesh.
fs::path report_of(const std::string& mesh) {
  const fs::path json = scratch() / (fs::path(mesh).filename().string() + ".json");
  if (!fs::exists(json)) {
    const CliRun r = run("loops -q " + mesh + " --json " + json.string());
    EXPECT_EQ(r.code, 0) << r.err;
  }
  return json;
}

// Pixel classes. Loop shades are green (handles: g 1.4 times r and b) or red (tunnels: r
// 1.6 times g and b); the surface and background are grey or white, features blue,
// amber, violet, pink, cyan, brown: none of them passes for a loop colour.
bool is_handle_color(const std::uint8_t* p) { return p[1] >= 50 && p[1] * 10 > p[0] * 14 && p[1] * 10 > p[2] * 14; }
bool is_tunnel_color(const std::uint8_t* p) { return p[0] >= 50 && p[0] * 10 > p[1] * 16 && p[0] * 10 > p[2] * 16; }
bool is_blue(const std::uint8_t* p) { return p[2] > p[0] + 60 && p[2] > p[1] + 30; }
bool is_background(const std::uint8_t* p) { return p[0] == 255 && p[1] == 255 && p[2] == 255; }

struct Census {
  std::size_t handle = 0, tunnel = 0, blue = 0, background = 0, total = 0;
};

Census census(const Image& im) {
  Census c;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      c.handle += is_handle_color(p);
      c.tunnel += is_tunnel_color(p);
      c.blue += is_blue(p);
      c.background += is_background(p);
      ++c.total;
    }
  return c;
}

Surface load(const std::string& path) { return validate_surface(read_mesh(path), path); }

TEST(Render, CastingShowsHandlesGreenAndTunnelsRedInPlausibleProportion) {
  const std::string mesh = testing_data::example("casting.off");
  const Surface s = load(mesh);
  const Picture picture = read_picture_report(report_of(mesh).string(), s);
  ASSERT_EQ(picture.loops.size(), 18u);  // genus 9
  RenderOptions o;
  o.width = 480;
  o.height = 360;
  const Image im = render_picture(s, picture, o);
  ASSERT_EQ(im.width, 480);
  ASSERT_EQ(im.height, 360);
  ASSERT_EQ(im.rgba.size(), 480u * 360u * 4u);
  const Census c = census(im);
  // The mesh covers a good part of the framed image, and does not spill over it.
  const double covered = 1.0 - static_cast<double>(c.background) / static_cast<double>(c.total);
  EXPECT_GT(covered, 0.25) << "mesh covers " << covered;
  EXPECT_LT(covered, 0.95) << "mesh covers " << covered;
  // Loops are thin tubes: a visible but small share of the image, and both kinds show.
  EXPECT_GT(c.handle, c.total / 2000) << c.handle;
  EXPECT_GT(c.tunnel, c.total / 2000) << c.tunnel;
  EXPECT_LT(c.handle + c.tunnel, c.total / 5);
  // 9 handles and 9 tunnels of similar total length (2.23 vs 2.04): similar areas.
  const double ratio = static_cast<double>(c.handle) / static_cast<double>(c.tunnel);
  EXPECT_GT(ratio, 0.25) << c.handle << " handle vs " << c.tunnel << " tunnel pixels";
  EXPECT_LT(ratio, 4.0) << c.handle << " handle vs " << c.tunnel << " tunnel pixels";
}

TEST(Render, HiddenPartsShowThroughTheSurfaceUnlessSwitchedOff) {
  const std::string mesh = testing_data::example("casting.off");
  const Surface s = load(mesh);
  const Picture picture = read_picture_report(report_of(mesh).string(), s);
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.view_direction = parse_view("iso");
  const Census with = census(render_picture(s, picture, o));
  o.show_hidden = false;
  const Census without = census(render_picture(s, picture, o));
  EXPECT_GT(with.handle + with.tunnel, without.handle + without.tunnel);
  EXPECT_GT(without.handle + without.tunnel, 0u);
}

TEST(Render, GenusZeroSphereHasNoLoopColour) {
  const std::string mesh = testing_data::data("sphere.off");
  const Surface s = load(mesh);
  const Picture picture = read_picture_report(report_of(mesh).string(), s);
  EXPECT_TRUE(picture.loops.empty());
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  const Census c = census(render_picture(s, picture, o));
  EXPECT_EQ(c.handle, 0u);
  EXPECT_EQ(c.tunnel, 0u);
  EXPECT_GT(c.total - c.background, c.total / 10) << "the mesh is drawn";
}

TEST(Render, FeaturesAreColouredFaces) {
  const std::string mesh = testing_data::data("sphere.off");
  const Surface s = load(mesh);
  nlohmann::json report = {{"loops", nlohmann::json::array()}};
  std::vector<Index> faces(s.mesh.triangles.size());
  for (std::size_t t = 0; t < faces.size(); ++t) faces[t] = static_cast<Index>(t);
  report["features"] = {{{"kind", "everything"}, {"faces", faces}}};
  const Picture picture = picture_from_report(report, s, "r.json");
  ASSERT_EQ(picture.features.size(), 1u);
  RenderOptions o;
  o.width = 200;
  o.height = 150;
  const Census c = census(render_picture(s, picture, o));
  EXPECT_GT(c.blue, (c.total - c.background) / 2) << "the first feature colour is blue";
  EXPECT_EQ(c.handle + c.tunnel, 0u);
}

TEST(Render, BackgroundAndSizeOptions) {
  const Surface s = validate_surface(htloops::testing::make_torus(24, 12), "torus");
  RenderOptions o;
  o.width = 64;
  o.height = 48;
  o.background = parse_color("transparent");
  const Image im = render_picture(s, {}, o);
  EXPECT_EQ(im.pixel(0, 0)[3], 0) << "corner is transparent";
  std::size_t opaque = 0;
  for (std::size_t i = 3; i < im.rgba.size(); i += 4) opaque += im.rgba[i] == 255;
  EXPECT_GT(opaque, im.rgba.size() / 4 / 5) << "the torus is opaque";
  o.background = parse_color("#102030");
  const Image dark = render_picture(s, {}, o);
  EXPECT_EQ(dark.pixel(0, 0)[0], 0x10);
  EXPECT_EQ(dark.pixel(0, 0)[2], 0x30);
  // PNG round trip keeps every byte.
  const Image back = decode_png(encode_png(im), "mem");
  EXPECT_EQ(back.width, 64);
  EXPECT_EQ(back.height, 48);
  EXPECT_EQ(back.rgba, im.rgba);
  o.width = 0;
  EXPECT_THROW(render_picture(s, {}, o), Error);
}

TEST(Render, OptionParsing) {
  EXPECT_EQ((parse_size("640x480")), (std::array<int, 2>{640, 480}));
  for (const char* bad : {"640", "640x", "x480", "0x10", "640x480x3", "99999x10", "axb"})
    EXPECT_THROW(parse_size(bad), Error) << bad;
  const Point iso = parse_view("iso");
  EXPECT_NEAR(iso[0], 1 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(parse_view("-y"), (Point{0, -1, 0}));
  const Point v = parse_view("0,0,2");
  EXPECT_EQ(v, (Point{0, 0, 1}));
  EXPECT_EQ(parse_view("auto"), (Point{0, 0, 0}));
  for (const char* bad : {"sideways", "1,2", "0,0,0", "1,2,3,4", "1,,2"})
    EXPECT_THROW(parse_view(bad), Error) << bad;
  EXPECT_EQ(parse_color("white")[0], 1.0f);
  EXPECT_THROW(parse_color("#12345"), Error);
  EXPECT_THROW(parse_color("purple"), Error);
}

TEST(Render, CameraFramesEveryPoint) {
  const std::vector<Point> pts = {{0, 0, 0}, {10, 0, 0}, {0, 3, 0}, {0, 0, 1}, {10, 3, 1}};
  for (const char* view : {"iso", "+x", "-y", "1,2,3"}) {
    const Camera cam = frame_points(pts, parse_view(view), 400, 300);
    double umax = 0, vmax = 0;
    for (const Point& p : pts) {
      // Project with the camera's matrices (column-major).
      std::array<double, 4> e{}, c{};
      for (int r = 0; r < 4; ++r)
        e[r] = cam.view[r] * p[0] + cam.view[4 + r] * p[1] + cam.view[8 + r] * p[2] + cam.view[12 + r];
      for (int r = 0; r < 4; ++r)
        c[r] = cam.projection[r] * e[0] + cam.projection[4 + r] * e[1] + cam.projection[8 + r] * e[2] +
               cam.projection[12 + r] * e[3];
      umax = std::max(umax, std::abs(c[0] / c[3]));
      vmax = std::max(vmax, std::abs(c[1] / c[3]));
      EXPECT_LT(std::abs(c[2] / c[3]), 1.0) << view << ": between near and far";
    }
    EXPECT_LE(umax, 1.0) << view;
    EXPECT_LE(vmax, 1.0) << view;
    EXPECT_GT(std::max(umax, vmax), 0.85) << view << ": framed tightly";
  }
}

TEST(Render, TubeKeepsItsRadiusAndCloses) {
  // A square loop: mitred corners, so every ring point is r from the nearest side's line.
  const std::vector<Point> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  TubeMesh tube;
  append_tube(square, 0.1, 8, tube);
  EXPECT_EQ(tube.positions.size(), 4u * 8u);
  EXPECT_EQ(tube.triangles.size(), 4u * 8u * 2u * 3u);
  for (const Point& p : tube.positions) {
    // distance to the nearest of the square's four side lines, within the tube's plane
    const double d = std::min({std::hypot(p[1], p[2]), std::hypot(p[1] - 1, p[2]),
                               std::hypot(p[0], p[2]), std::hypot(p[0] - 1, p[2])});
    EXPECT_NEAR(d, 0.1, 1e-9);
  }
  // A walk that turns back on itself gets a sphere at the turn.
  TubeMesh back;
  append_tube({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 0.001, 0}}, 0.1, 8, back);
  EXPECT_GT(back.positions.size(), 4u * 8u);
  for (std::uint32_t t : back.triangles) EXPECT_LT(t, back.positions.size());
}

TEST(Render, ReportMustFitTheMesh) {
  const Surface s = validate_surface(htloops::testing::make_torus(12, 8), "torus");
  auto error_of = [&](const nlohmann::json& r) -> std::string {
    try {
      picture_from_report(r, s, "r.json");
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Malformed);
      return e.what();
    }
    return "";
  };
  // Around the tube at i = 0: ids 0..7, consecutive ones joined by an edge.
  const nlohmann::json ring = {0, 1, 2, 3, 4, 5, 6, 7};
  const nlohmann::json good = {{"loops", {{{"kind", "handle"}, {"component", 0}, {"vertices", ring}}}}};
  const Picture p = picture_from_report(good, s, "r.json");
  ASSERT_EQ(p.loops.size(), 1u);
  EXPECT_GT(p.loops[0].length, 0) << "a missing length is computed";
  EXPECT_NE(error_of({{"loops", {{{"kind", "handle"}, {"vertices", {0, 1, 96}}}}}}).find("vertex 96 does not exist"),
            std::string::npos);
  EXPECT_NE(error_of({{"loops", {{{"kind", "handle"}, {"vertices", {0, 1, 3}}}}}}).find("not joined by a mesh edge"),
            std::string::npos);
  EXPECT_NE(error_of({{"loops", {{{"kind", "both"}, {"vertices", ring}}}}}).find("neither"), std::string::npos);
  EXPECT_NE(error_of({{"loops", {{{"kind", "tunnel"}, {"vertices", "0 1"}}}}}).find("not an array"),
            std::string::npos);
  EXPECT_NE(error_of({{"mesh", {{"vertices", 5}}}, {"loops", nlohmann::json::array()}}).find("5 vertices"),
            std::string::npos);
  EXPECT_NE(error_of({{"genus", 1}}).find("no \"loops\""), std::string::npos);
  EXPECT_NE(error_of({{"loops", nlohmann::json::array()}, {"features", {{{"faces", {0, 9999}}}}}})
                .find("face 9999 does not exist"),
            std::string::npos);
  EXPECT_NE(error_of(nlohmann::json::array()).find("not a report"), std::string::npos);
}

TEST(Render, NeighbouringLoopsGetDifferentShades) {
  const std::string mesh = testing_data::example("casting.off");
  const Surface s = load(mesh);
  const Picture picture = read_picture_report(report_of(mesh).string(), s);
  std::size_t handle_shades = 0, tunnel_shades = 0;
  std::vector<Rgb> seen;
  for (const PictureLoop& l : picture.loops) {
    const auto& palette = l.kind == LoopKind::Handle ? handle_palette() : tunnel_palette();
    EXPECT_NE(std::find(palette.begin(), palette.end(), l.color), palette.end());
    if (std::find(seen.begin(), seen.end(), l.color) == seen.end()) {
      seen.push_back(l.color);
      (l.kind == LoopKind::Handle ? handle_shades : tunnel_shades)++;
    }
  }
  EXPECT_GE(handle_shades, 3u);
  EXPECT_GE(tunnel_shades, 3u);
  // Every palette colour is what the pixel census calls it.
  auto as_bytes = [](const Rgb& c) {
    return std::array<std::uint8_t, 3>{static_cast<std::uint8_t>(c[0] * 255), static_cast<std::uint8_t>(c[1] * 255),
                                       static_cast<std::uint8_t>(c[2] * 255)};
  };
  for (const Rgb& c : handle_palette()) EXPECT_TRUE(is_handle_color(as_bytes(c).data()));
  for (const Rgb& c : tunnel_palette()) EXPECT_TRUE(is_tunnel_color(as_bytes(c).data()));
  for (const Rgb& c : feature_palette()) {
    EXPECT_FALSE(is_handle_color(as_bytes(c).data()));
    EXPECT_FALSE(is_tunnel_color(as_bytes(c).data()));
  }
}

TEST(RenderCli, RenderWritesThePngOfTheRequestedSize) {
  const std::string mesh = testing_data::example("casting.off");
  const fs::path png = scratch() / "casting.png";
  fs::remove(png);
  const CliRun r = run("render " + mesh + " --report " + report_of(mesh).string() + " -o " + png.string() +
                       " --size 300x200 --view iso --background black");
  ASSERT_EQ(r.code, 0) << r.err;
  const Image im = read_png(png.string());
  EXPECT_EQ(im.width, 300);
  EXPECT_EQ(im.height, 200);
  EXPECT_EQ(im.pixel(0, 0)[0], 0) << "black background";
  const Census c = census(im);
  EXPECT_GT(c.handle, 0u);
  EXPECT_GT(c.tunnel, 0u);
}

TEST(RenderCli, LoopsPngRendersDirectly) {
  const fs::path png = scratch() / "eight.png";
  fs::remove(png);
  const CliRun r = run("loops -q " + std::string(HTLOOPS_SOURCE_DIR) + "/examples/eight.off --png " + png.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const Image im = read_png(png.string());
  EXPECT_EQ(im.width, 1200);
  EXPECT_EQ(im.height, 900);
  const Census c = census(im);
  EXPECT_GT(c.handle, c.total / 2000);
  EXPECT_GT(c.tunnel, c.total / 2000);
}

TEST(RenderCli, BadReportsAndOutputsAreRefusedWithTheirExitCodes) {
  const fs::path d = scratch();
  const std::string eight = std::string(HTLOOPS_SOURCE_DIR) + "/examples/eight.off";
  const std::string casting_report = report_of(testing_data::example("casting.off")).string();
  {
    std::ofstream(d / "broken.json") << "{\"loops\": [";
  }
  struct Case {
    std::string args;
    int code;
    const char* phrase;
  };
  const std::vector<Case> cases = {
      {"render " + eight + " --report " + (d / "missing.json").string() + " -o " + (d / "x.png").string(), 3,
       "cannot read the report"},
      {"render " + eight + " --report " + (d / "broken.json").string() + " -o " + (d / "x.png").string(), 4,
       "not JSON"},
      {"render " + eight + " --report " + casting_report + " -o " + (d / "x.png").string(), 4,
       "the report is of a mesh with 5096 vertices"},
      {"view " + eight + " --report " + casting_report + " -o " + (d / "x.html").string(), 4,
       "the report is of a mesh with 5096 vertices"},
      {"render " + eight + " -o " + (d / "no/such/folder/x.png").string(), 15, "cannot write"},
      {"view " + eight + " -o " + (d / "no/such/folder/x.html").string(), 15, "cannot write"},
      {"loops -q " + eight + " --png " + (d / "no/such/folder/x.png").string(), 15, "cannot write"},
      {"render " + eight + " -o " + (d / "x.png").string() + " --size 10", 2, "WIDTHxHEIGHT"},
      {"render " + eight + " -o " + (d / "x.png").string() + " --view sideways", 2, "--view sideways"},
      {"render " + eight + " -o " + (d / "x.png").string() + " --background purple", 2, "colour purple"},
      {"render " + d.string() + "/none.off -o " + (d / "x.png").string(), 3, "none.off"},
  };
  for (const Case& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("htloops: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(c.phrase), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(d / "x.png"));
  EXPECT_FALSE(fs::exists(d / "x.html"));
}

TEST(RenderCli, ViewWritesOneSelfContainedPage) {
  const std::string mesh = testing_data::example("casting.off");
  const fs::path html = scratch() / "casting.html";
  const CliRun r = run("view " + mesh + " --report " + report_of(mesh).string() + " -o " + html.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = slurp(html);
  // Nothing is loaded from elsewhere: no src= or href= at all, and exactly two scripts.
  EXPECT_EQ(page.find("src="), std::string::npos);
  EXPECT_EQ(page.find("href="), std::string::npos);
  std::size_t scripts = 0;
  for (std::size_t at = page.find("</script"); at != std::string::npos; at = page.find("</script", at + 1)) ++scripts;
  EXPECT_EQ(scripts, 2u);
  EXPECT_NE(page.find(std::string(viewer_script().substr(0, 200))), std::string::npos) << "the bundle is inlined";
  // The data: every vertex as 3 float32, every triangle as 3 uint32, 18 loops.
  const std::string open = "<script id=\"htloops-data\" type=\"application/json\">";
  const std::size_t from = page.find(open) + open.size();
  const nlohmann::json d = nlohmann::json::parse(page.substr(from, page.find("</script>", from) - from));
  const Surface s = load(mesh);
  EXPECT_EQ(d["positions"].get<std::string>().size(), (s.mesh.vertices.size() * 12 + 2) / 3 * 4);
  EXPECT_EQ(d["triangles"].get<std::string>().size(), (s.mesh.triangles.size() * 12 + 2) / 3 * 4);
  ASSERT_EQ(d["loops"].size(), 18u);
  std::size_t walked = 0;
  for (const auto& l : d["loops"]) walked += l["count"].get<std::size_t>();
  EXPECT_EQ(d["loop_vertices"].get<std::string>().size(), (walked * 4 + 2) / 3 * 4);
  EXPECT_EQ(d["title"], "casting.off");  // the file name
}

}  // namespace
