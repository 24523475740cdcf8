// Outputs: the JSON report (the format ../shared/tools/verify_loops.py reads, extended),
// loop polylines as OBJ, and the human summary.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "htloops/topology/loop_set.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {

struct RunInfo {
  std::string input_path;
  std::string engine = "hantun";
  std::map<std::string, double> seconds;  // read, validate, loops, total
  double peak_rss_mb = 0;
  bool huge_pages = false;  // glibc backed the heap with transparent huge pages
  // What the summary and the report show: components of lower genus or fewer
  // triangles are left out (counted in the report's "reported" entry and the summary).
  int report_min_genus = 0;
  Index report_min_faces = 0;
};

// Whether a component of this genus and size is in the summary and the report (min_genus,
// min_faces); the report counts the others in "reported".
bool reported(int genus, Index triangles, const RunInfo& info);

double bounding_box_diagonal(const Surface& surface);

nlohmann::json make_report(const Surface& surface, const LoopSet& loops, const RunInfo& info);

// OBJ with the mesh vertices and one object per loop, grouped by kind (g handles / g
// tunnels) so that viewers can colour them apart. Each segment of a loop is its own
// `l a b` line, the last one back to the first vertex: MeshLab's reader keeps only the
// first segment of a longer `l` line.
std::string make_polyline_obj(const Surface& surface, const LoopSet& loops);

// VTK XML PolyData (ASCII .vtp) for ParaView and 3D Slicer: the loops' vertices as Points
// (each loop its own copies, in loop order), one closed polyline per loop as Lines (its
// first point repeated at the end), CellData "kind" (0 handle, 1 tunnel), "component" and
// "loop" (the loop's index in the report's "loops"), PointData "vertex_id" (input ids).
std::string make_polyline_vtp(const Surface& surface, const LoopSet& loops);

// 3D Slicer markups (.mrk.json, schema markups-schema-v1.0.3): one "ClosedCurve" markup per
// loop, named handle-N / tunnel-N (N counts per kind, as the OBJ's objects), its control
// points the loop's vertices in order (id "1", "2", ..., label NAME-k, description the
// input vertex id), coordinates as in the mesh and declared "LPS" (Slicer's own for
// models and ITK's for volumes, so the curves lie on the surface as Slicer loads it),
// locked, coloured: handles in greens, tunnels in reds.
std::string make_markups_json(const Surface& surface, const LoopSet& loops);

std::string make_summary(const Surface& surface, const LoopSet& loops, const RunInfo& info);

// Writes `content` to `path` atomically (a temporary file in the same folder, then a
// rename), so that a failed run never leaves a truncated file nor loses an older one.
// Checks `path` as check_writable does first, and once more just before the rename.
void write_file_atomically(const std::string& path, const std::string& content);

// Throws Error(Output) now, before any long computation, if `path` cannot be written: its
// folder is missing or not writable, its name is too long, or it exists and is not a
// regular file (a folder, a symbolic link, a device, a FIFO, a socket: never written
// through nor replaced). Creates and removes a temporary file in its folder to be sure.
void check_writable(const std::string& path);

// A file of a run and the option (or argument) that named it, for messages.
struct NamedPath {
  std::string option;  // "--json", "-o", "MESH", ...
  std::string path;    // "" = not given (skipped)
};

// The outputs of one run, checked before any work: check_writable for each, then
// Error(Output) if an output is one of the inputs or two outputs are the same file (same
// device and inode when both exist, else the same absolute path after resolving links).
void check_output_paths(const std::vector<NamedPath>& inputs,
                        const std::vector<NamedPath>& outputs);

// True when `a` and `b` name the same file (as check_output_paths compares them).
bool same_file(const std::string& a, const std::string& b);

// The version of htloops (CMake's project(VERSION)), e.g. "0.1.0".
const char* version();

// The "tool" object of every JSON report: {"name": "htloops", "version": ...}.
nlohmann::json tool_json();

}  // namespace htloops
