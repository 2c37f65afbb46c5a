#!/usr/bin/env bash
# Emulated instruction rate of sds920 against SIMH's /usr/bin/sds on the same scripts, in
# the same run (best of 3 each), and the ratio. Usage: bench/compare_simh.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
shared=$(cd "$here/../shared" && pwd)
sds920=$build/app/sds920
command -v sds >/dev/null || { echo "SIMH's sds not installed (apt-get install simh)"; exit 2; }
for name in bench_add bench_muldiv; do
  script=$shared/simh/$name.sim
  ours=$("$sds920" bench --repeat 3 "$script" | sed -n 's/.*= \([0-9.]*\) M instructions\/s.*/\1/p')
  n=$("$sds920" bench --repeat 1 "$script" | sed -n 's/.*: \([0-9]*\) instructions in.*/\1/p')
  best=999
  for _ in 1 2 3; do
    t0=$(date +%s.%N); sds "$script" < /dev/null > /dev/null; t1=$(date +%s.%N)
    best=$(awk -v a="$t0" -v c="$t1" -v b="$best" 'BEGIN{d = c - a; print (d < b) ? d : b}')
  done
  simh=$(awk -v n="$n" -v t="$best" 'BEGIN{printf "%.1f", n / t / 1e6}')
  ratio=$(awk -v a="$ours" -v b="$simh" 'BEGIN{printf "%.2f", a / b}')
  printf '%-13s sds920 %7.1f M instr/s   SIMH %7.1f M instr/s   ratio %sx\n' "$name" "$ours" "$simh" "$ratio"
done
