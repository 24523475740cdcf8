"""What the benchmark scripts share: running htloops for a report, summing its per-component
stage timings, and asking the referee (../shared/tools/verify_loops.py) for a verdict."""
import json
import os
import subprocess
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REFEREE = os.path.join(ROOT, "..", "shared", "tools", "verify_loops.py")


def run_report(cmd, report):
    """Runs cmd (which writes the JSON `report`); returns (report as dict, per-stage seconds
    summed over components, wall seconds), or raises RuntimeError with htloops' message."""
    t0 = time.time()
    r = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.time() - t0
    if r.returncode != 0:
        raise RuntimeError("htloops failed (exit %d): %s" % (r.returncode, r.stderr.strip()))
    j = json.load(open(report))
    stages = {}
    for c in j["components"]:
        for k, v in c.get("timings", {}).items():
            stages[k] = stages.get(k, 0.0) + v
    return j, stages, wall


def referee(mesh, report):
    """The referee's verdict on `report` for `mesh`: (one cell of text, passed)."""
    t0 = time.time()
    v = subprocess.run(["/usr/bin/python3", REFEREE, mesh, report, "--quiet"],
                       capture_output=True, text=True)
    last = (v.stdout.strip().splitlines() or ["?"])[-1]
    text = "%s %s (%.0f s)" % ({0: "PASS", 1: "FAIL"}.get(v.returncode, "CANNOT VERIFY"),
                               last.replace("verify: ", ""), time.time() - t0)
    return text, v.returncode == 0
