// The facade (htloops/htloops.hpp): validation, the pipeline's policy (run_engine), and the
// split of what an engine returns into results and diagnostics.
#include "htloops/htloops.hpp"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <cmath>
#include <functional>
#include <utility>

#include "htloops/complex/grid_complex.hpp"
#include "htloops/core/vec.hpp"
#include "htloops/pipeline/run_engine.hpp"
#include "htloops/util/timer.hpp"

namespace htloops {
namespace {

LoopsResult results_of(const LoopSet& loops) {
  LoopsResult r;
  for (const ComponentLoops& c : loops.components)
    r.components.push_back({c.component, c.genus, c.vertices, c.edges, c.triangles});
  r.loops = loops.all_loops();
  return r;
}

Surface validated(TriangleMesh mesh, const std::string& name, Diagnostics& d,
                  const std::function<void(const std::string&)>& warning) {
  const auto t = Clock::now();
  Surface surface = validate_surface(std::move(mesh), name);
  d.seconds["validate"] = seconds_since(t);
  for (const std::string& w : surface.warnings) {
    d.warnings.push_back(w);
    if (warning) warning(w);
  }
  return surface;
}

// The engine on a validated surface, into `d` (the one path of every facade call).
void find_loops(const LoopsOptions& options, const IsoGrid* grid, Diagnostics& d) {
  const auto t = Clock::now();
  d.detail = run_engine(d.surface, options, grid, &d.warnings);
  d.seconds["loops"] = seconds_since(t);
  d.engine = engine_name(options.engine);
  for (const ComponentLoops& c : d.detail.components) {
    std::string w;
    if (!c.linking.fallback.empty())
      w = "component " + std::to_string(c.component) + ": the linking form's certificate failed (" +
          c.linking.fallback + "); its loops are HanTun's";
    else if (!c.notes.empty())
      w = "component " + std::to_string(c.component) + " needed " + c.volume_method + " after " +
          std::to_string(c.notes.size()) + " failed TetGen run(s): " + c.notes.front();
    if (w.empty()) continue;
    d.warnings.push_back(w);
    if (options.warning) options.warning(w);
  }
}

}  // namespace

TriangleMesh make_mesh(std::span<const double> vertices, std::span<const std::int64_t> faces,
                       const std::string& name) {
  if (vertices.size() % 3 != 0)
    throw Error(ErrorKind::Malformed, name + ": " + std::to_string(vertices.size()) +
                                          " vertex coordinates, not 3 per vertex");
  if (faces.size() % 3 != 0)
    throw Error(ErrorKind::Malformed,
                name + ": " + std::to_string(faces.size()) + " face ids, not 3 per triangle");
  const std::size_t n = vertices.size() / 3;
  if (n > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
    throw Error(ErrorKind::Malformed, name + ": more vertices than htloops can number");
  TriangleMesh mesh;
  mesh.format = "arrays";
  mesh.vertices.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    for (int d = 0; d < 3; ++d) {
      const double x = vertices[3 * v + d];
      if (!std::isfinite(x))
        throw Error(ErrorKind::NonFinite, name + ": vertex " + std::to_string(v) +
                                              " has a non-finite coordinate");
      mesh.vertices[v][d] = x;
    }
  }
  const std::size_t m = faces.size() / 3;
  mesh.triangles.resize(m);
  mesh.source_face.resize(m);
  mesh.source_line.assign(m, 0);
  for (std::size_t t = 0; t < m; ++t) {
    for (int c = 0; c < 3; ++c) {
      const std::int64_t id = faces[3 * t + c];
      if (id < 0 || static_cast<std::uint64_t>(id) >= n)
        throw Error(ErrorKind::IndexOutOfRange, name + ": face " + std::to_string(t) +
                                                    " refers to vertex " + std::to_string(id) +
                                                    " of " + std::to_string(n));
      mesh.triangles[t][c] = static_cast<Index>(id);
    }
    mesh.source_face[t] = static_cast<Index>(t);
  }
  return mesh;
}

LoopsResult compute_loops(TriangleMesh mesh, const LoopsOptions& options, Diagnostics* diagnostics) {
  validate(options);
  Diagnostics local;
  Diagnostics& d = diagnostics ? *diagnostics : local;
  d.surface = validated(std::move(mesh), options.name, d, options.warning);
  find_loops(options, nullptr, d);
  return results_of(d.detail);
}

LoopsResult compute_loops(Surface surface, const LoopsOptions& options, Diagnostics* diagnostics) {
  validate(options);
  Diagnostics local;
  Diagnostics& d = diagnostics ? *diagnostics : local;
  d.surface = std::move(surface);
  find_loops(options, nullptr, d);
  return results_of(d.detail);
}

LoopsResult compute_loops(std::span<const double> vertices, std::span<const std::int64_t> faces,
                          const LoopsOptions& options, Diagnostics* diagnostics) {
  return compute_loops(make_mesh(vertices, faces, options.name), options, diagnostics);
}

namespace {
// The iso-surface of `volume`, validated, into `d`; `vertex_edges` (may be null) gets each
// vertex's Kuhn edge.
Surface validated_iso_surface(const ScalarVolume& volume, const IsoOptions& iso, const std::string& name,
                              const std::function<void(const std::string&)>& warning, Diagnostics& d,
                              std::vector<std::int64_t>* vertex_edges) {
  const auto t = Clock::now();
  TriangleMesh mesh = extract_iso_surface(volume, iso, &d.iso, vertex_edges);
  d.seconds["iso_surface"] = seconds_since(t);
  if (mesh.triangles.empty())
    throw Error(ErrorKind::Empty, name + ": no iso-surface at " + std::to_string(iso.iso) +
                                      " (every voxel is on the same side)");
  return validated(std::move(mesh), name, d, warning);
}
}  // namespace

LoopsResult compute_loops_iso(const ScalarVolume& volume, const IsoOptions& iso,
                              const LoopsOptions& options, Diagnostics* diagnostics) {
  validate(options);
  Diagnostics local;
  Diagnostics& d = diagnostics ? *diagnostics : local;
  IsoGrid grid;
  d.surface = validated_iso_surface(volume, iso, options.name, options.warning, d, &grid.vertex_edges);
  grid.volume = &volume;
  grid.options = iso;
  LoopsOptions embedded = options;
  embedded.assume_embedded = true;  // an iso-surface of the Kuhn tets is embedded by construction
  find_loops(embedded, &grid, d);
  return results_of(d.detail);
}

std::vector<LoopClass> classify_loops(TriangleMesh mesh, const std::vector<std::vector<Index>>& loops,
                                      const ClassifyOptions& options, Diagnostics* diagnostics) {
  Diagnostics local;
  Diagnostics& d = diagnostics ? *diagnostics : local;
  Surface surface = validated(std::move(mesh), options.name, d, nullptr);
  return classify_loops(std::move(surface), loops, options, &d);
}

std::vector<LoopClass> classify_loops(Surface surface, const std::vector<std::vector<Index>>& loops,
                                      const ClassifyOptions& options, Diagnostics* diagnostics) {
  Diagnostics local;
  Diagnostics& d = diagnostics ? *diagnostics : local;
  d.surface = std::move(surface);
  if (options.engine == Engine::Dls)
    throw Error(ErrorKind::Usage, options.name + ": classify against dls core graphs is "
                                                 "classify_loops_dls (dls/detect.hpp)");
  const auto t = Clock::now();
  d.detail = reference_loops(d.surface, options.name, options.engine, options.threads, options.progress);
  d.seconds["loops"] = seconds_since(t);
  d.engine = engine_name(options.engine);
  return classify_loops(d.surface, d.detail, loops);
}

FeaturesResult compute_features(TriangleMesh mesh, const FeatureOptions& features,
                                const LoopsOptions& loops, Diagnostics* diagnostics) {
  validate(loops);
  Diagnostics local;
  Diagnostics& d = diagnostics ? *diagnostics : local;
  Surface surface = validated(std::move(mesh), loops.name, d, loops.warning);
  return compute_features(std::move(surface), features, loops, &d);
}

FeaturesResult compute_features(Surface surface, const FeatureOptions& features,
                                const LoopsOptions& loops, Diagnostics* diagnostics) {
  validate(loops);
  if (loops.engine == Engine::Dls)
    throw Error(ErrorKind::Usage, "features: the dls engine is not offered here (it answers "
                                  "graph-retractable surfaces only): use hantun or linking");
  Diagnostics local;
  Diagnostics& d = diagnostics ? *diagnostics : local;
  d.surface = std::move(surface);
  find_loops(loops, nullptr, d);
  FeaturesResult r;
  r.loops = results_of(d.detail);
  r.features = compute_features(d.surface, d.detail, features);
  return r;
}

FeaturesResult compute_features(Surface surface, const std::vector<Loop>& loops,
                                const FeatureOptions& features, Diagnostics* diagnostics) {
  Diagnostics local;
  Diagnostics& d = diagnostics ? *diagnostics : local;
  d.surface = std::move(surface);
  d.engine = "given";
  const Index nv = static_cast<Index>(d.surface.mesh.vertices.size());
  std::vector<Index> component_of_vertex(nv, -1);
  for (size_t t = 0; t < d.surface.mesh.triangles.size(); ++t)
    for (const Index v : d.surface.mesh.triangles[t]) component_of_vertex[v] = d.surface.component_of_triangle[t];
  // Each loop is checked as a closed walk along edges of the component it names; the loops
  // go per component in order of first appearance, as an engine returns them.
  for (size_t i = 0; i < loops.size(); ++i) {
    Loop l = loops[i];
    auto refuse = [&](const std::string& why) {
      throw Error(ErrorKind::Malformed, "loop " + std::to_string(i) + ": " + why);
    };
    if (l.vertices.size() < 2) refuse("fewer than 2 vertices");
    const Index first = l.vertices[0];
    if (l.component < 0 && first >= 0 && first < nv) l.component = component_of_vertex[first];
    double length = 0;
    for (size_t k = 0; k < l.vertices.size(); ++k) {
      const Index a = l.vertices[k], b = l.vertices[(k + 1) % l.vertices.size()];
      if (a < 0 || a >= nv || component_of_vertex[a] < 0)
        refuse("vertex " + std::to_string(a) + " is not a vertex of the surface");
      if (component_of_vertex[a] != l.component)
        refuse("vertex " + std::to_string(a) + " is on component " +
               std::to_string(component_of_vertex[a]) + ", not on component " + std::to_string(l.component));
      if (find_edge(d.surface, a, b) < 0)
        refuse("vertices " + std::to_string(a) + " and " + std::to_string(b) + " (positions " +
               std::to_string(k) + ", " + std::to_string((k + 1) % l.vertices.size()) +
               ") are not joined by a mesh edge");
      length += norm(sub(d.surface.mesh.vertices[a], d.surface.mesh.vertices[b]));
    }
    if (!(l.length > 0)) l.length = length;  // not given: the walk's own
    auto c = std::find_if(d.detail.components.begin(), d.detail.components.end(),
                          [&](const ComponentLoops& x) { return x.component == l.component; });
    if (c == d.detail.components.end()) {
      d.detail.components.push_back(component_counts(d.surface.components[l.component], l.component));
      c = std::prev(d.detail.components.end());
    }
    c->loops.push_back(std::move(l));
  }
  FeaturesResult r;
  r.loops = results_of(d.detail);
  r.features = compute_features(d.surface, d.detail, features);
  return r;
}

SimplifyResult simplify_topology(TriangleMesh mesh, const SimplifyOptions& options,
                                 Diagnostics* diagnostics) {
  Diagnostics local;
  Diagnostics& d = diagnostics ? *diagnostics : local;
  Surface surface = validated(std::move(mesh), options.loops.name, d, options.loops.warning);
  return simplify_topology(std::move(surface), options, &d);
}

SimplifyResult simplify_topology(Surface surface, const SimplifyOptions& options,
                                 Diagnostics* diagnostics) {
  Diagnostics local;
  Diagnostics& d = diagnostics ? *diagnostics : local;
  d.surface = std::move(surface);
  const auto t = Clock::now();
  SimplifyResult r = simplify_topology(d.surface, options.loops.name, options);
  d.seconds["simplify"] = seconds_since(t);
  d.engine = engine_name(options.loops.engine);
  for (const std::string& n : r.notes) d.warnings.push_back(n);
  return r;
}

IsoSimplifyResult simplify_topology_iso(const ScalarVolume& volume, const IsoOptions& iso,
                                        const SimplifyOptions& options, const IsoSimplifyOptions& what,
                                        Diagnostics* diagnostics) {
  Diagnostics local;
  Diagnostics& d = diagnostics ? *diagnostics : local;
  Surface surface = validated_iso_surface(volume, iso, options.loops.name, options.loops.warning, d, nullptr);
  const auto t = Clock::now();
  IsoSimplifyResult r = simplify_iso(volume, iso, std::move(surface), options, what, options.loops.name);
  d.seconds["simplify"] = seconds_since(t);
  d.engine = engine_name(options.loops.engine);
  for (const std::string& n : r.surgery.notes) d.warnings.push_back(n);
  return r;
}

}  // namespace htloops
