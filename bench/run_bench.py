#!/usr/bin/python3
"""Benchmark: htloops on every mesh of ../shared/data/good, one table row per mesh.

usage: bench/run_bench.py [--htloops build/htloops] [--data DIR] [--only SUBSTR ...]
                          [--engines hantun linking] [--reference]
                          [--no-referee] [--markdown] [-- extra htloops options]

--engines runs each mesh with each engine (`htloops loops --engine E`), one row per engine,
the stages of both in their columns (HanTun: volume ... walks; linking: candidates ...
shorten). --reference adds the total (handles + tunnels) / diagonal of
../shared/tools/greedy_reference.py (Erickson-Whittlesey greedy over every root, not
shortened; single-component meshes up to genus 32, needs python3-scipy) from the first
engine's report.

Columns: faces, genus, seconds per stage (read, validate, surface = components and
tree-cotree, volume = TetGen, skeleton, geodesic sizes, pairing inside / outside, walks
= cycles to walks and shortening), total seconds, peak memory (htloops and its TetGen
children), total handle and tunnel length (absolute and over the bounding-box diagonal),
and the verdict of ../shared/tools/verify_loops.py. With --dls, also the DLS engine
(htloops loops --engine dls): its seconds per stage and in total, loop lengths and referee verdict, or its
refusal. Not a test: nothing here asserts.

--simplify adds `htloops simplify` columns: seconds and resulting genus of --genus0 by
surgery (the default) and by the papers' volume method, and seconds of --count 1
(meshes above 150k faces are skipped: each round recomputes the loops; the volume method,
one loop per round, is skipped above genus 20).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


# DLS stages (seconds summed over the sample levels tried): column name, timing key.
DLS_STAGES = [("delaunay", "delaunay"), ("sides", "voronoi_sides"),
              ("complex", "voronoi_complex"), ("mgf", "medial_geodesic"),
              ("collapse", "collapse_and_knots"), ("certificate", "certificate"),
              ("generation", "generation")]


def run_one(htloops, mesh, out_dir, extra, referee, timeout, tag=""):
    name = os.path.basename(mesh)
    report = os.path.join(out_dir, name + tag + ".json")
    t0 = time.time()
    r = subprocess.run([htloops, "loops", mesh, "--json", report, "-q"] + extra,
                       capture_output=True, text=True, timeout=timeout)
    wall = time.time() - t0
    row = {"mesh": name, "exit": r.returncode, "wall": wall, "report": report}
    if r.returncode != 0:
        row["error"] = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else "failed"
        return row
    j = json.load(open(report))
    row["faces"] = j["mesh"]["triangles"]
    row["vertices"] = j["mesh"]["vertices"]
    row["genus"] = j["genus"]
    stages = {}
    for c in j["components"]:
        for k, v in c.get("timings", {}).items():
            stages[k] = stages.get(k, 0.0) + v
    stages["read"] = j["timings"].get("read", 0.0)
    stages["validate"] = j["timings"].get("validate", 0.0)
    row["stages"] = stages
    row["total"] = j["timings"]["total"]
    row["peak_mb"] = j.get("peak_rss_mb", 0.0)
    diag = j["mesh"]["bbox_diagonal"]
    row["handle"] = sum(c["handle_length"] for c in j["components"])
    row["tunnel"] = sum(c["tunnel_length"] for c in j["components"])
    row["diag"] = diag
    row["methods"] = sorted({c["volume"]["method"] for c in j["components"] if "volume" in c})
    if referee:
        try:
            v = subprocess.run(["/usr/bin/python3", referee, mesh, report, "--quiet"],
                               capture_output=True, text=True, timeout=timeout)
            last = (v.stdout.strip().splitlines() or ["?"])[-1]
            row["referee"] = ("PASS " if v.returncode == 0 else
                              "FAIL " if v.returncode == 1 else "CANNOT VERIFY ") + \
                last.replace("verify: ", "")
        except subprocess.TimeoutExpired:
            row["referee"] = "referee timed out"
    return row


def greedy_reference(mesh, report, timeout, vertices):
    """The greedy reference's total (handles + tunnels) / diagonal, or why there is none:
    over every root up to 6000 vertices, else 1500 seeded random roots (its run time grows
    as vertices x roots)."""
    tool = os.path.join(ROOT, "..", "shared", "tools", "greedy_reference.py")
    out = report + ".greedy.json"
    roots = [] if vertices <= 6000 else ["--roots", "1500"]
    try:
        r = subprocess.run(["/usr/bin/python3", tool, mesh, report, "--json", out] + roots,
                           capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timed out"
    if r.returncode != 0:
        last = (r.stderr.strip() or r.stdout.strip() or "failed").splitlines()[-1]
        return "n/a: " + last[:60]
    line = r.stdout.strip().splitlines()[-1]
    value = line.split("greedy ")[-1].split(" ")[0] if "greedy " in line else line
    return value + ("" if not roots else " (1500 roots)")


def simplify_one(htloops, mesh, out_dir, flags, timeout):
    """[seconds, "genus before -> after (refused)"] of one `htloops simplify` run."""
    out = os.path.join(out_dir, "simplified.off")
    report = os.path.join(out_dir, "simplified.json")
    r = subprocess.run([htloops, "simplify", mesh, "-o", out, "--json", report, "-q"] + flags,
                       capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        return ["exit %d" % r.returncode, ""]
    j = json.load(open(report))
    refused = " (%d refused)" % len(j["refused"]) if j["refused"] else ""
    return ["%.2f" % j["seconds"]["total"],
            "%d -> %d%s" % (sum(j["input"]["genus"]), sum(j["output"]["genus"]), refused)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--htloops", default=os.path.join(ROOT, "build", "htloops"))
    ap.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data", "good"))
    ap.add_argument("--only", nargs="*", default=[])
    ap.add_argument("--no-referee", action="store_true")
    ap.add_argument("--timeout", type=float, default=3600)
    ap.add_argument("--compare", action="store_true",
                    help="also run without refinements (section 5.1 of the paper) and with "
                         "the paper's refinements only (no shortening): extra length columns")
    ap.add_argument("--simplify", action="store_true",
                    help="also time `htloops simplify` (--genus0 by surgery and by the volume "
                         "method, --count 1)")
    ap.add_argument("--dls", action="store_true",
                    help="also run htloops loops --engine dls: extra columns")
    ap.add_argument("--dls-timeout", type=float, default=900)
    ap.add_argument("--engines", nargs="+", default=["hantun"],
                    help="engines to run, one row each (hantun, linking, dls)")
    ap.add_argument("--reference", action="store_true",
                    help="also the greedy reference's total / diagonal (greedy_reference.py)")
    ap.add_argument("extra", nargs="*", help="options passed to htloops loops (after --)")
    a = ap.parse_args()
    referee = None if a.no_referee else os.path.join(ROOT, "..", "shared", "tools",
                                                      "verify_loops.py")
    meshes = sorted(os.listdir(a.data))
    if a.only:
        meshes = [m for m in meshes if any(s in m for s in a.only)]
    stage_names = ["read", "validate", "surface", "volume", "skeleton", "geodesic",
                   "pair-inside", "pair-outside", "walks"]
    if "linking" in a.engines:
        stage_names += ["candidates", "linking-form", "select", "refine", "shorten"]
    header = (["mesh", "engine", "faces", "g"] + stage_names +
              ["total s", "peak MB", "handles", "tunnels", "h/diag", "t/diag", "(h+t)/diag",
               "referee"])
    if a.reference:
        header += ["reference (h+t)/diag"]
    variants = [("topological", ["--no-geodesic", "--no-first-surface-loop", "--no-shorten"]),
                ("paper R1+R2", ["--no-shorten"])] if a.compare else []
    for name, _ in variants:
        header += ["h %s" % name, "t %s" % name]
    simplify_runs = [("genus0", ["--genus0"]), ("volume genus0", ["--genus0", "--method", "volume"]),
                     ("count 1", ["--count", "1"])] if a.simplify else []
    for name, _ in simplify_runs:
        header += ["%s s" % name, "%s genus" % name]
    if a.dls:
        header += ["dls " + k for k, _ in DLS_STAGES] + \
                  ["dls s", "dls handles", "dls tunnels", "dls referee"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    sys.stdout.flush()
    with tempfile.TemporaryDirectory() as out_dir:
        for m in meshes:
            reference = None
            for engine in a.engines:
                row = run_one(a.htloops, os.path.join(a.data, m), out_dir,
                              a.extra + ["--engine", engine], referee, a.timeout, "." + engine)
                if row["exit"] != 0:
                    cells = [m, engine, "", ""] + [""] * len(stage_names) + \
                            ["%.1f" % row["wall"], "", "", "", "", "", "",
                             "htloops exit %d: %s" % (row["exit"], row["error"])] + \
                            [""] * (2 * len(variants) + 2 * len(simplify_runs))
                else:
                    s = row["stages"]
                    cells = ([m, engine, str(row["faces"]), str(row["genus"])] +
                             ["%.2f" % s.get(k, 0.0) for k in stage_names] +
                             ["%.2f" % row["total"], "%.0f" % row["peak_mb"],
                              "%.4g" % row["handle"], "%.4g" % row["tunnel"],
                              "%.3f" % (row["handle"] / row["diag"]),
                              "%.3f" % (row["tunnel"] / row["diag"]),
                              "%.4f" % ((row["handle"] + row["tunnel"]) / row["diag"]),
                              row.get("referee", "not run")])
                    if a.reference:
                        if reference is None:
                            reference = greedy_reference(os.path.join(a.data, m), row["report"],
                                                         a.timeout, row["vertices"])
                        cells.append(reference)
                    for vname, flags in variants:
                        v = run_one(a.htloops, os.path.join(a.data, m), out_dir, a.extra + flags,
                                    None, a.timeout)
                        cells += (["%.4g" % v["handle"], "%.4g" % v["tunnel"]] if v["exit"] == 0
                                  else ["exit %d" % v["exit"]] * 2)
                    for _, flags in simplify_runs:
                        if row["faces"] > 150000:
                            cells += ["skipped (large)"] * 2
                            continue
                        if "volume" in flags and row["genus"] > 20:
                            cells += ["skipped (one loop per round)"] * 2
                            continue
                        cells += simplify_one(a.htloops, os.path.join(a.data, m), out_dir, flags,
                                              a.timeout)
                if a.dls:
                    try:
                        d = run_one(a.htloops, os.path.join(a.data, m), out_dir,
                                    a.extra + ["--engine", "dls"], referee, a.dls_timeout)
                        cells += (["%.2f" % d["stages"].get("dls_" + k, 0.0) for _, k in DLS_STAGES] +
                                  ["%.2f" % d["total"], "%.4g" % d["handle"], "%.4g" % d["tunnel"],
                                   d.get("referee", "not run")] if d["exit"] == 0 else
                                  [""] * len(DLS_STAGES) +
                                  ["%.1f" % d["wall"], "", "", "exit %d: %s" % (d["exit"], d["error"])])
                    except subprocess.TimeoutExpired:
                        cells += [""] * len(DLS_STAGES) + [">%.0f" % a.dls_timeout, "", "", "timed out"]
                print("| " + " | ".join(cells) + " |")
                sys.stdout.flush()


if __name__ == "__main__":
    main()
