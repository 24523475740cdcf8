#!/usr/bin/env bash
# A gyroid lattice (tools/gen_gyroid.py: N^3 voxels, P periods) through the iso-surface path,
# then its surface through tests/linking_referee.sh.
# Usage: linking_gyroid.sh HTLOOPS N PERIODS OUTDIR
set -euo pipefail
htloops=$1 n=$2 periods=$3 out=$4
mkdir -p "$out"
volume="$out/gyroid_${n}_${periods}.raw"
surface="$out/gyroid_${n}_${periods}.ply"
/usr/bin/python3 "$(dirname "$0")/../../tools/gen_gyroid.py" "$n" "$periods" "$volume"
"$htloops" loops "$volume" --dims "$n" "$n" "$n" --type uint8 --iso 128 --write-surface "$surface" -q >/dev/null
bash "$(dirname "$0")/linking_referee.sh" "$htloops" "$surface" "$out"
