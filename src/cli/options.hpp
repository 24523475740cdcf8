// Checks of numeric options shared by the subcommands. CLI11's own (PositiveNumber,
// NonNegativeNumber, Range) let NaN through (every comparison with it is false) and print
// DBL_MAX as a 309-digit number; these refuse NaN and infinities and print bounds as %g.
#pragma once

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

#include "htloops/core/errors.hpp"
#include "htloops/io/write_mesh.hpp"

namespace cli_options {

// The longest --tetgen-timeout: a day (a TetGen run of a million faces takes about 20 s).
constexpr double kMaxTetgenTimeout = 86400;

// The most threads any subcommand starts (each is a TetGen child or a worker thread).
constexpr int kMaxThreads = 256;

inline std::string readable(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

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
// -1 (no limit, the default) or a finite number >= 0.
inline CLI::Validator no_limit_or_non_negative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double x = 0;
        if (!CLI::detail::lexical_cast(text, x)) return "'" + text + "' is not a number";
        if (!std::isfinite(x)) return "'" + text + "' is not a finite number";
        if (x != -1 && x < 0) return text + " is negative: must be -1 (no limit) or at least 0";
        return "";
      },
      "-1 OR NONNEGATIVE");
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

}  // namespace cli_options
