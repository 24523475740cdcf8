// The viewer in a real browser: Debian's headless Chromium opens the HTML of `htloops view`
// from a file (no server, no network), and we read its screenshots and its DOM.
// Chromium comes from scripts/install-deps.sh --tests; HTLOOPS_CHROMIUM overrides its path.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "htloops/render/image.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("htloops_browser_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string chromium() {
  const char* env = std::getenv("HTLOOPS_CHROMIUM");
  return env ? env : "/usr/bin/chromium";
}

// One headless Chromium run on `url` with a fresh profile; `what` is --screenshot=FILE or
// --dump-dom. No GPU: WebGL runs on SwiftShader, which Chromium only allows when asked.
int run_chromium(const std::string& url, const std::string& what, const fs::path& out) {
  static int run = 0;
  const fs::path profile = scratch() / ("profile" + std::to_string(run++));
  fs::remove_all(profile);
  const std::string cmd =
      "timeout 120 " + chromium() +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --enable-unsafe-swiftshader --use-angle=swiftshader --hide-scrollbars"
      " --user-data-dir=" + profile.string() +
      " --window-size=900,700 --virtual-time-budget=10000 " + what + " '" + url + "' >" + out.string() +
      ".stdout 2>" + out.string() + ".stderr";
  const int code = shell(cmd);
  fs::remove_all(profile);
  return code;
}

bool is_handle_color(const std::uint8_t* p) { return p[1] >= 50 && p[1] * 10 > p[0] * 14 && p[1] * 10 > p[2] * 14; }
bool is_tunnel_color(const std::uint8_t* p) { return p[0] >= 50 && p[0] * 10 > p[1] * 16 && p[0] * 10 > p[2] * 16; }

struct Census {
  std::size_t handle = 0, tunnel = 0, grey = 0, total = 0;
};

Census screenshot(const std::string& url) {
  static int n = 0;
  const fs::path png = scratch() / ("shot" + std::to_string(n++) + ".png");
  fs::remove(png);
  const int code = run_chromium(url, "--screenshot=" + png.string(), png);
  EXPECT_EQ(code, 0) << slurp(png.string() + ".stderr");
  Census c;
  if (!fs::exists(png)) {
    ADD_FAILURE() << "no screenshot of " << url;
    return c;
  }
  const htloops::Image im = htloops::read_png(png.string());
  EXPECT_EQ(im.width, 900);
  EXPECT_EQ(im.height, 700);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      c.handle += is_handle_color(p);
      c.tunnel += is_tunnel_color(p);
      c.grey += p[0] < 235 && std::abs(p[0] - p[1]) < 8 && std::abs(p[1] - p[2]) < 8;
      ++c.total;
    }
  return c;
}

class ViewBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path d = scratch();
    const std::string mesh = std::string(HTLOOPS_SHARED_DIR) + "/data/good/vhacd__casting.off";
    report_ = d / "casting.json";
    html_ = d / "casting.html";
    const std::string bin = HTLOOPS_BINARY;
    ASSERT_EQ(shell(bin + " loops -q " + mesh + " --json " + report_.string() + " >/dev/null"), 0);
    ASSERT_EQ(shell(bin + " view " + mesh + " --report " + report_.string() + " -o " + html_.string()), 0);
  }
  void SetUp() override {
    ASSERT_TRUE(fs::exists(chromium()))
        << chromium() << " not found: scripts/install-deps.sh --tests installs Debian's chromium";
  }
  static std::string url(const std::string& hash) { return "file://" + html_.string() + "#" + hash; }
  static fs::path report_, html_;
};

fs::path ViewBrowser::report_, ViewBrowser::html_;

TEST_F(ViewBrowser, ShowsTheMeshAndBothLoopColours) {
  const Census c = screenshot(url("panel=0"));
  EXPECT_GT(c.grey, c.total / 10) << "the surface is drawn";
  EXPECT_GT(c.handle, 100u);
  EXPECT_GT(c.tunnel, 100u);
}

TEST_F(ViewBrowser, HandlesOffLeavesNoHandleColour) {
  const Census on = screenshot(url("panel=0"));
  const Census off = screenshot(url("panel=0&handles=0"));
  EXPECT_GT(on.handle, 100u);
  EXPECT_EQ(off.handle, 0u);
  EXPECT_GT(off.tunnel, 100u) << "tunnels stay";
  const Census no_tunnels = screenshot(url("panel=0&tunnels=0"));
  EXPECT_EQ(no_tunnels.tunnel, 0u);
  EXPECT_GT(no_tunnels.handle, 100u) << "handles stay";
}

TEST_F(ViewBrowser, ClickingALoopShowsItsKindLengthAndVertexCount) {
  const nlohmann::json report = nlohmann::json::parse(slurp(report_));
  const auto& loops = report["loops"];
  for (const char* hash : {"pick=0", "pick=9", "pick=0&handles=0"}) {
    const fs::path out = scratch() / "dom.html";
    ASSERT_EQ(run_chromium(url(hash), "--dump-dom", out), 0) << slurp(out.string() + ".stderr");
    const std::string dom = slurp(out.string() + ".stdout");
    ASSERT_NE(dom.find("data-ready=\"1\""), std::string::npos) << hash << ": the page ran";
    std::smatch m;
    const std::regex info(R"re(<div id="info" data-loop="(\d+)">(handle|tunnel) loop \d+ \(component (\d+)\): length ([0-9.e+-]+), (\d+) vertices<)re");
    const bool picked = std::regex_search(dom, m, info);
    const std::size_t wanted = std::string(hash).find("pick=9") != std::string::npos ? 9 : 0;
    if (std::string(hash).find("handles=0") != std::string::npos) {
      // Hidden handle loops cannot be clicked: nothing, or a tunnel in front of it.
      EXPECT_TRUE(!picked || m[2] == "tunnel") << hash << ": " << m[0];
      continue;
    }
    ASSERT_TRUE(picked) << hash << ": no loop info in the page";
    const std::size_t i = std::stoul(m[1]);
    ASSERT_LT(i, loops.size());
    EXPECT_EQ(i, wanted) << "the clicked loop is the one under the pointer";
    EXPECT_EQ(m[2], loops[i]["kind"].get<std::string>());
    EXPECT_EQ(std::stoul(m[3]), loops[i]["component"].get<std::size_t>());
    EXPECT_NEAR(std::stod(m[4]), loops[i]["length"].get<double>(), 1e-4 * loops[i]["length"].get<double>());
    EXPECT_EQ(std::stoul(m[5]), loops[i]["vertices"].size());
  }
}

}  // namespace
