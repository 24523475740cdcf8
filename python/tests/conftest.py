"""Shared fixtures: the shared data, the CLI binary to compare with, a scratch folder.

Run by CTest (python.pytest, with PYTHONPATH=<build>/python, HTLOOPS_BINARY and
HTLOOPS_SHARED_DIR set), or by hand against an installed module:
    HTLOOPS_BINARY=build/htloops /usr/bin/python3 -m pytest python/tests
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
SHARED = Path(os.environ.get("HTLOOPS_SHARED_DIR", REPO.parent / "shared")).resolve()
BINARY = Path(os.environ.get("HTLOOPS_BINARY", REPO / "build" / "htloops"))

GOOD = SHARED / "data" / "good"
BAD = SHARED / "data" / "bad"

# The shared bad files and what they are (as tests/cli/cli_test.cpp's SharedBad cases).
BAD_KINDS = {
    "cfwen__eight.hole.off": "boundary",
    "vhacd__crank.off": "degenerate-faces",
    "gamer__klein.off": "non-orientable",
    "gamer__projective.off": "malformed",
    "cgal551__elk.off": "self-intersection",
    "index_out_of_range.off": "index-out-of-range",
    "nan_coordinate.off": "non-finite",
    "empty.off": "empty",
    "truncated.off": "malformed",
    "truncated_binary.ply": "malformed",
}

# The small meshes of good/ (under 30k faces), for the batch test.
SMALL_GOOD = ["igltests__TinyTorus.obj", "cfwen__eight.off", "avax__Kitten.off",
              "trimesh__fixed_top.ply", "igltut__fertility.off", "vhacd__casting.off",
              "cgal551__knot2.off", "cgal551__cheese.off", "cgal551__turbine.off",
              "c3dtm__rocker-arm.obj"]


@pytest.fixture(scope="session")
def shared():
    if not GOOD.is_dir():
        pytest.skip(f"no shared data at {SHARED}")
    return SHARED


class CliRun:
    def __init__(self, code, report, err):
        self.code, self.report, self.err = code, report, err


def run_cli(mesh, out_dir, *args):
    """`htloops loops -q MESH --json OUT [args]`: exit code, report (or None), stderr."""
    if not BINARY.exists():
        pytest.skip(f"no htloops binary at {BINARY} (set HTLOOPS_BINARY)")
    out = Path(out_dir) / (Path(mesh).name + ".cli.json")
    if out.exists():
        out.unlink()
    p = subprocess.run([str(BINARY), "loops", "-q", str(mesh), "--json", str(out), *args],
                       capture_output=True, text=True)
    report = json.loads(out.read_text()) if out.exists() else None
    return CliRun(p.returncode, report, p.stderr)


@pytest.fixture
def cli(tmp_path):
    return lambda mesh, *args: run_cli(mesh, tmp_path, *args)


def loop_tuples(loops):
    """Loops as comparable tuples (kind, component, vertex ids, length)."""
    return [(l["kind"], l["component"], [int(v) for v in l["vertices"]], l["length"]) for l in loops]
