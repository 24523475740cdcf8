"""What the CLI does, Python does too, with the same result: repair, min_faces/min_genus, the
loop writers and the viewer, features of given loops, classify with dls, render's kinds."""

import json
import subprocess

import numpy as np
import pytest

import htloops
from conftest import BAD, BINARY, GOOD, loop_tuples, run_cli

EIGHT = GOOD / "cfwen__eight.off"
HOLE = BAD / "cfwen__eight.hole.off"


def run(*args):
    c = subprocess.run([str(BINARY), *map(str, args)], capture_output=True, text=True)
    assert c.returncode == 0, c.stderr
    return c


def test_repair_true_answers_what_the_cli_answers_with_repair(shared, tmp_path):
    V, F = htloops.read_mesh(HOLE)
    with pytest.raises(htloops.Error, match=r"; repair=True may fix this$") as e:
        htloops.loops(V, F)
    assert e.value.kind == "boundary"
    with pytest.warns(htloops.HtloopsWarning, match="repair: "):
        r = htloops.loops_file(HOLE, repair=True)
    cli = run_cli(HOLE, tmp_path, "--repair")
    assert r["report"]["repair"] == cli.report["repair"]
    assert loop_tuples(r["loops"]) == loop_tuples(cli.report["loops"])
    # the loops walk on the repaired mesh, which the result holds as the CLI's --write-surface
    run("loops", HOLE, "--repair", "-q", "--write-surface", tmp_path / "s.off")
    Vs, Fs = htloops.read_mesh(tmp_path / "s.off")
    assert np.array_equal(r["surface"][1], Fs) and np.allclose(r["surface"][0], Vs)
    # what repair leaves says how to get further, in Python's words
    with pytest.raises(htloops.Error, match=r"more than max_hole_edges=0\)$"):
        htloops.loops(V, F, repair=True, max_hole_edges=0)


def test_repair_alone_is_the_cli_repair(shared, tmp_path):
    V, F = htloops.read_mesh(HOLE)
    V2, F2, report = htloops.repair(V, F)
    run("repair", HOLE, "-o", tmp_path / "r.ply", "--json", tmp_path / "r.json", "-q")
    cli = json.loads((tmp_path / "r.json").read_text())
    assert report["repair"] == cli["repair"] and report["output"] == {
        k: cli["output"][k] for k in ("vertices", "triangles", "components", "genus")}
    Vc, Fc = htloops.read_mesh(tmp_path / "r.ply")
    assert np.array_equal(F2, Fc) and np.allclose(V2, Vc)
    assert htloops.loops(V2, F2)["genus"] == 2


def test_repair_in_every_function_that_reads_a_mesh(shared):
    V, F = htloops.read_mesh(HOLE)
    assert htloops.features(V, F, repair=True)["report"]["repair"]["holes_filled"] == 1
    V2, F2, report = htloops.simplify(V, F, genus0=True, repair=True)
    assert report["repair"]["holes_filled"] == 1 and report["output"]["genus"] == [0]
    r = htloops.loops(V, F, repair=True)
    assert [c["kind"] for c in htloops.classify(V, F, r, repair=True)] == [l["kind"] for l in r["loops"]]


def test_min_genus_and_min_faces_leave_components_out_as_the_cli(shared, tmp_path):
    mesh = GOOD / "cgal551__cheese.off"
    for args, kw in (([], {}), (["--min-genus", "3"], {"min_genus": 3}),
                     (["--min-faces", "100000"], {"min_faces": 100000})):
        cli = run_cli(mesh, tmp_path, *args)
        r = htloops.loops_file(mesh, **kw)
        assert r["report"].get("reported") == cli.report.get("reported")
        assert r["genus"] == cli.report["genus"]  # the surface's, left-out components too
        assert [c["id"] for c in r["components"]] == [c["id"] for c in cli.report["components"]]
        assert loop_tuples(r["loops"]) == loop_tuples(cli.report["loops"])
    assert htloops.loops_file(mesh, min_faces=100000)["loops"] == []


@pytest.mark.parametrize("ext,flag", [("obj", "--polyline"), ("vtp", "--vtp"), ("mrk.json", "--mrk-json")])
def test_write_loops_writes_the_cli_files_byte_for_byte(shared, tmp_path, ext, flag):
    V, F = htloops.read_mesh(EIGHT)
    r = htloops.loops(V, F)
    htloops.write_loops(tmp_path / f"py.{ext}", V, F, r)
    run("loops", EIGHT, "-q", flag, tmp_path / f"cli.{ext}")
    assert (tmp_path / f"py.{ext}").read_bytes() == (tmp_path / f"cli.{ext}").read_bytes()
    # from the report too, and refused for a name that says another format
    htloops.write_loops(tmp_path / f"report.{ext}", V, F, r["report"])
    assert (tmp_path / f"report.{ext}").read_bytes() == (tmp_path / f"cli.{ext}").read_bytes()


def test_write_loops_checks_the_loops_and_the_name(shared, tmp_path):
    V, F = htloops.read_mesh(EIGHT)
    r = htloops.loops(V, F)
    with pytest.raises(htloops.Error, match="write_loops writes .obj, .vtp or .mrk.json"):
        htloops.write_loops(tmp_path / "x.json", V, F, r)
    broken = [dict(r["loops"][0], vertices=r["loops"][0]["vertices"][::2])]
    with pytest.raises(htloops.Error, match="not joined by a mesh edge") as e:
        htloops.write_loops(tmp_path / "x.obj", V, F, broken)
    assert e.value.kind == "malformed"
    assert not (tmp_path / "x.obj").exists()


def test_write_viewer_writes_the_page_of_htloops_view(shared, tmp_path):
    V, F = htloops.read_mesh(EIGHT)
    r = htloops.loops(V, F)
    try:
        htloops.write_viewer(tmp_path / "py.html", V, F, r, title=EIGHT.name)
    except htloops.Error as e:
        pytest.skip(f"no pictures in this build: {e}")
    (tmp_path / "r.json").write_text(json.dumps(r["report"]))
    run("view", EIGHT, "--report", tmp_path / "r.json", "-o", tmp_path / "cli.html", "-q")
    assert (tmp_path / "py.html").read_bytes() == (tmp_path / "cli.html").read_bytes()


def test_write_mesh_writes_what_the_cli_reads_back(shared, tmp_path):
    V, F = htloops.read_mesh(EIGHT)
    for ext in ("ply", "off", "obj", "stl"):
        htloops.write_mesh(tmp_path / f"m.{ext}", V, F)
        assert htloops.loops_file(tmp_path / f"m.{ext}")["genus"] == 2
    with pytest.raises(htloops.Error, match="unknown mesh format"):
        htloops.write_mesh(tmp_path / "m.vtk", V, F)


def test_features_of_given_loops_are_the_cli_features_of_a_report(shared, tmp_path):
    V, F = htloops.read_mesh(EIGHT)
    r = htloops.loops(V, F, engine="hantun")
    f = htloops.features(V, F, loops=r)
    (tmp_path / "r.json").write_text(json.dumps(r["report"]))
    run("features", EIGHT, "--report", tmp_path / "r.json", "-o", tmp_path / "f.ply",
        "--json", tmp_path / "f.json", "-q")
    cli = json.loads((tmp_path / "f.json").read_text())
    assert htloops.to_json(f["report"]["features"]) == cli["features"]
    # the loops are the given ones, not the default engine's
    assert loop_tuples(f["loops"]) == loop_tuples(r["loops"])
    assert htloops.to_json(htloops.features(V, F, r)["features"]) == htloops.to_json(f["features"])
    with pytest.raises(htloops.Error, match="kind"):
        htloops.features(V, F, loops=[{"kind": "knot", "vertices": r["loops"][0]["vertices"]}])


def test_classify_with_dls_is_the_cli_classify_engine_dls(shared, tmp_path):
    V, F = htloops.read_mesh(EIGHT)
    r = htloops.loops(V, F)
    (tmp_path / "r.json").write_text(json.dumps(r["report"]))
    run("classify", EIGHT, tmp_path / "r.json", "--engine", "dls", "--json", tmp_path / "c.json", "-q")
    cli = json.loads((tmp_path / "c.json").read_text())["loops"]
    py = htloops.classify(V, F, r, engine="dls")
    assert [(c["kind"], c["kind_mod2"], c["component"], c["inside_linking"], c["outside_linking"]) for c in py] == \
        [(c["kind"], c["kind_mod2"], c["component"], c["linking"]["inside"], c["linking"]["outside"]) for c in cli]
    assert [c["kind"] for c in py] == [l["kind"] for l in r["loops"]]


def test_render_kinds_is_the_cli_loops_option(shared, tmp_path):
    V, F = htloops.read_mesh(EIGHT)
    r = htloops.loops(V, F)
    try:
        py = htloops.render(V, F, r, kinds="tunnels", width=160, height=120, path=tmp_path / "py.png")
    except htloops.Error as e:
        pytest.skip(f"no pictures in this build: {e}")
    (tmp_path / "r.json").write_text(json.dumps(r["report"]))
    run("render", EIGHT, "--report", tmp_path / "r.json", "--loops", "tunnels", "--size", "160x120",
        "-o", tmp_path / "cli.png", "-q")
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    assert not (py == htloops.render(V, F, r, width=160, height=120)).all()
    with pytest.raises(htloops.Error, match="kinds must be"):
        htloops.render(V, F, r, kinds="knots")


def test_repair_by_voxels_is_the_clis(shared, tmp_path):
    """repair_method='voxel' (as --repair-method voxel): overlapping tori become their union,
    the same surface and report as the CLI's."""
    import sys
    from conftest import REPO
    mesh = tmp_path / "tori.off"
    genus = subprocess.run([sys.executable, str(REPO / "tests" / "cli" / "make_overlapping_solids.py"),
                            "overlapping-tori", str(mesh)], capture_output=True, text=True, check=True).stdout
    r = htloops.loops_file(mesh, repair_method="voxel", voxel_size=0.08)
    assert r["genus"] == int(genus) == 2 and len(r["components"]) == 1
    cli = run_cli(mesh, tmp_path, "--repair-method", "voxel", "--voxel-size", "0.08")
    assert r["report"]["repair"] == cli.report["repair"]
    assert r["report"]["repair"]["method"] == "voxel"
    assert loop_tuples(r["loops"]) == loop_tuples(cli.report["loops"])
    V2, F2, report = htloops.repair(*htloops.read_mesh(mesh), repair_method="voxel", voxel_size=0.08)
    assert report["output"]["genus"] == 2 and np.array_equal(F2, r["surface"][1])
    with pytest.raises(htloops.Error, match="repair_method must be"):
        htloops.loops_file(mesh, repair_method="melt")
