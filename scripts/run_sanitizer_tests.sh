#!/usr/bin/env bash
# Builds the test executables and the program with AddressSanitizer and UndefinedBehaviorSanitizer
# (CMake option PSS_SANITIZE; -O1 -g; clang++ by default, which compiles them faster than g++
# and adds UBSan's float-cast-overflow check; PSS_SANITIZER_CXX=g++ to change) in build-asan,
# and runs them with ctest. A sanitizer report fails the test that triggered it.
# The four small example programs of the manual are left out (4 more translation units, about
# 4 minutes on 2 cores); PSS_SANITIZE_EXAMPLES=1 builds and runs them too.
# Extra arguments go to ctest (e.g. -R test_robustness). BUILD_DIR sets the build directory.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
build=${BUILD_DIR:-build-asan}
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER="${PSS_SANITIZER_CXX:-clang++}" -DPSS_SANITIZE=ON \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
      -DPSS_BUILD_BENCHMARKS=OFF -DPSS_BUILD_DOC=OFF
# test_quality and test_pipeline are left out: the stages that test_robustness runs on many
# inputs, on larger ones (40-70 s per test_quality test under ASan); with them CI would pass
# its 30 minutes (29.2 min measured with test_pipeline in).
targets="test_front_stages test_clustering test_skeleton_graph test_io test_robustness skeletonize_point_set"
# package_install_and_consume builds a project of its own, without the sanitizers.
exclude="test_quality|test_pipeline|package_install_and_consume|NOT_BUILT"
if [ "${PSS_SANITIZE_EXAMPLES:-0}" = 1 ]; then
  cmake --build "$build" -j"$(nproc)"
else
  cmake --build "$build" --target $targets -j"$(nproc)"
  exclude="$exclude|compilation_of__|execution___of__|check_build_system|Point_set_skeletonization_(Setup|Cleanup)Fixture"
fi
export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd "$build"
ctest --output-on-failure -j"$(nproc)" -E "$exclude" "$@"
