#!/usr/bin/env bash
# The DLS detection (htloops classify --engine dls) on the referee's synthetic surfaces
# (../shared/tools/gen_meshes.py): on the loops the referee passes, every kind must be the
# one claimed; on the files with swapped kinds, every kind the other one; a diagonal is
# neither. The trefoil tube (not graph-retractable) must be refused with exit 17 and one
# line, while the HanTun engine's loops on it pass the referee.
set -uo pipefail
htloops=$1 out=$2
tools=$(cd "$(dirname "$0")/../../../shared/tools" && pwd)
rm -rf "$out" && mkdir -p "$out"
/usr/bin/python3 "$tools/gen_meshes.py" "$out" > "$out/gen.log" 2>&1 || { echo "gen_meshes failed"; cat "$out/gen.log"; exit 1; }
fail=0
# expect: same (the claimed kinds), swapped (the other kind), or a list of kinds
check() {
  local mesh=$1 loops=$2 expect=$3
  if ! "$htloops" classify "$out/$mesh" "$out/$loops" --engine dls -q --json "$out/$loops.dls.json" > "$out/$loops.dls.txt" 2>&1; then
    echo "FAIL $mesh $loops: htloops failed: $(cat "$out/$loops.dls.txt")"; fail=1; return
  fi
  if /usr/bin/python3 - "$out/$loops" "$out/$loops.dls.json" "$expect" <<'PY'
import json, sys
given = [l["kind"] for l in json.load(open(sys.argv[1]))["loops"]]
got = [l["kind"] for l in json.load(open(sys.argv[2]))["loops"]]
mod2 = [l["kind_mod2"] for l in json.load(open(sys.argv[2]))["loops"]]
other = {"handle": "tunnel", "tunnel": "handle"}
exp = {"same": given, "swapped": [other[k] for k in given]}.get(sys.argv[3]) or sys.argv[3].split(",")
ok = got == exp and mod2 == exp
print(("ok  " if ok else "BAD ") + "got %s, want %s" % (got, exp))
sys.exit(0 if ok else 1)
PY
  then echo "ok   $mesh $loops"; else echo "FAIL $mesh $loops"; fail=1; fi
}
for m in torus genus2 genus3; do
  ext=off; [[ $m != torus ]] && ext=ply
  if /usr/bin/python3 "$tools/verify_loops.py" "$out/$m.$ext" "$out/$m.loops.json" --quiet > "$out/$m.verify" 2>&1; then
    echo "ok   referee passes $m.loops.json"
  else
    echo "FAIL referee on $m.loops.json: $(cat "$out/$m.verify")"; fail=1
  fi
  check "$m.$ext" "$m.loops.json" same
  check "$m.$ext" "$m.bad-swapped.json" swapped
done
check torus.off torus.ok-variants.json same
check torus_flipped.off torus.loops.json same
check torus.off torus.bad-diagonal-handle.json neither,tunnel
check genus2.ply genus2.bad-swapped-one.json handle,handle,tunnel,tunnel  # first handle and tunnel claimed swapped
check two_tori.obj two_tori.loops.json same
check two_tori.obj two_tori.bad-swapped-second.json handle,tunnel,tunnel,handle
check nested.off nested.loops.json same
# Bad loops: one line, the malformed-input exit code.
for case in torus.bad-nonedge.json:4 torus.bad-out-of-range.json:4; do
  f=${case%%:*} want=${case##*:}
  "$htloops" classify "$out/torus.off" "$out/$f" --engine dls -q > /dev/null 2> "$out/$f.err"; got=$?
  if [[ $got == "$want" && $(wc -l < "$out/$f.err") == 1 ]]; then
    echo "ok   $f refused: $(cat "$out/$f.err")"
  else
    echo "FAIL $f: exit $got (want $want): $(cat "$out/$f.err")"; fail=1
  fi
done
# Generation: dls loops must pass the referee.
for m in torus.off genus2.ply genus3.ply two_tori.obj nested.off torus_quads.obj; do
  if "$htloops" loops "$out/$m" --engine dls -q --json "$out/$m.dls-loops.json" > /dev/null 2> "$out/$m.dls-loops.err" &&
     /usr/bin/python3 "$tools/verify_loops.py" "$out/$m" "$out/$m.dls-loops.json" --quiet > "$out/$m.dls-verify" 2>&1; then
    echo "ok   $m: dls loops pass the referee: $(tail -1 "$out/$m.dls-verify")"
  else
    echo "FAIL $m: dls loops: $(cat "$out/$m.dls-loops.err" "$out/$m.dls-verify" 2>/dev/null)"; fail=1
  fi
done
"$htloops" loops "$out/trefoil.off" --engine dls -q > /dev/null 2> "$out/trefoil.loops.err"; got=$?
if [[ $got == 17 && $(wc -l < "$out/trefoil.loops.err") == 1 ]]; then
  echo "ok   trefoil.off: htloops loops --engine dls refused with exit 17"
else
  echo "FAIL trefoil.off: htloops loops --engine dls exit $got: $(cat "$out/trefoil.loops.err")"; fail=1
fi
# The trefoil tube: refused by dls, solved by hantun.
"$htloops" classify "$out/trefoil.off" "$out/trefoil.loops.json" --engine dls -q > /dev/null 2> "$out/trefoil.err"; got=$?
if [[ $got == 17 && $(wc -l < "$out/trefoil.err") == 1 ]] && grep -q "not graph-retractable" "$out/trefoil.err"; then
  echo "ok   trefoil.off refused by dls: $(cat "$out/trefoil.err")"
else
  echo "FAIL trefoil.off: dls exit $got: $(cat "$out/trefoil.err")"; fail=1
fi
if "$htloops" loops "$out/trefoil.off" -q --json "$out/trefoil.ours.json" > /dev/null &&
   /usr/bin/python3 "$tools/verify_loops.py" "$out/trefoil.off" "$out/trefoil.ours.json" --quiet > "$out/trefoil.verify" 2>&1; then
  echo "ok   trefoil.off hantun loops pass the referee: $(tail -1 "$out/trefoil.verify")"
else
  echo "FAIL trefoil.off hantun: $(cat "$out/trefoil.verify" 2>/dev/null)"; fail=1
fi
exit $fail
