#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite.
#   deploy/test.sh              warnings-as-errors build in build/
#   deploy/test.sh --sanitize   the same suite under AddressSanitizer + UBSan in build-asan/
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

if [ "$(id -u)" -eq 0 ]; then
  "$root/deploy/install-deps.sh"
fi
"$root/deploy/build.sh" "$@"
build_dir="$root/build"
[ "${1:-}" = "--sanitize" ] && build_dir="$root/build-asan"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$build_dir" --output-on-failure --timeout 300 -j 2
