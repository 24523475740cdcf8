#!/usr/bin/env bash
# The long fuzz run of issue 17: tools/fuzz.py on many more cases than ctest's fuzz.short
# (300), failing cases saved for regression tests.
#   bench/fuzz_long.sh [HTLOOPS] [RUNS] [SEED]     defaults: build/htloops 5000 1000
# Prints the counts per outcome; exits 1 on any crash, hang, exit 16, destroyed file,
# temporary file left or error that is not one line (saved under build/fuzz-long-failures).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
htloops=${1:-$here/build/htloops}
runs=${2:-5000}
seed=${3:-1000}
# A copy: a rebuild during the run must not change the binary under test.
bin=$(mktemp /tmp/htloops-fuzz-bin.XXXXXX)
trap 'rm -f "$bin"' EXIT
cp "$htloops" "$bin"
chmod +x "$bin"
echo "bench/fuzz_long.sh: tools/fuzz.py --seed $seed --runs $runs --jobs 2 --timeout 120 --memory-mb 2048"
/usr/bin/python3 "$here/tools/fuzz.py" --htloops "$bin" --seed "$seed" --runs "$runs" --jobs 2 \
  --timeout 120 --memory-mb 2048 --save "$here/build/fuzz-long-failures"
