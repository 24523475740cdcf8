#!/usr/bin/env bash
# A real scan from Debian's insighttoolkit5-examples (a 128x128x62 T1 MRI with a k-means
# label map): the surface of the labels >= 4 (--iso 4) is extracted, its loops computed
# and judged by the referee. Skipped (77) when the package is not installed.
set -euo pipefail
htloops=$1 out=$2
data=/usr/share/doc/insighttoolkit5-examples/examples/Data/KmeansTest_T1RawSkullStrip.nii.gz
[[ -f $data ]] || { echo "skipped: $data not installed (apt-get install insighttoolkit5-examples)"; exit 77; }
mkdir -p "$out"
"$htloops" loops "$data" --iso 4 --json "$out/mri.json" --write-surface "$out/mri.ply" -q
referee=$(dirname "$0")/../../../shared/tools/verify_loops.py
/usr/bin/python3 "$referee" "$out/mri.ply" "$out/mri.json" --quiet
