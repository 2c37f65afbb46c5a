#!/usr/bin/env bash
# tools/web.sh -- the web page (docs/WEB.md): the emulator, the run-time and the memo's
# program built with Emscripten into a static folder, and that folder served.
#
#   tools/web.sh build [DIR]          builds DIR/web/site (DIR: build-web)
#   tools/web.sh serve [DIR] [PORT]   builds it, then serves it on http://127.0.0.1:PORT/ (8000)
#
# Exit status 77 when emcc is not installed (Debian: apt-get install emscripten).
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-serve}
dir=${2:-build-web}
port=${3:-8000}
if ! command -v emcc >/dev/null; then
  echo "emscripten is not installed (Debian: apt-get install emscripten): no web page" >&2
  exit 77
fi
# Debian's emscripten 3.1.6 finds its JavaScript modules (acorn) only through NODE_PATH
# under a Node newer than its own.
if [[ -z "${NODE_PATH:-}" && -d /usr/share/nodejs ]]; then
  export NODE_PATH=/usr/share/nodejs
fi
case $what in
  build|serve) ;;
  *) echo "usage: tools/web.sh build|serve [DIR] [PORT]" >&2; exit 2 ;;
esac
# -O2: -O3 makes a larger .wasm and is not faster here (docs/WEB.md).
emcmake cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" >/dev/null
cmake --build "$dir" --target sds920_web
site=$dir/web/site
echo "the page: $site"
if [[ $what == serve ]]; then
  echo "serving it on http://127.0.0.1:$port/ (Ctrl-C ends)"
  exec python3 -m http.server --bind 127.0.0.1 --directory "$site" "$port"
fi
