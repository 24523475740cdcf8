#!/usr/bin/env bash
# Bodies that touch, as multibody exports write them (tests/cli/make_dirty_solids.py): each
# case is refused without --repair with one line that names --repair; with --repair it is
# answered, every body has the genus the construction means, and the referee passes on the
# repaired surface (--write-surface) and its loops, with its check that the surface does not
# intersect itself.
# Usage: dirty_solids_check.sh HTLOOPS OUTDIR
set -euo pipefail
htloops=$1 out=$2
here=$(dirname "$0")
referee=$here/../../../shared/tools/verify_loops.py
mkdir -p "$out"
fail=0
for case in edge-cubes vertex-cubes face-cubes edge-ring face-ring ring-and-edge doubled-wall inside-out; do
  mesh=$out/$case.off
  want=$(/usr/bin/python3 "$here/make_dirty_solids.py" "$case" "$mesh")
  set +e
  "$htloops" loops -q "$mesh" >/dev/null 2>"$out/$case.err"; code=$?
  set -e
  if [[ $code == 0 || $(wc -l <"$out/$case.err") != 1 ]] || ! grep -q -- "; --repair may fix this" "$out/$case.err"; then
    echo "FAIL $case: without --repair: exit $code, $(cat "$out/$case.err")"; fail=1
  fi
  "$htloops" loops -q "$mesh" --repair --json "$out/$case.json" --write-surface "$out/$case.repaired.off" \
    >/dev/null 2>"$out/$case.log" || { echo "FAIL $case: --repair: $(cat "$out/$case.log")"; fail=1; continue; }
  got=$(/usr/bin/python3 -c "import json, sys; r = json.load(open(sys.argv[1]))
print(' '.join(map(str, sorted(c['genus'] for c in r['components']))))" "$out/$case.json")
  [[ "$got" == "$want" ]] || { echo "FAIL $case: genus $got, want $want"; fail=1; }
  /usr/bin/python3 "$referee" "$out/$case.repaired.off" "$out/$case.json" --check-intersections --quiet \
    >"$out/$case.referee" 2>&1 || { echo "FAIL $case: the referee:"; cat "$out/$case.referee"; fail=1; }
  echo "$case: genus $got; $(sed 's/.*repair: [^:]*: //' "$out/$case.log")"
done
exit $fail
