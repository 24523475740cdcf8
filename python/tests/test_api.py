"""The Python module against the CLI, meshio, the shared bad files, and itself."""

import json
import math
import struct
import subprocess
from pathlib import Path
import sys
import threading

import numpy as np
import pytest

import htloops
from conftest import BAD, BAD_KINDS, BINARY, GOOD, loop_tuples


def without_run_facts(report):
    """A report without what differs from run to run (timings, memory, huge pages)."""
    if isinstance(report, dict):
        return {k: without_run_facts(v) for k, v in report.items()
                if k not in ("timings", "peak_rss_mb", "huge_pages")}
    if isinstance(report, list):
        return [without_run_facts(v) for v in report]
    return report


@pytest.mark.parametrize("name", ["cfwen__eight.off", "igltests__TinyTorus.obj",
                                  "trimesh__fixed_top.ply", "avax__Kitten.off"])
def test_loops_equal_the_cli_report(shared, cli, name):
    mesh = GOOD / name
    c = cli(mesh)
    assert c.code == 0, c.err
    V, F = htloops.read_mesh(mesh)
    r = htloops.loops(V, F)
    assert loop_tuples(r["loops"]) == loop_tuples(c.report["loops"])
    assert [x["genus"] for x in r["components"]] == [x["genus"] for x in c.report["components"]]
    assert r["genus"] == c.report["genus"] and r["genus"] > 0
    assert r["engine"] == c.report["tool"]["engine"] == "linking"
    for l in r["loops"]:
        assert isinstance(l["vertices"], np.ndarray) and l["vertices"].dtype == np.int64
    # The report itself: the CLI's but for the run's facts and the mesh's origin.
    assert without_run_facts(r["report"])["loops"] == without_run_facts(c.report)["loops"]
    assert r["report"]["components"][0]["genus"] == c.report["components"][0]["genus"]
    # Read as the CLI reads it, the whole report is the CLI's.
    f = htloops.loops_file(mesh)
    assert without_run_facts(f["report"]) == without_run_facts(c.report)


@pytest.mark.parametrize("engine", ["hantun", "dls"])
def test_other_engines_equal_the_cli(shared, cli, engine):
    mesh = GOOD / "cfwen__eight.off"
    c = cli(mesh, "--engine", engine)
    assert c.code == 0, c.err
    r = htloops.loops(*htloops.read_mesh(mesh), engine=engine, threads=1)
    assert r["engine"] == engine
    assert loop_tuples(r["loops"]) == loop_tuples(c.report["loops"])
    assert without_run_facts(htloops.loops_file(mesh, engine=engine)["report"]) == \
        without_run_facts(c.report)


@pytest.mark.parametrize("name", ["cfwen__eight.off", "igltests__TinyTorus.obj"])
def test_a_mesh_read_by_meshio_gives_the_same_loops(shared, cli, name):
    meshio = pytest.importorskip("meshio")
    m = meshio.read(GOOD / name)
    triangles = [c.data for c in m.cells if c.type == "triangle"]
    assert len(triangles) == 1
    r = htloops.loops(m.points, triangles[0].astype(np.int32))  # any integer dtype
    c = cli(GOOD / name)
    assert loop_tuples(r["loops"]) == loop_tuples(c.report["loops"])
    assert r["genus"] == c.report["genus"]


def in_python_words(err):
    """The CLI's error line with its hint at --repair as Python spells it."""
    return err.replace("; --repair may fix this\n", "; repair=True may fix this\n")


@pytest.mark.parametrize("name", sorted(BAD_KINDS))
def test_each_bad_file_raises_its_error_kind(shared, cli, name):
    c = cli(BAD / name)
    assert c.code == htloops.ERROR_KINDS[BAD_KINDS[name]], c.err
    with pytest.raises(htloops.Error) as e:
        htloops.loops_file(BAD / name)
    assert e.value.kind == BAD_KINDS[name]
    assert e.value.exit_code == c.code
    assert isinstance(e.value, ValueError)
    # The message is the library's one line, as the CLI prints it after "htloops: ", with
    # the hint at repair where the CLI has one at --repair.
    assert "htloops: " + str(e.value) + "\n" == in_python_words(c.err)


@pytest.mark.parametrize("name", ["cfwen__eight.hole.off", "gamer__klein.off", "vhacd__crank.off",
                                  "cgal551__elk.off"])
def test_bad_meshes_as_arrays_raise_their_kind(shared, name):
    V, F = htloops.read_mesh(BAD / name)
    with pytest.raises(htloops.Error) as e:
        htloops.loops(V, F)
    assert e.value.kind == BAD_KINDS[name]


def tetrahedron():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    return V, F


def test_arrays_are_checked():
    V, F = tetrahedron()
    assert htloops.loops(V, F)["genus"] == 0
    for bad_v in (V[:, :2], V.ravel(), np.array(["a"] * 12).reshape(4, 3)):
        with pytest.raises(ValueError, match="V must"):
            htloops.loops(bad_v, F)
    for bad_f in (F[:, :2], F.astype(float), F.ravel()):
        with pytest.raises(ValueError, match="F must"):
            htloops.loops(V, bad_f)
    with pytest.raises(htloops.Error) as e:
        htloops.loops(V, F + 1)
    assert e.value.kind == "index-out-of-range" and "vertex 4" in str(e.value)
    V2 = V.copy()
    V2[1, 1] = np.nan
    with pytest.raises(htloops.Error) as e:
        htloops.loops(V2, F)
    assert e.value.kind == "non-finite"
    with pytest.raises(htloops.Error) as e:
        htloops.loops(V, np.zeros((0, 3), dtype=np.uint8))
    assert e.value.kind == "empty"
    for dtype in (np.int8, np.uint16, np.int32, np.uint64):  # any integer dtype, any layout
        assert htloops.loops(V.astype(np.float32), np.asfortranarray(F.astype(dtype)))["genus"] == 0


def test_options_are_checked():
    V, F = tetrahedron()
    with pytest.raises(TypeError, match="'thread', 'engines'"):
        htloops.loops(V, F, thread=2, engines="hantun")
    with pytest.raises(TypeError, match="threads must be an integer"):
        htloops.loops(V, F, threads="2")
    with pytest.raises(TypeError, match="shorten must be True or False"):
        htloops.loops(V, F, shorten=1)
    with pytest.raises(htloops.Error) as e:
        htloops.loops(V, F, threads=0)
    assert e.value.kind == "usage" and e.value.exit_code == 2
    with pytest.raises(htloops.Error) as e:
        htloops.loops(V, F, engine="fast")
    assert e.value.kind == "usage"
    # Left out or None: the library chooses; a given value means itself (no 0 or -1 for "none").
    assert htloops.loops(V, F, engine="hantun", tetgen_timeout=None, linking_roots=None)["genus"] == 0
    assert htloops.loops(V, F, engine="hantun", tetgen_timeout=math.inf)["genus"] == 0
    for bad in ({"tetgen_timeout": 0}, {"tetgen_timeout": -1}, {"linking_roots": 0}):
        with pytest.raises(htloops.Error) as e:
            htloops.loops(V, F, **bad)
        assert e.value.kind == "usage", bad
    with pytest.raises(TypeError, match="unexpected keyword argument 'bogus'"):
        htloops.simplify(V, F, bogus=1)
    with pytest.raises(htloops.Error, match="genus0"):
        htloops.simplify(V, F, genus0=True, count=1)
    # The library's one check of simplify's options, as the CLI's: a target is needed, and
    # a value left out is None, never -1 or 0.
    for bad in ({}, {"count": None}, {"genus0": True, "time_limit": 0},
                {"genus0": True, "offset": 0.5}, {"count": -1}):
        with pytest.raises(htloops.Error) as e:
            htloops.simplify(V, F, **bad)
        assert e.value.kind == "usage", bad
    V2, F2, report = htloops.simplify(V, F, count=1, max_length=None, time_limit=None)
    assert len(F2) == len(F) and report["removed"] == []   # a tetrahedron has no loop


def test_options_reach_the_library(shared):
    V, F = htloops.read_mesh(GOOD / "cfwen__eight.off")
    short = htloops.loops(V, F, engine="hantun")
    raw = htloops.loops(V, F, engine="hantun", shorten=False, geodesic_order=False,
                        first_surface_loop=False)
    total = lambda r: sum(l["length"] for l in r["loops"])
    assert total(raw) > total(short)
    lines = []
    htloops.loops(V, F, engine="hantun", progress=lines.append, name="eight")
    assert lines and all(isinstance(s, str) for s in lines)


def test_a_callback_error_is_raised_after_the_call(shared):
    V, F = htloops.read_mesh(GOOD / "cfwen__eight.off")

    def progress(line):
        raise KeyError("stop")

    with pytest.raises(KeyError, match="stop"):
        htloops.loops(V, F, engine="hantun", progress=progress)


def test_classify(shared):
    V, F = htloops.read_mesh(GOOD / "cfwen__eight.off")
    r = htloops.loops(V, F)
    triangle = F[0]  # the boundary of a face bounds on the surface
    for engine in ("hantun", "linking"):
        c = htloops.classify(V, F, r["loops"] + [triangle], engine=engine)
        assert [x["kind"] for x in c] == [l["kind"] for l in r["loops"]] + ["neither"]
        assert [x["trivial"] for x in c] == [False] * len(r["loops"]) + [True]
        assert all(x["component"] == 0 for x in c)
    assert [x["kind"] for x in htloops.classify(V, F, r)] == [l["kind"] for l in r["loops"]]
    with pytest.raises(htloops.Error) as e:
        htloops.classify(V, F, [[0, 500]])  # not joined by an edge
    assert e.value.kind == "malformed"


def test_features(shared):
    V, F = htloops.read_mesh(GOOD / "cfwen__eight.off")
    r = htloops.features(V, F, ratio=1.2)
    assert len(r["features"]) == len(r["loops"]) == 4
    label = r["face_label"]
    assert label.shape == (len(F),)
    for i, (f, l) in enumerate(zip(r["features"], r["loops"])):
        assert f["kind"] == l["kind"] and f["loop"] == i
        assert len(f["faces"]) > 0 and f["area"] > 0
        # Overlapping features: a face is labelled with the feature of the nearest loop.
        assert set(np.flatnonzero(label == i)) <= set(f["faces"].tolist())
    covered = set().union(*(f["faces"].tolist() for f in r["features"]))
    assert covered == set(np.flatnonzero(label >= 0))
    report = r["report"]  # the CLI's `features --json`
    assert [f["faces"] for f in report["features"]] == [f["faces"].tolist() for f in r["features"]]
    assert report["ratio"] == 1.2 and report["tool"]["engine"] == "linking"
    wider = htloops.features(V, F, ratio=2.0)
    assert (wider["face_label"] >= 0).sum() > (label >= 0).sum()


@pytest.mark.parametrize("name", ["cfwen__eight.off", "igltests__TinyTorus.obj"])
def test_simplify_to_genus_0(shared, name):
    V, F = htloops.read_mesh(GOOD / name)
    genus = htloops.loops(V, F)["genus"]
    V2, F2, report = htloops.simplify(V, F, genus0=True)
    assert V2.shape[1] == 3 and F2.shape[1] == 3 and len(F2) > len(F)
    # Surgery keeps the input's vertex ids; only the vertices of cut loops move (towards
    # their side's faces).
    moved = (V2[:len(V)] != V).any(axis=1).sum()
    assert 0 < moved <= sum(r["loop_vertices"] for r in report["removed"])
    assert htloops.loops(V2, F2)["genus"] == 0
    assert sum(report["input"]["genus"]) == genus
    assert report["output"]["genus"] == [0]
    assert len(report["removed"]) == genus
    assert report["tool"]["name"] == "htloops"


def test_simplify_count_one(shared):
    V, F = htloops.read_mesh(GOOD / "cfwen__eight.off")
    V2, F2, report = htloops.simplify(V, F, count=1, engine="linking")
    assert htloops.loops(V2, F2)["genus"] == 1
    assert len(report["removed"]) == 1 and report["tool"]["engine"] == "linking"


def png_size(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])
    return width, height


def test_render(shared, tmp_path):
    V, F = htloops.read_mesh(GOOD / "cfwen__eight.off")
    r = htloops.loops(V, F)
    image = htloops.render(V, F, r, width=320, height=240)
    assert image.shape == (240, 320, 3) and image.dtype == np.uint8
    rgb = image.reshape(-1, 3).astype(int)
    greenish = (rgb[:, 1] > rgb[:, 0] + 60) & (rgb[:, 1] > rgb[:, 2] + 60)  # handles
    reddish = (rgb[:, 0] > rgb[:, 1] + 60) & (rgb[:, 0] > rgb[:, 2] + 60)  # tunnels
    assert greenish.sum() > 50 and reddish.sum() > 50
    plain = htloops.render(V, F, None, width=320, height=240)
    p = plain.reshape(-1, 3).astype(int)
    assert not ((p[:, 1] > p[:, 0] + 60) & (p[:, 1] > p[:, 2] + 60)).any()
    assert (plain != 255).any()  # the surface is there
    path = tmp_path / "eight.png"
    rgba = htloops.render(V, F, r["report"], width=200, height=100, path=path, background="transparent")
    assert rgba.shape == (100, 200, 4) and (rgba[..., 3] == 0).any()
    assert png_size(path.read_bytes()) == (200, 100)
    with pytest.raises(htloops.Error) as e:
        htloops.render(V, F, r, path=tmp_path / "eight.jpg")
    assert e.value.kind == "output"
    feats = htloops.features(V, F)
    assert htloops.render(V, F, feats, width=64, height=48).shape == (48, 64, 3)


def test_loops_iso_of_a_voxel_torus():
    n = 40
    x, y, z = np.meshgrid(*(np.arange(n) - (n - 1) / 2,) * 3, indexing="ij")
    torus = (np.hypot(x, y) - 11) ** 2 + z ** 2 < 5 ** 2
    r = htloops.loops_iso(torus.astype(np.uint8), 0.5, spacing=(0.5, 0.5, 0.5), origin=(1, 2, 3))
    assert r["genus"] == 1
    assert sorted(l["kind"] for l in r["loops"]) == ["handle", "tunnel"]
    V, F = r["surface"]
    assert V.min(axis=0)[0] >= 1 and V.max(axis=0)[0] <= 1 + 0.5 * (n - 1)
    assert htloops.loops(V, F)["genus"] == 1
    with pytest.raises(htloops.Error) as e:
        htloops.loops_iso(np.zeros((4, 4, 4)), 0.5)
    assert e.value.kind == "empty"


def two_tori_and_a_ball():
    """A 0/1 mask: a thin torus and a thick one (the voxel pass cuts the thin one and leaves
    the thick one to surgery) and a ball; i fastest, as the files store it."""
    x, y, z = np.meshgrid(np.arange(62), np.arange(41), np.arange(16), indexing="ij")
    thin = (np.hypot(x - 9, y - 20) - 5.5) ** 2 + (z - 7.5) ** 2 < 2.3 ** 2
    thick = (np.hypot(x - 38.5, y - 20) - 13) ** 2 + (z - 7.5) ** 2 < 6.2 ** 2
    ball = (x - 57) ** 2 + (y - 5) ** 2 + (z - 7.5) ** 2 < 3 ** 2
    return (thin | thick | ball).astype(np.uint8)


def write_nrrd(path, volume, spacing, origin):
    """A raw little-endian float64 NRRD of `volume` (i fastest)."""
    header = ("NRRD0004\ntype: double\ndimension: 3\nsizes: %d %d %d\nencoding: raw\n"
              "endian: little\nspace: left-posterior-superior\n"
              "space directions: (%r,0,0) (0,%r,0) (0,0,%r)\nspace origin: (%r,%r,%r)\n\n"
              % (volume.shape + tuple(spacing) + tuple(origin)))
    data = np.asarray(volume, dtype="<f8").tobytes(order="F")
    Path(path).write_bytes(header.encode() + data)


def test_simplify_iso_gives_the_cli_mesh_report_and_label_map(tmp_path):
    mask = two_tori_and_a_ball()
    spacing, origin = (0.5, 0.75, 1.25), (10.0, -3.0, 2.0)
    V, F, report, fixed = htloops.simplify_iso(mask, 0.5, spacing=spacing, origin=origin, genus0=True)
    # The pass cut the thin torus, surgery the thick one.
    vp = report["voxel_pass"]
    assert sorted(vp["genus_before"]) == [0, 1, 1] and vp["cuts"] + vp["fills"] == 1
    assert len(report["removed"]) == 1 and report["output"]["genus"] == [0, 0, 0]
    assert htloops.loops(V, F)["genus"] == 0
    # The label map: the mask's grid, 0/1, changed in exactly the reported points, and its
    # iso-surface has the simplified topology.
    assert fixed.shape == mask.shape and set(np.unique(fixed)) <= {0.0, 1.0}
    flipped = (vp["flipped_to_outside"] + vp["flipped_to_inside"] +
               report["volume"]["flipped_to_outside"] + report["volume"]["flipped_to_inside"])
    assert 0 < (fixed != mask).sum() == flipped < mask.size // 20
    again = htloops.loops_iso(fixed, 0.5, spacing=spacing, origin=origin)
    assert again["genus"] == 0 and len(again["components"]) == 3
    # The CLI on the same volume: the same mesh and the same removals.
    if not BINARY.exists():
        pytest.skip(f"no htloops binary at {BINARY} (set HTLOOPS_BINARY)")
    write_nrrd(tmp_path / "mask.nrrd", mask, spacing, origin)
    p = subprocess.run([str(BINARY), "simplify", "-q", str(tmp_path / "mask.nrrd"), "--iso", "0.5",
                        "--genus0", "-o", str(tmp_path / "out.ply"), "--json", str(tmp_path / "r.json")],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    cli = json.loads((tmp_path / "r.json").read_text())
    V2, F2 = htloops.read_mesh(tmp_path / "out.ply")
    assert np.array_equal(F, F2) and np.allclose(V, V2, rtol=0, atol=1e-6)
    assert cli["voxel_pass"]["flipped_to_outside"] == vp["flipped_to_outside"]
    assert cli["voxel_pass"]["flipped_to_inside"] == vp["flipped_to_inside"]
    assert [r["loop_length"] for r in cli["removed"]] == [r["loop_length"] for r in report["removed"]]


def test_simplify_iso_options():
    mask = two_tori_and_a_ball()
    V, F, report, fixed = htloops.simplify_iso(mask, 0.5, genus0=True, voxel_pass=False, label_map=False)
    assert fixed is None and report["voxel_pass"] is None and report["volume"] is None
    assert len(report["removed"]) == 2 and report["output"]["genus"] == [0, 0, 0]
    _, _, one, fixed = htloops.simplify_iso(mask, 0.5, count=1)
    assert one["voxel_pass"]["cuts"] + one["voxel_pass"]["fills"] == 1 and one["removed"] == []
    assert htloops.loops_iso(fixed, 0.5)["genus"] == 1
    with pytest.raises(htloops.Error) as e:
        htloops.simplify_iso(mask, 0.5, genus0=True, prefer="smaller")
    assert e.value.kind == "usage" and "simplify_iso(): prefer" in str(e.value)
    with pytest.raises(TypeError):
        htloops.simplify_iso(mask, 0.5, genus0=True, write_volume="x.nii.gz")
    with pytest.raises(htloops.Error) as e:
        htloops.simplify_iso(np.zeros((4, 4, 4)), 0.5, genus0=True)
    assert e.value.kind == "empty"


def test_simplify_prefer_fill_closes_the_casting_holes(shared):
    V, F = htloops.read_mesh(GOOD / "vhacd__casting.off")
    _, _, report = htloops.simplify(V, F, genus0=True, prefer="fill", time_limit=600)
    assert len(report["removed"]) == 9 and {r["kind"] for r in report["removed"]} == {"tunnel"}


def test_the_gil_is_released_while_computing(shared):
    """With a switch interval far longer than the test, a thread waiting for the GIL gets it
    only when the running thread lets it go: the main thread can run while the other is in
    loops() only if loops() released the GIL."""
    V, F = htloops.read_mesh(GOOD / "avax__Kitten.off")
    entered = threading.Event()
    seen = {}
    main_ran = []

    def work():
        entered.set()  # wakes the main thread, which must wait for the GIL
        r = htloops.loops(V, F, engine="hantun", threads=1)
        seen["main ran during loops()"] = bool(main_ran)
        seen["genus"] = r["genus"]

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        t = threading.Thread(target=work)
        t.start()
        entered.wait()
        main_ran.append(True)
        t.join()
    finally:
        sys.setswitchinterval(interval)
    assert seen == {"main ran during loops()": True, "genus": 1}


def test_two_threads_compute_at_once(shared):
    V, F = htloops.read_mesh(GOOD / "cfwen__eight.off")
    alone = loop_tuples(htloops.loops(V, F)["loops"])
    results = [None, None]

    def work(i):
        results[i] = loop_tuples(htloops.loops(V, F)["loops"])

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == [alone, alone]


def test_error_pickles_with_its_kind():
    import pickle
    e = pickle.loads(pickle.dumps(htloops.Error("x: not closed", "boundary", 8)))
    assert (str(e), e.kind, e.exit_code) == ("x: not closed", "boundary", 8)


def test_version():
    assert htloops.__version__.count(".") == 2


def test_simplify_words_mean_what_the_cli_says(shared):
    """handles=True / tunnels=True mean "only this kind", as --handles / --tunnels; an
    engine that cannot run there is refused, as the CLI refuses it."""
    V, F = htloops.read_mesh(GOOD / "cfwen__eight.off")   # genus 2
    for only, kind in (({"tunnels": True}, "tunnel"), ({"handles": True}, "handle"),
                       ({"handles": False}, "tunnel")):
        _, _, report = htloops.simplify(V, F, count=2, **only)
        assert [r["kind"] for r in report["removed"]] == [kind, kind], only
    _, _, both = htloops.simplify(V, F, count=4, handles=True, tunnels=True)
    assert len(both["removed"]) >= 2
    with pytest.raises(htloops.Error, match="leave nothing"):
        htloops.simplify(V, F, count=1, handles=False, tunnels=False)
    for call in (lambda: htloops.simplify(V, F, genus0=True, engine="dls"),
                 lambda: htloops.features(V, F, engine="dls")):
        with pytest.raises(htloops.Error, match="dls engine") as e:
            call()
        assert e.value.kind == "usage"


def test_mesh_objects_and_plain_results(shared):
    """A (V, F) pair, a meshio Mesh, a trimesh-like and a PyMeshLab-like object are meshes
    too; to_json turns a result into plain values that json.dumps takes and == compares."""
    import meshio
    path = GOOD / "cfwen__eight.off"
    V, F = htloops.read_mesh(path)
    plain = htloops.to_json(htloops.loops(V, F)["loops"])

    class TrimeshLike:
        vertices, faces = V, F

    class PyMeshLabLike:
        def vertex_matrix(self):
            return V

        def face_matrix(self):
            return F

    for mesh in ((V, F), meshio.read(path), TrimeshLike(), PyMeshLabLike()):
        r = htloops.loops(mesh)
        assert htloops.to_json(r["loops"]) == plain, type(mesh).__name__
    json.dumps(htloops.to_json(htloops.loops(V, F)))   # every part plain
    assert len(htloops.classify((V, F), plain)) == 4
    assert htloops.simplify((V, F), count=1)[2]["removed"]
    line = meshio.Mesh(V, [("line", np.array([[0, 1]]))])
    with pytest.raises(htloops.Error, match="no triangle cells"):
        htloops.loops(line)
    with pytest.raises(htloops.Error, match="give V and F"):
        htloops.loops(V)


def test_array_messages_name_the_arrays_once():
    V, F = tetrahedron()
    with pytest.raises(htloops.Error) as e:
        htloops.loops(V, F[:3])
    assert str(e.value).startswith("(V, F): mesh is not closed: 3 boundary edge(s)")
    big = np.vstack([F[:3], [1, 2, 2 ** 63]]).astype(np.uint64)
    with pytest.raises(htloops.Error) as e:
        htloops.loops(V, big)
    assert str(e.value) == "(V, F): face 3 refers to vertex 9223372036854775808 of 4"
    assert e.value.kind == "index-out-of-range"


def test_classify_takes_the_clis_engine_words(shared):
    V, F = htloops.read_mesh(GOOD / "cfwen__eight.off")
    r = htloops.loops(V, F)
    kinds = [c["kind"] for c in htloops.classify(V, F, r, engine="hantun")]
    assert kinds == [l["kind"] for l in r["loops"]]
    assert [c["kind"] for c in htloops.classify(V, F, r, engine="exact")] == kinds
    assert [c["kind"] for c in htloops.classify(V, F, r, engine="linking")] == kinds


def test_warnings_go_through_pythons_warnings_module(shared):
    path = GOOD.parent / "tricky" / "gamer__complex-myocardial-surfacemesh.off"   # re-wound
    with pytest.warns(htloops.HtloopsWarning, match="reoriented|orient"):
        r = htloops.loops_file(path)
    assert r["warnings"]


def test_render_takes_the_clis_view_names(shared):
    V, F = htloops.read_mesh(GOOD / "cfwen__eight.off")
    r = htloops.loops(V, F)
    iso = htloops.render(V, F, r, width=80, height=60, view="iso")
    assert np.array_equal(iso, htloops.render(V, F, r, width=80, height=60, view=(1, 1, 1)))
    assert not np.array_equal(iso, htloops.render(V, F, r, width=80, height=60, view="top"))
    with pytest.raises(htloops.Error) as e:
        htloops.render(V, F, r, width=80, height=60, view="sideways")
    assert e.value.kind == "usage"
