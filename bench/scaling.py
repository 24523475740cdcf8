#!/usr/bin/python3
"""Scaling benchmark: one model (a genus-2 chain of tori by marching tetrahedra, from
../shared/tools/gen_meshes.py) at about 10k, 100k and 1M faces; htloops on each.

usage: bench/scaling.py [--htloops build/htloops] [--sizes 10000 100000 1000000] [--repeat 5]
                        [--engines hantun linking]

Each size runs --repeat times, the sizes taking turns (10k, 100k, 1M, 10k, ...), so that
every size sees the same drift of the machine: on the 2-core VM the same 1M run took 23 to
34 s within an hour, and with the sizes in blocks a slow spell fell on one row. The row is
the run of median total, and the last column lists every run's total.
Prints one row per size: faces, seconds per stage, total, microseconds per face,
that divided by log2(faces) (flat or falling = time per face grows no faster than log n),
peak memory, and the loop lengths; then, for each size after the first, whether that
figure is no higher than the size before's. With several --engines, one table each (the
engines take turns too). Not a test: nothing here asserts.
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


def write_chain(target, path):
    h = 0.066 * math.sqrt(48700.0 / target)   # 48.7k faces at h = 0.066
    V, F, _, _, _ = gen_meshes.chain_of_tori(2, h)
    gen_meshes.write_ply(path, V, F)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--htloops", default=os.path.join(ROOT, "build", "htloops"))
    ap.add_argument("--sizes", type=int, nargs="*", default=[10000, 100000, 1000000])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--engines", nargs="+", default=["hantun"])
    ap.add_argument("--write-chain", nargs=2, metavar=("FACES", "PATH"), help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.write_chain:
        write_chain(int(a.write_chain[0]), a.write_chain[1])
        return
    engine_stages = {
        "hantun": ["read", "validate", "surface", "volume", "volume-tetgen", "skeleton",
                   "geodesic", "pair-inside", "pair-outside", "walks"],
        "linking": ["read", "validate", "surface", "candidates", "covering-roots", "linking-form", "select",
                    "refine", "shorten"]}
    with tempfile.TemporaryDirectory() as d:
        # Each mesh is made by a child process: a process's peak memory (the report's
        # peak_rss_mb) counts the process it was forked from, and the generator's grid at
        # 1M faces takes gigabytes.
        meshes = []
        for target in a.sizes:
            mesh = os.path.join(d, "chain_%d.ply" % target)
            subprocess.run([sys.executable, os.path.abspath(__file__), "--write-chain",
                            str(target), mesh], check=True)
            with open(mesh, "rb") as f:
                ply_header = f.read(4096).split(b"end_header")[0].decode("ascii", "replace")
            n = int(next(l.split()[2] for l in ply_header.splitlines()
                         if l.startswith("element face")))
            meshes.append((mesh, n))
        runs = {(e, mesh): [] for e in a.engines for mesh, _ in meshes}
        failed = {}
        for i in range(a.repeat):
            for mesh, n in meshes:
                for engine in a.engines:
                    key = (engine, mesh)
                    if key in failed:
                        continue
                    report = mesh + "." + engine + ".json"
                    r = subprocess.run([a.htloops, "loops", mesh, "--engine", engine, "--json",
                                        report, "-q"], capture_output=True, text=True)
                    if r.returncode != 0:
                        failed[key] = "htloops exit %d: %s" % (r.returncode, r.stderr.strip())
                        continue
                    runs[key].append(json.load(open(report)))
        for engine in a.engines:
            print_table(engine, engine_stages.get(engine, engine_stages["hantun"]), meshes,
                        runs, failed)


def print_table(engine, stages, meshes, runs, failed):
        header = ["faces", "g"] + stages + ["total s", "us/face", "us/face/log2 n", "peak MB",
                                             "handles", "tunnels", "totals of all runs"]
        print("engine: %s\n" % engine)
        print("| " + " | ".join(header) + " |")
        print("|" + "---|" * len(header))
        per_log = []
        for mesh, n in meshes:
            key = (engine, mesh)
            if key in failed:
                print("| %d | %s |" % (n, failed[key]))
                per_log.append(None)
                continue
            rs = sorted(runs[key], key=lambda j: j["timings"]["total"])
            j = rs[len(rs) // 2]
            s = {}
            for c in j["components"]:
                for k, v in c.get("timings", {}).items():
                    s[k] = s.get(k, 0.0) + v
            s["read"], s["validate"] = j["timings"]["read"], j["timings"]["validate"]
            total = j["timings"]["total"]
            us = 1e6 * total / n
            per_log.append((n, us / math.log2(n)))
            cells = [str(n), str(j["genus"])] + ["%.2f" % s.get(k, 0.0) for k in stages] + [
                "%.2f" % total, "%.2f" % us, "%.3f" % (us / math.log2(n)),
                "%.0f" % j["peak_rss_mb"],
                "%.4g" % sum(c["handle_length"] for c in j["components"]),
                "%.4g" % sum(c["tunnel_length"] for c in j["components"]),
                " ".join("%.2f" % r["timings"]["total"] for r in runs[key])]
            print("| " + " | ".join(cells) + " |")
        print()
        for before, after in zip(per_log, per_log[1:]):
            if before and after:
                print("us/face/log2 n, %d -> %d faces: %.3f -> %.3f (%s)" % (
                    before[0], after[0], before[1], after[1],
                    "no higher" if after[1] <= before[1] else "higher"))
        print()

if __name__ == "__main__":
    main()
