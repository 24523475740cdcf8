#!/usr/bin/env bash
# The referee's own synthetic surfaces (../shared/tools/gen_meshes.py): htloops' loops on
# every valid one must pass verify_loops.py; every broken one must be refused with its
# exit code.
set -uo pipefail
htloops=$1 out=$2
tools=$(cd "$(dirname "$0")/../../../shared/tools" && pwd)
rm -rf "$out" && mkdir -p "$out"
/usr/bin/python3 "$tools/gen_meshes.py" "$out" > "$out/gen.log" 2>&1 || { echo "gen_meshes failed"; cat "$out/gen.log"; exit 1; }
fail=0
for m in genus2.ply genus3.ply nested.off sphere.ply torus.off torus_ascii.ply torus_bin.ply \
         torus_flipped.off torus_quads.obj trefoil.off two_tori.obj; do
  if ! "$htloops" loops "$out/$m" -q --json "$out/$m.ours.json" > /dev/null; then
    echo "FAIL $m: htloops failed"; fail=1; continue
  fi
  if /usr/bin/python3 "$tools/verify_loops.py" "$out/$m" "$out/$m.ours.json" --quiet > "$out/$m.verify" 2>&1; then
    echo "ok   $m: $(tail -1 "$out/$m.verify")"
  else
    echo "FAIL $m: $(cat "$out/$m.verify")"; fail=1
  fi
done
for case in coincident.off:11 open.off:8 pinched.off:9 rp2.off:10 selfint.off:13; do
  m=${case%%:*} want=${case##*:}
  "$htloops" loops "$out/$m" -q > /dev/null 2> "$out/$m.err"; got=$?
  if [[ $got == "$want" && $(wc -l < "$out/$m.err") == 1 ]]; then
    echo "ok   $m: refused with exit $got: $(cat "$out/$m.err")"
  else
    echo "FAIL $m: exit $got (want $want): $(cat "$out/$m.err")"; fail=1
  fi
done
exit $fail
