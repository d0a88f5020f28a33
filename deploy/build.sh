#!/usr/bin/env bash
# Configures and builds aquapool: build/ by default, build-asan/ with --sanitize
# (AddressSanitizer + UBSan at -O1, fast enough for the integration tests).
# Warnings are errors here, as in CI.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

build_dir="$root/build"
extra=()
if [ "${1:-}" = "--sanitize" ]; then
  build_dir="$root/build-asan"
  extra=(-DAQUAPOOL_SANITIZER=address,undefined -DCMAKE_BUILD_TYPE=RelWithDebInfo
         "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g")
fi

generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build_dir" "${generator[@]}" -DAQUAPOOL_WERROR=ON "${extra[@]}"
fi
cmake --build "$build_dir" --parallel "$(nproc)"
