#!/usr/bin/env bash
# Build the libFuzzer targets (fuzz/, clang, ASan+UBSan) in build-fuzz and run each for
# SECONDS seconds (default 60) on a corpus seeded from the repository's real inputs.
#   tools/fuzz.sh [SECONDS] [TARGET...]       e.g. tools/fuzz.sh 600 fortran asm
# Targets: fortran asm object image tape cbn digitek link console operator cpu deck.
# A crash, a sanitizer report or a hang (-timeout=10) stops with the input in
# build-fuzz/artifacts/TARGET/; the corpora grow in build-fuzz/corpus/TARGET/. Each run
# ends with a line "fuzz TARGET: N inputs executed in S s, ..." (libFuzzer's own counts).
# Set SDS_FUZZ_SEED_TOOL to an sds920 executable to seed the object, image, tape and
# card readers with generated files too (tools/test.sh passes the Release one).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
all=(fortran asm object image tape cbn digitek link console operator cpu deck)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")
build=$(realpath -m "${SDS_FUZZ_BUILD:-build-fuzz}")  # absolute: the console and operator targets chdir
jobs=${SDS_FUZZ_JOBS:-$(nproc)}

if [ -z "${SDS_FUZZ_NO_BUILD:-}" ]; then  # set it to run targets already built
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="-O1" \
    -DSDS_FUZZ=ON -DSDS_BUILD_TESTS=OFF -DSDS_BUILD_BENCH=OFF >/dev/null
  cmake --build "$build" -j "$jobs" --target "${targets[@]/#/fuzz_}"
fi

# Seeds: the repository's own inputs, copied fresh (the corpus keeps what the fuzzer added).
seed() {  # seed TARGET FILE...
  local dir=$build/corpus/$1
  shift
  mkdir -p "$dir"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$dir/seed-$(basename "$(dirname "$f")")-$(basename "$f")"; done
  return 0
}
seed fortran listings/*.f tests/fortran/corpus/*.f
seed asm fortran/runtime/*.s listings/*.s
seed link fortran/runtime/*.s listings/*.s
seed operator listings/procedures/*.op
seed console examples/*.sim
seed deck model/data/*.deck
seed tape listings/data/*.ptp
shared=${SDS_SHARED_DIR:-../shared}/sds-software
if [ -d "$shared" ]; then
  for f in "$shared"/programs/*.cbn "$shared"/decks/*/*.cbn; do
    [ -f "$f" ] && [ "$(stat -c %s "$f")" -le 65536 ] && seed cbn "$f" && seed digitek "$f"
  done
fi
# Generated seeds: objects, images, tapes and decks of the run-time's units.
tool=${SDS_FUZZ_SEED_TOOL:-}
if [ -n "$tool" ] && [ -x "$tool" ]; then
  gen=$build/seeds
  mkdir -p "$gen"
  for s in fortran/runtime/stmt.s fortran/runtime/mathsqrt.s listings/dmath1.s; do
    n=$(basename "$s" .s)
    "$tool" asm "$s" -o "$gen/$n.rel" --deck "$gen/$n.cbn" >/dev/null 2>&1 || continue
    "$tool" link "$gen/$n.rel" -o "$gen/$n.img" --tape "$gen/$n.ptp" --deck "$gen/$n-boot.cbn" >/dev/null 2>&1 || true
    seed object "$gen/$n.rel"
    seed image "$gen/$n.img"
    seed tape "$gen/$n.ptp"
    seed cbn "$gen/$n.cbn" "$gen/$n-boot.cbn"
  done
  "$tool" fortran listings/accel.f -o "$gen/accel.s" --deck "$gen/accel.cbn" >/dev/null 2>&1 && seed digitek "$gen/accel.cbn"
fi
# The CPU: words of the run-time's images as memory (any bytes will do; these start it
# among real instructions).
for f in "$build"/corpus/image/seed-*; do [ -f "$f" ] && seed cpu "$f"; done
mkdir -p "$build/corpus/cpu" && head -c 3000 /dev/urandom >"$build/corpus/cpu/seed-random" 

status=0
for t in "${targets[@]}"; do
  art=$build/artifacts/$t
  mkdir -p "$art" "$build/corpus/$t"
  log=$build/fuzz-$t.log
  regress=()
  [ -d "fuzz/regressions/$t" ] && regress=("$PWD/fuzz/regressions/$t")
  set +e
  start=$(date +%s)
  "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$art/" "$build/corpus/$t" "${regress[@]}" >"$log" 2>&1
  rc=$?
  set -e
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  secs=$(($(date +%s) - start))
  echo "fuzz $t: ${runs:-0} inputs executed in $secs s, exit $rc$( [ $rc -ne 0 ] && echo ", see $log and $art/")"
  [ $rc -ne 0 ] && { tail -40 "$log"; status=1; }
done
exit $status
