#!/usr/bin/env bash
# Repair by voxels (--repair-method voxel), judged by the referee: overlapping bodies (refused
# without it, as components that cross) and a
# surface among loose triangles (tests/cli/make_overlapping_solids.py) become one closed,
# manifold, embedded surface of the genus the solid they mean has; the referee passes on it
# (--write-surface) and its loops, with its check that it does not intersect itself, and the
# report says how it was made (voxel size, grid, distances to the input).
# Usage: voxel_repair_check.sh HTLOOPS OUTDIR
set -euo pipefail
htloops=$1 out=$2
here=$(dirname "$0")
referee=$here/../../../shared/tools/verify_loops.py
mkdir -p "$out"
fail=0
for case in overlapping-tori sphere-in-torus torus-in-soup; do
  mesh=$out/$case.off
  want=$(/usr/bin/python3 "$here/make_overlapping_solids.py" "$case" "$mesh")
  # Bodies that cross are no surface of one solid: refused (exit 13) without repair, in one
  # line that names the two components (each engine sees one component at a time).
  if [[ $case != torus-in-soup ]]; then
    set +e
    "$htloops" loops -q "$mesh" >/dev/null 2>"$out/$case.err"; code=$?
    set -e
    if [[ $code != 13 || $(wc -l <"$out/$case.err") != 1 ]] || ! grep -q "(components 0 and 1): surface intersects itself" "$out/$case.err"; then
      echo "FAIL $case: without repair: exit $code, $(cat "$out/$case.err")"; fail=1
    fi
  fi
  "$htloops" loops -q "$mesh" --repair-method voxel --voxel-size 0.08 --json "$out/$case.json" \
    --write-surface "$out/$case.repaired.off" >/dev/null 2>"$out/$case.log" ||
    { echo "FAIL $case: $(cat "$out/$case.log")"; fail=1; continue; }
  got=$(/usr/bin/python3 -c "import json, sys; r = json.load(open(sys.argv[1]))
assert r['repair']['method'] == 'voxel' and r['repair']['voxel_size'] == 0.08, r['repair']
assert r['repair']['mean_distance_to_input'] <= r['repair']['max_distance_to_input']
print(sum(c['genus'] for c in r['components']), len(r['components']))" "$out/$case.json")
  [[ "$got" == "$want 1" ]] || { echo "FAIL $case: genus and components $got, want $want 1"; fail=1; }
  /usr/bin/python3 "$referee" "$out/$case.repaired.off" "$out/$case.json" --check-intersections --quiet \
    >"$out/$case.referee" 2>&1 || { echo "FAIL $case: the referee:"; cat "$out/$case.referee"; fail=1; }
  echo "$case: genus $want; $(sed 's/.*repair: [^:]*: //' "$out/$case.log")"
done
# The loose triangles alone enclose nothing: refused as empty, with the voxel size.
/usr/bin/python3 - "$out/soup.off" <<'PY'
import sys
with open(sys.argv[1], "w") as f:
    f.write("OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0\n4 0 0\n3 1 0\n3 0 1 2\n3 3 4 5\n")
PY
set +e
"$htloops" loops -q "$out/soup.off" --repair-method voxel >/dev/null 2>"$out/soup.err"; code=$?
set -e
if [[ $code != 7 ]] || ! grep -q "found no solid" "$out/soup.err"; then
  echo "FAIL soup: exit $code, $(cat "$out/soup.err")"; fail=1
fi
exit $fail
