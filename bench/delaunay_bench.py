#!/usr/bin/python3
"""Benchmark: the Delaunay path against the TetGen path on a Delaunay surface (issue 4).

usage: bench/delaunay_bench.py [--htloops build/htloops] [--gen build/gen_delaunay_surface]
                               [--shape genus3] [--cells 178] [--paths delaunay,tetgen]
                               [--out DIR] [--referee] [-- extra htloops options]

Generates a surface that is a subcomplex of a 3D Delaunay triangulation, of known genus
(tools/gen_delaunay_surface.cpp; about 100k faces for genus3 at 178 cells), runs
`htloops loops MESH --json --volume-complex PATH` once per path and prints one markdown
table, a column per path: seconds per stage (read, validate, then the per-component stages
summed over components; volume-delaunay-test is the Delaunay test's share of volume) and
total, the volume method, tets in K, peak memory (htloops and
its TetGen children), loop counts, and with --referee the verdict of
../shared/tools/verify_loops.py. Not a test: nothing here asserts.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import bench_common  # noqa: E402 (beside this script)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
STAGES = ["surface", "volume", "volume-delaunay-test", "skeleton", "geodesic", "pair-inside", "pair-outside", "walks"]


def run_path(a, mesh, path):
    report = "%s.%s.json" % (mesh, path)
    try:
        j, stages, wall = bench_common.run_report(
            [a.htloops, "loops", mesh, "--json", report, "--volume-complex", path, "-q"] + a.extra,
            report)
    except RuntimeError as e:
        return {"error": str(e)}
    t = j["timings"]
    rows = {"read": t.get("read", 0), "validate": t.get("validate", 0)}
    for k in STAGES:
        rows[k] = stages.get(k, 0.0)
    rows["total (htloops)"] = t["total"]
    rows["wall clock (process)"] = wall
    vols = [c["volume"] for c in j["components"] if "volume" in c]
    res = {"rows": rows, "json": j,
           "method": ", ".join(sorted({v["method"] for v in vols})),
           "tets": sum(v["tets"] for v in vols), "peak": j.get("peak_rss_mb", 0),
           "loops": "%d handles, %d tunnels" % (sum(c["handles"] for c in j["components"]),
                                                sum(c["tunnels"] for c in j["components"]))}
    if a.referee:
        res["referee"], res["referee_ok"] = bench_common.referee(mesh, report)
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--htloops", default=os.path.join(ROOT, "build", "htloops"))
    ap.add_argument("--gen", default=os.path.join(ROOT, "build", "gen_delaunay_surface"))
    ap.add_argument("--shape", default="genus3", help="torus, genus3 or two_tori")
    ap.add_argument("--cells", type=int, default=178)
    ap.add_argument("--paths", default="delaunay,tetgen")
    ap.add_argument("--out", default=None)
    ap.add_argument("--referee", action="store_true")
    ap.add_argument("extra", nargs="*")
    a = ap.parse_args()
    out = a.out or tempfile.mkdtemp(prefix="delaunay_bench_")
    os.makedirs(out, exist_ok=True)
    mesh = os.path.join(out, "%s_%d.ply" % (a.shape, a.cells))
    t0 = time.time()
    g = subprocess.run([a.gen, a.shape, str(a.cells), mesh], capture_output=True, text=True)
    print("%s (generated in %.1f s)" % ((g.stdout + g.stderr).strip(), time.time() - t0))
    if g.returncode != 0:
        return 1
    paths = a.paths.split(",")
    res = {}
    for p in paths:
        res[p] = run_path(a, mesh, p)
        if "error" in res[p]:
            print(p + ": " + res[p]["error"])
            return 1
    j = res[paths[0]]["json"]
    print("surface: %d vertices, %d triangles, %d components, genus %d"
          % (j["mesh"]["vertices"], j["mesh"]["triangles"], len(j["components"]), j["genus"]))
    print("| --volume-complex | " + " | ".join(paths) + " |")
    print("|---|" + "---:|" * len(paths))
    print("| volume method | " + " | ".join(res[p]["method"] for p in paths) + " |")
    for name in res[paths[0]]["rows"]:
        print("| %s (s) | " % name + " | ".join("%.2f" % res[p]["rows"][name] for p in paths) + " |")
    print("| tets in K | " + " | ".join("%d" % res[p]["tets"] for p in paths) + " |")
    print("| peak memory (MB) | " + " | ".join("%.0f" % res[p]["peak"] for p in paths) + " |")
    print("| loops | " + " | ".join(res[p]["loops"] for p in paths) + " |")
    if a.referee:
        print("| referee | " + " | ".join(res[p]["referee"] for p in paths) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
