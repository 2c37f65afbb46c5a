#!/usr/bin/env bash
# The whole test suite: a Release build running every test, and an ASan+UBSan build running
# all but the slow ones and the web page's (its WebAssembly build has no sanitizers).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# With SDS920_NO_SKIPS=1 (.ci/run sets it where ../shared exists) a skipped test fails the run:
# a test that needs ../shared or /usr/bin/sds must run wherever they are there.
no_skips() {
  local log=$1
  if [ "${SDS920_NO_SKIPS:-}" = 1 ] && grep -q "(Skipped)" "$log"; then
    echo "tools/test.sh: tests skipped although ../shared is there (SDS920_NO_SKIPS=1):" >&2
    grep "(Skipped)" "$log" >&2
    return 1
  fi
}
log=$(mktemp)
trap 'rm -f "$log"' EXIT
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs" | tee "$log"
no_skips "$log"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSDS_SANITIZE=ON -DSDS_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="-O1" >/dev/null
cmake --build build-asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS=suppressions=$PWD/tools/lsan.supp:print_suppressions=0 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE "slow|web" | tee "$log"
no_skips "$log"
# The libFuzzer targets (clang), 30 s each on corpora seeded from the repository (and
# from files the Release build generates), after their regression inputs (fuzz/regressions).
SDS_FUZZ_SEED_TOOL=$PWD/build/app/sds920 bash tools/fuzz.sh "${SDS_FUZZ_SECONDS:-30}"
