#!/usr/bin/env bash
# Runs htloops loops --engine dls on MESH and has ../shared/tools/verify_loops.py judge every loop.
set -euo pipefail
htloops=$1 mesh=$2 out=$3
mkdir -p "$out"
name=$(basename "$mesh")
"$htloops" loops "$mesh" --engine dls --json "$out/$name.json" --polyline "$out/$name.obj" -q
referee=$(dirname "$0")/../../../shared/tools/verify_loops.py
/usr/bin/python3 "$referee" "$mesh" "$out/$name.json" --quiet
