"""htloops: handle and tunnel loops of closed triangle meshes, on numpy arrays.

A closed surface of genus g has g handle loops (each bounds a disk inside) and g tunnel
loops (each bounds one outside)::

    import htloops
    V, F = htloops.read_mesh("eight.off")      # or any (n, 3) floats and (m, 3) ints
    r = htloops.loops(V, F)                    # engine="linking" (default), "hantun", "dls"
    for loop in r["loops"]:
        loop["kind"], loop["component"], loop["vertices"], loop["length"]
    r["report"]                                # what `htloops loops MESH --json` writes

Every keyword of every function is a row of the option table that the CLI is built from
too (htloops.OPTIONS; docs/options.md lists them with their CLI flags and defaults):
help(htloops.loops) shows the function's own, with their defaults, and the type stubs
(__init__.pyi) let editors complete them. An unknown keyword is a TypeError. What the
library refuses raises htloops.Error (a ValueError) with the CLI's one-line message, its
options spelled as here ("repair=True may fix this"), ``.kind`` and ``.exit_code``.

The GIL is released while the library computes: other Python threads run meanwhile, and
several threads may compute at once.
"""

import ast as _ast
import inspect as _inspect
import json as _json
import warnings as _warnings

import numpy as _np

from ._errors import Error
from . import _htloops as _lib

__version__ = _lib.version()

#: The error kinds and the exit codes the CLI gives for them, e.g. {"boundary": 8, ...}.
ERROR_KINDS = dict(_lib.error_kinds())

#: The option table: per row its "keyword", CLI "flag", "commands" (CLI subcommands),
#: "functions" (of this module), "type", "python_default", "cli_default", "values", "help"
#: (and "cli_help", "python_instead": what Python has instead of a CLI-only option).
OPTIONS = [dict(row) for row in _lib.option_table()]

__all__ = ["Error", "HtloopsWarning", "ERROR_KINDS", "OPTIONS", "loops", "loops_file", "loops_iso",
           "read_mesh", "repair", "classify", "features", "simplify", "simplify_iso", "render",
           "write_loops", "write_viewer", "write_mesh", "to_json", "__version__"]


def _default(function, keyword):
    """The table's default of `keyword` for `function`, as a value."""
    for row in OPTIONS:
        if row["keyword"] == keyword and function in row["functions"]:
            return _ast.literal_eval(row["python_default"])
    raise KeyError(f"{function}() has no keyword {keyword} in the option table")


class HtloopsWarning(UserWarning):
    """What the library warns about (a reoriented mesh, a self-intersecting genus-0
    component, ...): the CLI's "htloops: warning: " lines, through Python's warnings module
    (and in a result's "warnings")."""


def _warned(result):
    for w in result.get("warnings", []):
        _warnings.warn(w, HtloopsWarning, stacklevel=3)
    return result


def _malformed(message):
    return Error(message, "malformed", ERROR_KINDS["malformed"])


def _is_mesh(x):
    """Whether x is a mesh on its own: a (V, F) pair, a meshio Mesh (points, cells), a
    trimesh-like object (vertices, faces) or a PyMeshLab Mesh (vertex_matrix())."""
    if isinstance(x, (tuple, list)):
        return len(x) == 2 and _np.ndim(x[0]) == 2
    return (hasattr(x, "points") and hasattr(x, "cells")) or \
        (hasattr(x, "vertices") and hasattr(x, "faces")) or hasattr(x, "vertex_matrix")


def _split_mesh(mesh):
    """(V, F) of a mesh object (see _is_mesh); htloops.Error(malformed) for one without
    triangles."""
    if isinstance(mesh, (tuple, list)):
        return mesh[0], mesh[1]
    if hasattr(mesh, "vertex_matrix"):  # PyMeshLab
        return mesh.vertex_matrix(), mesh.face_matrix()
    if hasattr(mesh, "points") and hasattr(mesh, "cells"):  # meshio
        triangles = [c.data for c in mesh.cells if c.type == "triangle"]
        if not triangles:
            kinds = ", ".join(sorted({c.type for c in mesh.cells})) or "none"
            raise _malformed(f"the meshio mesh has no triangle cells (it has: {kinds})")
        return mesh.points, _np.concatenate(triangles)
    return mesh.vertices, mesh.faces


def _mesh_arrays(V, F):
    """V as C-contiguous float64 (n, 3), F as int64 (m, 3); htloops.Error(malformed) else.
    With F None, V is a mesh object (_is_mesh)."""
    if F is None:
        if not _is_mesh(V):
            raise _malformed("give V and F, a (V, F) pair or a mesh object (meshio's points "
                             f"and cells, or vertices and faces), not a {type(V).__name__} alone")
        V, F = _split_mesh(V)
    V = _np.asarray(V)
    F = _np.asarray(F)
    if V.ndim != 2 or V.shape[1] != 3:
        raise _malformed(f"V must be an (n, 3) array of vertex coordinates, not of shape {V.shape}")
    if V.dtype.kind not in "fiu":
        raise _malformed(f"V must hold numbers, not {V.dtype}")
    if F.ndim != 2 or F.shape[1] != 3:
        raise _malformed(f"F must be an (m, 3) array of vertex ids (triangles), not of shape {F.shape}")
    if F.dtype.kind not in "iu":
        raise _malformed(f"F must be an integer array, not {F.dtype}")
    if F.dtype.kind == "u" and F.size and F.max() > _np.uint64(_np.iinfo(_np.int64).max):
        face = int(_np.argmax(F.max(axis=1)))  # as the library words it, for ids it cannot hold
        raise Error(f"(V, F): face {face} refers to vertex {F[face].max()} of {len(V)}",
                    "index-out-of-range", ERROR_KINDS["index-out-of-range"])
    return (_np.ascontiguousarray(V, dtype=_np.float64),
            _np.ascontiguousarray(F, dtype=_np.int64))


def loops(V, F=None, **options):
    """The handle and tunnel loops of every component of the closed mesh (V, F).

    V: (n, 3) vertex coordinates; F: (m, 3) vertex ids of the triangles (any integer dtype).
    Or, with F left out, a mesh: a (V, F) pair, a meshio Mesh (its triangle cells), a
    trimesh-like object (vertices, faces) or a PyMeshLab Mesh. So every function.
    Returns a dict:
      "loops":      per component its g handle loops, then its g tunnel loops; each a dict
                    {"kind": "handle"|"tunnel", "component", "vertices": int64 array of
                    vertex ids (a closed walk along mesh edges), "length"}
      "components": [{"id", "genus", "vertices", "edges", "triangles"}, ...]
      "genus":      the sum of the components' genera (all of them, as the report's)
      "engine", "warnings"
      "report":     the JSON report of `htloops loops --json`, as a dict
      "surface":    with repair=True, (V, F) of the repaired mesh, whose ids the loops use
    Components that min_genus or min_faces leave out are in none of it.
    """
    V, F = _mesh_arrays(V, F)
    return _warned(_lib.loops(V, F, options))


def loops_file(path, **options):
    """loops() of a mesh file read as the CLI reads it (OFF, OBJ, PLY, STL): the report is
    `htloops loops PATH --json`'s, timings and memory aside."""
    return _warned(_lib.loops_file(str(path), options))


def read_mesh(path):
    """(V, F) of a mesh file, read as the CLI reads it: float64 (n, 3), int64 (m, 3); the
    file's vertex order, polygons fan-triangulated, identical STL corners welded."""
    return _lib.read_mesh(str(path))


def loops_iso(volume, iso, **options):
    """loops() of the iso-surface of a scalar volume: the boundary of the voxels with value
    >= iso (inside="above") or < iso ("below").

    volume[i, j, k] is the value at origin + (i, j, k) * spacing. The result has also
    "surface": (V, F), the surface whose vertex ids the loops use.
    """
    a, inside, spacing, origin = _volume_args("loops_iso", volume, options)
    return _warned(_lib.loops_iso(a, float(iso), inside, spacing, origin, options))


def _volume_args(function, volume, options):
    """The volume as float64 in Fortran order, inside, spacing and origin (3-tuples) taken
    out of options (the table's defaults where not given), or Error."""
    inside = options.pop("inside", _default(function, "inside"))
    spacing = options.pop("spacing", _default(function, "spacing"))
    origin = options.pop("origin", _default(function, "origin"))
    a = _np.asarray(volume)
    if a.ndim != 3:
        raise _malformed(f"the volume must be a 3D array, not of shape {a.shape}")
    if a.dtype.kind not in "fiub":
        raise _malformed(f"the volume must hold numbers, not {a.dtype}")
    spacing = tuple(float(s) for s in spacing)
    origin = tuple(float(o) for o in origin)
    if len(spacing) != 3 or len(origin) != 3:
        raise Error("spacing and origin take three numbers each", "usage", ERROR_KINDS["usage"])
    return _np.asfortranarray(a, dtype=_np.float64), inside, spacing, origin


def _loop_list(loops, what):
    """The loops of a loops() result, a report dict or a list (of loop dicts or id sequences)."""
    if isinstance(loops, dict):
        if "loops" not in loops:
            raise _malformed(f"{what}: a dict of loops needs a \"loops\" entry")
        loops = loops["loops"]
    if isinstance(loops, _np.ndarray) and loops.ndim == 1 and loops.dtype.kind in "iu":
        loops = [loops]
    return list(loops)


def _walk(loop, i):
    ids = loop["vertices"] if isinstance(loop, dict) else loop
    a = _np.asarray(ids)
    if a.ndim != 1 or (a.size and a.dtype.kind not in "iu"):
        raise _malformed(f"loop {i}: its vertices must be a sequence of vertex ids")
    return a.astype(_np.int64).tolist()


def classify(V, F=None, loops=None, **options):
    """Classifies each loop (a closed walk of vertex ids along mesh edges) as "handle",
    "tunnel" or "neither", in the given order.

    loops: a loops() result or report dict, or a list of loops (dicts with "vertices", or id
    sequences). engine: the subspaces to classify against, as the CLI's --engine: "hantun"
    (or "exact", the same) and "linking" classify exactly over Z/2 and return
    [{"kind", "component", "trivial", "handle_part", "tunnel_part"}, ...] as the CLI's
    `classify --json` (handle_part / tunnel_part: the class in the component's basis);
    "dls" uses linking numbers with core-graph knots (graph-retractable surfaces) and
    returns [{"kind", "kind_mod2", "component", "inside_linking", "outside_linking"}, ...].
    """
    if loops is None and F is not None and _is_mesh(V):  # classify(mesh, loops)
        F, loops = None, F
    if loops is None:
        raise TypeError("classify() needs the loops to classify")
    V, F = _mesh_arrays(V, F)
    walks = [_walk(l, i) for i, l in enumerate(_loop_list(loops, "classify"))]
    return _lib.classify(V, F, walks, options)


def _given_loops(loops, what):
    """(kind, component, ids, length) per loop of a loops() or features() result, a report
    dict or a list of loop dicts ({"kind", "vertices"} and, optionally, "component" and
    "length"; without them, the component of the loop's first vertex and the walk's length)."""
    out = []
    for i, l in enumerate(_loop_list(loops, what)):
        if not isinstance(l, dict) or "kind" not in l:
            raise _malformed(f"{what}: loop {i} must be a dict with \"kind\" and \"vertices\"")
        out.append((str(l["kind"]), int(l.get("component", -1)), _walk(l, i), float(l.get("length", 0))))
    return out


def features(V, F=None, loops=None, **options):
    """The handle and tunnel features: the region of the surface around each loop, swept
    from it on both sides until the wave front is longer than ratio times the loop.

    loops: the loops to sweep from, computed already (a loops() result, its report or a
    list of loop dicts, as the CLI's --report); None: found here with the loops' options.
    Returns {"loops": as loops(), "features": [{"loop", "kind", "component", "faces" (int64
    triangle ids), "area", "loop_length", "sweep_radius"}], "face_label": per triangle its
    feature or -1, "ratio", "report": the CLI's `features --json` as a dict}; with
    repair=True also "surface", the repaired (V, F).
    """
    if loops is None and F is not None and _is_mesh(V):  # features(mesh, loops)
        F, loops = None, F
    V, F = _mesh_arrays(V, F)
    given = None if loops is None else _given_loops(loops, "features")
    return _warned(_lib.features(V, F, given, options))


def simplify(V, F=None, **options):
    """Removes handles (cut) and tunnels (fill) by surgery along their loops.

    Say what to remove (as the CLI, nothing is removed by default): genus0=True (every
    handle and tunnel, until each component is a sphere), count=K (the K shortest),
    max_length=L or max_relative_length=F (loops up to that length); handles=True or
    tunnels=True remove only that kind. The other keywords are listed below.
    Returns (V2, F2, report): the new mesh (surgery keeps the input's vertex ids, or the
    repaired mesh's with repair=True, and adds new ones after them) and the CLI's
    `simplify --json` report as a dict.
    """
    V, F = _mesh_arrays(V, F)
    return _lib.simplify(V, F, options)


def simplify_iso(volume, iso, **options):
    """simplify() of the iso-surface of a scalar volume (volume, iso, spacing, origin and
    inside as for loops_iso), as `htloops simplify VOLUME --iso T` does: first the voxel
    pass (small handles and tunnels go by flipping grid points; voxel_pass=False skips it),
    then surgery on what it leaves.

    Returns (V2, F2, report, fixed): the simplified mesh, the CLI's `simplify --json` report
    (with "voxel_pass" and "volume") and, with label_map=True, the volume (float64, the
    shape of `volume`) whose iso-surface has the simplified topology, as `--write-volume`
    writes it: the input's values but for the flipped grid points, which take the values
    of the volume farthest from iso on their new side (0 and 1 on a 0/1 mask); else None.
    Error (kind "output") when the volume cannot carry a removal.
    """
    a, inside, spacing, origin = _volume_args("simplify_iso", volume, options)
    return _lib.simplify_iso(a, float(iso), inside, spacing, origin, options)


def to_json(result):
    """A result of this module (or any part of it) with its numpy arrays and numbers as
    lists and Python numbers: json.dumps(to_json(r)) works, and to_json(a) == to_json(b)
    compares two results as values."""
    if isinstance(result, dict):
        return {k: to_json(v) for k, v in result.items()}
    if isinstance(result, (list, tuple)):
        return [to_json(v) for v in result]
    if isinstance(result, _np.ndarray):
        return result.tolist()
    if isinstance(result, _np.generic):
        return result.item()
    return result


def _plain(x):
    if isinstance(x, _np.ndarray):
        return x.tolist()
    if isinstance(x, _np.generic):
        return x.item()
    raise TypeError(f"cannot show a {type(x).__name__} in a picture")


def _picture(loops, what):
    """The loops (and features) of a picture as the JSON of a report, for the library."""
    picture = {}
    if loops is not None:
        if isinstance(loops, dict) and "features" in loops:
            picture["features"] = [{"kind": f["kind"], "faces": f["faces"]} for f in loops["features"]]
        picture["loops"] = [{k: v for k, v in l.items() if k in ("kind", "component", "vertices", "length")}
                            if isinstance(l, dict) else {"vertices": l}
                            for l in _loop_list(loops, what)]
    return _json.dumps(picture, default=_plain)


def render(V, F=None, loops=None, **options):
    """A picture of the surface with its loops as tubes (headless OpenGL), as `htloops
    render` draws it.

    loops: a loops() or features() result, a report dict, a list of loop dicts
    ({"kind", "vertices", ...}), or None (the surface alone). view: a name as the CLI's
    --view ("iso", "front", "top", "+x", ..., "auto") or the direction towards the camera
    (three numbers).
    Returns the image, (height, width, 3) uint8 (RGB; (height, width, 4) RGBA when the
    background is not opaque); with path= also writes it as a PNG file.
    """
    if loops is None and F is not None and _is_mesh(V):  # render(mesh, loops)
        F, loops = None, F
    V, F = _mesh_arrays(V, F)
    if options.get("path") is not None:
        options["path"] = str(options["path"])
    else:
        options.pop("path", None)
    return _lib.render(V, F, _picture(loops, "render"), options)


def write_viewer(path, V, F=None, loops=None, **options):
    """Writes one self-contained HTML page (it opens offline) to turn the surface and its
    loops (and features) in a browser, as `htloops view MESH --report R -o PATH` does;
    loops as for render()."""
    if loops is None and F is not None and _is_mesh(V):  # write_viewer(path, mesh, loops)
        F, loops = None, F
    V, F = _mesh_arrays(V, F)
    _lib.write_viewer(str(path), V, F, _picture(loops, "write_viewer"), options)


def repair(V, F=None, **options):
    """Repairs a mesh as `htloops repair` (and every function's repair=True) does: welds
    coincident vertices, drops duplicate, repeated-vertex and zero-area faces, orients,
    splits non-manifold vertices, fills small holes, drops small components; then checks
    the result as every function checks its input.

    Returns (V2, F2, report): the repaired mesh and what was changed ({"output": vertices,
    triangles, components, genus; "repair": every count; "warnings"}). Error when the mesh
    cannot be repaired (an edge on more than two faces, say), or is still not closed.
    """
    V, F = _mesh_arrays(V, F)
    return _lib.repair(V, F, options)


def write_loops(path, V, F=None, loops=None):
    """Writes loops as `htloops loops` does, the format by the file's name: .obj (OBJ
    polylines, --polyline), .vtp (VTK XML PolyData for ParaView and 3D Slicer, --vtp) or
    .mrk.json (3D Slicer markups, --mrk-json). loops: a loops() result, its report or a
    list of loop dicts; each is checked to be a closed walk along the mesh's edges."""
    if loops is None and F is not None and _is_mesh(V):  # write_loops(path, mesh, loops)
        F, loops = None, F
    if loops is None:
        raise TypeError("write_loops() needs the loops to write")
    V, F = _mesh_arrays(V, F)
    _lib.write_loops(str(path), V, F, _given_loops(loops, "write_loops"))


def write_mesh(path, V, F=None):
    """Writes a mesh as the CLI writes its meshes (.ply, .off, .obj or .stl by the name)."""
    V, F = _mesh_arrays(V, F)
    _lib.write_mesh(str(path), V, F)


# ---------------------------------------------------------------------------------------
# Signatures and docstrings from the option table: help() and inspect show every keyword
# with its default; __init__.pyi (python3 -m htloops._stubs) says the same to editors.

_ANNOTATIONS = {"flag": "bool", "integer": "int", "number": "float", "choice": "str",
                "text": "str", "triple": "tuple[float, float, float]", "path": "str",
                "callable": "Callable[[str], object]"}


def keywords(function):
    """The option table's rows of `function` (a name): the function's own first (the rows
    that fewer functions share), then in the table's order."""
    rows = [row for row in OPTIONS if function in row["functions"]]
    return sorted(rows, key=lambda row: len(row["functions"]))


def _annotation(row):
    a = _ANNOTATIONS[row["type"]]
    return f"{a} | None" if row["python_default"] == "None" else a


def _signed(fn):
    sig = _inspect.signature(fn)
    own = [p for p in sig.parameters.values() if p.kind != p.VAR_KEYWORD]
    names = {p.name for p in own}
    rows = [row for row in keywords(fn.__name__) if row["keyword"] not in names and row["python_default"]]
    if not rows:
        return
    extra = [_inspect.Parameter(row["keyword"], _inspect.Parameter.KEYWORD_ONLY,
                                default=_ast.literal_eval(row["python_default"]),
                                annotation=_annotation(row)) for row in rows]
    fn.__signature__ = sig.replace(parameters=own + extra)
    lines = [f"    {row['keyword']}={row['python_default']}: {row['help']}" +
             (f" [{row['values']}]" if row["values"] else "") for row in rows]
    fn.__doc__ = ((fn.__doc__ or "").rstrip() + "\n\n    Keywords (the option table; docs/options.md):\n" +
                  "\n".join(lines) + "\n")


for _fn in (loops, loops_file, loops_iso, classify, features, simplify, simplify_iso, render,
            write_viewer, repair):
    _signed(_fn)
del _fn
