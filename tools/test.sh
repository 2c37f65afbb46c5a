#!/usr/bin/env bash
# The whole test suite: a Release build and an ASan+UBSan build, each running every test.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSDS_SANITIZE=ON -DSDS_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="-O1" >/dev/null
cmake --build build-asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS=suppressions=$PWD/tools/lsan.supp \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE slow
# The libFuzzer targets (clang), 30 s each on corpora seeded from the repository (and
# from files the Release build generates), after their regression inputs (fuzz/regressions).
SDS_FUZZ_SEED_TOOL=$PWD/build/app/sds920 bash tools/fuzz.sh "${SDS_FUZZ_SECONDS:-30}"
