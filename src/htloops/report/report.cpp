#include "htloops/report/report.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/report/version.hpp"

namespace htloops {

double bounding_box_diagonal(const Surface& s) { return bounding_box(s.mesh).diagonal(); }

bool reported(int genus, Index triangles, const RunInfo& info) {
  return genus >= info.report_min_genus && triangles >= info.report_min_faces;
}

namespace {

bool reported(const ComponentLoops& c, const RunInfo& info) { return reported(c.genus, c.triangles, info); }

bool filtering(const RunInfo& info) { return info.report_min_genus > 0 || info.report_min_faces > 0; }

}  // namespace

nlohmann::json make_report(const Surface& s, const LoopSet& set, const RunInfo& info) {
  using nlohmann::json;
  const double diag = bounding_box_diagonal(s);
  json report;
  report["tool"] = tool_json();
  report["tool"]["engine"] = info.engine;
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
  Index left_out = 0, left_out_triangles = 0;
  for (const ComponentLoops& c : set.components) {
    if (!reported(c, info)) {
      genus_total += c.genus;
      ++left_out;
      left_out_triangles += c.triangles;
      continue;
    }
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
  if (filtering(info))
    report["reported"] = {{"min_genus", info.report_min_genus},
                          {"min_faces", info.report_min_faces},
                          {"components_left_out", left_out},
                          {"triangles_left_out", left_out_triangles}};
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
      const size_t n = l.vertices.size();
      for (size_t k = 0; k < n; ++k)
        out << "l " << l.vertices[k] + 1 << ' ' << l.vertices[(k + 1) % n] + 1 << '\n';
    }
  }
  return out.str();
}

std::string make_polyline_vtp(const Surface& s, const LoopSet& set) {
  const std::vector<Loop> all = set.all_loops();
  size_t points = 0;
  for (const Loop& l : all) points += l.vertices.size();
  std::ostringstream out;
  out << std::setprecision(17);
  // One list of values per line of the file, as VTK writes them.
  auto array = [&](const char* type, const char* name, int components, auto&& each) {
    out << "        <DataArray type=\"" << type << "\"";
    if (name) out << " Name=\"" << name << "\"";
    if (components > 1) out << " NumberOfComponents=\"" << components << "\"";
    out << " format=\"ascii\">\n";
    each();
    out << "        </DataArray>\n";
  };
  out << "<?xml version=\"1.0\"?>\n"
      << "<!-- htloops loops: " << all.size() << " closed polylines; cell data kind: 0 handle, "
      << "1 tunnel -->\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
      << "  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << points << "\" NumberOfVerts=\"0\" NumberOfLines=\""
      << all.size() << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out << "      <PointData Scalars=\"vertex_id\">\n";
  array("Int64", "vertex_id", 1, [&] {
    for (const Loop& l : all)
      for (Index v : l.vertices) out << ' ' << v;
    out << '\n';
  });
  out << "      </PointData>\n      <CellData Scalars=\"kind\">\n";
  array("Int32", "kind", 1, [&] {
    for (const Loop& l : all) out << ' ' << (l.kind == LoopKind::Handle ? 0 : 1);
    out << '\n';
  });
  array("Int32", "component", 1, [&] {
    for (const Loop& l : all) out << ' ' << l.component;
    out << '\n';
  });
  array("Int32", "loop", 1, [&] {
    for (size_t i = 0; i < all.size(); ++i) out << ' ' << i;
    out << '\n';
  });
  out << "      </CellData>\n      <Points>\n";
  array("Float64", "Points", 3, [&] {
    for (const Loop& l : all)
      for (Index v : l.vertices) {
        const Point& p = s.mesh.vertices[v];
        out << ' ' << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
      }
  });
  out << "      </Points>\n      <Lines>\n";
  array("Int64", "connectivity", 1, [&] {
    size_t first = 0;
    for (const Loop& l : all) {
      for (size_t k = 0; k < l.vertices.size(); ++k) out << ' ' << first + k;
      out << ' ' << first << '\n';
      first += l.vertices.size();
    }
  });
  array("Int64", "offsets", 1, [&] {
    size_t end = 0;
    for (const Loop& l : all) out << ' ' << (end += l.vertices.size() + 1);
    out << '\n';
  });
  out << "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out.str();
}

std::string make_markups_json(const Surface& s, const LoopSet& set) {
  nlohmann::json markups = nlohmann::json::array();
  int count[2] = {0, 0};
  for (const Loop& l : set.all_loops()) {
    const bool handle = l.kind == LoopKind::Handle;
    const int i = count[handle ? 0 : 1]++;
    const std::string name = std::string(handle ? "handle-" : "tunnel-") + std::to_string(i);
    // Five shades per kind, so that neighbouring loops tell apart.
    const double shade = 0.45 + 0.125 * (i % 5);
    const std::vector<double> color =
        handle ? std::vector<double>{0.1, shade, 0.1} : std::vector<double>{shade, 0.1, 0.1};
    nlohmann::json points = nlohmann::json::array();
    for (size_t k = 0; k < l.vertices.size(); ++k) {
      const Point& p = s.mesh.vertices[l.vertices[k]];
      points.push_back({{"id", std::to_string(k + 1)},
                        {"label", name + "-" + std::to_string(k + 1)},
                        {"description", "vertex " + std::to_string(l.vertices[k])},
                        {"position", {p[0], p[1], p[2]}},
                        {"selected", false},
                        {"locked", true},
                        {"visibility", true},
                        {"positionStatus", "defined"}});
    }
    markups.push_back({{"type", "ClosedCurve"},
                       {"name", name},
                       {"coordinateSystem", "LPS"},
                       {"coordinateUnits", "mm"},
                       {"locked", true},
                       {"fixedNumberOfControlPoints", true},
                       {"labelFormat", "%N-%d"},
                       {"lastUsedControlPointNumber", l.vertices.size()},
                       {"controlPoints", points},
                       {"measurements", nlohmann::json::array()},
                       {"display",
                        {{"visibility", true},
                         {"opacity", 1.0},
                         {"color", color},
                         {"selectedColor", color},
                         {"activeColor", color},
                         {"propertiesLabelVisibility", false},
                         {"pointLabelsVisibility", false},
                         {"glyphType", "Sphere3D"},
                         {"glyphScale", 0.5},
                         {"lineThickness", 0.3}}}});
  }
  const nlohmann::json doc = {
      {"@schema",
       "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/"
       "Resources/Schema/markups-schema-v1.0.3.json#"},
      {"markups", markups}};
  return doc.dump(1) + "\n";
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
  auto lengths = [&](double h, double t) {
    out << "total length handles " << h << " (" << h / diag << " x diagonal), tunnels " << t
        << " (" << t / diag << " x diagonal)\n";
  };
  // Totals first, when there is more than one component.
  Index positive = 0, spheres = 0, sphere_triangles = 0, left_out = 0, left_out_triangles = 0;
  int loops = 0;
  double handles = 0, tunnels = 0;
  for (const ComponentLoops& c : set.components) {
    if (!reported(c, info)) {
      ++left_out;
      left_out_triangles += c.triangles;
      continue;
    }
    if (c.genus == 0) {
      ++spheres;
      sphere_triangles += c.triangles;
      continue;
    }
    ++positive;
    loops += 2 * c.genus;
    for (const Loop& l : c.loops) (l.kind == LoopKind::Handle ? handles : tunnels) += l.length;
  }
  const bool single = set.components.size() == 1;
  if (!single && positive > 0) {
    out << "  total: " << loops / 2 << " handle + " << loops / 2 << " tunnel loops on " << positive
        << " component" << (positive == 1 ? "" : "s") << " of positive genus; ";
    lengths(handles, tunnels);
  }
  for (const ComponentLoops& c : set.components) {
    if (!reported(c, info) || (c.genus == 0 && !single)) continue;
    double h = 0, t = 0;
    for (const Loop& l : c.loops) (l.kind == LoopKind::Handle ? h : t) += l.length;
    out << "  component " << c.component << ": genus " << c.genus;
    if (c.genus == 0) {
      out << ", no loops\n";
      continue;
    }
    out << ", " << c.genus << " handle + " << c.genus << " tunnel loops; ";
    lengths(h, t);
  }
  // Genus-0 components in one line: a noisy scan or segmentation has hundreds.
  if (!single && spheres > 0)
    out << "  " << spheres << " component" << (spheres == 1 ? "" : "s") << " of genus 0 ("
        << sphere_triangles << " triangles): no loops\n";
  if (left_out > 0) {
    out << "  " << left_out << " component" << (left_out == 1 ? "" : "s") << " ("
        << left_out_triangles << " triangles) not shown:";
    if (info.report_min_genus > 0) out << " genus under " << info.report_min_genus;
    if (info.report_min_genus > 0 && info.report_min_faces > 0) out << " or";
    if (info.report_min_faces > 0) out << " fewer than " << info.report_min_faces << " triangles";
    out << '\n';
  }
  out << std::setprecision(2) << "  time " << info.seconds.at("total") << " s\n";
  return out.str();
}

namespace {

namespace fs = std::filesystem;

fs::path folder_of(const std::string& path) {
  const fs::path p(path);
  return p.has_parent_path() ? p.parent_path() : fs::path(".");
}

// What an existing non-regular file is, for the message ("" for a regular file).
std::string non_regular_kind(const struct stat& st) {
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISLNK(st.st_mode)) return "is a symbolic link";
  if (S_ISDIR(st.st_mode)) return "is a folder";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO";
  if (S_ISSOCK(st.st_mode)) return "is a socket";
  return "is not a regular file";
}

// Throws if `path` exists and is not a regular file (lstat: a symbolic link itself counts).
void refuse_non_regular(const std::string& path) {
  struct stat st{};
  if (::lstat(path.c_str(), &st) != 0) return;
  const std::string kind = non_regular_kind(st);
  if (!kind.empty())
    throw Error(ErrorKind::Output,
                path + ": cannot write: " + kind + " (only regular files are written or replaced)");
}

// A new, empty file in `folder` for write_file_atomically, opened for writing; its name in
// `name`. Mode 0666 less the umask, as an ordinary new file.
int create_temporary(const fs::path& folder, std::string& name) {
  static std::atomic<int> counter = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    name = (folder / (".htloops." + std::to_string(::getpid()) + "." + std::to_string(counter++) +
                      ".tmp"))
               .string();
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

}  // namespace

void check_writable(const std::string& path) {
  if (path.empty()) throw Error(ErrorKind::Output, "an output file name is empty");
  const fs::path dir = folder_of(path);
  refuse_non_regular(path);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error(ErrorKind::Output, path + ": cannot write: folder " + dir.string() +
                                       " does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw Error(ErrorKind::Output, path + ": cannot write: " + std::strerror(errno));
  const long name_max = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  const std::string name = fs::path(path).filename().string();
  if (name_max > 0 && name.size() > static_cast<size_t>(name_max))
    throw Error(ErrorKind::Output, path + ": cannot write: the file name is longer than " +
                                       std::to_string(name_max) + " bytes");
  // access() says yes to root on read-only or virtual file systems (/proc): try.
  std::string tmp;
  const int fd = create_temporary(dir, tmp);
  if (fd < 0)
    throw Error(ErrorKind::Output, path + ": cannot write: cannot create a file in folder " +
                                       dir.string() + ": " + std::strerror(errno));
  ::close(fd);
  ::unlink(tmp.c_str());
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa{}, sb{};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a), ea);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b), eb);
  return !ea && !eb && ca == cb;
}

void check_output_paths(const std::vector<NamedPath>& inputs,
                        const std::vector<NamedPath>& outputs) {
  for (const NamedPath& o : outputs)
    if (!o.path.empty()) check_writable(o.path);
  for (size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& o = outputs[i];
    if (o.path.empty()) continue;
    for (const NamedPath& in : inputs)
      if (!in.path.empty() && same_file(o.path, in.path))
        throw Error(ErrorKind::Output, o.path + ": cannot write: " + o.option + " names the input " +
                                           in.option + " (" + in.path + ")");
    for (size_t j = 0; j < i; ++j)
      if (!outputs[j].path.empty() && same_file(o.path, outputs[j].path))
        throw Error(ErrorKind::Output, o.path + ": cannot write: " + outputs[j].option + " and " +
                                           o.option + " name the same file");
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  check_writable(path);
  std::string tmp;
  const int fd = create_temporary(folder_of(path), tmp);
  if (fd < 0) throw Error(ErrorKind::Output, path + ": cannot write: " + std::strerror(errno));
  const char* data = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(n < 0 ? errno : EIO);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw Error(ErrorKind::Output, path + ": cannot write: " + why);
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw Error(ErrorKind::Output, path + ": cannot write: " + why);
  }
  // Something may have been put there since check_writable: never replace it.
  try {
    refuse_non_regular(path);
  } catch (const Error&) {
    ::unlink(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw Error(ErrorKind::Output, path + ": cannot write: " + why);
  }
}

const char* version() { return HTLOOPS_VERSION; }

nlohmann::json tool_json() { return {{"name", "htloops"}, {"version", version()}}; }

}  // namespace htloops
