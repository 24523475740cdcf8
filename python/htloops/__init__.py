"""htloops: handle and tunnel loops of closed triangle meshes, on numpy arrays.

A closed surface of genus g has g handle loops (each bounds a disk inside) and g tunnel
loops (each bounds one outside)::

    import htloops
    V, F = htloops.read_mesh("eight.off")      # or any (n, 3) floats and (m, 3) ints
    r = htloops.loops(V, F)                    # engine="linking" (default), "hantun", "dls"
    for loop in r["loops"]:
        loop["kind"], loop["component"], loop["vertices"], loop["length"]
    r["report"]                                # what `htloops loops MESH --json` writes

Every keyword option is a field of the C++ library's LoopsOptions
(src/htloops/pipeline/loops_options.hpp), with its default: engine, threads, shorten,
linking_roots, volume_complex, tetgen_timeout, tetgen_perturb, tetgen_delaunay_recovery
("auto" | "always" | "never"), tetgen_delaunay_recovery_max_triangles, geodesic_order,
first_surface_loop, geodesic_max_radius, geodesic_budget, dls_collapse, name (prefixes every
message), progress and warning (callables given each line). An unknown keyword is a
TypeError. What the library refuses raises htloops.Error (a ValueError) with the CLI's
one-line message, ``.kind`` and ``.exit_code``.

The GIL is released while the library computes: other Python threads run meanwhile, and
several threads may compute at once.
"""

import json as _json
import warnings as _warnings

import numpy as _np

from ._errors import Error
from . import _htloops as _lib

__version__ = _lib.version()

#: The error kinds and the exit codes the CLI gives for them, e.g. {"boundary": 8, ...}.
ERROR_KINDS = dict(_lib.error_kinds())

__all__ = ["Error", "HtloopsWarning", "ERROR_KINDS", "loops", "loops_file", "loops_iso", "read_mesh", "classify",
           "features", "simplify", "simplify_iso", "render", "to_json", "__version__"]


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
      "genus":      the sum of the components' genera
      "engine", "warnings"
      "report":     the JSON report of `htloops loops --json`, as a dict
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


def loops_iso(volume, iso, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), inside="above",
              **options):
    """loops() of the iso-surface of a scalar volume: the boundary of the voxels with value
    >= iso (inside="above") or < iso ("below").

    volume[i, j, k] is the value at origin + (i, j, k) * spacing. The result has also
    "surface": (V, F), the surface whose vertex ids the loops use.
    """
    a, spacing, origin = _volume_args(volume, spacing, origin)
    return _warned(_lib.loops_iso(a, float(iso), inside, spacing, origin, options))


def _volume_args(volume, spacing, origin):
    """The volume as float64 in Fortran order, spacing and origin as 3-tuples, or Error."""
    a = _np.asarray(volume)
    if a.ndim != 3:
        raise _malformed(f"the volume must be a 3D array, not of shape {a.shape}")
    if a.dtype.kind not in "fiub":
        raise _malformed(f"the volume must hold numbers, not {a.dtype}")
    spacing = tuple(float(s) for s in spacing)
    origin = tuple(float(o) for o in origin)
    if len(spacing) != 3 or len(origin) != 3:
        raise Error("spacing and origin take three numbers each", "usage", ERROR_KINDS["usage"])
    return _np.asfortranarray(a, dtype=_np.float64), spacing, origin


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


def classify(V, F=None, loops=None, engine="hantun", threads=2, **options):
    """Classifies each loop (a closed walk of vertex ids along mesh edges) as "handle",
    "tunnel" or "neither", exactly over Z/2, in the given order.

    loops: a loops() result or report dict, or a list of loops (dicts with "vertices", or id
    sequences). engine: the subspaces to classify against ("hantun", also "exact", or "linking", as
    the CLI's --engine; "dls" is the CLI's alone). Returns
    [{"kind", "component", "trivial", "handle_part", "tunnel_part"}, ...] as the CLI's
    `classify --json` (handle_part / tunnel_part: the class in the component's basis).
    """
    if loops is None and F is not None and _is_mesh(V):  # classify(mesh, loops)
        F, loops = None, F
    if loops is None:
        raise TypeError("classify() needs the loops to classify")
    V, F = _mesh_arrays(V, F)
    walks = [_walk(l, i) for i, l in enumerate(_loop_list(loops, "classify"))]
    return _lib.classify(V, F, walks, dict(options, engine=engine, threads=threads))


def features(V, F=None, ratio=1.2, **options):
    """The handle and tunnel features: the region of the surface around each loop, swept
    from it on both sides until the wave front is longer than ratio times the loop.

    Returns {"loops": as loops(), "features": [{"loop", "kind", "component", "faces" (int64
    triangle ids), "area", "loop_length", "sweep_radius"}], "face_label": per triangle its
    feature or -1, "ratio", "report": the CLI's `features --json` as a dict}.
    """
    V, F = _mesh_arrays(V, F)
    return _lib.features(V, F, dict(options, ratio=ratio))


def simplify(V, F=None, genus0=False, count=None, max_length=None, engine="linking", **options):
    """Removes handles (cut) and tunnels (fill) by surgery along their loops.

    genus0: remove every one until each component is a sphere (the shorter loop of a
    crossing handle and tunnel first); count: the K shortest; max_length: loops up to this
    length (max_relative_length: as a fraction of the bounding-box diagonal). One of the
    four is needed (None: no such limit). Also handles=True (only handles, as the CLI's
    --handles) or tunnels=True (only tunnels; by default both kinds),
    prefer="cheaper"|"cut"|"fill" (which kind goes first), method="surgery"|"volume",
    offset, surface_loops, volume_fallback, feature_ratio, max_rounds, time_limit (seconds,
    None: none; then the surface so far, and the report says it is partial), and the loops' options
    (engine: "linking" by default, as the CLI's).
    Returns (V2, F2, report): the new mesh (surgery keeps the input's vertex ids and adds
    new ones after them) and the CLI's `simplify --json` report as a dict.
    """
    V, F = _mesh_arrays(V, F)
    return _lib.simplify(V, F, dict(options, genus0=genus0, count=count,
                                    max_length=max_length, engine=engine))


def simplify_iso(volume, iso, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), inside="above",
                 genus0=False, count=None, max_length=None, engine="linking",
                 voxel_pass=True, label_map=True, **options):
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
    a, spacing, origin = _volume_args(volume, spacing, origin)
    return _lib.simplify_iso(a, float(iso), inside, spacing, origin,
                             dict(options, genus0=genus0, count=count, max_length=max_length,
                                  engine=engine, voxel_pass=voxel_pass, label_map=label_map))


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


def render(V, F=None, loops=None, width=1200, height=900, path=None, **options):
    """A picture of the surface with its loops as tubes (headless OpenGL).

    loops: a loops() or features() result, a report dict, a list of loop dicts
    ({"kind", "vertices", ...}), or None (the surface alone). Options: background ("white",
    "black", "grey", "transparent", "#rrggbb[aa]"), view (a name as the CLI's --view: "iso",
    "front", "top", "+x", ..., "auto"; or the direction towards the camera, three numbers;
    default the view that shows the most loops), tube_pixels, show_hidden.
    Returns the image, (height, width, 3) uint8 (RGB; (height, width, 4) RGBA when the
    background is not opaque); with path= also writes it as a PNG file.
    """
    if loops is None and F is not None and _is_mesh(V):  # render(mesh, loops)
        F, loops = None, F
    V, F = _mesh_arrays(V, F)
    picture = {}
    if loops is not None:
        if isinstance(loops, dict) and "features" in loops:
            picture["features"] = [{"kind": f["kind"], "faces": f["faces"]} for f in loops["features"]]
        picture["loops"] = [{k: v for k, v in l.items() if k in ("kind", "component", "vertices", "length")}
                            if isinstance(l, dict) else {"vertices": l}
                            for l in _loop_list(loops, "render")]
    kwargs = dict(options, width=width, height=height)
    if path is not None:
        kwargs["path"] = str(path)
    return _lib.render(V, F, _json.dumps(picture, default=_plain), kwargs)
