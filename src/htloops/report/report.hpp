// Outputs: the JSON report (the format ../shared/tools/verify_loops.py reads, extended),
// loop polylines as OBJ, and the human summary.
#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "htloops/loops/loop_set.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {

struct RunInfo {
  std::string input_path;
  std::string engine = "hantun";
  std::map<std::string, double> seconds;  // read, validate, loops, total
  double peak_rss_mb = 0;
  bool huge_pages = false;  // glibc backed the heap with transparent huge pages
};

double bounding_box_diagonal(const Surface& surface);

nlohmann::json make_report(const Surface& surface, const LoopSet& loops, const RunInfo& info);

// OBJ with the mesh vertices and one `l` polyline per loop (closed: first vertex repeated),
// grouped by kind (g handles / g tunnels) so that viewers can colour them apart.
std::string make_polyline_obj(const Surface& surface, const LoopSet& loops);

std::string make_summary(const Surface& surface, const LoopSet& loops, const RunInfo& info);

// Writes `content` to `path` atomically (a temporary file in the same folder, then a
// rename), so that a failed run never leaves a truncated file nor loses an older one.
void write_file_atomically(const std::string& path, const std::string& content);

// Throws Error(Output) now, before any long computation, if `path` cannot be written.
void check_writable(const std::string& path);

}  // namespace htloops
