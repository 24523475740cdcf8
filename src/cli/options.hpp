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
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <CLI/CLI.hpp>

#include "htloops/api/option_table.hpp"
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
// Option `keyword` of this subcommand as the option table has it (api/option_table.hpp): its
// flag, its help and the default --help shows. The variable's own default must be the one
// the table shows (std::logic_error at start-up otherwise: a test runs every --help).
template <class T>
CLI::Option* add(CLI::App* sub, const std::string& keyword, T& variable) {
  using htloops::Interface;
  const htloops::OptionSpec& s = htloops::option_spec(Interface::Cli, sub->get_name(), keyword);
  const std::string help = htloops::help_text(Interface::Cli, s);
  if constexpr (std::is_same_v<T, bool>) {
    if (s.type != htloops::OptionType::Flag || variable)
      throw std::logic_error(s.flag + ": a flag that is off by default in the option table");
    return sub->add_flag(s.flag, variable, help);
  } else {
    CLI::Option* o = sub->add_option(s.flag, variable, help);
    if (s.type == htloops::OptionType::Choice) {
      std::vector<std::string> words;
      for (size_t i = 0, bar; i <= s.values.size(); i = bar + 1) {
        bar = std::min(s.values.find('|', i), s.values.size());
        words.push_back(s.values.substr(i, bar - i));
      }
      o->check(CLI::IsMember(words));
    }
    if (s.cli_default.empty()) return o;
    std::string own;
    if constexpr (std::is_same_v<T, std::string>) own = variable;
    else if constexpr (std::is_arithmetic_v<T>) own = readable(static_cast<double>(variable));
    else own = s.cli_default;  // optional or several values: the table's word ("auto", "none")
    if (own != s.cli_default)
      throw std::logic_error(s.flag + ": the option table shows the default " + s.cli_default +
                             ", the variable holds " + own);
    return o->default_str(s.cli_default);
  }
}

// -q, the same on every subcommand.
inline CLI::Option* add_quiet_flag(CLI::App* sub, bool& quiet) { return add(sub, "quiet", quiet); }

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

// --repair and its settings, for every subcommand that reads a mesh; `htloops
// repair` always repairs (`always`: no --repair flag).
struct RepairArgs {
  bool repair = false;
  double weld_tolerance = 0;
  int max_hole_edges = htloops::RepairOptions{}.max_hole_edges;
  int min_faces = 0;
  std::string method = "local";       // local (face by face) or voxel (implies --repair)
  std::optional<double> voxel_size;   // voxel: empty, the bounding-box diagonal / 256
  bool enabled() const { return repair || method == "voxel"; }
  htloops::RepairOptions options() const {
    htloops::RepairOptions o;
    o.weld_tolerance = weld_tolerance;
    o.max_hole_edges = max_hole_edges;
    o.min_faces = min_faces;
    return o;
  }
};

// --repair (unless `always`: `htloops repair` always repairs) and its settings, in a group
// of their own.
inline void add_repair_options(CLI::App* sub, RepairArgs& r, bool always = false) {
  const std::string group = always ? "Repair" : "Repair (with --repair)";
  if (always)
    r.repair = true;
  else
    add(sub, "repair", r.repair)->group(group);
  add(sub, "repair_method", r.method)->group(group);
  add(sub, "voxel_size", r.voxel_size)->check(positive())->group(group);
  add(sub, "weld_tolerance", r.weld_tolerance)->check(non_negative())->group(group);
  add(sub, "max_hole_edges", r.max_hole_edges)->check(finite_number(0, 1e9, false, "0..1e9"))->group(group);
  // `loops` leaves small components out of its report also without --repair.
  add(sub, "min_faces", r.min_faces)
      ->check(finite_number(0, 2e9, false, "0..2e9"))
      ->group(sub->get_name() == "loops" ? "Options" : group);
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
  const std::string group = "Volume input";
  add(sub, "iso", v.iso)->check(finite())->group(group);
  add(sub, "inside", v.inside)->group(group);
  add(sub, "dims", v.raw_dims)->expected(3)->group(group);
  add(sub, "spacing", v.raw_spacing)->expected(3)->check(positive())->group(group);
  add(sub, "origin", v.raw_origin)->expected(3)->check(finite())->group(group);
  add(sub, "type", v.raw_type)->group(group);
  add(sub, "endian", v.raw_endian)->group(group);
}

// The MESH positional's help, for subcommands that take volumes too.
inline const char* kMeshOrVolume =
    "closed triangle mesh: .off .obj .ply .stl, or a scalar volume: .nrrd .nhdr .mha .mhd .nii "
    ".nii.gz .vtk .raw (with --iso)";

}  // namespace cli_options
