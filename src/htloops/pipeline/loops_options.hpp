// Everything a caller may choose about how loops are found, with the library's defaults:
// the one options struct behind `htloops loops`, the facade (htloops/htloops.hpp), the
// Python module and the loops that classify, features and simplify compute. The CLI binds
// its options to these fields, so `--help` shows these defaults.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "htloops/dls/collapse_order.hpp"
#include "htloops/pipeline/engines.hpp"
#include "htloops/hantun/hantun.hpp"

namespace htloops {

// How HanTun's volume complex is built (volume/): TetGen's constrained tetrahedralization;
// the Delaunay triangulation of the vertices when the surface is a subcomplex of it, else
// TetGen; for iso-surfaces, the grid's Kuhn tets. Auto: meshes as Delaunay (quietly),
// iso-surface components the grid when its box has at most one grid point per surface
// triangle, else TetGen.
enum class VolumeComplexMethod { Auto, Delaunay, Tetgen, Grid };
const char* volume_complex_name(VolumeComplexMethod m);
VolumeComplexMethod parse_volume_complex(const std::string& name);  // else Error(Usage)

// The most threads any call starts (each a worker thread or a TetGen child process).
constexpr int kMaxThreads = 256;
// The longest TetGen time limit that may be given: a day.
constexpr double kMaxTetgenTimeout = 86400;

// One convention for values that may be left out: a std::optional that is empty means "no
// limit" for a limit and "the library chooses" for a setting (each field says which); a
// value that is given means itself. Nothing else (no -1, no 0) stands for "none".
struct LoopsOptions {
  Engine engine = kDefaultEngine;
  // Worker threads (geodesic searches, candidate roots, shortening, TetGen strategies),
  // 1..kMaxThreads; the loops are the same for any number.
  int threads = 2;
  // Shorten every loop within its homology class (topology/shorten.hpp).
  bool shorten = true;
  // The caller has checked that the surface does not intersect itself (simplify, on the
  // surfaces its rounds made): the linking engine skips its own test.
  bool assume_embedded = false;

  // The linking engine.
  struct Linking {
    // Roots of candidate loops per component (>= 1); empty: as a work budget allows.
    std::optional<int> roots;
    // Roots on and near the loops found, then select again (shorter loops).
    bool refine = true;
  } linking;

  // The HanTun engine (and the linking engine's fallback).
  struct Hantun {
    VolumeComplexMethod volume_complex = VolumeComplexMethod::Auto;
    // Seconds per TetGen run, > 0 and at most kMaxTetgenTimeout, or infinity (no limit);
    // empty: default_tetgen_timeout(triangles), 10 s + 1 ms per surface triangle.
    std::optional<double> tetgen_timeout;
    bool tetgen_perturb = true;  // retry TetGen on a slightly perturbed copy
    std::size_t tetgen_delaunay_recovery_max_triangles = ComplexOptions{}.delaunay_recovery_max_triangles;
    bool geodesic_order = HantunOptions{}.geodesic_order;            // the paper's Refinement 2
    bool first_surface_loop = HantunOptions{}.first_surface_loop;    // its Refinement 1
    double geodesic_max_radius = HantunOptions{}.max_radius;         // > 0
    double geodesic_budget = HantunOptions{}.geodesic_budget;        // >= 0
  } hantun;

  // The DLS engine.
  struct Dls {
    dls::CollapseOrder collapse = dls::CollapseOrder::Geodesic;
  } dls;

  // Prefixes every message (a file name, say).
  std::string name = "mesh";
  // Progress lines as the work goes on; none by default (the library prints nothing).
  std::function<void(const std::string&)> progress;
  // Warnings as they happen (they are also returned in Diagnostics::warnings).
  std::function<void(const std::string&)> warning;
};

// How a message of validate() names an option: its keyword (the field's name) and a
// placeholder value to "--count K" (the CLI), "count=K" (Python); empty: as the C++ field,
// "count = K". The option table spells it for each interface (api/option_table.hpp).
using OptionSpeller = std::function<std::string(std::string_view keyword, std::string_view value)>;
std::string spell_option(const OptionSpeller& spell, std::string_view keyword, std::string_view value = "");

// Error(Usage) naming the first field out of its range (as `threads = 0 is outside 1..256`).
// Every entry point that takes LoopsOptions (the facade, the CLI, Python) calls it.
void validate(const LoopsOptions& options);

}  // namespace htloops
