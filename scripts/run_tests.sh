#!/usr/bin/env bash
# Quick start command 2: installs what is missing, builds everything and runs all tests.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
build=${BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPSS_BUILD_BENCHMARKS="${PSS_BUILD_BENCHMARKS:-OFF}"
cmake --build "$build" -j"$(nproc)"
cmake --build "$build" --target doc
cd "$build"
ctest --output-on-failure -j"$(nproc)"
