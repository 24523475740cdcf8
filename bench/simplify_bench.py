#!/usr/bin/python3
"""Topology simplification at scale: `htloops simplify ... --genus0` on the cases of issue #18.

usage: bench/simplify_bench.py [--htloops build/htloops] [--cases cheese mri casting]
                               [--engine ENGINE] [--repeat 1] [-- extra simplify options]

Cases:
  cheese   ../shared/data/good/derived__cheese_subdiv2.ply (genus 133)
  mri      the ITK example MRI KmeansTest_T1UCharRaw.nii.gz (Debian package
           insighttoolkit5-examples) at --iso 100: 627k triangles, 733 components,
           total genus 1400
  mri50    the same at --iso 50 (860 components, total genus 1492), --time-limit 180:
           what surgery is left after the voxel pass is voxel staircase, slow to refuse
  casting  ../shared/data/good/vhacd__casting.off (genus 9), --prefer fill

Each run goes under /usr/bin/time -v; the row is the run of median wall time. Columns:
wall seconds, what the voxel pass did (volume inputs: loops cut + filled by flipping grid
points, how many points, its rounds and seconds), the report's seconds of surgery in
loops / planning / checks, peak RSS, surgery rounds, loops removed by surgery (cuts +
fills) and refused, genus before -> after, and whether the result is partial (and why). Then the output is checked independently: `htloops loops` on the
written mesh must report the genus the simplify report claims. Volume cases also write the
label map (--write-volume), whose genus is the last column but one (with the removals it
could not carry). Not a test: nothing here asserts.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SHARED = os.path.join(ROOT, "..", "shared", "data", "good")
MRI = "/usr/share/doc/insighttoolkit5-examples/examples/Data/KmeansTest_T1UCharRaw.nii.gz"

CASES = {
    "cheese": (os.path.join(SHARED, "derived__cheese_subdiv2.ply"), []),
    "mri": (MRI, ["--iso", "100"]),
    "mri50": (MRI, ["--iso", "50", "--time-limit", "180"]),
    "casting": (os.path.join(SHARED, "vhacd__casting.off"), ["--prefer", "fill"]),
}


def timed(cmd):
    """Runs cmd under /usr/bin/time -v: (exit code, wall s, peak RSS MB, stderr)."""
    t0 = time.time()
    r = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True)
    wall = time.time() - t0
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", r.stderr)
    return r.returncode, wall, (int(m.group(1)) / 1024.0 if m else float("nan")), r.stderr


def check_output(htloops, out, report_dir):
    """Total genus of the written mesh, by `htloops loops` (the default engine)."""
    rep = os.path.join(report_dir, "check.json")
    r = subprocess.run([htloops, "loops", out, "--json", rep, "-q"], capture_output=True, text=True)
    if r.returncode != 0:
        return "loops failed: exit %d" % r.returncode
    j = json.load(open(rep))
    return str(sum(c["genus"] for c in j["components"]))


def label_map_cell(v):
    """The written label map's genus, and the removals it could not carry."""
    if not v:
        return "-"
    dropped = len(v.get("dropped_removals", []))
    return "%d%s" % (v["total_genus"], " (%d not carried)" % dropped if dropped else "")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--htloops", default=os.path.join(ROOT, "build", "htloops"))
    ap.add_argument("--cases", nargs="+", default=["cheese", "mri"], choices=sorted(CASES))
    ap.add_argument("--engine", default=None, help="simplify's --engine (default: its own)")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("extra", nargs="*", help="more simplify options (after --)")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for name in a.cases:
            path, options = CASES[name]
            if not os.path.exists(path):
                rows.append((name, "missing: " + path))
                continue
            runs = []
            for k in range(a.repeat):
                out = os.path.join(d, "%s_%d.ply" % (name, k))
                rep = os.path.join(d, "%s_%d.json" % (name, k))
                cmd = [a.htloops, "simplify", path, "--genus0", "-o", out, "--json", rep] + options
                if "--iso" in options:
                    cmd += ["--write-volume", os.path.join(d, "%s_%d.nii.gz" % (name, k))]
                if a.engine:
                    cmd += ["--engine", a.engine]
                cmd += a.extra
                code, wall, rss, err = timed(cmd)
                if code != 0:
                    last = [l for l in err.splitlines() if not l.startswith("\t")]
                    runs.append((wall, None, rss, "exit %d: %s" % (code, last[-1] if last else "")))
                    continue
                runs.append((wall, json.load(open(rep)), rss, check_output(a.htloops, out, d)))
            runs.sort(key=lambda r: r[0])
            wall, j, rss, check = runs[len(runs) // 2]
            every = " ".join("%.1f" % r[0] for r in runs)
            if j is None:
                rows.append((name, "%.1f s, %s" % (wall, check)))
                continue
            cuts = sum(1 for r in j["removed"] if r["operation"] == "cut")
            fills = len(j["removed"]) - cuts
            s = j["seconds"]
            vp = j.get("voxel_pass")
            genus_in = sum(vp["genus_before"]) if vp else sum(j["input"]["genus"])
            pass_cell = ("%d + %d, %d points, %d rounds, %.1f s" %
                         (vp["cuts"], vp["fills"], vp["flipped_to_outside"] + vp["flipped_to_inside"],
                          vp["rounds"], vp["seconds"])) if vp else "-"
            rows.append((name, j["input"]["triangles"], wall, pass_cell, s["loops"], s["surgery"],
                         s["checks"], rss, j["rounds"], "%d + %d" % (cuts, fills), len(j["refused"]),
                         "%d -> %d" % (genus_in, sum(j["output"]["genus"])), check,
                         ("partial: " + j["partial_reason"]) if j["partial"] else "complete",
                         label_map_cell(j.get("volume")), every))
    head = ("case", "triangles", "wall s", "voxel pass: cut + fill", "loops s", "surgery s",
            "checks s", "peak MB", "rounds", "cut + fill", "refused", "genus", "recheck", "result",
            "label map genus", "every run s")
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in rows:
        if len(r) == 2:
            print("| %s | %s |" % r)
            continue
        print("| %s | %d | %.1f | %s | %.1f | %.1f | %.1f | %.0f | %d | %s | %d | %s | %s | %s | %s | %s |" % r)
    return 0


if __name__ == "__main__":
    sys.exit(main())
