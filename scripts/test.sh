#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: install, build, run every test
# (unit tests, CLI tests on ../shared/data, and the referee on ../shared/data/good).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --tests
scripts/build.sh -DHTLOOPS_BUILD_TESTS=ON
cd build
ctest -j"$(nproc)" --output-on-failure --timeout 900
