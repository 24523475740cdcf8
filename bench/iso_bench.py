#!/usr/bin/python3
"""Benchmark: htloops on the iso-surface of a synthetic scalar volume (issue 4).

usage: bench/iso_bench.py [--htloops build/htloops] [--n 256] [--holes 5] [--balls 40]
                          [--paths grid,tetgen] [--out DIR] [--referee] [--check]
                          [-- extra htloops options]

Builds an n^3 float32 volume (written as NRRD with a hand-written header): a slab with
holes x holes round holes (genus holes^2, 25 by default) plus `balls` tiny balls of 1 to 3
voxels radius (genus 0 each), runs `htloops loops VOLUME --iso 0 --json --write-surface`
once per volume-complex path (--paths, default grid) and prints one table, a column per
path: the surface size, genus per component (the known values next to
them), seconds per stage (volume read, iso-surface, validate, then per-component stages
summed over components) and total, peak memory (htloops and its TetGen children), and with
--referee the verdict of ../shared/tools/verify_loops.py on the written surface. Not a
test: nothing here asserts, but the genus is compared with the known one.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import bench_common  # noqa: E402 (beside this script)

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def make_volume(n, holes, balls, seed=4):
    """Values > 0 inside. World coordinates are voxel indices (spacing 1)."""
    ax = np.arange(n, dtype=np.float32)
    x = ax[:, None, None]
    y = ax[None, :, None]
    z = ax[None, None, :]
    lo, hi = 0.12 * n, 0.88 * n         # slab extent in x and y
    zc, half = 0.3 * n, 0.06 * n        # slab mid-plane and half thickness
    f = np.minimum(np.minimum(x - lo, hi - x), np.minimum(y - lo, hi - y))
    f = np.minimum(f, half - np.abs(z - zc))
    pitch = (hi - lo) / holes
    rh = 0.3 * pitch
    cx = lo + pitch * (np.arange(holes) + 0.5)
    d2 = np.full((n, n, 1), np.inf, dtype=np.float32)
    for a in cx:
        for b in cx:
            d2 = np.minimum(d2, (x - a) ** 2 + (y - b) ** 2)
    f = np.minimum(f, np.sqrt(d2) - rh)
    # Tiny balls above the slab, on a jittered grid so that they never touch.
    rng = np.random.default_rng(seed)
    side = int(np.ceil(np.sqrt(balls)))
    step = (hi - lo) / side
    k = 0
    for i in range(side):
        for j in range(side):
            if k == balls:
                break
            r = rng.uniform(1.0, 3.0)
            c = (lo + step * (i + 0.5) + rng.uniform(-1, 1), lo + step * (j + 0.5) + rng.uniform(-1, 1),
                 0.7 * n + rng.uniform(-2, 2))
            s = slice(max(int(c[0] - 5), 0), int(c[0] + 6)), slice(max(int(c[1] - 5), 0), int(c[1] + 6)), \
                slice(max(int(c[2] - 5), 0), int(c[2] + 6))
            sub = r - np.sqrt((x[s[0]] - c[0]) ** 2 + (y[:, s[1]] - c[1]) ** 2 + (z[:, :, s[2]] - c[2]) ** 2)
            f[s] = np.maximum(f[s], sub)
            k += 1
    return f.astype(np.float32), holes * holes, k


def write_nrrd(path, f):
    # NRRD is x fastest: numpy array indexed [x, y, z] in Fortran order.
    with open(path, "wb") as out:
        out.write(("NRRD0004\ntype: float\ndimension: 3\nsizes: %d %d %d\nspacings: 1 1 1\n"
                   "endian: little\nencoding: raw\n\n" % f.shape).encode())
        out.write(np.asfortranarray(f).astype("<f4").tobytes(order="F"))


STAGES = ["surface", "volume", "skeleton", "geodesic", "pair-inside", "pair-outside", "walks"]


def run_path(a, vol, path):
    report, surf = "%s.%s.json" % (vol, path), "%s.%s.surf.ply" % (vol, path)
    try:
        j, stages, wall = bench_common.run_report(
            [a.htloops, "loops", vol, "--iso", "0", "--json", report, "--write-surface", surf,
             "--volume-complex", path, "-q"] + a.extra, report)
    except RuntimeError as e:
        return {"error": str(e)}
    t = j["timings"]
    rows = {"read volume": t.get("read_volume", 0), "iso-surface": t.get("iso_surface", 0),
            "validate": t.get("validate", 0)}
    for k in STAGES:
        rows[k + " (sum over components)"] = stages.get(k, 0.0)
    rows["loops (all components)"] = t.get("loops", 0)
    rows["total (htloops)"] = t["total"]
    rows["wall clock (process)"] = wall
    big = max(j["components"], key=lambda c: c["triangles"])
    res = {"rows": rows, "json": j, "report": report, "surf": surf,
           "genera": sorted((c["genus"] for c in j["components"]), reverse=True),
           "tets": big.get("volume", {}).get("tets", 0), "peak": j.get("peak_rss_mb", 0)}
    if a.referee:
        res["referee"], res["referee_ok"] = bench_common.referee(surf, report)
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--htloops", default=os.path.join(ROOT, "build", "htloops"))
    ap.add_argument("--n", type=int, default=256)
    ap.add_argument("--holes", type=int, default=5)
    ap.add_argument("--balls", type=int, default=40)
    ap.add_argument("--paths", default="grid", help="comma-separated: grid, tetgen")
    ap.add_argument("--out", default=None)
    ap.add_argument("--referee", action="store_true")
    ap.add_argument("--check", action="store_true",
                    help="exit 1 unless the genera are the known ones (and the referee passes)")
    ap.add_argument("extra", nargs="*")
    a = ap.parse_args()
    out = a.out or tempfile.mkdtemp(prefix="iso_bench_")
    os.makedirs(out, exist_ok=True)
    t0 = time.time()
    f, genus, nballs = make_volume(a.n, a.holes, a.balls)
    vol = os.path.join(out, "slab%d_%d.nrrd" % (a.n, genus))
    write_nrrd(vol, f)
    print("volume %s: %d^3 float32, generated in %.1f s" % (vol, a.n, time.time() - t0))
    want = [genus] + [0] * nballs
    paths = a.paths.split(",")
    res = {}
    ok = True
    for p in paths:
        res[p] = run_path(a, vol, p)
        if "error" in res[p]:
            print(p + ": " + res[p]["error"])
            return 1
        g = res[p]["genera"]
        print("%s: known 1 component of genus %d + %d tiny balls; found %d components, genera %s%s"
              % (p, genus, nballs, len(g), g[:3] + (["..."] if len(g) > 3 else []),
                 "  (as known)" if g == want else "  (DIFFERENT from the known genera)"))
        ok = ok and g == want and res[p].get("referee_ok", True)
    j = res[paths[0]]["json"]
    print("surface: %d vertices, %d triangles, %d components, genus %d"
          % (j["mesh"]["vertices"], j["mesh"]["triangles"], len(j["components"]), j["genus"]))
    print("| stage | " + " | ".join("%s (s)" % p for p in paths) + " |")
    print("|---|" + "---:|" * len(paths))
    for name in res[paths[0]]["rows"]:
        print("| %s | " % name + " | ".join("%.2f" % res[p]["rows"][name] for p in paths) + " |")
    print("| tets in K (largest component) | " + " | ".join("%d" % res[p]["tets"] for p in paths) + " |")
    print("| peak memory (MB) | " + " | ".join("%.0f" % res[p]["peak"] for p in paths) + " |")
    if a.referee:
        print("| referee | " + " | ".join(res[p]["referee"] for p in paths) + " |")
    return 0 if ok or not a.check else 1


if __name__ == "__main__":
    sys.exit(main())
