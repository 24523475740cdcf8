#include "htloops/pipeline/run_engine.hpp"

#include <cmath>
#include <limits>

#include "htloops/core/errors.hpp"
#include "htloops/complex/grid_complex.hpp"
#include "htloops/mesh/component_mesh.hpp"
#include "htloops/complex/delaunay_complex.hpp"
#include "htloops/complex/volume_complex.hpp"
#include "htloops/util/number_text.hpp"
#ifdef HTLOOPS_WITH_DLS
#include "htloops/dls/generate.hpp"
#endif

namespace htloops {

const char* volume_complex_name(VolumeComplexMethod m) {
  switch (m) {
    case VolumeComplexMethod::Auto: return "auto";
    case VolumeComplexMethod::Delaunay: return "delaunay";
    case VolumeComplexMethod::Tetgen: return "tetgen";
    case VolumeComplexMethod::Grid: return "grid";
  }
  return "?";
}

VolumeComplexMethod parse_volume_complex(const std::string& name) {
  for (VolumeComplexMethod m : {VolumeComplexMethod::Auto, VolumeComplexMethod::Delaunay,
                                VolumeComplexMethod::Tetgen, VolumeComplexMethod::Grid})
    if (name == volume_complex_name(m)) return m;
  throw Error(ErrorKind::Usage,
              "unknown volume complex '" + name + "' (auto, delaunay, tetgen or grid)");
}

namespace {

// HanTun's volume builder for `options`, or none (TetGen, compute_loops_hantun's own).
std::function<VolumeComplex(const ComponentMesh&, const std::string&)> volume_builder(
    const LoopsOptions& options, const IsoGrid* grid, const ComplexOptions& volume,
    std::vector<std::string>* warnings) {
  const VolumeComplexMethod how = options.hantun.volume_complex;
  auto warn = [warnings, sink = options.warning](const std::string& w) {
    if (warnings) warnings->push_back(w);
    if (sink) sink(w);
  };
  auto progress = options.progress;
  // The Delaunay path (complex/delaunay_complex.hpp): forced, or for meshes by default, since
  // its test costs a few percent of TetGen's time (docs/design.md, "Delaunay surfaces").
  if (how == VolumeComplexMethod::Delaunay || (how == VolumeComplexMethod::Auto && !grid))
    return [volume, warn, progress, forced = how == VolumeComplexMethod::Delaunay](
               const ComponentMesh& m, const std::string& name) {
      VolumeComplex k = build_complex_delaunay_or_tetgen(m.points, m.triangles, name, volume,
                                                        &m.global_vertex,
                                                        /*quick_rejection=*/!forced);
      if (k.delaunay_fallback.empty()) {
        if (progress) progress(name + ": a Delaunay subcomplex: the volume complex is its Delaunay triangulation");
      } else if (forced) {
        warn(name + ": Delaunay path asked for, but " + k.delaunay_fallback + "; using TetGen");
      } else if (progress) {
        progress(name + ": " + k.delaunay_fallback + "; using TetGen");
      }
      return k;
    };
  if (grid && how != VolumeComplexMethod::Tetgen)
    return [grid, how, volume](const ComponentMesh& m, const std::string& name) {
      if (how == VolumeComplexMethod::Grid || prefer_grid_complex(*grid, m))
        return build_complex_grid(*grid, m, name);
      return build_complex_tetgen(m.points, m.triangles, name, volume, &m.global_vertex);
    };
  return {};
}

}  // namespace

std::string spell_option(const OptionSpeller& spell, std::string_view keyword, std::string_view value) {
  if (spell) return spell(keyword, value);
  return value.empty() ? std::string(keyword) : std::string(keyword) + " = " + std::string(value);
}

void validate(const LoopsOptions& options) {
  auto refuse = [](const std::string& what) { throw Error(ErrorKind::Usage, what); };
  if (options.threads < 1 || options.threads > kMaxThreads)
    refuse("threads = " + std::to_string(options.threads) + " is outside 1.." +
           std::to_string(kMaxThreads));
  if (options.linking.roots && *options.linking.roots < 1)
    refuse("linking roots = " + std::to_string(*options.linking.roots) +
           " is not at least 1 (leave it out for the automatic number)");
  if (const auto& t = options.hantun.tetgen_timeout;
      t && !(*t > 0 && (*t <= kMaxTetgenTimeout || *t == std::numeric_limits<double>::infinity())))
    refuse("tetgen timeout = " + short_number_text(*t) + " s is outside (0, " + short_number_text(kMaxTetgenTimeout) +
           "] (infinity: no limit; leave it out for the default)");
  const double r = options.hantun.geodesic_max_radius, b = options.hantun.geodesic_budget;
  if (!(std::isfinite(r) && r > 0)) refuse("geodesic max radius = " + short_number_text(r) + " is not a finite number > 0");
  if (!(std::isfinite(b) && b >= 0)) refuse("geodesic budget = " + short_number_text(b) + " is not a finite number >= 0");
}

EngineOptions engine_options(const LoopsOptions& options, const IsoGrid* grid,
                             std::vector<std::string>* warnings) {
  validate(options);
  const LoopsOptions::Hantun& ho = options.hantun;
  if (ho.volume_complex == VolumeComplexMethod::Grid && !grid)
    throw Error(ErrorKind::Usage, options.name + ": the grid volume complex needs a volume input");
  EngineOptions eo;
  eo.engine = options.engine;
  HantunOptions& h = eo.hantun;
  h.threads = options.threads;
  h.volume.tetgen_timeout_seconds = ho.tetgen_timeout;
  h.volume.allow_perturbation = ho.tetgen_perturb;
  h.volume.delaunay_recovery_max_triangles = ho.tetgen_delaunay_recovery_max_triangles;
  h.geodesic_order = ho.geodesic_order;
  h.first_surface_loop = ho.first_surface_loop;
  h.shorten = options.shorten;
  h.max_radius = ho.geodesic_max_radius;
  h.geodesic_budget = ho.geodesic_budget;
  h.progress = options.progress;
  // as compute_loops_hantun does without a builder
  h.volume_builder = volume_builder(options, grid, with_threads(h.volume, options.threads), warnings);
  LinkingOptions& l = eo.linking;
  l.threads = options.threads;
  l.shorten = options.shorten;
  l.roots = options.linking.roots;
  l.refine = options.linking.refine;
  l.assume_embedded = options.assume_embedded;
  l.progress = options.progress;
  return eo;
}

LoopSet run_engine(const Surface& surface, const LoopsOptions& options, const IsoGrid* grid,
                   std::vector<std::string>* warnings) {
  if (options.engine == Engine::Dls) {
#ifdef HTLOOPS_WITH_DLS
    validate(options);
    if (surface.components.size() > 1) refuse_crossing_components(surface, options.name);
    return dls::compute_loops_dls(surface, options.name, options.dls.collapse);
#else
    throw Error(ErrorKind::Usage, options.name + ": this build of htloops has no dls engine");
#endif
  }
  return compute_loops(surface, options.name, engine_options(options, grid, warnings));
}

LoopSet run_engine_on(const Surface& surface, const LoopsOptions& options, const IsoGrid* grid,
                      std::vector<std::string>* warnings,
                      const std::function<bool(Index)>& wanted) {
  if (options.engine == Engine::Dls)
    throw Error(ErrorKind::Usage, options.name + ": the dls engine computes every component at once");
  const EngineOptions eo = engine_options(options, grid, warnings);
  return each_component(static_cast<Index>(surface.components.size()), [&](Index c) {
    return wanted(c) ? compute_component(surface, c, options.name, eo)
                     : component_counts(surface.components[c], c);
  });
}

LoopSet reference_loops(const Surface& surface, const std::string& name, Engine engine,
                        int threads, const std::function<void(const std::string&)>& progress) {
  EngineOptions eo;
  eo.engine = engine;
  eo.hantun.threads = eo.linking.threads = threads;
  eo.hantun.geodesic_order = false;
  eo.hantun.shorten = eo.linking.shorten = false;
  eo.linking.refine = false;
  eo.hantun.progress = eo.linking.progress = progress;
  return compute_loops(surface, name, eo);
}

}  // namespace htloops
