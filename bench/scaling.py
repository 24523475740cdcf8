#!/usr/bin/python3
"""Scaling benchmark: one model (a genus-2 chain of tori by marching tetrahedra, from
../shared/tools/gen_meshes.py) at about 10k, 100k and 1M faces; htloops on each.

usage: bench/scaling.py [--htloops build/htloops] [--sizes 10000 100000 1000000] [--repeat 5]

Each size runs --repeat times; the row is the run of median total (TetGen's time at a
million faces varies by +-20% between identical runs on the 2-core machine, 17 to 24 s on
the same input within minutes, so a median of 3 still moved by 10%), and the last column
lists every run's total.
Prints one row per size: faces, seconds per stage, total, microseconds per face,
that divided by log2(faces) (flat or falling = time per face grows no faster than log n),
peak memory, and the loop lengths. Not a test: nothing here asserts.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "..", "shared", "tools"))
sys.argv, _argv = sys.argv[:1], sys.argv            # gen_meshes reads no arguments on import
import gen_meshes  # noqa: E402
sys.argv = _argv


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--htloops", default=os.path.join(ROOT, "build", "htloops"))
    ap.add_argument("--sizes", type=int, nargs="*", default=[10000, 100000, 1000000])
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    stages = ["read", "validate", "surface", "volume", "skeleton", "geodesic", "pair-inside",
              "pair-outside", "walks"]
    header = ["faces", "g"] + stages + ["total s", "us/face", "us/face/log2 n", "peak MB",
                                         "handles", "tunnels", "totals of all runs"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    with tempfile.TemporaryDirectory() as d:
        for target in a.sizes:
            h = 0.066 * math.sqrt(48700.0 / target)   # 48.7k faces at h = 0.066
            V, F, _, _, _ = gen_meshes.chain_of_tori(2, h)
            mesh = os.path.join(d, "chain_%d.ply" % len(F))
            gen_meshes.write_ply(mesh, V, F)
            report = mesh + ".json"
            runs = []
            for i in range(a.repeat):
                r = subprocess.run([a.htloops, "loops", mesh, "--json", report, "-q"],
                                   capture_output=True, text=True)
                if r.returncode != 0:
                    break
                runs.append(json.load(open(report)))
            if r.returncode != 0:
                print("| %d | htloops exit %d: %s |" % (len(F), r.returncode, r.stderr.strip()))
                continue
            runs.sort(key=lambda j: j["timings"]["total"])
            j = runs[len(runs) // 2]
            s = {}
            for c in j["components"]:
                for k, v in c.get("timings", {}).items():
                    s[k] = s.get(k, 0.0) + v
            s["read"], s["validate"] = j["timings"]["read"], j["timings"]["validate"]
            total = j["timings"]["total"]
            n = len(F)
            us = 1e6 * total / n
            cells = [str(n), str(j["genus"])] + ["%.2f" % s.get(k, 0.0) for k in stages] + [
                "%.2f" % total, "%.2f" % us, "%.3f" % (us / math.log2(n)),
                "%.0f" % j["peak_rss_mb"],
                "%.4g" % sum(c["handle_length"] for c in j["components"]),
                "%.4g" % sum(c["tunnel_length"] for c in j["components"]),
                " ".join("%.2f" % r["timings"]["total"] for r in runs)]
            print("| " + " | ".join(cells) + " |")
            sys.stdout.flush()


if __name__ == "__main__":
    main()
