#!/usr/bin/env bash
# Repair on request, judged by the referee: MESH (closed, OFF) is broken in each way
# of tests/make_broken_mesh.py. Without --repair, htloops refuses it with one line that names
# --repair; with --repair, the repaired surface (--write-surface) passes the referee with the
# loops htloops reports, every component has the genus of the original's (the pinched case:
# two copies of it), and the loop lengths are the original's (exactly where repair restores
# the original faces, within 2% where it fills a hole with new ones, 1% where it moved the
# split vertex).
# Usage: repair_check.sh HTLOOPS MESH OUTDIR
set -euo pipefail
htloops=$1 mesh=$2 out=$3
here=$(dirname "$0")
referee=$here/../../../shared/tools/verify_loops.py
name=$(basename "$mesh" .off)
mkdir -p "$out"
fail=0

# "genus list; number of loops; total handle length; total tunnel length" of a report.
summary() {
  /usr/bin/python3 - "$1" "${2:-1}" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
copies = int(sys.argv[2])
genus = sorted(c["genus"] for c in r["components"])
h = sum(l["length"] for l in r["loops"] if l["kind"] == "handle") / copies
t = sum(l["length"] for l in r["loops"] if l["kind"] == "tunnel") / copies
print(" ".join(map(str, genus)), len(r["loops"]) // copies, "%.12g %.12g" % (h, t))
PY
}

"$htloops" loops -q "$mesh" --json "$out/$name.json" >/dev/null
read -r -a want <<<"$(summary "$out/$name.json")"
echo "original: ${want[*]}"

for case in deleted-face deleted-ring seam duplicate-faces pinched dust; do
  ext=off; [[ $case == seam ]] && ext=obj
  broken="$out/$name.$case.$ext"
  /usr/bin/python3 "$here/make_broken_mesh.py" "$case" "$mesh" "$broken"
  set +e
  "$htloops" loops -q "$broken" >/dev/null 2>"$out/$name.$case.err"; code=$?
  set -e
  if [[ $code == 0 || $(wc -l <"$out/$name.$case.err") != 1 ]] || ! grep -q -- "--repair" "$out/$name.$case.err"; then
    echo "FAIL $case: without --repair: exit $code, $(cat "$out/$name.$case.err")"; fail=1
  fi
  flags=(--repair)
  [[ $case == dust ]] && flags+=(--min-faces 2)
  "$htloops" loops -q "$broken" "${flags[@]}" --json "$out/$name.$case.json" \
    --write-surface "$out/$name.$case.repaired.off" >/dev/null 2>"$out/$name.$case.log" || {
    echo "FAIL $case: --repair: $(cat "$out/$name.$case.log")"; fail=1; continue; }
  if ! grep -q "repair: " "$out/$name.$case.log"; then
    echo "FAIL $case: no repair line on stderr"; fail=1
  fi
  /usr/bin/python3 "$referee" "$out/$name.$case.repaired.off" "$out/$name.$case.json" --quiet \
    >"$out/$name.$case.referee" 2>&1 || { echo "FAIL $case: the referee:"; cat "$out/$name.$case.referee"; fail=1; }
  copies=1; [[ $case == pinched ]] && copies=2
  read -r -a got <<<"$(summary "$out/$name.$case.json" $copies)"
  tolerance=0; [[ $case == deleted-* ]] && tolerance=0.02
  [[ $case == pinched ]] && tolerance=0.01  # the split vertex moved into its fan
  n=${#got[@]}
  want_genus="${want[*]:0:${#want[@]}-3}"
  if [[ $case == pinched ]]; then  # two copies: every genus twice
    want_genus=$(tr ' ' '\n' <<<"$want_genus $want_genus" | sort -n | tr '\n' ' ' | sed 's/ $//')
  fi
  if [[ "${got[*]:0:n-3}" != "$want_genus" || ${got[n-3]} != "${want[${#want[@]}-3]}" ]]; then
    echo "FAIL $case: genus/loops ${got[*]:0:n-2}, want $want_genus / ${want[${#want[@]}-3]}"; fail=1
  fi
  if ! /usr/bin/python3 -c "
import sys
g = [float(x) for x in sys.argv[1:3]]; w = [float(x) for x in sys.argv[3:5]]; tol = float(sys.argv[5])
sys.exit(0 if all(abs(a - b) <= tol * b + 1e-9 * b for a, b in zip(g, w)) else 1)" \
      "${got[n-2]}" "${got[n-1]}" "${want[${#want[@]}-2]}" "${want[${#want[@]}-1]}" $tolerance; then
    echo "FAIL $case: loop lengths ${got[n-2]} ${got[n-1]}, want ${want[${#want[@]}-2]} ${want[${#want[@]}-1]} (tolerance $tolerance)"; fail=1
  fi
  echo "$case: $(grep 'repair: ' "$out/$name.$case.log" | sed 's/.*: //'); ${got[*]}"
done
exit $fail
