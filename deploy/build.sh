#!/usr/bin/env bash
# Configures and builds aquapool into build/ (or build-asan/ with --sanitize).
# Warnings are errors here, as in CI.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

build_dir="$root/build"
extra=()
if [ "${1:-}" = "--sanitize" ]; then
  build_dir="$root/build-asan"
  extra=(-DAQUAPOOL_SANITIZER=address,undefined -DCMAKE_BUILD_TYPE=Debug)
fi

generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build_dir" "${generator[@]}" -DAQUAPOOL_WERROR=ON "${extra[@]}"
fi
cmake --build "$build_dir" --parallel "$(nproc)"
echo "$build_dir"
