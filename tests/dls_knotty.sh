#!/usr/bin/env bash
# Figure 4 of the DLS paper (issue 5, item 6), made by tools/gen_knotty_solid.cpp: a box
# with a knotted tunnel (genus 1: the inside is a knot complement) and the knotty cup
# (genus 2: a knotted tunnel and a knotted handle). The DLS engine must refuse both, in
# `loops` and in `classify`, with exit 17 and one line naming the reason; the HanTun
# engine must answer (g handles, g tunnels) and its loops must pass the referee.
# usage: dls_knotty.sh HTLOOPS GEN_KNOTTY_SOLID OUT_DIR
set -uo pipefail
htloops=$1 gen=$2 out=$3
referee=$(cd "$(dirname "$0")/../../shared/tools" && pwd)/verify_loops.py
rm -rf "$out" && mkdir -p "$out"
fail=0
reason="the inside Voronoi 2-complex does not collapse to a graph"
# expect_refusal SHAPE WHAT TAIL COMMAND...: COMMAND exits 17 with one stderr line that
# names $reason and matches TAIL.
expect_refusal() {
  local shape=$1 what=$2 tail=$3; shift 3
  local err="$out/$shape.${what// /_}.err"
  "$@" > /dev/null 2> "$err"; local got=$?
  if [[ $got == 17 && $(wc -l < "$err") == 1 ]] && grep -q "$reason" "$err" && grep -q "$tail" "$err"; then
    echo "ok   $shape: $what refused: $(cat "$err")"
  else
    echo "FAIL $shape: $what exit $got (want 17): $(cat "$err")"; fail=1
  fi
}
# shape, grid spacing, genus. At these spacings the outside complex of the cup still
# collapses to a graph (a sampling artefact, see docs/design.md), so the refusal names the
# inside only; it is the inside's non-collapse that is checked on both.
for case in tunnel:0.2:1 cup:0.22:2; do
  IFS=: read -r shape h g <<< "$case"
  mesh=$out/$shape.off
  if ! "$gen" "$shape" "$h" "$mesh" > "$out/$shape.gen" 2>&1; then
    echo "FAIL $shape: gen_knotty_solid: $(cat "$out/$shape.gen")"; fail=1; continue
  fi
  echo "ok   $(cat "$out/$shape.gen")"
  # DLS loops: refused.
  expect_refusal "$shape" "loops --engine dls" "not graph-retractable; use the hantun engine$" \
    "$htloops" loops "$mesh" --engine dls -q
  # HanTun loops: g handles and g tunnels, passed by the referee.
  if "$htloops" loops "$mesh" -q --json "$out/$shape.loops.json" > /dev/null 2> "$out/$shape.loops.err" &&
     /usr/bin/python3 - "$out/$shape.loops.json" "$g" <<'PY'
import json, sys
kinds = [l["kind"] for l in json.load(open(sys.argv[1]))["loops"]]
g = int(sys.argv[2])
sys.exit(0 if kinds.count("handle") == g and kinds.count("tunnel") == g and len(kinds) == 2 * g else 1)
PY
  then
    if /usr/bin/python3 "$referee" "$mesh" "$out/$shape.loops.json" --quiet > "$out/$shape.verify" 2>&1; then
      echo "ok   $shape: hantun $g handles + $g tunnels pass the referee: $(tail -1 "$out/$shape.verify")"
    else
      echo "FAIL $shape: referee on hantun loops: $(cat "$out/$shape.verify")"; fail=1
    fi
  else
    echo "FAIL $shape: hantun loops: $(cat "$out/$shape.loops.err") (want $g handles, $g tunnels)"; fail=1
  fi
  # DLS classify of those loops: refused the same way.
  expect_refusal "$shape" "classify --engine dls" "not graph-retractable" \
    "$htloops" classify "$mesh" "$out/$shape.loops.json" --engine dls -q
done
exit $fail
