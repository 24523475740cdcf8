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
  reason="the inside Voronoi 2-complex does not collapse to a graph"
  # DLS loops: refused.
  "$htloops" loops "$mesh" --engine dls -q > /dev/null 2> "$out/$shape.dls-loops.err"; got=$?
  if [[ $got == 17 && $(wc -l < "$out/$shape.dls-loops.err") == 1 ]] &&
     grep -q "$reason" "$out/$shape.dls-loops.err" &&
     grep -q "not graph-retractable; use the hantun engine$" "$out/$shape.dls-loops.err"; then
    echo "ok   $shape: loops --engine dls refused: $(cat "$out/$shape.dls-loops.err")"
  else
    echo "FAIL $shape: loops --engine dls exit $got (want 17): $(cat "$out/$shape.dls-loops.err")"; fail=1
  fi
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
  "$htloops" classify "$mesh" "$out/$shape.loops.json" --engine dls -q > /dev/null 2> "$out/$shape.dls-classify.err"; got=$?
  if [[ $got == 17 && $(wc -l < "$out/$shape.dls-classify.err") == 1 ]] &&
     grep -q "$reason" "$out/$shape.dls-classify.err" &&
     grep -q "not graph-retractable" "$out/$shape.dls-classify.err"; then
    echo "ok   $shape: classify --engine dls refused: $(cat "$out/$shape.dls-classify.err")"
  else
    echo "FAIL $shape: classify --engine dls exit $got (want 17): $(cat "$out/$shape.dls-classify.err")"; fail=1
  fi
done
exit $fail
