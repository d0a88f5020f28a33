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
# ccache makes a rebuild from a fresh checkout (CI, a second worktree) reuse the
# objects of an earlier one; paths are hashed relative to the checkout.
if command -v ccache >/dev/null; then
  extra+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true
fi
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build_dir" "${generator[@]}" -DAQUAPOOL_WERROR=ON "${extra[@]}"
fi
cmake --build "$build_dir" --parallel "$(nproc)"
