#include "htloops/api/option_table.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "htloops/algorithms/features.hpp"
#include "htloops/algorithms/simplify.hpp"
#include "htloops/algorithms/simplify_iso.hpp"
#include "htloops/htloops.hpp"
#include "htloops/mesh/repair.hpp"
#include "htloops/pipeline/loops_options.hpp"
#include "htloops/util/number_text.hpp"

namespace htloops {

namespace {

using T = OptionType;
using Names = std::vector<std::string>;

// A double as Python writes it: the shortest text that reads back the same, with a point.
std::string python_number(double x) {
  char buffer[64];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  std::string s(buffer, end);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}
std::string python_flag(bool b) { return b ? "True" : "False"; }
std::string quoted(const std::string& s) { return "'" + s + "'"; }

Names joined(std::initializer_list<Names> parts) {
  Names out;
  for (const Names& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// Who takes what. The Python functions of the loops themselves, and those that also find
// loops (so take the loops' options).
const Names kLoopsFunctions = {"loops", "loops_file", "loops_iso"};
const Names kFindsLoops = joined({kLoopsFunctions, {"features", "simplify", "simplify_iso"}});
// Subcommands and functions that read a mesh and may repair it first.
const Names kRepairCommands = {"loops", "simplify", "features", "classify", "render", "view", "repair"};
const Names kRepairFunctions = {"loops", "loops_file", "features", "simplify", "classify",
                                "render", "write_viewer", "repair"};
// Subcommands that take a scalar volume as input.
const Names kVolumeCommands = {"loops", "simplify", "features", "classify", "render", "view"};
const Names kVolumeFunctions = {"loops_iso", "simplify_iso"};

std::vector<OptionSpec> make_table() {
  const LoopsOptions lo;
  const SimplifyOptions so;
  const RepairOptions ro;
  const IsoSimplifyOptions iso;
  std::vector<OptionSpec> t;
  auto row = [&](OptionSpec s) { t.push_back(std::move(s)); };

  // --- Input: scalar volumes
  row({"iso", "--iso", false, kVolumeCommands, kVolumeFunctions, T::Number, "", "",
       "finite", "volume input: the iso-value of the surface", ""});
  row({"inside", "--inside", false, kVolumeCommands, kVolumeFunctions, T::Choice, quoted("above"),
       "above", "above|below",
       "volume input: inside is where values are >= iso (above) or < iso (below)", ""});
  row({"dims", "--dims", false, kVolumeCommands, {}, T::Triple, "", "", "3 integers",
       ".raw input: points along x y z", "the array's shape"});
  row({"spacing", "--spacing", false, kVolumeCommands, kVolumeFunctions, T::Triple,
       "(1.0, 1.0, 1.0)", "1 1 1", "3 numbers > 0", ".raw input: voxel size along x y z", ""});
  row({"origin", "--origin", false, kVolumeCommands, kVolumeFunctions, T::Triple,
       "(0.0, 0.0, 0.0)", "0 0 0", "3 finite numbers",
       ".raw input: world position of voxel 0 0 0", ""});
  row({"type", "--type", false, kVolumeCommands, {}, T::Choice, "", "",
       "uint8|int8|uint16|int16|uint32|int32|uint64|int64|float32|float64",
       ".raw input: the voxel type", "the array's dtype"});
  row({"endian", "--endian", false, kVolumeCommands, {}, T::Choice, "", "little", "little|big",
       ".raw input: byte order", "numpy reads the bytes (numpy.fromfile, dtype '<u2' or '>u2')"});

  // --- Input: repair
  row({"repair", "--repair", false, {"loops", "simplify", "features", "classify", "render", "view"},
       {"loops", "loops_file", "features", "simplify", "classify", "render", "write_viewer"},
       T::Flag, python_flag(false), "", "",
       "repair the mesh first: weld coincident vertices, drop duplicate, repeated-vertex and "
       "zero-area faces and internal walls, pair the faces of edges on more than two faces into "
       "bodies, orient, split non-manifold vertices, fill small holes, drop small components; every change is counted (a warning and the report), and vertex ids are "
       "those of the repaired mesh",
       "htloops.repair(V, F) alone"});
  row({"repair_method", "--repair-method", false, kRepairCommands, kRepairFunctions, T::Choice,
       quoted("local"), "local", "local|voxel",
       "local: mend face by face (the steps of {repair}); voxel: a new surface from the input's "
       "triangles by voxels (their signed distance's zero level: closed, manifold and embedded "
       "whatever the input, near it at the voxel size; for self-intersections, overlapping "
       "bodies, soups), implies {repair}",
       ""});
  row({"voxel_size", "--voxel-size", false, kRepairCommands, kRepairFunctions, T::Number, "None", "auto",
       "> 0 or None (the bounding-box diagonal / 256)",
       "{repair_method} voxel: the edge of a voxel (default: the bounding-box diagonal / 256)", ""});
  row({"weld_tolerance", "--weld-tolerance", false, kRepairCommands, kRepairFunctions, T::Number,
       python_number(ro.weld_tolerance), short_number_text(ro.weld_tolerance), ">= 0",
       "repair: weld vertices at most this far apart (0: identical positions only)", ""});
  row({"max_hole_edges", "--max-hole-edges", false, kRepairCommands, kRepairFunctions, T::Integer,
       std::to_string(ro.max_hole_edges), std::to_string(ro.max_hole_edges), "0..1e9",
       "repair: fill holes with at most this many boundary edges (refined and faired; 0: "
       "none); larger holes stay and the mesh is refused",
       ""});
  row({"min_faces", "--min-faces", false, {"loops"}, kLoopsFunctions, T::Integer,
       std::to_string(ro.min_faces), std::to_string(ro.min_faces), "0..2e9",
       "leave components with fewer faces out of the summary, the report and the loops (with "
       "{repair}, drop them from the mesh)",
       ""});
  row({"min_faces", "--min-faces", false,
       {"simplify", "features", "classify", "render", "view", "repair"},
       {"features", "simplify", "classify", "render", "write_viewer", "repair"}, T::Integer,
       std::to_string(ro.min_faces), std::to_string(ro.min_faces), "0..2e9",
       "repair: drop components with fewer faces (0: keep all)", ""});
  row({"min_genus", "--min-genus", false, {"loops"}, kLoopsFunctions, T::Integer, "0", "0", "0..1e9",
       "leave components of lower genus out of the summary, the report and the loops (the "
       "referee then misses them)",
       ""});

  // --- The loops
  row({"engine", "--engine", false, {"loops"}, kLoopsFunctions, T::Choice,
       quoted(engine_name(lo.engine)), engine_name(lo.engine), "linking|hantun|dls",
       "linking (any surface, no volume complex: the exact linking form of surface cycles; a "
       "component whose certificate fails goes to hantun), hantun (any surface: persistence on "
       "a volume complex, the paper's method; chosen when one of its own options is given "
       "without an engine) or dls (linking with core graphs; graph-retractable surfaces)",
       ""});
  row({"engine", "--engine", false, {"simplify", "features"}, {"simplify", "simplify_iso", "features"},
       T::Choice, quoted(engine_name(so.loops.engine)), engine_name(so.loops.engine), "linking|hantun",
       "the engine that finds the loops (of each round of simplify): linking (the exact "
       "linking form, no volume complex) or hantun (persistence on a volume complex)",
       ""});
  row({"engine", "--engine", false, {"classify"}, {"classify"}, T::Choice,
       quoted(engine_name(ClassifyOptions{}.engine)), engine_name(ClassifyOptions{}.engine),
       "hantun|exact|linking|dls",
       "the subspaces to classify against: hantun (or exact, the same: Z/2 classes against "
       "the HanTun subspaces, any surface), linking (those of the exact linking form, no "
       "volume complex) or dls (linking numbers with core-graph knots; graph-retractable "
       "surfaces)",
       ""});
  row({"threads", "--threads", false, {"loops", "simplify", "features", "classify"},
       joined({kFindsLoops, {"classify"}}), T::Integer, std::to_string(lo.threads),
       std::to_string(lo.threads), "1.." + std::to_string(kMaxThreads),
       "worker threads (the loops are the same for any number)", ""});
  row({"shorten", "--no-shorten", true, {"loops"}, kFindsLoops, T::Flag, python_flag(lo.shorten), "", "",
       "shorten every loop within its homology class (off: the loops as the pairing finds them)",
       ""});
  row({"linking_roots", "--linking-roots", false, {"loops"}, kFindsLoops, T::Integer, "None",
       "auto", ">= 1 or None (automatic)",
       "linking: roots of candidate loops per component (default: as a work budget allows)", ""});
  row({"dls_collapse", "--dls-collapse", false, {"loops"}, kFindsLoops, T::Choice,
       quoted(dls::collapse_order_name(lo.dls.collapse)), dls::collapse_order_name(lo.dls.collapse),
       "geodesic|geodesic-euclidean-astar|geodesic-dijkstra|euclidean",
       "dls: collapse order of the Voronoi facets: geodesic (the medial geodesic function, A* "
       "with landmark bounds), geodesic-euclidean-astar, geodesic-dijkstra (the same values by "
       "slower searches, for comparison) or euclidean (the dual Delaunay edge's length)",
       ""});
  row({"volume_complex", "--volume-complex", false, {"loops"}, kFindsLoops, T::Choice,
       quoted(volume_complex_name(lo.hantun.volume_complex)),
       volume_complex_name(lo.hantun.volume_complex), "auto|delaunay|grid|tetgen",
       "hantun: how the volume complex is built: TetGen's constrained tetrahedralization "
       "(tetgen); the Delaunay triangulation of the vertices when the surface is a subcomplex "
       "of it, else TetGen (delaunay); volume input: the grid's Kuhn tets (grid). auto: meshes "
       "as delaunay (quietly), volumes per component the grid when its box has at most one "
       "grid point per surface triangle, else TetGen",
       ""});
  row({"delaunay", "--delaunay", false, {"loops"}, {}, T::Flag, "", "", "",
       "= {volume_complex} delaunay, with a warning when the surface is not a Delaunay "
       "subcomplex and TetGen is used",
       "volume_complex='delaunay'"});
  row({"tetgen_timeout", "--tetgen-timeout", false, {"loops"}, kFindsLoops, T::Number, "None", "auto",
       "seconds > 0 (at most a day), none/inf (no limit) or auto",
       "hantun: seconds per TetGen run before it is abandoned, or none (no limit; default: 10 "
       "s + 1 ms per surface triangle of the component)",
       ""});
  row({"tetgen_perturb", "--no-perturb", true, {"loops"}, kFindsLoops, T::Flag,
       python_flag(lo.hantun.tetgen_perturb), "", "",
       "hantun: retry TetGen on a slightly perturbed copy when it fails", ""});
  row({"tetgen_delaunay_recovery", "--tetgen-delaunay-recovery", false, {"loops"}, kFindsLoops,
       T::Choice, quoted("auto"), "auto", "auto|always|never",
       "hantun: TetGen's last step, flips back to a constrained Delaunay tetrahedralization: "
       "auto (for components of up to " +
           std::to_string(ComplexOptions{}.delaunay_recovery_max_triangles) +
           " surface triangles; above, it takes a quarter of TetGen's time), always or never",
       ""});
  row({"tetgen_delaunay_recovery_max_triangles", "", false, {}, kFindsLoops, T::Integer,
       std::to_string(lo.hantun.tetgen_delaunay_recovery_max_triangles), "", ">= 0",
       "hantun: the most surface triangles of a component for which "
       "{tetgen_delaunay_recovery}='auto' flips",
       ""});
  row({"geodesic_order", "--no-geodesic", true, {"loops"}, kFindsLoops, T::Flag,
       python_flag(lo.hantun.geodesic_order), "", "",
       "hantun: Refinement 2, inside/outside simplices by geodesic size (off: in "
       "tetrahedralization order; topologically correct, geometrically wandering loops)",
       ""});
  row({"first_surface_loop", "--no-first-surface-loop", true, {"loops"}, kFindsLoops, T::Flag,
       python_flag(lo.hantun.first_surface_loop), "", "",
       "hantun: Refinement 1, the first loop of each killing triangle that lies on the surface "
       "(off: the fully reduced loop, as the paper's section 5.1)",
       ""});
  row({"geodesic_max_radius", "--geodesic-max-radius", false, {"loops"}, kFindsLoops, T::Number,
       python_number(lo.hantun.geodesic_max_radius), short_number_text(lo.hantun.geodesic_max_radius),
       "> 0",
       "hantun: geodesic sizes are exact up to this fraction of the bounding-box diagonal; "
       "larger ones are ordered by a lower bound (Euclidean or landmark)",
       ""});
  row({"geodesic_budget", "--geodesic-budget", false, {"loops"}, kFindsLoops, T::Number,
       python_number(lo.hantun.geodesic_budget), short_number_text(lo.hantun.geodesic_budget), ">= 0",
       "hantun: work for geodesic sizes beyond the first radius, in settled vertices per "
       "surface vertex; sizes it does not reach are ordered by a lower bound (more: exact "
       "further out, slower)",
       ""});

  // --- features
  row({"ratio", "--ratio", false, {"features"}, {"features"}, T::Number,
       python_number(FeatureOptions{}.ratio), short_number_text(FeatureOptions{}.ratio), "> 0",
       "stop a side's sweep when its front is longer than this times the loop", ""});
  row({"report", "--report", false, {"features", "render", "view"}, {}, T::Path, "", "", "a .json file",
       "the loops (and features) of an earlier `htloops loops --json` report for this mesh",
       "the loops argument: a loops() or features() result, its report or a list of loops"});

  // --- simplify
  row({"genus0", "--genus0", false, {"simplify"}, {"simplify", "simplify_iso"}, T::Flag,
       python_flag(so.genus0), "", "",
       "remove every handle and tunnel, the shorter loop first (cut or fill, whichever is "
       "cheaper), until each component is a sphere",
       ""});
  row({"count", "--count", false, {"simplify"}, {"simplify", "simplify_iso"}, T::Integer, "None",
       "no limit", ">= 0", "remove the K shortest loops", ""});
  row({"max_length", "--max-length", false, {"simplify"}, {"simplify", "simplify_iso"}, T::Number,
       "None", "no limit", ">= 0", "remove loops up to this length", ""});
  row({"max_relative_length", "--max-relative-length", false, {"simplify"},
       {"simplify", "simplify_iso"}, T::Number, "None", "no limit", ">= 0",
       "remove loops up to this fraction of the bounding-box diagonal", ""});
  row({"handles", "--handles", false, {"simplify"}, {"simplify", "simplify_iso"}, T::Flag, "None", "",
       "", "remove handles only (cut)", ""});
  row({"tunnels", "--tunnels", false, {"simplify"}, {"simplify", "simplify_iso"}, T::Flag, "None", "",
       "", "remove tunnels only (fill)", ""});
  row({"prefer", "--prefer", false, {"simplify"}, {"simplify", "simplify_iso"}, T::Choice,
       quoted("cheaper"), "cheaper", "cheaper|cut|fill",
       "with {genus0} or {count}: between a handle and a tunnel, remove the shorter (cheaper), "
       "every handle first (cut) or every tunnel first (fill: closes holes, as a CAD user "
       "would)",
       ""});
  row({"method", "--method", false, {"simplify"}, {"simplify", "simplify_iso"}, T::Choice,
       quoted("surgery"), "surgery", "surgery|volume",
       "surgery: cut along the loop and cap both sides; volume: the papers' method, move the "
       "tetrahedra whose four vertices are on the loop's feature to the other side",
       ""});
  row({"surface_loops", "--surface-loops", false, {"simplify"}, {"simplify", "simplify_iso"}, T::Flag,
       python_flag(so.surface_loops), "", "",
       "surgery along simple non-separating cycles found on the surface alone (no volume "
       "complex, no TetGen) instead of the engine's loops; otherwise they are the fallback when "
       "every loop of a round is refused (before the volume method)",
       ""});
  row({"volume_fallback", "--no-volume-fallback", true, {"simplify"}, {"simplify", "simplify_iso"},
       T::Flag, python_flag(so.volume_fallback), "", "",
       "surgery: when no loop of a round can be removed by surgery, try the volume method on "
       "them before giving up",
       ""});
  row({"feature_ratio", "--feature-ratio", false, {"simplify"}, {"simplify", "simplify_iso"},
       T::Number, python_number(so.feature_ratio), short_number_text(so.feature_ratio), "> 0",
       "the volume method: the features' sweep ratio (as {ratio} of features)", ""});
  row({"offset", "--offset", false, {"simplify"}, {"simplify", "simplify_iso"}, T::Number,
       python_number(so.offset), short_number_text(so.offset), "(0, 0.5)",
       "how far the two copies of a loop vertex move apart, as a fraction of the way to the "
       "centre of their side's faces (then a quarter of it, if that fails)",
       ""});
  row({"max_rounds", "--max-rounds", false, {"simplify"}, {"simplify", "simplify_iso"}, T::Integer,
       std::to_string(so.max_rounds), std::to_string(so.max_rounds), "1..1e6",
       "stop after this many rounds with the surface so far (the report says partial)", ""});
  row({"time_limit", "--time-limit", false, {"simplify"}, {"simplify", "simplify_iso"}, T::Number,
       "None", "none", "seconds > 0",
       "then no new round starts, the current one stops planning, and the surface of the last "
       "completed round is the result (the report says partial, and why)",
       ""});
  row({"voxel_pass", "--no-voxel-pass", true, {"simplify"}, {"simplify_iso"}, T::Flag,
       python_flag(iso.voxel_pass), "", "",
       "volume input: first remove small handles and tunnels by flipping grid points, then "
       "surgery removes the rest",
       ""});
  row({"write_volume", "--write-volume", false, {"simplify"}, {}, T::Path, "", "",
       ".nii.gz .nii .nrrd .nhdr .mha .mhd",
       "volume input: also write the volume (the input's grid, header and voxel type) with the "
       "grid points along each removal flipped across the iso-value (a cut handle's to outside, "
       "a filled tunnel's to inside), so that its iso-surface has the simplified topology "
       "(checked before writing)",
       "label_map=True (the default): simplify_iso() returns that volume as an array"});
  row({"label_map", "", false, {}, {"simplify_iso"}, T::Flag, python_flag(true), "", "",
       "also return the volume whose iso-surface has the simplified topology (the CLI's "
       "--write-volume)",
       ""});

  // --- Pictures
  row({"size", "--size", false, {"render"}, {}, T::Text, "", "1200x900", "WIDTHxHEIGHT",
       "WIDTHxHEIGHT in pixels", "width=1200, height=900"});
  row({"width", "", false, {}, {"render"}, T::Integer, "1200", "", "1..8192",
       "picture width in pixels", ""});
  row({"height", "", false, {}, {"render"}, T::Integer, "900", "", "1..8192",
       "picture height in pixels", ""});
  row({"view", "--view", false, {"render"}, {"render"}, T::Text, quoted("auto"), "auto",
       "a name (iso, front, top, +x, ...: the list in `htloops render --help`) or three numbers",
       "direction from the mesh to the camera; auto: the corner view (iso and its mirror "
       "images) that shows the most loops in front",
       ""});
  row({"background", "--background", false, {"render"}, {"render"}, T::Text, quoted("white"), "white",
       "white|black|grey|transparent|#rrggbb|#rrggbbaa",
       "the picture's background: white, black, grey, transparent, #rrggbb or #rrggbbaa", ""});
  row({"tube_pixels", "--tube-pixels", false, {"render"}, {"render"}, T::Number, "None", "auto", "> 0",
       "tube diameter in pixels (default: max(3, min(W,H)/170))", ""});
  row({"kinds", "--loops", false, {"render"}, {"render"}, T::Choice, quoted("all"), "all",
       "all|handles|tunnels", "which loops to draw", ""});
  row({"show_hidden", "--no-hidden", true, {"render"}, {"render"}, T::Flag, python_flag(true), "", "",
       "show the parts of loops hidden behind the surface, faintly", ""});
  row({"path", "", false, {}, {"render"}, T::Path, "None", "", ".png",
       "also write the picture to this PNG file (the CLI's -o)", ""});
  row({"title", "--title", false, {"view"}, {"write_viewer"}, T::Text, "None", "", "",
       "the page's title (default: the mesh's file name; Python: none)", ""});

  // --- Outputs
  const std::string report_instead = "the result's \"report\" (json.dump(r[\"report\"], f))";
  row({"json", "--json", false, {"loops"}, {}, T::Path, "", "", ".json",
       "write the JSON report (the referee's format)", report_instead});
  row({"json", "--json", false, {"simplify"}, {}, T::Path, "", "", ".json",
       "write what was removed (kind, loop length, cap area, vertices added), what was refused "
       "and why, and the input loops kept unchanged",
       report_instead});
  row({"json", "--json", false, {"features"}, {}, T::Path, "", "", ".json",
       "write the features (loop, kind, area, faces) and their loops as JSON; `htloops render "
       "MESH --report` shows them",
       report_instead});
  row({"json", "--json", false, {"classify"}, {}, T::Path, "", "", ".json",
       "write the labels as JSON (same order as given)", "the returned list"});
  row({"json", "--json", false, {"repair"}, {}, T::Path, "", "", ".json",
       "write what was changed (every count)", report_instead});
  row({"polyline", "--polyline", false, {"loops"}, {}, T::Path, "", "", ".obj",
       "write the loops as OBJ polylines (the mesh's vertices, one object per loop, one `l a b` "
       "line per segment)",
       "write_loops(PATH.obj, V, F, r)"});
  row({"vtp", "--vtp", false, {"loops"}, {}, T::Path, "", "", ".vtp",
       "write the loops as VTK XML PolyData (for ParaView and 3D Slicer): one closed polyline "
       "per loop, cell data kind (0 handle, 1 tunnel), component and loop, point data vertex_id",
       "write_loops(PATH.vtp, V, F, r)"});
  row({"mrk_json", "--mrk-json", false, {"loops"}, {}, T::Path, "", "", ".mrk.json",
       "write the loops as 3D Slicer markups: one closed curve per loop, named handle-N or "
       "tunnel-N, its control points the loop's vertices (coordinates as in the mesh, declared "
       "LPS)",
       "write_loops(PATH.mrk.json, V, F, r)"});
  row({"png", "--png", false, {"loops"}, {}, T::Path, "", "", ".png",
       "write a picture of the loops (as `htloops render` with its defaults)",
       "render(V, F, r, path=PATH.png)"});
  row({"write_surface", "--write-surface", false, {"loops"}, {}, T::Path, "", "", ".ply .off .obj",
       "volume input or {repair}: write the iso-surface or the repaired mesh; the report's "
       "vertex ids index into it",
       "the result's \"surface\" (V, F), and write_mesh(PATH, V, F)"});
  const std::string result_instead = "the function's result (write_mesh(PATH, V, F) writes a mesh)";
  row({"output", "-o,--output", false, {"simplify"}, {}, T::Path, "", "", ".ply .off .obj .stl",
       "the simplified mesh: .ply .off .obj .stl", result_instead});
  row({"output", "-o,--output", false, {"features"}, {}, T::Path, "", "", ".ply .off .obj .stl",
       "the mesh with per-face feature labels: .ply (face property 'feature', -1 = none, face and "
       "vertex colours), .off .obj .stl (geometry only)",
       "the result's \"face_label\""});
  row({"output", "-o,--output", false, {"render"}, {}, T::Path, "", "", ".png",
       "the PNG file to write (.png)", "render(..., path=PATH.png)"});
  row({"output", "-o,--output", false, {"view"}, {}, T::Path, "", "", ".html",
       "the HTML file to write (.html)", "write_viewer(PATH.html, V, F, r)"});
  row({"output", "-o,--output", false, {"repair"}, {}, T::Path, "", "", ".ply .off .obj .stl",
       "the repaired mesh: .ply .off .obj .stl", result_instead});
  row({"quiet", "-q,--quiet", false, {"loops", "simplify", "features", "classify", "render", "view", "repair"},
       {}, T::Flag, "", "", "",
       "no progress on stderr; warnings are printed at the end, and only when the run succeeds "
       "(a failed run prints one line, its error)",
       "progress=None (the default) and warnings through the warnings module"});

  // --- Python only: how messages are named and where they go
  row({"name", "", false, {}, joined({kFindsLoops, {"classify", "render"}}), T::Text,
       "None", "", "", "prefixes every message (the CLI uses the file's path)", ""});
  row({"messages", "", false, {}, {"loops", "loops_file"}, T::Choice, quoted("python"), "",
       "python|cli",
       "how messages name options: as Python does (repair=True may fix this) or as the CLI "
       "does (--repair), for tools that offer the CLI's flags (htloops.batch)",
       ""});
  row({"progress", "", false, {}, joined({kFindsLoops, {"classify"}}), T::Callable, "None", "", "",
       "a function given each progress line as the work goes on", ""});
  row({"warning", "", false, {}, kFindsLoops, T::Callable, "None", "", "",
       "a function given each warning as it happens (they also go to the warnings module and "
       "the result's \"warnings\")",
       ""});
  return t;
}

bool takes(const OptionSpec& s, Interface who, std::string_view where) {
  const Names& names = who == Interface::Cli ? s.commands : s.functions;
  return std::find(names.begin(), names.end(), where) != names.end();
}

// The row of `keyword` in any place (for spelling it in a message).
const OptionSpec* any_row(std::string_view keyword) {
  for (const OptionSpec& s : option_table())
    if (s.keyword == keyword) return &s;
  return nullptr;
}

// "-o,--output" -> "--output"
std::string long_flag(const std::string& flag) {
  const size_t comma = flag.rfind(',');
  return comma == std::string::npos ? flag : flag.substr(comma + 1);
}

}  // namespace

const std::vector<OptionSpec>& option_table() {
  static const std::vector<OptionSpec> table = make_table();
  return table;
}

bool has_option(Interface who, std::string_view where, std::string_view keyword) {
  for (const OptionSpec& s : option_table())
    if (s.keyword == keyword && takes(s, who, where)) return true;
  return false;
}

const OptionSpec& option_spec(Interface who, std::string_view where, std::string_view keyword) {
  for (const OptionSpec& s : option_table())
    if (s.keyword == keyword && takes(s, who, where)) return s;
  throw std::logic_error("option " + std::string(keyword) + " of " + std::string(where) +
                         " is not in the option table (api/option_table.cpp)");
}

std::string spelled(Interface who, std::string_view keyword, std::string_view value) {
  const OptionSpec* s = any_row(keyword);
  const std::string v(value);
  if (who == Interface::Cli && s && !s->flag.empty()) {
    const std::string flag = long_flag(s->flag);
    if (s->negated) return flag;  // --no-X stands for keyword=False
    return v.empty() ? flag : flag + " " + v;
  }
  const std::string k(keyword);
  const bool flag = s && s->type == OptionType::Flag;
  if (who == Interface::Python) return k + "=" + (v.empty() ? (flag ? "True" : "...") : v);
  return v.empty() ? k : k + " = " + v;
}

OptionSpeller speller(Interface who) {
  return [who](std::string_view keyword, std::string_view value) { return spelled(who, keyword, value); };
}

std::string help_text(Interface who, const OptionSpec& spec) {
  std::string out;
  const std::string& h = spec.help;
  for (size_t i = 0; i < h.size();) {
    const size_t close = h[i] == '{' ? h.find('}', i) : std::string::npos;
    if (close == std::string::npos) {
      out += h[i++];
      continue;
    }
    const std::string keyword = h.substr(i + 1, close - i - 1);
    const OptionSpec* s = any_row(keyword);
    out += who == Interface::Cli && s && !s->flag.empty() ? long_flag(s->flag) : keyword;
    i = close + 1;
  }
  if (who == Interface::Cli && spec.negated) return "turn off (on by default): " + out;
  return out;
}

}  // namespace htloops
