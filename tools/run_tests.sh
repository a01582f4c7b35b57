#!/usr/bin/env bash
# Sets up the machine, builds Vigil (Release) and runs the whole test suite.
# Usage: tools/run_tests.sh [extra ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."

tools/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
ctest --preset release -j "$(nproc)" "$@"
