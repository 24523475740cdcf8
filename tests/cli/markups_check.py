#!/usr/bin/python3
"""Reads `htloops loops --mrk-json` back with Python's json and checks it against 3D
Slicer's markups schema (markups-schema-v1.0.3: "@schema" and "markups" required, each
markup a "type" of its enum; coordinateSystem LPS or RAS; control points with string id
and label and a position of 3 numbers; display colours of 3 numbers in [0, 1]) and against
the JSON report: one ClosedCurve per loop in the report's order, named handle-N / tunnel-N
by its kind, its control points the loop's vertices (count, order, coordinates of the
mesh's vertices, "vertex ID" descriptions).

usage: markups_check.py HTLOOPS OUT_DIR MESH.off...
"""
import json
import math
import os
import re
import subprocess
import sys

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def off_vertices(path):
    words = [w for line in open(path) for w in line.split("#")[0].split()]
    n = int(words[1])
    return [[float(x) for x in words[4 + 3 * i: 7 + 3 * i]] for i in range(n)]


def is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def check_mesh(htloops, out, mesh):
    name = os.path.basename(mesh)
    report_path = os.path.join(out, name + ".json")
    mrk_path = os.path.join(out, name + ".mrk.json")
    subprocess.run([htloops, "loops", "-q", mesh, "--json", report_path, "--mrk-json", mrk_path],
                   check=True, stdout=subprocess.DEVNULL)
    loops = json.load(open(report_path))["loops"]
    vertices = off_vertices(mesh)
    doc = json.load(open(mrk_path))
    check(isinstance(doc, dict), f"{name}: an object")
    for key in ("@schema", "markups"):
        check(key in doc, f"{name}: required {key}")
    check(isinstance(doc.get("@schema"), str) and "markups-schema-v1.0.3.json" in doc["@schema"],
          f"{name}: @schema names markups-schema-v1.0.3")
    markups = doc.get("markups", [])
    check(isinstance(markups, list) and len(markups) == len(loops) > 0,
          f"{name}: one markup per loop ({len(markups)} for {len(loops)})")
    count = {"handle": 0, "tunnel": 0}
    for m, loop in zip(markups, loops):
        where = f"{name}: markup {m.get('name')}"
        check(m.get("type") == "ClosedCurve", f"{where}: type ClosedCurve")
        check(m.get("coordinateSystem") in ("LPS", "RAS"), f"{where}: coordinateSystem LPS or RAS")
        check(m.get("coordinateUnits") in ("mm", "um"), f"{where}: coordinateUnits")
        expected = "%s-%d" % (loop["kind"], count[loop["kind"]])
        count[loop["kind"]] += 1
        check(m.get("name") == expected, f"{where}: named {expected} (the report's kind and order)")
        points = m.get("controlPoints", [])
        check(len(points) == len(loop["vertices"]) >= 3,
              f"{where}: {len(points)} control points for {len(loop['vertices'])} loop vertices")
        ids = [p.get("id") for p in points]
        check(all(isinstance(i, str) for i in ids) and len(set(ids)) == len(ids), f"{where}: unique string ids")
        for p, v in zip(points, loop["vertices"]):
            check(isinstance(p.get("label"), str), f"{where}: string label")
            pos = p.get("position")
            ok = isinstance(pos, list) and len(pos) == 3 and all(is_number(x) for x in pos)
            check(ok, f"{where}: position of 3 numbers")
            if ok:
                check(pos == vertices[v], f"{where}: point at vertex {v}'s coordinates")
            check(p.get("description") == "vertex %d" % v, f"{where}: description names vertex {v}")
            check(p.get("positionStatus") in ("undefined", "preview", "defined"), f"{where}: positionStatus")
        display = m.get("display", {})
        for key in ("color", "selectedColor", "activeColor"):
            c = display.get(key)
            check(isinstance(c, list) and len(c) == 3 and all(is_number(x) and 0 <= x <= 1 for x in c),
                  f"{where}: display.{key} of 3 numbers in [0, 1]")
        green = display.get("color", [0, 0, 0])
        check((green[1] > green[0]) == (loop["kind"] == "handle"), f"{where}: handles green, tunnels red")
    print(f"{name}: {len(markups)} closed curves checked")


def main():
    htloops, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    for mesh in sys.argv[3:]:
        check_mesh(htloops, out, mesh)
    # the extension says what is written
    r = subprocess.run([htloops, "loops", "-q", sys.argv[3], "--mrk-json", os.path.join(out, "x.json")],
                       capture_output=True, text=True)
    check(r.returncode == 15 and ".mrk.json" in r.stderr, f"--mrk-json x.json refused: {r.stderr}")
    if failures:
        print(f"{len(failures)} failures")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
