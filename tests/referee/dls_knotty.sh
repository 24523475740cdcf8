#!/usr/bin/env bash
# Figure 4 of the DLS paper, made by tools/gen_knotty_solid.cpp: a box
# with a knotted tunnel (genus 1: the inside is a knot complement) and the knotty cup
# (genus 2: a knotted tunnel and a knotted handle). The DLS engine must refuse both, in
# `loops` and in `classify`, with exit 17 and one line naming the reason; the HanTun
# engine must answer (g handles, g tunnels) and its loops must pass the referee.
# usage: dls_knotty.sh HTLOOPS GEN_KNOTTY_SOLID OUT_DIR
set -uo pipefail
htloops=$1 gen=$2 out=$3
referee=$(cd "$(dirname "$0")/../../../shared/tools" && pwd)/verify_loops.py
rm -rf "$out" && mkdir -p "$out"
fail=0
reason="the inside Voronoi 2-complex does not collapse to a graph"
source "$(dirname "$0")/dls_expect.sh"
# shape, grid spacing, genus. At these spacings the outside complex of the cup still
# collapses to a graph (a sampling artefact, see docs/design.md), so the refusal names the
# inside only; it is the inside's non-collapse that is checked on both.
for case in tunnel:0.2:1 cup:0.22:2; do
  IFS=: read -r shape h g <<< "$case"
  mesh=$out/$shape.off
  if ! "$gen" "$shape" "$h" "$mesh" > "$out/$shape.gen" 2>&1; then
    bad "$shape: gen_knotty_solid: $(cat "$out/$shape.gen")"; continue
  fi
  ok "$(cat "$out/$shape.gen")"
  # DLS loops: refused.
  expect_refusal "$shape" "loops --engine dls" "not graph-retractable; use the hantun engine$" \
    "$htloops" loops "$mesh" --engine dls -q
  # HanTun loops: g handles and g tunnels, passed by the referee.
  expect_loops "$shape" hantun "$g"
  # DLS classify of those loops: refused the same way.
  expect_refusal "$shape" "classify --engine dls" "not graph-retractable" \
    "$htloops" classify "$mesh" "$out/$shape.hantun.json" --engine dls -q
done
exit $fail
