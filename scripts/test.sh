#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: install, build, run every test
# (unit tests, CLI tests on ../shared/data, the referee on ../shared/data/good, and the
# Python module's and batch mode's pytest suite with its offline venv install).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --tests
scripts/build.sh -DHTLOOPS_BUILD_TESTS=ON -DHTLOOPS_PYTHON=ON
cd build
ctest -j"$(nproc)" --output-on-failure --timeout 900
