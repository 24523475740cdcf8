#!/usr/bin/env bash
# A generated surface of genus k^2 (tools/gen_holey_plate.py) through tests/linking_referee.sh.
# Usage: linking_plate.sh HTLOOPS K OUTDIR [JITTER]
set -euo pipefail
htloops=$1 k=$2 out=$3 jitter=${4:-0}
mkdir -p "$out"
mesh="$out/plate_${k}_${jitter}.off"
/usr/bin/python3 "$(dirname "$0")/../../tools/gen_holey_plate.py" "$k" "$mesh" --jitter "$jitter"
bash "$(dirname "$0")/linking_referee.sh" "$htloops" "$mesh" "$out"
