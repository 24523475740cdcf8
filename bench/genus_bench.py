#!/usr/bin/python3
"""Scaling in genus: plates with k x k holes (tools/gen_holey_plate.py, genus k^2) and
gyroid lattices (tools/gen_gyroid.py, uint8 volumes through the iso-surface path), each
engine side by side, against chains of tori with as many triangles and genus 2.

usage: bench/genus_bench.py [--htloops build/htloops] [--plates 8 16 32 71 100]
                            [--gyroids 64:3 128:5 200:8] [--engines linking hantun]
                            [--chains] [--referee-max-triangles N] [--cross-check-max-triangles N]
                            [--timeout S] [--memory-gb G]

Prints one table per engine: per surface its triangles and genus, the seconds per stage
(summed over components; `self-intersection-test` runs beside the others on a second
thread), the total as the report gives it (reading, iso-surface, validation and loops),
peak memory, microseconds per triangle and the loop totals. With --chains, a third
table sets each plate's microseconds per triangle beside a genus-2 chain of as many
triangles (bench/scaling.py makes it): the ratio is what genus costs at that size.
--referee-max-triangles runs ../shared/tools/verify_loops.py on the default engine's
loops up to that size; --cross-check-max-triangles labels them with `htloops classify
--engine exact` (HanTun's subspaces): every handle a handle and every tunnel a tunnel
means both engines have the same handle and tunnel spaces. A run past --timeout seconds
or --memory-gb is reported as such. Not a test: nothing here asserts.
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
from bench_common import referee  # noqa: E402

STAGES = {
    "linking": ["candidates", "covering-roots", "linking-form", "select", "refine", "shorten",
                "self-intersection-test"],
    "hantun": ["volume", "skeleton", "geodesic", "pair-inside", "pair-outside", "walks"],
}


def make_plate(k, d):
    path = os.path.join(d, "plate_%d.off" % k)
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tools", "gen_holey_plate.py"), str(k),
                    path, "--jitter", "0.01"], check=True, capture_output=True)
    return path, []


def make_gyroid(spec, d):
    n, periods = spec.split(":")
    path = os.path.join(d, "gyroid_%s_%s.raw" % (n, periods))
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tools", "gen_gyroid.py"), n, periods,
                    path], check=True)
    return path, ["--dims", n, n, n, "--type", "uint8", "--iso", "128"]


def make_chain(triangles, d):
    path = os.path.join(d, "chain_%d.ply" % triangles)
    subprocess.run([sys.executable, os.path.join(HERE, "scaling.py"), "--write-chain",
                    str(triangles), path], check=True)
    return path, []


def limit_memory(gb):
    def set_limit():
        b = int(gb * 2**30)
        resource.setrlimit(resource.RLIMIT_AS, (b, b))
    return set_limit


def run(a, mesh, extra, engine, report, surface=None):
    """One htloops run: (report dict or None, failure text or None)."""
    cmd = [a.htloops, "loops", mesh, *extra, "--engine", engine, "--json", report, "-q"]
    if surface:
        cmd += ["--write-surface", surface]
    t0 = time.time()
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=a.timeout,
                           preexec_fn=limit_memory(a.memory_gb))
    except subprocess.TimeoutExpired:
        return None, "timed out after %.0f s" % a.timeout
    if r.returncode != 0:
        msg = (r.stderr.strip().splitlines() or ["?"])[-1]
        return None, "exit %d after %.0f s: %s" % (r.returncode, time.time() - t0, msg[:120])
    return json.load(open(report)), None


def cross_check(a, mesh, extra, report):
    """Labels the report's loops against HanTun's subspaces: a cell of text."""
    out = report + ".classified.json"
    r = subprocess.run([a.htloops, "classify", mesh, report, *extra, "--engine", "exact", "--json",
                        out, "-q"], capture_output=True, text=True, timeout=a.timeout,
                       preexec_fn=limit_memory(a.memory_gb))
    if r.returncode != 0:
        return "classify exit %d" % r.returncode
    given = json.load(open(report))["loops"]
    labels = json.load(open(out))["loops"]
    wrong = sum(1 for g, l in zip(given, labels) if g["kind"] != l["kind"])
    return ("same spaces (%d loops)" % len(given)) if wrong == 0 and len(given) == len(labels) \
        else "%d of %d loops differ" % (wrong, len(given))


def row_cells(j, stages):
    s = {}
    for c in j["components"]:
        for k, v in c.get("timings", {}).items():
            s[k] = s.get(k, 0.0) + v
    t = j["timings"]
    n = j["mesh"]["triangles"]
    front = t.get("read", 0) + t.get("read_volume", 0) + t.get("iso_surface", 0)
    return n, ["%d" % n, "%d" % j["genus"], "%.2f" % front, "%.2f" % t.get("validate", 0)] + \
        ["%.2f" % s.get(k, 0.0) for k in stages] + \
        ["%.2f" % t["total"], "%.0f" % j["peak_rss_mb"], "%.2f" % (1e6 * t["total"] / n),
         "%.6g" % sum(c["handle_length"] for c in j["components"]),
         "%.6g" % sum(c["tunnel_length"] for c in j["components"])]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--htloops", default=os.path.join(ROOT, "build", "htloops"))
    ap.add_argument("--plates", type=int, nargs="*", default=[8, 16, 32, 71, 100])
    ap.add_argument("--gyroids", nargs="*", default=["64:3", "128:5", "200:8"])
    ap.add_argument("--engines", nargs="+", default=["linking", "hantun"])
    ap.add_argument("--chains", action="store_true")
    ap.add_argument("--referee-max-triangles", type=int, default=0)
    ap.add_argument("--cross-check-max-triangles", type=int, default=0)
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--memory-gb", type=float, default=20)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        inputs = [("plate K=%d" % k,) + make_plate(k, d) for k in a.plates] + \
                 [("gyroid %s^3, %s periods" % tuple(g.split(":")),) + make_gyroid(g, d)
                  for g in a.gyroids]
        checks = {}
        plate_us = {}
        for engine in a.engines:
            stages = STAGES.get(engine, [])
            header = ["surface", "triangles", "genus", "read s", "validate s"] + stages + \
                     ["total s", "peak MB", "us/triangle", "handles", "tunnels"]
            print("engine: %s\n" % engine)
            print("| " + " | ".join(header) + " |")
            print("|" + "---|" * len(header))
            for name, mesh, extra in inputs:
                report = os.path.join(d, "%s.%s.json" % (os.path.basename(mesh), engine))
                surface = os.path.join(d, os.path.basename(mesh) + ".ply") if extra else None
                j, failure = run(a, mesh, extra, engine, report, surface)
                if failure:
                    print("| %s | %s |" % (name, failure))
                    continue
                n, cells = row_cells(j, stages)
                print("| " + " | ".join([name] + cells) + " |", flush=True)
                if name.startswith("plate"):
                    plate_us[(engine, name)] = (n, 1e6 * j["timings"]["total"] / n)
                if engine != a.engines[0]:
                    continue
                notes = []
                target = surface or mesh
                if n <= a.referee_max_triangles:
                    notes.append("referee: " + referee(target, report)[0])
                if n <= a.cross_check_max_triangles and "hantun" in a.engines:
                    notes.append("classify --engine exact: " + cross_check(a, mesh, extra, report))
                if notes:
                    checks[name] = notes
            print()
        for name, notes in checks.items():
            print("%s (%s): %s" % (name, a.engines[0], "; ".join(notes)))
        if checks:
            print()
        if a.chains:
            engine = a.engines[0]
            print("genus against size, %s: plates beside genus-2 chains of as many triangles\n"
                  % engine)
            print("| plate | triangles | genus | us/triangle | chain triangles | chain us/triangle"
                  " | plate / chain |")
            print("|---|---|---|---|---|---|---|")
            for k in a.plates:
                key = (engine, "plate K=%d" % k)
                if key not in plate_us:
                    continue
                n, us = plate_us[key]
                chain, _ = make_chain(n, d)
                j, failure = run(a, chain, [], engine, chain + ".json")
                if failure:
                    print("| K=%d | %d | %d | %.2f | %s |" % (k, n, k * k, us, failure))
                    continue
                cn = j["mesh"]["triangles"]
                cus = 1e6 * j["timings"]["total"] / cn
                print("| K=%d | %d | %d | %.2f | %d | %.2f | %.2f |" % (k, n, k * k, us, cn, cus,
                                                                      us / cus), flush=True)
            print()


if __name__ == "__main__":
    main()
