#!/usr/bin/env bash
# The Delaunay path on generated Delaunay surfaces of known genus
# (tools/gen_delaunay_surface.cpp): --volume-complex delaunay must detect them, give the same
# genus and loop counts per component as --volume-complex tetgen, and both reports must
# pass ../shared/tools/verify_loops.py. A shared mesh that is not a Delaunay subcomplex,
# with --delaunay, must fall back to TetGen with one warning line and still pass.
set -uo pipefail
htloops=$1 gen=$2 out=$3
tools=$(cd "$(dirname "$0")/../../../shared/tools" && pwd)
shared_mesh=$(cd "$(dirname "$0")/../../../shared/data/good" && pwd)/igltests__TinyTorus.obj
rm -rf "$out" && mkdir -p "$out"
fail=0

# method NAME.json: the volume methods of the components of genus > 0, one per line.
methods() { /usr/bin/python3 -c '
import json, sys
for c in json.load(open(sys.argv[1]))["components"]:
    if c["genus"] > 0: print(c["volume"]["method"], "|", c["volume"].get("delaunay_fallback", ""))
' "$1"; }
# counts NAME.json: genus, handles and tunnels per component.
counts() { /usr/bin/python3 -c '
import json, sys
print(" ".join("%d:%d/%d/%d" % (c["id"], c["genus"], c["handles"], c["tunnels"])
               for c in json.load(open(sys.argv[1]))["components"]))' "$1"; }
referee() { /usr/bin/python3 "$tools/verify_loops.py" "$1" "$2" --quiet > "$2.verify" 2>&1; }

for case in torus:40 genus3:50 two_tori:70; do
  shape=${case%%:*} cells=${case##*:} m=$out/$shape.ply
  if ! "$gen" "$shape" "$cells" "$m" > "$out/$shape.gen"; then
    echo "FAIL $shape: generator: $(cat "$out/$shape.gen")"; fail=1; continue
  fi
  for path in delaunay tetgen; do
    if ! "$htloops" loops "$m" -q --volume-complex $path --json "$out/$shape.$path.json" \
        > /dev/null 2> "$out/$shape.$path.err"; then
      echo "FAIL $shape --volume-complex $path: $(cat "$out/$shape.$path.err")"; fail=1; continue 2
    fi
    if [[ -s $out/$shape.$path.err ]]; then
      echo "FAIL $shape --volume-complex $path: unexpected stderr: $(cat "$out/$shape.$path.err")"; fail=1
    fi
    if ! referee "$m" "$out/$shape.$path.json"; then
      echo "FAIL $shape --volume-complex $path: referee: $(cat "$out/$shape.$path.json.verify")"; fail=1
    fi
  done
  d=$(methods "$out/$shape.delaunay.json") t=$(methods "$out/$shape.tetgen.json")
  if grep -qv '^delaunay (CGAL) | $' <<< "$d"; then
    echo "FAIL $shape: not detected as a Delaunay surface: $d"; fail=1
  fi
  if grep -q '^delaunay' <<< "$t"; then echo "FAIL $shape: --volume-complex tetgen used $t"; fail=1; fi
  cd_=$(counts "$out/$shape.delaunay.json") ct=$(counts "$out/$shape.tetgen.json")
  if [[ $cd_ != "$ct" ]]; then
    echo "FAIL $shape: delaunay $cd_ vs tetgen $ct"; fail=1
  else
    echo "ok   $shape ($(cut -d: -f2- "$out/$shape.gen")): $cd_ on both paths, $(tail -1 "$out/$shape.delaunay.json.verify")"
  fi
done

# HanTun's default (auto) tries the Delaunay path on meshes: quietly taken on a Delaunay surface,
# quietly (with -q) refused on the shared mesh, the reason in the report.
for m in "$out/torus.ply" "$shared_mesh"; do
  j=$out/auto.$(basename "$m").json
  if ! "$htloops" loops "$m" -q --engine hantun --json "$j" > /dev/null 2> "$out/auto.err" || [[ -s $out/auto.err ]]; then
    echo "FAIL auto $m: $(cat "$out/auto.err")"; fail=1; continue
  fi
  got=$(methods "$j")
  if [[ $m == "$shared_mesh" ]]; then want="tetgen*| not a Delaunay subcomplex: *"; else want="delaunay (CGAL) | "; fi
  # shellcheck disable=SC2053
  if [[ $got != $want ]]; then echo "FAIL auto $m: $got"; fail=1; else echo "ok   auto $(basename "$m"): $got"; fi
done

# Not a Delaunay subcomplex: --delaunay falls back to TetGen and says so on one line.
j=$out/fallback.json
if ! "$htloops" loops "$shared_mesh" -q --delaunay --json "$j" > /dev/null 2> "$out/fallback.err"; then
  echo "FAIL fallback: $(cat "$out/fallback.err")"; fail=1
else
  err=$(cat "$out/fallback.err") m=$(methods "$j")
  if [[ $(wc -l < "$out/fallback.err") != 1 || $err != *"not a Delaunay subcomplex: "*"; using TetGen" ]]; then
    echo "FAIL fallback: stderr was: $err"; fail=1
  elif [[ $m != tetgen*"| not a Delaunay subcomplex: "* ]]; then
    echo "FAIL fallback: report says $m"; fail=1
  elif ! referee "$shared_mesh" "$j"; then
    echo "FAIL fallback: referee: $(cat "$j.verify")"; fail=1
  else
    echo "ok   fallback: $err"
  fi
fi

# One-line usage errors.
for bad in "--delaunay --volume-complex tetgen" "--volume-complex grid"; do
  # shellcheck disable=SC2086
  "$htloops" loops "$shared_mesh" -q $bad > /dev/null 2> "$out/usage.err"; got=$?
  if [[ $got != 2 || $(wc -l < "$out/usage.err") != 1 ]]; then
    echo "FAIL $bad: exit $got: $(cat "$out/usage.err")"; fail=1
  else
    echo "ok   $bad: $(cat "$out/usage.err")"
  fi
done
exit $fail
