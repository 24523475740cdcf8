#!/usr/bin/env bash
# The linking engine on MESH: every component certified (no HanTun fallback), the loops
# pass ../shared/tools/verify_loops.py, and the volume method (`htloops classify`, the
# HanTun engine's classification) calls every handle a handle and every tunnel a tunnel.
set -euo pipefail
htloops=$1 mesh=$2 out=$3
mkdir -p "$out"
name=$(basename "$mesh")
"$htloops" loops "$mesh" --engine linking --json "$out/$name.json" -q >/dev/null
/usr/bin/python3 - "$out/$name.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["tool"]["engine"] == "linking", r["tool"]
for c in r["components"]:
    if c["genus"] == 0:
        continue
    k = c["linking"]
    assert k["certified"] and k["fallback"] is None, (c["id"], k)
    assert k["rank_v"] == c["genus"] and k["rank_intersection_form"] == 2 * c["genus"], k
PY
referee=$(dirname "$0")/../../../shared/tools/verify_loops.py
/usr/bin/python3 "$referee" "$mesh" "$out/$name.json" --quiet
# Every loop of GIVEN (a report) has the kind the classification FOUND gives it.
same_kinds() {
  /usr/bin/python3 - "$@" <<'PY'
import json, sys
given = json.load(open(sys.argv[1]))["loops"]
found = json.load(open(sys.argv[2]))["loops"]
assert len(given) == len(found), (len(given), len(found))
bad = [i for i, (g, f) in enumerate(zip(given, found)) if g["kind"] != f["kind"]]
assert not bad, "%s: loops classified otherwise: %s" % (sys.argv[3], bad)
print("%s: %d loops, all agree" % (sys.argv[3], len(given)))
PY
}
"$htloops" classify "$mesh" "$out/$name.json" --json "$out/$name.classified.json" -q >/dev/null
same_kinds "$out/$name.json" "$out/$name.classified.json" "linking loops, classified by the volume method"
# And the other way: HanTun's loops (the paper's, fastest settings) classified by the
# linking form.
"$htloops" loops "$mesh" --engine hantun --no-geodesic --no-shorten --json "$out/$name.hantun.json" -q >/dev/null
"$htloops" classify "$mesh" "$out/$name.hantun.json" --engine linking --json "$out/$name.hantun.classified.json" -q >/dev/null
same_kinds "$out/$name.hantun.json" "$out/$name.hantun.classified.json" "HanTun loops, classified by the linking form"
