#!/usr/bin/env bash
# Quick start command 2: installs what is missing, builds everything and runs all tests.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
build=${BUILD_DIR:-build}
# The Python module and its tests use the interpreter that has Debian's numpy and pytest (not
# whichever python3 comes first on the PATH); PSS_PYTHON chooses another.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPSS_BUILD_BENCHMARKS="${PSS_BUILD_BENCHMARKS:-OFF}" \
      -DPython3_EXECUTABLE="${PSS_PYTHON:-/usr/bin/python3}"
cmake --build "$build" -j"$(nproc)"
cmake --build "$build" --target doc
cd "$build"
ctest --output-on-failure -j"$(nproc)"
