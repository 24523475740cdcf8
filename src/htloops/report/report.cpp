#include "htloops/report/report.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"

namespace htloops {

double bounding_box_diagonal(const Surface& s) { return bounding_box(s.mesh).diagonal(); }

nlohmann::json make_report(const Surface& s, const LoopSet& set, const RunInfo& info) {
  using nlohmann::json;
  const double diag = bounding_box_diagonal(s);
  json report;
  report["tool"] = {{"name", "htloops"}, {"engine", info.engine}};
  report["mesh"] = {{"path", info.input_path},
                    {"format", s.mesh.format},
                    {"vertices", s.mesh.vertices.size()},
                    {"triangles", s.mesh.triangles.size()},
                    {"edges", s.edges.size()},
                    {"unreferenced_vertices", s.unreferenced_vertices},
                    {"reoriented_triangles", s.reoriented_triangles},
                    {"welded_corners", s.mesh.welded_corners},
                    {"bbox_diagonal", diag},
                    {"vertex_ids", s.mesh.format.rfind("stl", 0) == 0
                                       ? "order of first appearance after welding identical "
                                         "STL corners"
                                       : "the input file's vertex order"}};
  json comps = json::array();
  json loops = json::array();
  int genus_total = 0;
  for (const ComponentLoops& c : set.components) {
    double handle_total = 0, tunnel_total = 0;
    int handles = 0, tunnels = 0;
    for (const Loop& l : c.loops) {
      (l.kind == LoopKind::Handle ? handle_total : tunnel_total) += l.length;
      (l.kind == LoopKind::Handle ? handles : tunnels)++;
    }
    genus_total += c.genus;
    json jc = {{"id", c.component},
               {"genus", c.genus},
               {"vertices", c.vertices},
               {"edges", c.edges},
               {"triangles", c.triangles},
               {"handles", handles},
               {"tunnels", tunnels},
               {"handle_length", handle_total},
               {"tunnel_length", tunnel_total},
               {"handle_length_over_diagonal", diag > 0 ? handle_total / diag : 0.0},
               {"tunnel_length_over_diagonal", diag > 0 ? tunnel_total / diag : 0.0},
               {"timings", c.seconds}};
    if (c.linking.used) {
      const LinkingSummary& k = c.linking;
      jc["linking"] = {{"certified", k.certified},
                       {"form_matches_intersection_form", k.form_matches},
                       {"rank_intersection_form", k.rank_omega},
                       {"rank_v", k.rank_v},
                       {"roots", k.roots},
                       {"candidate_classes", k.candidate_classes},
                       {"completed_from_basis", k.completed},
                       {"directions_tried", k.directions_tried},
                       {"union_edges", k.union_edges},
                       {"far_tests", k.far_tests},
                       {"far_crossings", k.far_crossings},
                       {"near_tests", k.near_tests},
                       {"fallback", k.fallback.empty() ? json() : json(k.fallback)}};
    }
    if (c.genus > 0 && (!c.linking.used || !c.linking.fallback.empty())) {
      jc["volume"] = {{"method", c.volume_method},
                      {"tetgen_runs", c.volume_attempts},
                      {"tetgen_prefaulted_mb", c.volume_prefaulted_mb},
                      {"points", c.volume_points},
                      {"steiner_points", c.steiner_points},
                      {"steiner_points_on_surface", 0},
                      {"tets", c.volume_tets},
                      {"inside_tets", c.inside_tets},
                      {"outside_tets", c.outside_tets},
                      {"inside_triangles", c.inside_triangles},
                      {"outside_triangles", c.outside_triangles},
                      {"inside_columns_reduced", c.inside_reduced},
                      {"outside_columns_reduced", c.outside_reduced},
                      {"failed_attempts", c.notes}};
      if (!c.delaunay_fallback.empty()) jc["volume"]["delaunay_fallback"] = c.delaunay_fallback;
    }
    comps.push_back(jc);
    for (const Loop& l : c.loops)
      loops.push_back({{"kind", loop_kind_name(l.kind)},
                       {"component", l.component},
                       {"length", l.length},
                       {"unshortened_length", l.unshortened_length},
                       {"death", l.death},
                       {"vertices", l.vertices}});
  }
  report["genus"] = genus_total;
  report["components"] = comps;
  report["loops"] = loops;
  report["timings"] = info.seconds;
  report["peak_rss_mb"] = info.peak_rss_mb;
  report["huge_pages"] = info.huge_pages;
  return report;
}

std::string make_polyline_obj(const Surface& s, const LoopSet& set) {
  std::ostringstream out;
  out << std::setprecision(17);
  out << "# htloops loops: handle loops in group 'handles', tunnel loops in group 'tunnels'\n";
  out << "# vertices are those of " << s.mesh.vertices.size() << " input vertices, same order\n";
  for (const Point& p : s.mesh.vertices) out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for (LoopKind kind : {LoopKind::Handle, LoopKind::Tunnel}) {
    out << "g " << (kind == LoopKind::Handle ? "handles" : "tunnels") << '\n';
    int i = 0;
    for (const Loop& l : set.all_loops()) {
      if (l.kind != kind) continue;
      out << "o " << loop_kind_name(kind) << '_' << i++ << "_component_" << l.component << '\n';
      out << 'l';
      for (Index v : l.vertices) out << ' ' << v + 1;
      out << ' ' << l.vertices.front() + 1 << '\n';
    }
  }
  return out.str();
}

std::string make_summary(const Surface& s, const LoopSet& set, const RunInfo& info) {
  std::ostringstream out;
  const double diag = bounding_box_diagonal(s);
  int genus = 0;
  for (const auto& c : set.components) genus += c.genus;
  out << info.input_path << ": " << s.mesh.vertices.size() << " vertices, "
      << s.mesh.triangles.size() << " triangles, " << set.components.size() << " component"
      << (set.components.size() == 1 ? "" : "s") << ", genus " << genus << '\n';
  out << std::fixed << std::setprecision(4);
  for (const ComponentLoops& c : set.components) {
    double h = 0, t = 0;
    for (const Loop& l : c.loops) (l.kind == LoopKind::Handle ? h : t) += l.length;
    out << "  component " << c.component << ": genus " << c.genus;
    if (c.genus == 0) {
      out << ", no loops\n";
      continue;
    }
    out << ", " << c.genus << " handle + " << c.genus << " tunnel loops; total length handles "
        << h << " (" << h / diag << " x diagonal), tunnels " << t << " (" << t / diag
        << " x diagonal)\n";
  }
  out << std::setprecision(2) << "  time " << info.seconds.at("total") << " s\n";
  return out.str();
}

void check_writable(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error(ErrorKind::Output, path + ": cannot write: folder " + dir.string() +
                                       " does not exist");
  if (fs::is_directory(p, ec))
    throw Error(ErrorKind::Output, path + ": cannot write: is a folder");
  if (::access(dir.c_str(), W_OK) != 0)
    throw Error(ErrorKind::Output, path + ": cannot write: " + std::strerror(errno));
}

void write_file_atomically(const std::string& path, const std::string& content) {
  check_writable(path);
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary);
    f << content;
    f.flush();
    if (!f) {
      std::remove(tmp.c_str());
      throw Error(ErrorKind::Output, path + ": cannot write: " + std::strerror(errno));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw Error(ErrorKind::Output, path + ": cannot write: " + why);
  }
}

}  // namespace htloops
