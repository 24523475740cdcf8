#!/usr/bin/python3
"""Dirty inputs and what --repair makes of them: the generated cases of
tests/cli/make_dirty_solids.py (bodies touching at edges, vertices and walls; repaired face by
face) and tests/cli/make_overlapping_solids.py (overlapping bodies, a surface among loose
triangles; repaired by voxels), and the files of ../shared/data/bad with both methods.

usage: bench/dirty_repair_bench.py [--htloops build/htloops] [--voxel-size 0.08] [--work DIR]

Each row is one `htloops loops IN -q --json R [--repair | --repair-method voxel ...]`, timed as
a whole process under /usr/bin/time: wall seconds, peak RSS, exit code, what repair did (its
line on stderr), the largest distance from the input's vertices to the result (voxels), and
the genus of each body (or the error). Not a test: nothing here asserts.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BAD = os.path.join(ROOT, "..", "shared", "data", "bad")
TOOLS = os.path.join(ROOT, "tests", "cli")
DIRTY = ["edge-cubes", "vertex-cubes", "face-cubes", "edge-ring", "face-ring", "ring-and-edge",
         "doubled-wall", "inside-out"]
OVERLAPPING = ["overlapping-tori", "sphere-in-torus", "torus-in-soup"]


def run(htloops, mesh, flags, work):
    report = os.path.join(work, os.path.basename(mesh) + ".json")
    if os.path.exists(report):
        os.remove(report)
    cmd = ["/usr/bin/time", "-f", "TIME %e %M", htloops, "loops", mesh, "-q", "--json", report] + flags
    p = subprocess.run(cmd, capture_output=True, text=True)
    seconds, kb = re.search(r"TIME ([\d.]+) (\d+)", p.stderr).groups()
    lines = [l for l in p.stderr.splitlines()
             if not l.startswith("TIME ") and not l.startswith("Command exited")]
    prefix = f"repair: {mesh}: "
    did = next((l[l.index(prefix) + len(prefix):] for l in lines if prefix in l), "")
    row = {"seconds": float(seconds), "mb": int(kb) / 1024, "code": p.returncode, "did": did,
           "distance": "", "genus": ""}
    if p.returncode == 0:
        r = json.load(open(report))
        row["genus"] = " ".join(map(str, sorted(c["genus"] for c in r["components"])))
        if r.get("repair", {}).get("method") == "voxel":
            row["distance"] = "%.3g" % r["repair"]["max_distance_to_input"]
    else:
        row["genus"] = (lines[-1] if lines else "")[len("htloops: "):].replace(mesh + ": ", "")[:100]
    return row


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--htloops", default=os.path.join(ROOT, "build", "htloops"))
    p.add_argument("--voxel-size", default="0.08", help="for the overlapping cases")
    p.add_argument("--work")
    a = p.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="dirty-bench-")
    os.makedirs(work, exist_ok=True)
    rows = []
    for case in DIRTY:
        mesh = os.path.join(work, case + ".off")
        want = subprocess.run([sys.executable, os.path.join(TOOLS, "make_dirty_solids.py"), case, mesh],
                              capture_output=True, text=True, check=True).stdout.strip()
        rows.append((case, "--repair", want, run(a.htloops, mesh, ["--repair"], work)))
    for case in OVERLAPPING:
        mesh = os.path.join(work, case + ".off")
        want = subprocess.run([sys.executable, os.path.join(TOOLS, "make_overlapping_solids.py"), case, mesh],
                              capture_output=True, text=True, check=True).stdout.strip()
        flags = ["--repair-method", "voxel", "--voxel-size", a.voxel_size]
        rows.append((case, " ".join(flags), want, run(a.htloops, mesh, flags, work)))
    for name in sorted(os.listdir(BAD)):
        for flags in (["--repair"], ["--repair-method", "voxel"]):
            rows.append(("bad/" + name, " ".join(flags), "", run(a.htloops, os.path.join(BAD, name), flags, work)))
    print(f"`bench/dirty_repair_bench.py --voxel-size {a.voxel_size}`\n")
    print("| input | repair | want | genus (or error) | exit | s | peak MB | max distance | what repair did |")
    print("|---|---|---|---|---|---|---|---|---|")
    for case, flags, want, r in rows:
        print(f"| {case} | `{flags}` | {want} | {r['genus']} | {r['code']} | {r['seconds']:.2f} | "
              f"{r['mb']:.0f} | {r['distance']} | {r['did']} |")


if __name__ == "__main__":
    main()
