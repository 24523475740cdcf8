#!/usr/bin/env bash
# Runs htloops' HanTun engine on MESH and has ../shared/tools/verify_loops.py judge every
# loop (the default engine, linking, has tests/linking_referee.sh).
set -euo pipefail
htloops=$1 mesh=$2 out=$3
mkdir -p "$out"
name=$(basename "$mesh")
"$htloops" loops "$mesh" --engine hantun --json "$out/$name.json" --polyline "$out/$name.obj" -q
referee=$(dirname "$0")/../../../shared/tools/verify_loops.py
/usr/bin/python3 "$referee" "$mesh" "$out/$name.json" --quiet
