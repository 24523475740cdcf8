#include "htloops/render/picture.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/io/input_file.hpp"

namespace htloops {
namespace {

[[noreturn]] void malformed(const std::string& name, const std::string& what) {
  throw Error(ErrorKind::Malformed, name + ": " + what);
}

double walk_length(const Surface& s, const std::vector<Index>& walk) {
  double total = 0;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    const Point& a = s.mesh.vertices[walk[i]];
    const Point& b = s.mesh.vertices[walk[(i + 1) % walk.size()]];
    total += std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  }
  return total;
}

// Reads a JSON array of integers in [0, limit) into ids; `what` names it in messages.
std::vector<Index> read_ids(const nlohmann::json& a, Index limit, const std::string& name,
                            const std::string& what, const char* id_kind) {
  if (!a.is_array()) malformed(name, what + " is not an array of " + id_kind + " ids");
  std::vector<Index> ids;
  ids.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const nlohmann::json& v = a[i];
    if (!v.is_number_integer())
      malformed(name, what + ": entry " + std::to_string(i) + " is not an integer");
    const auto id = v.get<std::int64_t>();
    if (id < 0 || id >= limit)
      malformed(name, what + ": " + id_kind + " " + std::to_string(id) +
                          " does not exist (the mesh has " + std::to_string(limit) + ")");
    ids.push_back(static_cast<Index>(id));
  }
  return ids;
}

bool touches(const Box& a, const Box& b, double pad) {
  for (int k = 0; k < 3; ++k)
    if (a.lo[k] > b.hi[k] + pad || b.lo[k] > a.hi[k] + pad) return false;
  return true;
}

// Greedy colouring: each item takes the shade least used among the earlier items it
// touches (ties: the shade least used so far), so touching items differ while the
// palette lasts and the shades stay balanced.
std::vector<std::size_t> greedy_shades(const std::vector<Box>& boxes, double pad,
                                       std::size_t shades) {
  std::vector<std::size_t> shade(boxes.size(), 0);
  std::vector<std::size_t> used(shades, 0);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    std::vector<std::size_t> near(shades, 0);
    for (std::size_t j = 0; j < i; ++j)
      if (touches(boxes[i], boxes[j], pad)) ++near[shade[j]];
    std::size_t best = 0;
    for (std::size_t c = 1; c < shades; ++c)
      if (near[c] < near[best] || (near[c] == near[best] && used[c] < used[best])) best = c;
    shade[i] = best;
    ++used[best];
  }
  return shade;
}

}  // namespace

const std::vector<Rgb>& handle_palette() {
  static const std::vector<Rgb> p = {{0.05f, 0.62f, 0.12f}, {0.45f, 0.88f, 0.05f},
                                     {0.00f, 0.40f, 0.18f}, {0.20f, 0.82f, 0.48f},
                                     {0.28f, 0.55f, 0.00f}, {0.60f, 0.96f, 0.50f}};
  return p;
}

const std::vector<Rgb>& tunnel_palette() {
  static const std::vector<Rgb> p = {{0.86f, 0.05f, 0.05f}, {1.00f, 0.45f, 0.35f},
                                     {0.52f, 0.00f, 0.04f}, {0.92f, 0.10f, 0.42f},
                                     {0.97f, 0.28f, 0.10f}, {0.70f, 0.22f, 0.30f}};
  return p;
}

const std::vector<Rgb>& feature_palette() {
  static const std::vector<Rgb> p = {{0.16f, 0.38f, 0.92f}, {0.98f, 0.74f, 0.12f},
                                     {0.58f, 0.32f, 0.86f}, {0.10f, 0.72f, 0.86f},
                                     {0.90f, 0.52f, 0.78f}, {0.55f, 0.42f, 0.25f}};
  return p;
}

Rgb surface_color() { return {0.80f, 0.80f, 0.80f}; }

void assign_colors(const Surface& s, Picture& picture) {
  Box all;
  for (const Point& p : s.mesh.vertices) all.add(p);
  const double pad = 0.02 * all.diagonal();
  for (LoopKind kind : {LoopKind::Handle, LoopKind::Tunnel}) {
    const std::vector<Rgb>& palette = kind == LoopKind::Handle ? handle_palette() : tunnel_palette();
    std::vector<PictureLoop*> loops;
    std::vector<Box> boxes;
    for (PictureLoop& l : picture.loops) {
      if (l.kind != kind) continue;
      loops.push_back(&l);
      Box b;
      for (Index v : l.vertices) b.add(s.mesh.vertices[v]);
      boxes.push_back(b);
    }
    const std::vector<std::size_t> shade = greedy_shades(boxes, pad, palette.size());
    for (std::size_t i = 0; i < loops.size(); ++i) loops[i]->color = palette[shade[i]];
  }
  std::vector<Box> boxes;
  for (const PictureFeature& f : picture.features) {
    Box b;
    for (Index t : f.faces)
      for (Index v : s.mesh.triangles[t]) b.add(s.mesh.vertices[v]);
    boxes.push_back(b);
  }
  const std::vector<std::size_t> shade = greedy_shades(boxes, pad, feature_palette().size());
  for (std::size_t i = 0; i < picture.features.size(); ++i)
    picture.features[i].color = feature_palette()[shade[i]];
}

Picture picture_from_loops(const Surface& s, const LoopSet& set) {
  Picture p;
  for (const Loop& l : set.all_loops())
    p.loops.push_back({l.kind, l.component, l.vertices, l.length, {}});
  assign_colors(s, p);
  return p;
}

Picture picture_from_report(const nlohmann::json& report, const Surface& s,
                            const std::string& name) {
  if (!report.is_object()) malformed(name, "not a report (expected a JSON object)");
  const Index nv = static_cast<Index>(s.mesh.vertices.size());
  const Index nt = static_cast<Index>(s.mesh.triangles.size());
  // A report of another mesh is the likeliest mistake: say so rather than "no edge".
  if (report.contains("mesh") && report["mesh"].is_object() &&
      report["mesh"].contains("vertices") && report["mesh"]["vertices"].is_number_integer() &&
      report["mesh"]["vertices"].get<std::int64_t>() != nv)
    malformed(name, "the report is of a mesh with " +
                        std::to_string(report["mesh"]["vertices"].get<std::int64_t>()) +
                        " vertices, this one has " + std::to_string(nv));
  if (!report.contains("loops")) malformed(name, "not a loops report: no \"loops\"");
  const nlohmann::json& loops = report["loops"];
  if (!loops.is_array()) malformed(name, "\"loops\" is not an array");
  Picture p;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const nlohmann::json& l = loops[i];
    const std::string what = "loop " + std::to_string(i);
    if (!l.is_object()) malformed(name, what + " is not an object");
    if (!l.contains("kind") || !l["kind"].is_string())
      malformed(name, what + ": no \"kind\"");
    PictureLoop pl;
    const std::string kind = l["kind"].get<std::string>();
    if (kind == "handle")
      pl.kind = LoopKind::Handle;
    else if (kind == "tunnel")
      pl.kind = LoopKind::Tunnel;
    else
      malformed(name, what + ": kind \"" + kind + "\" is neither \"handle\" nor \"tunnel\"");
    if (l.contains("component")) {
      if (!l["component"].is_number_integer())
        malformed(name, what + ": \"component\" is not an integer");
      pl.component = l["component"].get<Index>();
    }
    if (!l.contains("vertices")) malformed(name, what + ": no \"vertices\"");
    pl.vertices = read_ids(l["vertices"], nv, name, what, "vertex");
    if (pl.vertices.size() < 2) malformed(name, what + ": fewer than 2 vertices");
    for (std::size_t k = 0; k < pl.vertices.size(); ++k) {
      const Index a = pl.vertices[k], b = pl.vertices[(k + 1) % pl.vertices.size()];
      if (find_edge(s, a, b) < 0)
        malformed(name, what + ": vertices " + std::to_string(a) + " and " +
                            std::to_string(b) + " (positions " + std::to_string(k) + ", " +
                            std::to_string((k + 1) % pl.vertices.size()) +
                            ") are not joined by a mesh edge");
    }
    if (l.contains("length") && l["length"].is_number())
      pl.length = l["length"].get<double>();
    else
      pl.length = walk_length(s, pl.vertices);
    p.loops.push_back(std::move(pl));
  }
  if (report.contains("features")) {
    const nlohmann::json& features = report["features"];
    if (!features.is_array()) malformed(name, "\"features\" is not an array");
    for (std::size_t i = 0; i < features.size(); ++i) {
      const nlohmann::json& f = features[i];
      const std::string what = "feature " + std::to_string(i);
      if (!f.is_object()) malformed(name, what + " is not an object");
      PictureFeature pf;
      pf.kind = f.contains("kind") && f["kind"].is_string() ? f["kind"].get<std::string>()
                                                            : "feature";
      if (!f.contains("faces")) malformed(name, what + ": no \"faces\"");
      pf.faces = read_ids(f["faces"], nt, name, what, "face");
      p.features.push_back(std::move(pf));
    }
  }
  assign_colors(s, p);
  return p;
}

Picture read_picture_report(const std::string& path, const Surface& s) {
  std::error_code exists_error;
  if (std::filesystem::exists(path, exists_error)) require_regular_input(path, "a JSON report");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(ErrorKind::Unreadable, path + ": cannot read the report");
  std::stringstream buffer;
  buffer << f.rdbuf();
  if (f.bad()) throw Error(ErrorKind::Unreadable, path + ": cannot read the report");
  nlohmann::json report;
  try {
    report = nlohmann::json::parse(buffer.str());
  } catch (const nlohmann::json::parse_error& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line 1, column 2: ..."
    std::string why = e.what();
    const auto colon = why.find("] ");
    if (colon != std::string::npos) why = why.substr(colon + 2);
    throw Error(ErrorKind::Malformed, path + ": not JSON: " + why);
  }
  return picture_from_report(report, s, path);
}

}  // namespace htloops
