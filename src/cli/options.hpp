// Checks of numeric options shared by the subcommands. CLI11's own (PositiveNumber,
// NonNegativeNumber, Range) let NaN through (every comparison with it is false) and print
// DBL_MAX as a 309-digit number; these refuse NaN and infinities and print bounds as %g.
#pragma once

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "htloops/core/errors.hpp"
#include "htloops/io/write_mesh.hpp"
#include "htloops/mesh/repair.hpp"
#include "htloops/pipeline/loops_options.hpp"
#include "htloops/util/number_text.hpp"

namespace cli_options {

using htloops::kMaxThreads;

inline std::string readable(double x) { return htloops::short_number_text(x); }

// A finite number in [lo, hi] (or (lo, hi] when `open_low`); `description` is what --help
// shows after the option (e.g. "POSITIVE").
inline CLI::Validator finite_number(double lo, double hi, bool open_low, const std::string& description) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double x = 0;
        if (!CLI::detail::lexical_cast(text, x)) return "'" + text + "' is not a number";
        if (!std::isfinite(x)) return "'" + text + "' is not a finite number";
        if (open_low ? !(x > lo) : !(x >= lo))
          return text + " is too small: must be " + (open_low ? "more than " : "at least ") +
                 readable(lo);
        if (!(x <= hi)) return text + " is too large: must be at most " + readable(hi);
        return "";
      },
      description);
}

constexpr double kHuge = std::numeric_limits<double>::max();

// Any finite number.
inline CLI::Validator finite() { return finite_number(-kHuge, kHuge, false, "FINITE"); }
// A finite number > 0.
inline CLI::Validator positive() { return finite_number(0, kHuge, true, "POSITIVE"); }
// A finite number >= 0.
inline CLI::Validator non_negative() { return finite_number(0, kHuge, false, "NONNEGATIVE"); }
// A time limit in seconds, more than 0 and at most `most`, or the word none (no limit, which
// the library's options write as infinity).
inline CLI::Validator seconds_or_none(double most) {
  const CLI::Validator number = finite_number(0, most, true, "");
  return CLI::Validator(
      [number](std::string& text) -> std::string {
        if (text == "none") {
          text = "inf";
          return "";
        }
        std::string copy = text;
        return number(copy);
      },
      "SECONDS OR none");
}
// -q, the same on every subcommand.
inline CLI::Option* add_quiet_flag(CLI::App* sub, bool& quiet) {
  return sub->add_flag("-q,--quiet", quiet,
                       "no progress on stderr; warnings are printed at the end, and only when "
                       "the run succeeds (a failed run prints one line, its error)");
}

// --threads: 1 to kMaxThreads.
inline CLI::Validator thread_count() {
  return finite_number(1, kMaxThreads, false, "1.." + std::to_string(kMaxThreads));
}

// Error(Output) unless `path` (if given) ends in one of `extensions` (lower case, no dot):
// an output is refused rather than written in a format its name does not say.
inline void require_extension(const std::string& path, const std::string& option,
                              std::initializer_list<const char*> extensions) {
  if (path.empty()) return;
  const std::string ext = htloops::extension_of(path);
  std::string names;
  for (const char* e : extensions) {
    if (ext == e) return;
    names += std::string(names.empty() ? "" : " or ") + "." + e;
  }
  throw htloops::Error(htloops::ErrorKind::Output,
                       path + ": " + option + " writes " + names + " files; name it so");
}

// Whether `path` ends in `suffix` (lower case), ignoring case.
inline bool ends_with_lower(const std::string& path, const std::string& suffix) {
  if (path.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i) {
    const char c = path[path.size() - suffix.size() + i];
    if ((c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c) != suffix[i]) return false;
  }
  return true;
}

// --engine for a subcommand that finds loops with hantun or linking; `what` begins the help.
inline CLI::Option* add_engine_option(CLI::App* sub, std::string& engine, const std::string& what) {
  return sub
      ->add_option("--engine", engine,
                   what + ": hantun (persistence on a volume complex) or linking (the exact "
                          "linking form, no volume complex)")
      ->capture_default_str()
      ->check(CLI::IsMember({"hantun", "linking"}));
}

// --repair and its settings, for every subcommand that reads a mesh; `htloops
// repair` always repairs (`always`: no --repair flag).
struct RepairArgs {
  bool repair = false;
  double weld_tolerance = 0;
  int max_hole_edges = htloops::RepairOptions{}.max_hole_edges;
  int min_faces = 0;
  htloops::RepairOptions options() const {
    htloops::RepairOptions o;
    o.weld_tolerance = weld_tolerance;
    o.max_hole_edges = max_hole_edges;
    o.min_faces = min_faces;
    return o;
  }
};

// `min_faces_also`: what --min-faces does besides, in this subcommand (help text).
inline void add_repair_options(CLI::App* sub, RepairArgs& r, bool always = false,
                               const std::string& min_faces_also = "") {
  const std::string group = always ? "" : "with --repair: ";
  if (always)
    r.repair = true;
  else
    sub->add_flag("--repair", r.repair,
                  "repair the mesh first: weld coincident vertices, drop duplicate, "
                  "repeated-vertex and zero-area faces, orient, split non-manifold vertices, "
                  "fill small holes, drop small components; every change is counted on stderr "
                  "and in the report, and vertex ids are those of the repaired mesh");
  sub->add_option("--weld-tolerance", r.weld_tolerance,
                  group + "weld vertices at most this far apart (0: identical positions only)")
      ->check(non_negative());
  sub->add_option("--max-hole-edges", r.max_hole_edges,
                  group + "fill holes with at most this many boundary edges (refined and "
                          "faired; 0: none); larger holes stay and the mesh is refused")
      ->check(finite_number(0, 1e9, false, "0..1e9"));
  sub->add_option("--min-faces", r.min_faces,
                  group + "drop components with fewer faces (0: keep all)" + min_faces_also)
      ->check(finite_number(0, 2e9, false, "0..2e9"));
}

// A scalar volume as input (every subcommand that reads a mesh): the
// iso-surface is the mesh. Read by read_volume_input() (cli/input.hpp).
struct VolumeArgs {
  std::optional<double> iso;
  std::string inside = "above", raw_type, raw_endian = "little";
  std::vector<std::int64_t> raw_dims;
  std::vector<double> raw_spacing{1, 1, 1}, raw_origin{0, 0, 0};
};

inline void add_volume_options(CLI::App* sub, VolumeArgs& v) {
  sub->add_option("--iso", v.iso, "volume input: the iso-value of the surface")->check(finite());
  sub->add_option("--inside", v.inside,
                  "volume input: inside is where values are >= iso (above) or < iso (below)")
      ->check(CLI::IsMember({"above", "below"}));
  sub->add_option("--dims", v.raw_dims, ".raw input: points along x y z")->expected(3);
  sub->add_option("--spacing", v.raw_spacing, ".raw input: voxel size along x y z")
      ->expected(3)
      ->check(positive());
  sub->add_option("--origin", v.raw_origin, ".raw input: world position of voxel 0 0 0")
      ->expected(3)
      ->check(finite());
  sub->add_option("--type", v.raw_type,
                  ".raw input: uint8 int8 uint16 int16 uint32 int32 uint64 int64 float32 float64");
  sub->add_option("--endian", v.raw_endian, ".raw input: byte order")
      ->check(CLI::IsMember({"little", "big"}));
}

// The MESH positional's help, for subcommands that take volumes too.
inline const char* kMeshOrVolume =
    "closed triangle mesh: .off .obj .ply .stl, or a scalar volume: .nrrd .nhdr .mha .mhd .nii "
    ".nii.gz .vtk .raw (with --iso)";

}  // namespace cli_options
