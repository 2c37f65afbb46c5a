#!/usr/bin/env bash
# Emulated instruction rate of sds920 against SIMH's /usr/bin/sds on the same scripts, in
# the same run (best of 3 each), and the ratio, by wall-clock time and by CPU time (user +
# system; steadier on a shared machine). Usage: bench/compare_simh.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
shared=$(cd "$here/../shared" && pwd)
sds920=$build/app/sds920
command -v sds >/dev/null || { echo "SIMH's sds not installed (apt-get install simh)"; exit 2; }
for name in bench_add bench_muldiv; do
  script=$shared/simh/$name.sim
  line=$("$sds920" bench --repeat 3 "$script")
  n=$(sed -n 's/.*: \([0-9]*\) instructions in.*/\1/p' <<<"$line")
  ours=$(sed -n 's/.*= \([0-9.]*\) M instructions\/s.*/\1/p' <<<"$line")
  ours_cpu=$(sed -n 's/.*(CPU \([0-9.]*\) s).*/\1/p' <<<"$line")
  best=999 best_cpu=999
  for _ in 1 2 3; do
    t=$( { TIMEFORMAT='%R %U %S'; time sds "$script" < /dev/null > /dev/null 2>&1; } 2>&1 | tail -1)
    read -r wall user sys <<<"$t"
    best=$(awk -v a="$wall" -v b="$best" 'BEGIN{print (a < b) ? a : b}')
    best_cpu=$(awk -v u="$user" -v s="$sys" -v b="$best_cpu" 'BEGIN{c = u + s; print (c < b) ? c : b}')
  done
  simh=$(awk -v n="$n" -v t="$best" 'BEGIN{printf "%.1f", n / t / 1e6}')
  ratio=$(awk -v a="$ours" -v b="$simh" 'BEGIN{printf "%.2f", a / b}')
  ratio_cpu=$(awk -v c="$ours_cpu" -v s="$best_cpu" 'BEGIN{printf "%.2f", s / c}')
  printf '%-13s sds920 %7.1f M instr/s   SIMH %7.1f M instr/s   ratio %sx (CPU time: %sx)\n' \
    "$name" "$ours" "$simh" "$ratio" "$ratio_cpu"
done
