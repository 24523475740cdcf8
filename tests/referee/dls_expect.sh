# Shared by tests/dls_knotty.sh and tests/dls_house.sh (sourced): checks of one engine's
# answer on a generated shape. Uses $htloops, $out, $referee and $reason; sets fail=1 on a
# failure.
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=1; }
# expect_refusal SHAPE WHAT TAIL COMMAND...: COMMAND exits 17 with one stderr line that
# names $reason and ends with TAIL.
expect_refusal() {
  local shape=$1 what=$2 tail=$3; shift 3
  local err="$out/$shape.${what// /_}.err"
  "$@" > /dev/null 2> "$err"; local got=$?
  if [[ $got == 17 && $(wc -l < "$err") == 1 ]] && grep -q "$reason" "$err" && grep -q "$tail" "$err"; then
    ok "$shape: $what refused: $(cat "$err")"
  else
    bad "$shape: $what exit $got (want 17): $(cat "$err")"
  fi
}
# expect_loops SHAPE ENGINE G: `loops --engine ENGINE` exits 0 with G handles and G tunnels,
# and the referee passes them (writes $out/SHAPE.ENGINE.json).
expect_loops() {
  local shape=$1 engine=$2 g=$3 mesh=$out/$1.off json=$out/$1.$2.json
  if "$htloops" loops "$mesh" --engine "$engine" -q --json "$json" > /dev/null 2> "$out/$shape.$engine.err" &&
     /usr/bin/python3 - "$json" "$g" <<'PY'
import json, sys
kinds = [l["kind"] for l in json.load(open(sys.argv[1]))["loops"]]
g = int(sys.argv[2])
sys.exit(0 if kinds.count("handle") == g and kinds.count("tunnel") == g and len(kinds) == 2 * g else 1)
PY
  then
    if /usr/bin/python3 "$referee" "$mesh" "$json" --quiet > "$out/$shape.$engine.verify" 2>&1; then
      ok "$shape: $engine $g handles + $g tunnels pass the referee: $(tail -1 "$out/$shape.$engine.verify")"
    else
      bad "$shape: referee on $engine loops: $(cat "$out/$shape.$engine.verify")"
    fi
  else
    bad "$shape: $engine loops: $(cat "$out/$shape.$engine.err") (want $g handles, $g tunnels)"
  fi
}
