#!/usr/bin/env bash
# Builds the libFuzzer target fuzz_skeletonize with clang++ (CMake option PSS_BUILD_FUZZER;
# libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer; -O1 -g without NDEBUG) in
# build-fuzz, then fuzzes it from the seed corpus test/Point_set_skeletonization/fuzz/corpus.
#   scripts/run_fuzzer.sh [SECONDS] [extra libFuzzer options]     (default 60 s)
# New interesting inputs go to build-fuzz/fuzz_corpus; crashes, leaks and hangs (-timeout=20)
# to build-fuzz/fuzz_artifacts/. libFuzzer runs in fork mode and goes on after a crash; at the
# end every artifact is replayed and shown, and the script fails if there is any (every
# artifact is a finding: no library bug is known). FUZZ_SEED fixes the seed (0: random).
# Replay one file: build-fuzz/test/Point_set_skeletonization/fuzz/fuzz_skeletonize FILE
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
build=${BUILD_DIR:-build-fuzz}
seconds=${1:-60}
shift || true
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
      -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE -DPSS_BUILD_FUZZER=ON -DBUILD_TESTING=OFF -DPSS_BUILD_EXAMPLES=OFF -DPSS_BUILD_BENCHMARKS=OFF -DPSS_BUILD_DOC=OFF
cmake --build "$build" --target fuzz_skeletonize -j"$(nproc)"
fuzzer="$build/test/Point_set_skeletonization/fuzz/fuzz_skeletonize"
artifacts="$build/fuzz_artifacts"
mkdir -p "$build/fuzz_corpus" "$artifacts"
rm -f "$artifacts"/crash-* "$artifacts"/leak-* "$artifacts"/timeout-* "$artifacts"/oom-* "$artifacts"/slow-unit-*
export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
"$fuzzer" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
  -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -max_len=16384 -seed="${FUZZ_SEED:-0}" \
  -print_final_stats=1 -artifact_prefix="$artifacts/" "$@" \
  "$build/fuzz_corpus" test/Point_set_skeletonization/fuzz/corpus || status=$?

findings=0
for f in "$artifacts"/*; do
  [ -f "$f" ] || continue
  findings=$((findings + 1))
  replay=$("$fuzzer" "$f" 2>&1 || true)
  echo "fuzz: FINDING $f"
  grep -E -A12 'ERROR|runtime error|finding' <<< "$replay" | head -n 30 || true
done
echo "fuzz: libFuzzer exit $status, $findings finding(s)"
[ "$findings" -eq 0 ] && [ "$status" -eq 0 ]
