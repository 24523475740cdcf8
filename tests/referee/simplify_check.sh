#!/usr/bin/env bash
# Checks `htloops simplify` on MESH with tools that are not the project's own:
#   --genus0  : the referee (../shared/tools/verify_loops.py) reads the output as a closed,
#               manifold, oriented surface and finds genus 0 on every component; TetGen's
#               own `tetgen -d` finds no intersecting faces.
#   --genus0 --surface-loops (surface): as --genus0, with loops from the surface alone in
#               every round (no TetGen); every removal must report that source.
#   --count 1 : the referee's genus of the output is the input's minus one; the loops htloops
#               finds on the output pass the referee; `tetgen -d` finds no intersections; and
#               the input loops reported as kept still classify as the same kind.
# Usage: simplify_check.sh HTLOOPS MESH OUTDIR [genus0|count1|both|surface]
set -euo pipefail
# With HTLOOPS_ENGINE set (hantun or linking), every simplify runs with --engine.
htloops=$1 mesh=$2 out=$3 what=${4:-both}
engine=()
if [[ -n "${HTLOOPS_ENGINE:-}" ]]; then engine=(--engine "$HTLOOPS_ENGINE"); fi
mkdir -p "$out"
name=$(basename "$mesh")
referee=$(dirname "$0")/../../../shared/tools/verify_loops.py
echo '{"loops": []}' >"$out/$name.none.json"

# Sum of the referee's per-component genus of a mesh.
referee_genus() {
  { /usr/bin/python3 "$referee" "$1" "$out/$name.none.json" 2>&1 || true; } |
    sed -n 's/^\[comp [0-9]*\] genus \([0-9]*\) .*/\1/p' | awk '{s += $1} END {print s + 0}'
}
no_intersections() {
  local log
  log=$(cd "$(dirname "$1")" && timeout 600 tetgen -d "$(basename "$1")" 2>&1 || true)
  if ! grep -q "No faces are intersecting" <<<"$log"; then
    echo "FAIL: tetgen -d finds intersecting faces in $1:"
    grep -i -m 5 "intersect" <<<"$log" || echo "$log" | tail -5
    exit 1
  fi
}

genus_in=$(referee_genus "$mesh")
echo "input genus (referee): $genus_in"

if [[ $what == genus0 || $what == both || $what == surface ]]; then
  flags=() g0="$out/${name%.*}.genus0.off" want_source=""
  if [[ $what == surface ]]; then
    flags=(--surface-loops) g0="$out/${name%.*}.genus0-surface.off" want_source=surface
  fi
  "$htloops" simplify "$mesh" -o "$g0" --genus0 "${flags[@]}" "${engine[@]}" --json "$g0.json" -q
  log=$(/usr/bin/python3 "$referee" "$g0" "$out/$name.none.json" 2>&1) || {
    echo "FAIL: the referee rejects $g0:"; echo "$log"; exit 1; }
  bad=$(sed -n 's/^\[comp [0-9]*\] genus \([0-9]*\) .*/\1/p' <<<"$log" | grep -vc '^0$' || true)
  if [[ $bad != 0 ]]; then
    echo "FAIL: $bad component(s) of $g0 have genus > 0"; grep '\] genus' <<<"$log"; exit 1
  fi
  no_intersections "$g0"
  # The report is honest: one removal per unit of genus the referee saw go, each with its
  # method and the source of its loop.
  /usr/bin/python3 - "$g0.json" "$genus_in" "$want_source" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
removed = r["removed"]
if len(removed) != int(sys.argv[2]):
    sys.exit("FAIL: %d removals reported for a genus drop of %s" % (len(removed), sys.argv[2]))
for x in removed:
    assert x["method"] in ("surgery", "volume") and x["loop_source"] in (
        "hantun", "hantun-unshortened", "linking", "linking-unshortened", "surface"), x
    assert x["operation"] == ("cut" if x["kind"] == "handle" else "fill"), x
sources = sorted(set(x["loop_source"] for x in removed))
if sys.argv[3] and sources != [sys.argv[3]] and removed:
    sys.exit("FAIL: loop sources %s, expected only %s" % (sources, sys.argv[3]))
print("removals: %d (loop sources: %s)" % (len(removed), ", ".join(sources) or "none"))
EOF
  echo "genus0: PASS (every component genus 0, no intersections)"
fi

if [[ $what == count1 || $what == both ]]; then
  c1="$out/${name%.*}.count1.off"
  "$htloops" simplify "$mesh" -o "$c1" --count 1 "${engine[@]}" --json "$c1.json" -q
  genus_out=$(referee_genus "$c1")
  if [[ $genus_out != $((genus_in - 1)) ]]; then
    echo "FAIL: genus $genus_in -> $genus_out with --count 1"; exit 1
  fi
  no_intersections "$c1"
  "$htloops" loops "$c1" --json "$c1.loops.json" -q >/dev/null
  /usr/bin/python3 "$referee" "$c1" "$c1.loops.json" --quiet
  # Kept input loops: same kind on the output (exact classification).
  /usr/bin/python3 - "$c1.json" "$c1.kept.json" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
json.dump({"loops": r["kept_loops"]}, open(sys.argv[2], "w"))
EOF
  "$htloops" classify "$c1" "$c1.kept.json" --json "$c1.kept.classes.json" -q >/dev/null
  /usr/bin/python3 - "$c1.kept.json" "$c1.kept.classes.json" <<'EOF'
import json, sys
kept = json.load(open(sys.argv[1]))["loops"]
got = json.load(open(sys.argv[2]))["loops"]
assert len(kept) == len(got), (len(kept), len(got))
wrong = [i for i, (a, b) in enumerate(zip(kept, got)) if a["kind"] != b["kind"]]
if wrong:
    sys.exit("FAIL: kept loops changed kind: %s" % wrong)
print("kept loops: %d, all of the same kind on the output" % len(kept))
EOF
  echo "count1: PASS (genus $genus_in -> $genus_out)"
fi
