// htloops._htloops: the library's facade (htloops/htloops.hpp) on numpy arrays. The
// package's Python side (python/htloops/__init__.py) checks the arrays' shapes and types
// and hands over C-contiguous float64 (n, 3) vertices and int64 (m, 3) faces.
//
// - Keyword options are the option table's (api/option_table.hpp): a function takes only the
//   keywords the table lists for it (std::logic_error otherwise, so the table and the
//   binding cannot part), an unknown one is a TypeError naming it, a value of the wrong type
//   a TypeError naming the option. Messages spell options as Python does ("repair=True").
// - htloops::Error becomes htloops.Error (python/htloops/_errors.py) with the library's one
//   line as its message, .kind its ErrorKind name and .exit_code the CLI's exit code.
// - The GIL is released while the library computes; Python callbacks (progress, warning)
//   take it back, and since the library may call them from its worker threads, an exception
//   a callback raises is kept and raised when the call returns, never unwound through C++.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "htloops/api/option_table.hpp"
#include "htloops/api/repair_input.hpp"
#include "htloops/core/box.hpp"
#include "htloops/htloops.hpp"
#include "htloops/io/read_mesh.hpp"
#include "htloops/io/write_mesh.hpp"
#include "htloops/report/report.hpp"
#include "htloops/report/results_json.hpp"
#ifdef HTLOOPS_PYTHON_RENDER  // built with htloops::render (HTLOOPS_WITH_RENDER)
#include "htloops/render/image.hpp"
#include "htloops/render/picture.hpp"
#include "htloops/render/render_image.hpp"
#include "htloops/render/camera.hpp"
#include "htloops/render/viewer_html.hpp"
#endif
#ifdef HTLOOPS_PYTHON_DLS  // built with the DLS engine (HTLOOPS_WITH_DLS)
#include "htloops/dls/detect.hpp"
#endif
#include "htloops/util/timer.hpp"

namespace py = pybind11;
using namespace htloops;

namespace {

using Vertices = py::array_t<double, py::array::c_style>;
using Faces = py::array_t<std::int64_t, py::array::c_style>;


// ---------------------------------------------------------------------------------------
// Errors

void raise_python_error(const Error& e) {
  py::object type = py::module_::import("htloops._errors").attr("Error");
  py::object value = type(e.what(), error_kind_name(e.kind()), e.exit_code());
  PyErr_SetObject(type.ptr(), value.ptr());
}

[[noreturn]] void usage(const std::string& message) { throw Error(ErrorKind::Usage, message); }

// ---------------------------------------------------------------------------------------
// Callbacks

// Python callables given to the library as std::function. Each wrapper holds a shared
// pointer to this state (copies of options copy only that pointer, without the GIL); the
// Python objects die with the last owner, which is the binding's own options (with the GIL).
class Callbacks {
 public:
  Callbacks() : state_(std::make_shared<State>()) {}

  std::function<void(const std::string&)> wrap(const py::object& fn, const std::string& option) {
    if (fn.is_none()) return {};
    if (!PyCallable_Check(fn.ptr())) throw py::type_error(option + " must be callable");
    state_->functions.push_back(fn);
    const std::size_t i = state_->functions.size() - 1;
    std::shared_ptr<State> s = state_;
    return [s, i](const std::string& line) {
      py::gil_scoped_acquire gil;
      if (s->failed) return;
      try {
        s->functions[i](line);
      } catch (py::error_already_set& e) {
        s->failed = true;
        s->error = e.value();
      }
    };
  }

  // With the GIL, after the computation: the first exception a callback raised.
  void raise_if_failed() {
    if (!state_->failed) return;
    py::object value = state_->error;
    PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(value.ptr())), value.ptr());
    throw py::error_already_set();
  }

 private:
  struct State {
    std::vector<py::object> functions;
    bool failed = false;  // guarded by the GIL
    py::object error;
  };
  std::shared_ptr<State> state_;
};

// ---------------------------------------------------------------------------------------
// Keyword options

// The keyword arguments of one call: each is taken by name and checked; finish() names the
// ones nobody took.
class Kwargs {
 public:
  Kwargs(py::dict kwargs, std::string function) : kwargs_(std::move(kwargs)), function_(std::move(function)) {}

  std::optional<py::object> take(const std::string& name) {
    if (!has_option(Interface::Python, function_, name))
      throw std::logic_error(function_ + "(): keyword " + name +
                             " is not in the option table (src/htloops/api/option_table.cpp)");
    py::str key(name);
    if (!kwargs_.contains(key)) return std::nullopt;
    py::object value = kwargs_[key];
    PyDict_DelItem(kwargs_.ptr(), key.ptr());
    return value;
  }

  void integer(const std::string& name, int& out, long long lo, long long hi) {
    if (auto v = take(name)) out = integer_of(name, *v, lo, hi);
  }

  // An integer or None (left out: the library chooses, or no limit).
  void optional_integer(const std::string& name, std::optional<int>& out, long long lo, long long hi) {
    if (auto v = take(name)) out = v->is_none() ? std::nullopt : std::optional<int>(integer_of(name, *v, lo, hi));
  }

  void size(const std::string& name, std::size_t& out) {
    auto v = take(name);
    if (!v) return;
    if (PyBool_Check(v->ptr()) || !PyIndex_Check(v->ptr()))
      throw py::type_error(function_ + "(): " + name + " must be an integer, not " + type_name(*v));
    const long long y = py::int_(*v).cast<long long>();
    if (y < 0) usage(function_ + "(): " + name + " must be >= 0");
    out = static_cast<std::size_t>(y);
  }

  // A finite number (or +inf where `infinite` allows) at least `lo` (above it if `open`).
  void number(const std::string& name, double& out, double lo, bool open, bool infinite = false) {
    if (auto v = take(name)) out = number_of(name, *v, lo, open, infinite);
  }

  // A number or None, as optional_integer.
  void optional_number(const std::string& name, std::optional<double>& out, double lo, bool open,
                       bool infinite = false) {
    if (auto v = take(name))
      out = v->is_none() ? std::nullopt : std::optional<double>(number_of(name, *v, lo, open, infinite));
  }

  void flag(const std::string& name, bool& out) {
    if (auto v = take(name)) out = flag_of(name, *v);
  }

  // True, False or None (left out).
  void optional_flag(const std::string& name, std::optional<bool>& out) {
    if (auto v = take(name)) out = v->is_none() ? std::nullopt : std::optional<bool>(flag_of(name, *v));
  }

  // A str; None is "not given" (the library's default).
  std::optional<std::string> text(const std::string& name) {
    auto v = take(name);
    if (!v || v->is_none()) return std::nullopt;
    if (!PyUnicode_Check(v->ptr()))
      throw py::type_error(function_ + "(): " + name + " must be a str, not " + type_name(*v));
    return v->cast<std::string>();
  }

  void text(const std::string& name, std::string& out) {
    if (auto v = text(name)) out = *v;
  }

  // TypeError naming every keyword nobody took (as Python does for a wrong keyword).
  void finish() const {
    if (kwargs_.empty()) return;
    std::string names;
    for (auto item : kwargs_) names += (names.empty() ? "'" : ", '") + py::str(item.first).cast<std::string>() + "'";
    throw py::type_error(function_ + "() got unexpected keyword argument" +
                         (kwargs_.size() > 1 ? "s " : " ") + names);
  }

  const std::string& function() const { return function_; }

 private:
  int integer_of(const std::string& name, const py::object& v, long long lo, long long hi) const {
    if (PyBool_Check(v.ptr()) || !PyIndex_Check(v.ptr()))
      throw py::type_error(function_ + "(): " + name + " must be an integer, not " + type_name(v));
    const long long x = py::int_(v).cast<long long>();
    if (x < lo || x > hi)
      usage(function_ + "(): " + name + " = " + std::to_string(x) + " is outside " +
            std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(x);
  }

  double number_of(const std::string& name, const py::object& v, double lo, bool open, bool infinite) const {
    if (PyBool_Check(v.ptr()) || !(PyFloat_Check(v.ptr()) || PyIndex_Check(v.ptr()) ||
                                   py::hasattr(v, "__float__")) ||
        PyUnicode_Check(v.ptr()))
      throw py::type_error(function_ + "(): " + name + " must be a number, not " + type_name(v));
    const double x = py::float_(v).cast<double>();
    const bool ok = (std::isfinite(x) || (infinite && x == std::numeric_limits<double>::infinity())) &&
                    (open ? x > lo : x >= lo);
    if (!ok) {
      std::string bound = std::string(open ? "> " : ">= ") + py::str(py::float_(lo)).cast<std::string>();
      usage(function_ + "(): " + name + " must be a finite number " + bound);
    }
    return x;
  }

  bool flag_of(const std::string& name, const py::object& v) const {
    const bool numpy_bool = py::hasattr(v, "dtype") && py::str(v.attr("dtype")).cast<std::string>() == "bool";
    if (!PyBool_Check(v.ptr()) && !numpy_bool)
      throw py::type_error(function_ + "(): " + name + " must be True or False, not " + type_name(v));
    return v.cast<bool>();
  }

  static std::string type_name(const py::object& v) {
    return py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>();
  }
  py::dict kwargs_;
  std::string function_;
};

// LoopsOptions from its fields by name (the Python names are the C++ ones; the CLI's
// --tetgen-delaunay-recovery auto|always|never is `tetgen_delaunay_recovery` too).
LoopsOptions take_loops_options(Kwargs& kw, Callbacks& callbacks, LoopsOptions o = {}) {
  if (auto e = kw.text("engine")) o.engine = parse_engine(*e);
  kw.integer("threads", o.threads, 1, kMaxThreads);
  kw.flag("shorten", o.shorten);
  kw.optional_integer("linking_roots", o.linking.roots, 1, std::numeric_limits<int>::max());
  LoopsOptions::Hantun& h = o.hantun;
  if (auto v = kw.text("volume_complex")) h.volume_complex = parse_volume_complex(*v);
  kw.optional_number("tetgen_timeout", h.tetgen_timeout, 0, true, /*infinite=*/true);
  kw.flag("tetgen_perturb", h.tetgen_perturb);
  kw.size("tetgen_delaunay_recovery_max_triangles", h.tetgen_delaunay_recovery_max_triangles);
  if (auto v = kw.text("tetgen_delaunay_recovery")) {
    if (*v == "always") h.tetgen_delaunay_recovery_max_triangles = std::numeric_limits<std::size_t>::max();
    else if (*v == "never") h.tetgen_delaunay_recovery_max_triangles = 0;
    else if (*v != "auto")
      usage(kw.function() + "(): tetgen_delaunay_recovery must be auto, always or never, not " + *v);
  }
  kw.flag("geodesic_order", h.geodesic_order);
  kw.flag("first_surface_loop", h.first_surface_loop);
  kw.number("geodesic_max_radius", h.geodesic_max_radius, 0, true);
  kw.number("geodesic_budget", h.geodesic_budget, 0, false);
  if (auto v = kw.text("dls_collapse")) o.dls.collapse = dls::parse_collapse_order(*v);
  kw.text("name", o.name);
  if (auto f = kw.take("progress")) o.progress = callbacks.wrap(*f, "progress");
  if (auto f = kw.take("warning")) o.warning = callbacks.wrap(*f, "warning");
  return o;
}

// LoopsOptions named for the messages of an input that has no file name: the prefix of
// every error, "(V, F): mesh is not closed ...", where the CLI has the path.
LoopsOptions named(const std::string& name) {
  LoopsOptions o;
  o.name = name;
  return o;
}

// The library's own check of options (validate), once every keyword is taken (an unknown
// keyword is a TypeError first): its Error(Usage) with this function's name in front.
template <class Options>
void validate_options(const Kwargs& kw, const Options& o) {
  try {
    if constexpr (std::is_same_v<Options, SimplifyOptions>) validate(o, speller(Interface::Python));
    else validate(o);
  } catch (const Error& e) {
    std::string what = e.what();
    const std::string same = kw.function() + ": ";  // the library's "simplify: ..."
    if (what.rfind(same, 0) == 0) what = what.substr(same.size());
    usage(kw.function() + "(): " + what);
  }
}

// ---------------------------------------------------------------------------------------
// Arrays

TriangleMesh mesh_of(const Vertices& V, const Faces& F, const std::string& name) {
  return make_mesh(std::span<const double>(V.data(), static_cast<std::size_t>(V.size())),
                   std::span<const std::int64_t>(F.data(), static_cast<std::size_t>(F.size())), name);
}

py::array_t<std::int64_t> ids_array(const std::vector<Index>& ids) {
  py::array_t<std::int64_t> a(static_cast<py::ssize_t>(ids.size()));
  std::copy(ids.begin(), ids.end(), a.mutable_data());
  return a;
}

py::array_t<double> vertices_array(const std::vector<Point>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  double* out = a.mutable_data();
  for (const Point& p : points) out = std::copy(p.begin(), p.end(), out);
  return a;
}

py::array_t<std::int64_t> faces_array(const std::vector<Triangle>& triangles) {
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(triangles.size()), py::ssize_t{3}});
  std::int64_t* out = a.mutable_data();
  for (const Triangle& t : triangles) out = std::copy(t.begin(), t.end(), out);
  return a;
}

py::object python_json(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::list loops_list(const std::vector<Loop>& loops) {
  py::list out;
  for (const Loop& l : loops) {
    py::dict d;
    d["kind"] = loop_kind_name(l.kind);
    d["component"] = l.component;
    d["vertices"] = ids_array(l.vertices);
    d["length"] = l.length;
    out.append(d);
  }
  return out;
}

double peak_rss_mb() {
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  return static_cast<double>(std::max(self.ru_maxrss, children.ru_maxrss)) / 1024.0;
}

// ---------------------------------------------------------------------------------------
// The input mesh: repaired on request, then validated (as the CLI's subcommands do)

struct InputOptions {
  std::optional<RepairOptions> repair;  // repair=True
  RepairOptions settings;               // weld_tolerance, max_hole_edges, min_faces
  std::optional<VoxelRepairOptions> voxel;  // repair_method='voxel' (implies repair=True)
  int min_genus = 0;                    // loops: components left out of the result
  Interface words = Interface::Python;  // messages="cli": as the CLI spells options
};

// repair (where the function has it; `repair` itself always repairs), its settings, and
// min_genus where the function has it.
InputOptions take_input_options(Kwargs& kw) {
  InputOptions in;
  bool repair = kw.function() == "repair";
  if (has_option(Interface::Python, kw.function(), "repair")) kw.flag("repair", repair);
  RepairOptions& r = in.settings;
  if (has_option(Interface::Python, kw.function(), "weld_tolerance")) {
    std::optional<double> voxel_size;
    kw.optional_number("voxel_size", voxel_size, 0, true);
    if (auto m = kw.text("repair_method")) {
      if (*m == "voxel") in.voxel = VoxelRepairOptions{voxel_size};
      else if (*m != "local")
        usage(kw.function() + "(): repair_method must be 'local' or 'voxel', not " + *m);
    }
    kw.number("weld_tolerance", r.weld_tolerance, 0, false);
    int holes = r.max_hole_edges, min_faces = r.min_faces;
    kw.integer("max_hole_edges", holes, 0, 1000000000);
    kw.integer("min_faces", min_faces, 0, 2000000000);
    r.max_hole_edges = holes;
    r.min_faces = min_faces;
  } else if (has_option(Interface::Python, kw.function(), "min_faces")) {
    int min_faces = 0;  // loops_iso: a filter of the result only
    kw.integer("min_faces", min_faces, 0, 2000000000);
    r.min_faces = min_faces;
  }
  if (has_option(Interface::Python, kw.function(), "min_genus"))
    kw.integer("min_genus", in.min_genus, 0, 1000000000);
  if (has_option(Interface::Python, kw.function(), "messages"))
    if (auto m = kw.text("messages")) {
      if (*m != "python" && *m != "cli") usage(kw.function() + "(): messages must be 'python' or 'cli', not " + *m);
      in.words = *m == "cli" ? Interface::Cli : Interface::Python;
    }
  if (repair && !in.voxel) in.repair = r;
  return in;
}

// What the input became: the surface and what repair did.
struct Input {
  Surface surface;
  RepairRecord repair;
  std::vector<std::string> warnings;  // repair's line, then validation's warnings
};

// Without the GIL (it calls `warning`, which takes it back).
Input input_surface(TriangleMesh mesh, const std::string& name, const InputOptions& in,
                    const std::function<void(const std::string&)>& warning) {
  RepairedSurface r = repair_and_validate(std::move(mesh), name, in.repair, in.words, in.voxel);
  Input out;
  if (r.repair) out.warnings.push_back(r.repair_line);
  for (const std::string& w : r.surface.warnings) out.warnings.push_back(w);
  if (warning)
    for (const std::string& w : out.warnings) warning(w);
  out.surface = std::move(r.surface);
  out.repair = r.repair;
  return out;
}

// ---------------------------------------------------------------------------------------
// loops

// The loops' result: what LoopsResult holds, and the CLI's --json report (make_report); the
// components that min_genus and min_faces leave out are out of all of it.
py::dict loops_result(const LoopsResult& r, const Diagnostics& d, RunInfo info) {
  for (const auto& [stage, seconds] : d.seconds) info.seconds[stage] = seconds;
  info.engine = d.engine;
  info.peak_rss_mb = peak_rss_mb();
  py::dict out;
  py::list components;
  int genus = 0;
  std::vector<Loop> loops;
  for (const ComponentInfo& c : r.components) {
    genus += c.genus;
    if (!reported(c.genus, c.triangles, info)) continue;  // as the CLI's report
    py::dict pc;
    pc["id"] = c.id;
    pc["genus"] = c.genus;
    pc["vertices"] = c.vertices;
    pc["edges"] = c.edges;
    pc["triangles"] = c.triangles;
    components.append(pc);
    for (const Loop& l : r.loops)
      if (l.component == c.id) loops.push_back(l);
  }
  out["genus"] = genus;  // the surface's, as the report's (left-out components too)
  out["components"] = components;
  out["loops"] = loops_list(loops);
  out["engine"] = d.engine;
  out["warnings"] = d.warnings;
  out["report"] = python_json(make_report(d.surface, d.detail, info));
  return out;
}

// loops() of a mesh: its input options taken already, the loops' options and min_genus.
py::dict loops_of_mesh(TriangleMesh mesh, const LoopsOptions& options, const InputOptions& in,
                       Callbacks& callbacks, RunInfo info, Clock::time_point start) {
  Diagnostics d;
  LoopsResult r;
  RepairRecord repaired;
  {
    py::gil_scoped_release release;
    const auto t = Clock::now();
    Input input = input_surface(std::move(mesh), options.name, in, options.warning);
    const double validate_seconds = seconds_since(t);
    repaired = input.repair;
    r = compute_loops(std::move(input.surface), options, &d);
    d.warnings.insert(d.warnings.begin(), input.warnings.begin(), input.warnings.end());
    d.seconds["validate"] = validate_seconds;
    info.seconds["total"] = seconds_since(start);
  }
  callbacks.raise_if_failed();
  info.report_min_genus = in.min_genus;
  info.report_min_faces = in.settings.min_faces;
  py::dict out = loops_result(r, d, std::move(info));
  if (repaired) {
    // The loops' vertex ids are the repaired mesh's.
    out["surface"] = py::make_tuple(vertices_array(d.surface.mesh.vertices), faces_array(d.surface.mesh.triangles));
    out["report"]["repair"] = python_json(repair_json(repaired, in.settings));
  }
  return out;
}

py::dict loops(const Vertices& V, const Faces& F, py::dict kwargs) {
  const auto start = Clock::now();
  Callbacks callbacks;
  Kwargs kw(std::move(kwargs), "loops");
  const LoopsOptions options = take_loops_options(kw, callbacks, named("(V, F)"));
  const InputOptions in = take_input_options(kw);
  kw.finish();
  validate_options(kw, options);
  RunInfo info;
  info.input_path = options.name;
  return loops_of_mesh(mesh_of(V, F, options.name), options, in, callbacks, info, start);
}

// The CLI's `htloops loops FILE --json`: the library's reader (same vertex ids, STL welding,
// the file's face numbers in messages), then loops; the report is the CLI's but for timings.
py::dict loops_file(const std::string& path, py::dict kwargs) {
  const auto start = Clock::now();
  Callbacks callbacks;
  Kwargs kw(std::move(kwargs), "loops_file");
  LoopsOptions defaults;
  defaults.name = path;
  const LoopsOptions options = take_loops_options(kw, callbacks, defaults);
  const InputOptions in = take_input_options(kw);
  kw.finish();
  validate_options(kw, options);
  RunInfo info;
  info.input_path = path;
  TriangleMesh mesh;
  {
    py::gil_scoped_release release;
    const auto t = Clock::now();
    mesh = read_mesh(path);
    info.seconds["read"] = seconds_since(t);
  }
  return loops_of_mesh(std::move(mesh), options, in, callbacks, info, start);
}

// The keywords of loops_file checked as loops_file checks them, without a mesh: what the
// batch does before it starts (a wrong value is one usage error, not a failed row per mesh).
void check_loops_file_options(py::dict kwargs) {
  Callbacks callbacks;
  Kwargs kw(std::move(kwargs), "loops_file");
  const LoopsOptions options = take_loops_options(kw, callbacks);
  take_input_options(kw);
  kw.finish();
  validate_options(kw, options);
}

py::tuple read_mesh_arrays(const std::string& path) {
  TriangleMesh mesh;
  {
    py::gil_scoped_release release;
    mesh = read_mesh(path);
  }
  return py::make_tuple(vertices_array(mesh.vertices), faces_array(mesh.triangles));
}

// `values` holds volume[i, j, k] with i fastest (Fortran order, as ScalarVolume stores it).
using VolumeArray = py::array_t<double, py::array::f_style>;

// The volume and iso options that loops_iso's and simplify_iso's arguments stand for.
ScalarVolume volume_of(const VolumeArray& values, double iso, const std::string& inside,
                       const std::array<double, 3>& spacing, const std::array<double, 3>& origin,
                       const std::string& function, const std::string& name, IsoOptions& io) {
  if (values.ndim() != 3) throw Error(ErrorKind::Malformed, name + ": the volume must be a 3D array");
  if (!std::isfinite(iso)) usage(function + "(): iso must be finite");
  if (inside != "above" && inside != "below") usage(function + "(): inside must be 'above' or 'below'");
  ScalarVolume volume;
  for (int a = 0; a < 3; ++a) {
    volume.dims[a] = values.shape(a);
    if (!(spacing[a] > 0) || !std::isfinite(spacing[a]))
      usage(function + "(): spacing must be three finite numbers > 0");
    if (!std::isfinite(origin[a])) usage(function + "(): origin must be three finite numbers");
    volume.spacing[a] = spacing[a];
    volume.origin[a] = origin[a];
  }
  volume.values.assign(values.data(), values.data() + values.size());
  for (std::size_t i = 0; i < volume.values.size(); ++i)
    if (!std::isfinite(volume.values[i]))
      throw Error(ErrorKind::NonFinite, name + ": voxel " + std::to_string(i) + " is not finite");
  volume.format = "array";
  volume.file_type = VoxelType::Float64;
  io.iso = iso;
  io.inside_above = inside == "above";
  return volume;
}

py::dict loops_iso(const VolumeArray& values, double iso, const std::string& inside,
                   const std::array<double, 3>& spacing, const std::array<double, 3>& origin,
                   py::dict kwargs) {
  const auto start = Clock::now();
  Callbacks callbacks;
  Kwargs kw(std::move(kwargs), "loops_iso");
  const LoopsOptions options = take_loops_options(kw, callbacks, named("volume"));
  const InputOptions in = take_input_options(kw);
  kw.finish();
  validate_options(kw, options);
  IsoOptions io;
  const ScalarVolume volume = volume_of(values, iso, inside, spacing, origin, "loops_iso", options.name, io);
  Diagnostics d;
  LoopsResult r;
  RunInfo info;
  info.input_path = options.name;
  {
    py::gil_scoped_release release;
    r = compute_loops_iso(volume, io, options, &d);
    info.seconds["total"] = seconds_since(start);
  }
  callbacks.raise_if_failed();
  info.report_min_genus = in.min_genus;
  info.report_min_faces = in.settings.min_faces;
  py::dict out = loops_result(r, d, info);
  out["surface"] = py::make_tuple(vertices_array(d.surface.mesh.vertices),
                                  faces_array(d.surface.mesh.triangles));
  return out;
}

// ---------------------------------------------------------------------------------------
// classify, features, simplify

// Loops given as vertex ids: each id checked against the mesh's vertex count.
std::vector<std::vector<Index>> walks_of(const std::vector<std::vector<std::int64_t>>& walks,
                                         std::int64_t vertices, const std::string& name) {
  std::vector<std::vector<Index>> loops;
  for (size_t i = 0; i < walks.size(); ++i) {
    std::vector<Index>& l = loops.emplace_back();
    for (const std::int64_t v : walks[i]) {
      if (v < 0 || v >= vertices)
        throw Error(ErrorKind::IndexOutOfRange, name + ": loop " + std::to_string(i) + " refers to vertex " +
                                                    std::to_string(v) + " of " + std::to_string(vertices));
      l.push_back(static_cast<Index>(v));
    }
  }
  return loops;
}

// The CLI's words for classify: hantun (or exact, the same), linking, dls.
py::list classify(const Vertices& V, const Faces& F, const std::vector<std::vector<std::int64_t>>& walks,
                  py::dict kwargs) {
  Callbacks callbacks;
  Kwargs kw(std::move(kwargs), "classify");
  ClassifyOptions o;
  o.name = "(V, F)";
  bool dls = false;
  if (auto e = kw.text("engine")) {
    dls = *e == "dls";
    if (!dls) o.engine = parse_engine(*e == "exact" ? "hantun" : *e);
    if (o.engine == Engine::Dls) dls = true;
  }
  kw.integer("threads", o.threads, 1, kMaxThreads);
  kw.text("name", o.name);
  if (auto f = kw.take("progress")) o.progress = callbacks.wrap(*f, "progress");
  const InputOptions in = take_input_options(kw);
  kw.finish();
  const std::vector<std::vector<Index>> loops = walks_of(walks, V.shape(0), o.name);
  TriangleMesh mesh = mesh_of(V, F, o.name);
  std::vector<LoopClass> classes;
#ifdef HTLOOPS_PYTHON_DLS
  std::vector<dls::DlsLoopClass> dls_classes;
#endif
  {
    py::gil_scoped_release release;
    Input input = input_surface(std::move(mesh), o.name, in, nullptr);
    if (dls) {
#ifdef HTLOOPS_PYTHON_DLS
      const std::vector<dls::CoreGraphs> graphs = dls::core_graphs_for(input.surface, loops, o.name);
      dls_classes = dls::classify_loops_dls(input.surface, graphs, loops);
#else
      usage("classify(): this build of htloops has no DLS engine (HTLOOPS_WITH_DLS=OFF)");
#endif
    } else {
      classes = classify_loops(std::move(input.surface), loops, o);
    }
  }
  callbacks.raise_if_failed();
  py::list out;
#ifdef HTLOOPS_PYTHON_DLS
  // As the CLI's `classify --engine dls --json`: integer linking numbers with the core
  // graphs' knots, and the same rule mod 2.
  for (const dls::DlsLoopClass& c : dls_classes) {
    py::dict d;
    d["kind"] = loop_class_name(c.kind);
    d["kind_mod2"] = loop_class_name(c.kind_mod2);
    d["component"] = c.component;
    d["inside_linking"] = c.inside_linking;
    d["outside_linking"] = c.outside_linking;
    out.append(d);
  }
#endif
  for (const LoopClass& c : classes) {
    py::dict d;
    d["kind"] = loop_class_name(c.kind);
    d["component"] = c.component;
    d["trivial"] = c.trivial;
    d["handle_part"] = c.handle_part;
    d["tunnel_part"] = c.tunnel_part;
    out.append(d);
  }
  return out;
}

// Loops given as Python dicts (kind, component, vertices, length; component -1: that of
// the first vertex), for the functions that take loops computed already.
// kind, component, ids, length (<= 0: the walk's)
using GivenLoop = std::tuple<std::string, Index, std::vector<std::int64_t>, double>;

std::vector<Loop> given_loops(const std::vector<GivenLoop>& given, std::int64_t vertices, const std::string& name) {
  std::vector<std::vector<std::int64_t>> walks;
  for (const GivenLoop& g : given) walks.push_back(std::get<2>(g));
  const std::vector<std::vector<Index>> ids = walks_of(walks, vertices, name);
  std::vector<Loop> loops;
  for (size_t i = 0; i < given.size(); ++i) {
    Loop l;
    const std::string& kind = std::get<0>(given[i]);
    if (kind == "handle") l.kind = LoopKind::Handle;
    else if (kind == "tunnel") l.kind = LoopKind::Tunnel;
    else throw Error(ErrorKind::Malformed, name + ": loop " + std::to_string(i) + ": kind '" + kind +
                                               "' is neither 'handle' nor 'tunnel'");
    l.component = std::get<1>(given[i]);
    l.length = l.unshortened_length = std::get<3>(given[i]);
    l.vertices = ids[i];
    loops.push_back(std::move(l));
  }
  return loops;
}

py::dict features(const Vertices& V, const Faces& F, std::optional<std::vector<GivenLoop>> given, py::dict kwargs) {
  Callbacks callbacks;
  Kwargs kw(std::move(kwargs), "features");
  FeatureOptions fo;
  kw.number("ratio", fo.ratio, 0, true);
  const LoopsOptions options = take_loops_options(kw, callbacks, named("(V, F)"));
  const InputOptions in = take_input_options(kw);
  kw.finish();
  validate_options(kw, options);
  std::vector<Loop> loops;
  if (given) loops = given_loops(*given, V.shape(0), options.name);
  TriangleMesh mesh = mesh_of(V, F, options.name);
  FeaturesResult r;
  Diagnostics d;
  RepairRecord repaired;
  {
    py::gil_scoped_release release;
    Input input = input_surface(std::move(mesh), options.name, in, options.warning);
    repaired = input.repair;
    if (given) {
      try {
        r = compute_features(std::move(input.surface), loops, fo, &d);
      } catch (const Error& e) {
        throw Error(e.kind(), options.name + ": " + e.what());
      }
    } else {
      r = compute_features(std::move(input.surface), fo, options, &d);
    }
  }
  callbacks.raise_if_failed();
  py::list feats;
  for (const Feature& f : r.features.features) {
    py::dict pf;
    pf["loop"] = f.loop;
    pf["kind"] = loop_kind_name(f.kind);
    pf["component"] = f.component;
    pf["faces"] = ids_array(f.faces);
    pf["area"] = f.area;
    pf["loop_length"] = f.loop_length;
    pf["sweep_radius"] = py::make_tuple(f.radius[0], f.radius[1]);
    feats.append(pf);
  }
  py::dict out;
  out["loops"] = loops_list(r.loops.loops);
  out["features"] = feats;
  out["face_label"] = ids_array(r.features.face_label);
  out["ratio"] = fo.ratio;
  // The CLI's `features --json` (its engine "from --report" is "given" here).
  nlohmann::json report = features_json(d.surface, options.name, d.engine, fo.ratio, r.features, r.loops.loops);
  if (repaired) {
    report["repair"] = repair_json(repaired, in.settings);
    out["surface"] = py::make_tuple(vertices_array(d.surface.mesh.vertices), faces_array(d.surface.mesh.triangles));
  }
  out["report"] = python_json(report);
  return out;
}

SimplifyOptions take_simplify_options(Kwargs& kw, Callbacks& callbacks, const std::string& name) {
  const std::string& f = kw.function();
  SimplifyOptions o;
  o.loops.name = name;
  kw.flag("genus0", o.genus0);
  kw.optional_integer("count", o.count, 0, std::numeric_limits<int>::max());
  kw.optional_number("max_length", o.max_length, 0, false, /*infinite=*/true);
  kw.optional_number("max_relative_length", o.max_relative_length, 0, false);
  // handles=True: only handles, as the CLI's --handles (tunnels=False says the same);
  // tunnels=True: only tunnels; both or neither given: both kinds.
  std::optional<bool> handles, tunnels;
  kw.optional_flag("handles", handles);
  kw.optional_flag("tunnels", tunnels);
  const bool only_handles = handles.value_or(false) || (tunnels && !*tunnels);
  const bool only_tunnels = tunnels.value_or(false) || (handles && !*handles);
  if (handles && tunnels && !*handles && !*tunnels)
    usage(f + "(): handles=False and tunnels=False leave nothing to remove");
  if (only_handles != only_tunnels) o.kinds = only_handles ? SimplifyKinds::Handles : SimplifyKinds::Tunnels;
  if (auto m = kw.text("method")) {
    if (*m == "volume") o.method = SimplifyMethod::Volume;
    else if (*m != "surgery") usage(f + "(): method must be 'surgery' or 'volume', not " + *m);
  }
  if (auto p = kw.text("prefer")) {
    if (*p == "cut") o.prefer = SimplifyPrefer::Cut;
    else if (*p == "fill") o.prefer = SimplifyPrefer::Fill;
    else if (*p != "cheaper") usage(f + "(): prefer must be 'cut', 'fill' or 'cheaper', not " + *p);
  }
  kw.number("offset", o.offset, 0, true);
  kw.flag("surface_loops", o.surface_loops);
  kw.flag("volume_fallback", o.volume_fallback);
  kw.number("feature_ratio", o.feature_ratio, 0, true);
  kw.integer("max_rounds", o.max_rounds, 1, std::numeric_limits<int>::max());
  kw.optional_number("time_limit", o.time_limit, 0, true);
  o.loops = take_loops_options(kw, callbacks, o.loops);
  o.progress = o.loops.progress;
  return o;
}

const char* prefer_name(SimplifyPrefer p) {
  return p == SimplifyPrefer::Cut ? "cut" : p == SimplifyPrefer::Fill ? "fill" : "cheaper";
}

py::tuple simplify(const Vertices& V, const Faces& F, py::dict kwargs) {
  const auto start = Clock::now();
  Callbacks callbacks;
  Kwargs kw(std::move(kwargs), "simplify");
  const SimplifyOptions o = take_simplify_options(kw, callbacks, "(V, F)");
  const InputOptions in = take_input_options(kw);
  kw.finish();
  validate_options(kw, o);
  TriangleMesh mesh = mesh_of(V, F, o.loops.name);
  SimplifyResult r;
  Diagnostics d;
  RepairRecord repaired;
  {
    py::gil_scoped_release release;
    Input input = input_surface(std::move(mesh), o.loops.name, in, o.loops.warning);
    repaired = input.repair;
    r = simplify_topology(std::move(input.surface), o, &d);
  }
  callbacks.raise_if_failed();
  // The CLI's `simplify --json` report; no output file, so no output path.
  nlohmann::json report = simplify_json(d.surface, r, o.loops.name, "", engine_name(o.loops.engine),
                                        seconds_since(start));
  report["prefer"] = prefer_name(o.prefer);
  if (repaired) report["repair"] = repair_json(repaired, in.settings);
  py::dict out = python_json(report);
  if (!r.vertex_map.empty()) out["vertex_map"] = ids_array(r.vertex_map);
  return py::make_tuple(vertices_array(r.mesh.vertices), faces_array(r.mesh.triangles), out);
}

// `values` as in loops_iso. Returns the simplified mesh, the CLI's `simplify VOLUME --iso T
// --json` report and, with label_map=True (the default), the volume whose iso-surface has the
// simplified topology (`--write-volume`), Fortran-ordered like `values`; else None.
py::tuple simplify_iso_arrays(const VolumeArray& values, double iso, const std::string& inside,
                              const std::array<double, 3>& spacing, const std::array<double, 3>& origin,
                              py::dict kwargs) {
  const auto start = Clock::now();
  Callbacks callbacks;
  Kwargs kw(std::move(kwargs), "simplify_iso");
  const SimplifyOptions o = take_simplify_options(kw, callbacks, "volume");
  IsoSimplifyOptions what;
  what.label_map = true;
  kw.flag("voxel_pass", what.voxel_pass);
  kw.flag("label_map", what.label_map);
  kw.finish();
  validate_options(kw, o);
  IsoOptions io;
  const ScalarVolume volume = volume_of(values, iso, inside, spacing, origin, "simplify_iso", o.loops.name, io);
  IsoSimplifyResult r;
  {
    py::gil_scoped_release release;
    r = simplify_topology_iso(volume, io, o, what);
  }
  callbacks.raise_if_failed();
  py::dict report = python_json(simplify_iso_json(r, o.loops.name, "", "", engine_name(o.loops.engine), seconds_since(start)));
  py::object label_map = py::none();
  if (r.label_map) {
    const auto& dims = r.label_map->volume.dims;
    VolumeArray out({dims[0], dims[1], dims[2]});
    std::copy(r.label_map->volume.values.begin(), r.label_map->volume.values.end(), out.mutable_data());
    label_map = std::move(out);
  }
  return py::make_tuple(vertices_array(r.surgery.mesh.vertices), faces_array(r.surgery.mesh.triangles),
                        report, label_map);
}

// ---------------------------------------------------------------------------------------
// render

#ifdef HTLOOPS_PYTHON_RENDER
// The surface of a picture (repaired on request) and its picture: `picture` is a report's
// JSON ({"loops": [...], "features": [...]}, both optional), `kinds` all, handles or
// tunnels (keeping one kind keeps the shades the loops have in the full picture).
std::pair<Surface, Picture> picture_input(TriangleMesh mesh, const std::string& name, const InputOptions& in,
                                          const std::string& picture, const std::string& kinds) {
  Input input = input_surface(std::move(mesh), name, in, nullptr);
  nlohmann::json report = nlohmann::json::parse(picture);
  if (!report.contains("loops")) report["loops"] = nlohmann::json::array();
  Picture p = picture_from_report(report, input.surface, name);
  if (kinds != "all")
    std::erase_if(p.loops, [&](const PictureLoop& l) { return (l.kind == LoopKind::Handle) != (kinds == "handles"); });
  return {std::move(input.surface), std::move(p)};
}

py::array_t<std::uint8_t> render(const Vertices& V, const Faces& F, const std::string& picture,
                                 py::dict kwargs) {
  Kwargs kw(std::move(kwargs), "render");
  RenderOptions ro;
  kw.integer("width", ro.width, 1, 8192);
  kw.integer("height", ro.height, 1, 8192);
  if (auto b = kw.text("background")) ro.background = parse_color(*b);
  if (auto v = kw.take("view"); v && PyUnicode_Check(v->ptr())) {
    // A named view, as the CLI's --view: iso, front, +x, ..., or auto.
    ro.view_direction = parse_view(v->cast<std::string>());
  } else if (v && !v->is_none()) {
    std::vector<double> dir;
    try {
      dir = v->cast<std::vector<double>>();
    } catch (const py::cast_error&) {
      throw py::type_error("render(): view must be a name (" + view_names() +
                           ") or three numbers");
    }
    if (dir.size() != 3 || std::any_of(dir.begin(), dir.end(), [](double x) { return !std::isfinite(x); }) ||
        (dir[0] == 0 && dir[1] == 0 && dir[2] == 0))
      usage("render(): view must be three finite numbers, not all zero");
    ro.view_direction = {dir[0], dir[1], dir[2]};
  }
  kw.optional_number("tube_pixels", ro.tube_pixels, 0, true);
  kw.flag("show_hidden", ro.show_hidden);
  std::string kinds = "all";
  kw.text("kinds", kinds);
  if (kinds != "all" && kinds != "handles" && kinds != "tunnels")
    usage("render(): kinds must be 'all', 'handles' or 'tunnels', not " + kinds);
  const std::string path = kw.text("path").value_or("");
  std::string name = "(V, F)";
  kw.text("name", name);
  const InputOptions in = take_input_options(kw);
  kw.finish();
  if (!path.empty()) {
    if (extension_of(path) != "png") throw Error(ErrorKind::Output, path + ": render writes .png files; name it so");
    check_writable(path);
  }
  TriangleMesh mesh = mesh_of(V, F, name);
  Image image;
  {
    py::gil_scoped_release release;
    const auto [surface, p] = picture_input(std::move(mesh), name, in, picture, kinds);
    image = render_picture(surface, p, ro);
    if (!path.empty()) write_png(path, image);
  }
  const py::ssize_t channels = ro.background[3] < 1 ? 4 : 3;
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(image.height),
                                 static_cast<py::ssize_t>(image.width), channels});
  std::uint8_t* o = out.mutable_data();
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  for (std::size_t i = 0; i < pixels; ++i)
    for (py::ssize_t c = 0; c < channels; ++c) *o++ = image.rgba[4 * i + static_cast<std::size_t>(c)];
  return out;
}

// `htloops view MESH --report R -o PATH.html`: the self-contained page.
void write_viewer(const std::string& path, const Vertices& V, const Faces& F, const std::string& picture,
                  py::dict kwargs) {
  Kwargs kw(std::move(kwargs), "write_viewer");
  ViewerOptions vo;
  if (auto t = kw.take("title"); t && !t->is_none()) {
    if (!PyUnicode_Check(t->ptr())) throw py::type_error("write_viewer(): title must be a str");
    vo.title = t->cast<std::string>();
  }
  const InputOptions in = take_input_options(kw);
  kw.finish();
  const std::string ext = extension_of(path);
  if (ext != "html" && ext != "htm")
    throw Error(ErrorKind::Output, path + ": write_viewer writes .html files; name it so");
  check_writable(path);
  TriangleMesh mesh = mesh_of(V, F, "(V, F)");
  py::gil_scoped_release release;
  const auto [surface, p] = picture_input(std::move(mesh), "(V, F)", in, picture, "all");
  write_file_atomically(path, make_viewer_html(surface, p, vo));
}
#else
py::array_t<std::uint8_t> render(const Vertices&, const Faces&, const std::string&, py::dict) {
  usage("render(): this build of htloops has no pictures (HTLOOPS_WITH_RENDER=OFF)");
}
void write_viewer(const std::string&, const Vertices&, const Faces&, const std::string&, py::dict) {
  usage("write_viewer(): this build of htloops has no pictures (HTLOOPS_WITH_RENDER=OFF)");
}
#endif

// ---------------------------------------------------------------------------------------
// repair and the writers

// `htloops repair MESH -o OUT --json R`: the repaired mesh and the report (without paths).
py::tuple repair(const Vertices& V, const Faces& F, py::dict kwargs) {
  Kwargs kw(std::move(kwargs), "repair");
  const InputOptions in = take_input_options(kw);
  kw.finish();
  TriangleMesh mesh = mesh_of(V, F, "(V, F)");
  Input input;
  {
    py::gil_scoped_release release;
    input = input_surface(std::move(mesh), "(V, F)", in, nullptr);
  }
  const Surface& s = input.surface;
  int genus = 0;
  for (const SurfaceComponent& c : s.components) genus += c.genus;
  nlohmann::json report;
  report["tool"] = tool_json();
  report["output"] = {{"vertices", s.mesh.vertices.size()},
                      {"triangles", s.mesh.triangles.size()},
                      {"components", s.components.size()},
                      {"genus", genus}};
  report["repair"] = repair_json(input.repair, in.settings);
  py::dict out = python_json(report);
  out["warnings"] = input.warnings;
  return py::make_tuple(vertices_array(s.mesh.vertices), faces_array(s.mesh.triangles), out);
}

// The loops as `htloops loops --polyline/--vtp/--mrk-json` write them, by the path's name.
void write_loops(const std::string& path, const Vertices& V, const Faces& F, const std::vector<GivenLoop>& given) {
  const std::string ext = extension_of(path);
  const bool markups = path.size() >= 9 && extension_of(path.substr(0, path.size() - 5)) == "mrk" && ext == "json";
  if (ext != "obj" && ext != "vtp" && !markups)
    throw Error(ErrorKind::Output, path + ": write_loops writes .obj, .vtp or .mrk.json files; name it so");
  check_writable(path);
  const std::vector<Loop> loops = given_loops(given, V.shape(0), "(V, F)");
  TriangleMesh mesh = mesh_of(V, F, "(V, F)");
  py::gil_scoped_release release;
  Diagnostics d;
  try {
    compute_features(validate_surface(std::move(mesh), "(V, F)"), loops, {}, &d);  // checks the loops
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::Malformed) throw;
    throw Error(e.kind(), "(V, F): " + std::string(e.what()));
  }
  const std::string text = ext == "obj"   ? make_polyline_obj(d.surface, d.detail)
                           : ext == "vtp" ? make_polyline_vtp(d.surface, d.detail)
                                          : make_markups_json(d.surface, d.detail);
  write_file_atomically(path, text);
}

// A mesh file as the CLI writes its meshes (.ply .off .obj .stl).
void write_mesh_file(const std::string& path, const Vertices& V, const Faces& F) {
  const std::string ext = extension_of(path);
  if (ext != "ply" && ext != "off" && ext != "obj" && ext != "stl")
    throw Error(ErrorKind::Output, path + ": unknown mesh format (use .ply .off .obj .stl)");
  check_writable(path);
  TriangleMesh mesh = mesh_of(V, F, "(V, F)");
  py::gil_scoped_release release;
  write_file_atomically(path, encode_mesh(mesh, ext, nullptr));
}

// The option table as Python dicts (htloops.OPTIONS).
py::list option_table_list() {
  py::list out;
  const char* types[] = {"flag", "integer", "number", "choice", "text", "triple", "path", "callable"};
  for (const OptionSpec& s : option_table()) {
    py::dict d;
    d["keyword"] = s.keyword;
    d["flag"] = s.flag;
    d["negated"] = s.negated;
    d["commands"] = s.commands;
    d["functions"] = s.functions;
    d["type"] = types[static_cast<int>(s.type)];
    d["python_default"] = s.python_default;
    d["cli_default"] = s.cli_default;
    d["values"] = s.values;
    d["help"] = help_text(Interface::Python, s);
    d["cli_help"] = help_text(Interface::Cli, s);
    d["python_instead"] = s.python_instead;
    out.append(d);
  }
  return out;
}

py::dict error_kinds() {
  py::dict out;
  for (int code = static_cast<int>(ErrorKind::Usage); code <= static_cast<int>(ErrorKind::NotGraphRetractable); ++code)
    out[error_kind_name(static_cast<ErrorKind>(code))] = code;
  return out;
}

}  // namespace

PYBIND11_MODULE(_htloops, m) {
  m.doc() = "htloops' C++ library (use the htloops package, not this module)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      raise_python_error(e);
    }
  });
  m.def("version", [] { return std::string(htloops::version()); });
  m.def("error_kinds", &error_kinds);
  m.def("loops", &loops);
  m.def("loops_file", &loops_file);
  m.def("check_loops_file_options", &check_loops_file_options);
  m.def("loops_iso", &loops_iso);
  m.def("read_mesh", &read_mesh_arrays);
  m.def("classify", &classify);
  m.def("features", &features);
  m.def("simplify", &simplify);
  m.def("simplify_iso", &simplify_iso_arrays);
  m.def("render", &render);
  m.def("write_viewer", &write_viewer);
  m.def("repair", &repair);
  m.def("write_loops", &write_loops);
  m.def("write_mesh", &write_mesh_file);
  m.def("option_table", &option_table_list);
}
