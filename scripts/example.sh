#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: install, build, run on the bundled example.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh -DHTLOOPS_BUILD_TESTS=OFF
mkdir -p out
build/htloops loops examples/eight.off --json out/eight.json --polyline out/eight.obj
echo "wrote out/eight.json (report) and out/eight.obj (loops as polylines)"
