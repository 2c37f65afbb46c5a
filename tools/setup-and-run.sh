#!/usr/bin/env bash
# Install the dependencies (Debian), build, and run the main job on the bundled defaults.
set -euo pipefail
cd "$(dirname "$0")/.."
export DEBIAN_FRONTEND=noninteractive
sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
$sudo_cmd apt-get update -qq
$sudo_cmd apt-get install -y -qq cmake ninja-build g++ libcli11-dev libgtest-dev libbenchmark-dev \
  libeigen3-dev libcairo2-dev simh >/dev/null
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
# The main job: the memo's inner-dead-point start of Appendix E on the emulated 920.
./build/app/sds920 reproduce idp --out out/reproduce-idp
