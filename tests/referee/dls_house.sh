#!/usr/bin/env bash
# Bing's house with two rooms, thickened (tools/knotty_solid.hpp, made by
# tools/gen_knotty_solid.cpp): a contractible 2-complex with no free edge, so the inside
# Voronoi complex, which follows the medial axis, cannot collapse to a graph.
#   house-handle (genus 1, the house with a solid handle outside): the DLS engine must
#     refuse, in `loops` and in `classify`, with exit 17 and one line naming the inside's
#     non-collapse; the HanTun engine answers 1 handle + 1 tunnel and the referee passes.
#   house-slit (genus 1, the control: the same house with a slit in the middle floor, whose
#     free edges let everything collapse to a circle): the DLS engine must answer, 1 handle
#     + 1 tunnel, the referee passing them, and classify HanTun's loops as HanTun does. This
#     is what makes the refusal above the house's doing and not the walls' sampling.
#   house (genus 0, a 3-ball): nothing to refuse; both engines answer "no loops".
# usage: dls_house.sh HTLOOPS GEN_KNOTTY_SOLID OUT_DIR
set -uo pipefail
htloops=$1 gen=$2 out=$3
referee=$(cd "$(dirname "$0")/../../../shared/tools" && pwd)/verify_loops.py
rm -rf "$out" && mkdir -p "$out"
fail=0
h=0.25  # walls 0.4 thick: 1.6 grid steps; about 39k faces each
reason="the inside Voronoi 2-complex does not collapse to a graph"
source "$(dirname "$0")/dls_expect.sh"
for case in house-handle:1 house-slit:1 house:0; do
  IFS=: read -r shape g <<< "$case"
  mesh=$out/$shape.off
  if ! "$gen" "$shape" "$h" "$mesh" > "$out/$shape.gen" 2>&1; then
    bad "$shape: gen_knotty_solid: $(cat "$out/$shape.gen")"; continue
  fi
  ok "$(cat "$out/$shape.gen")"
  expect_loops "$shape" hantun "$g"
  case $shape in
    house-handle)
      expect_refusal "$shape" "loops --engine dls" "not graph-retractable; use the hantun engine$" \
        "$htloops" loops "$mesh" --engine dls -q
      expect_refusal "$shape" "classify --engine dls" "not graph-retractable; use the exact engine$" \
        "$htloops" classify "$mesh" "$out/$shape.hantun.json" --engine dls -q ;;
    house-slit)
      expect_loops "$shape" dls "$g"
      # DLS classify of HanTun's loops: the same labels as HanTun gave them.
      if "$htloops" classify "$mesh" "$out/$shape.hantun.json" --engine dls -q \
           --json "$out/$shape.classify.json" > /dev/null 2> "$out/$shape.classify.err" &&
         /usr/bin/python3 - "$out/$shape.hantun.json" "$out/$shape.classify.json" <<'PY'
import json, sys
want = [l["kind"] for l in json.load(open(sys.argv[1]))["loops"]]
got = [l["kind"] for l in json.load(open(sys.argv[2]))["loops"]]
sys.exit(0 if got == want else 1)
PY
      then ok "$shape: classify --engine dls labels HanTun's loops as HanTun does"
      else bad "$shape: classify --engine dls: $(cat "$out/$shape.classify.err")"
      fi ;;
    house)
      expect_loops "$shape" dls 0 ;;
  esac
done
exit $fail
