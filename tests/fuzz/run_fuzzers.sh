#!/usr/bin/env bash
# Runs both libFuzzer targets (the protocol decoder and the journal reader) for a
# bounded time each, under ASan + UBSan, in a clang build of their own (build-fuzz/).
#   tests/fuzz/run_fuzzers.sh           10 minutes or 1,000,000 inputs each, whichever comes first
#   tests/fuzz/run_fuzzers.sh --quick   30 s or 100,000 inputs each (what CI can afford)
# New inputs the fuzzer finds go to out/fuzz/<target>/, not into the checked-in corpus;
# a crash leaves its input in out/fuzz/ and makes this script exit non-zero.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
seconds=600
runs=1000000
if [ "${1:-}" = "--quick" ]; then
  seconds=30
  runs=100000
fi

build_dir="$root/build-fuzz"
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true
fi
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAQUAPOOL_WERROR=ON "${launcher[@]}"
fi
cmake --build "$build_dir" --parallel 2 --target decoder_fuzz journal_fuzz

status=0
for target in decoder journal; do
  work="$root/out/fuzz/$target"
  mkdir -p "$work"
  echo "== ${target}_fuzz: up to $seconds s or $runs inputs (load: $(cut -d' ' -f1-3 /proc/loadavg)) =="
  if ! "$build_dir/tests/fuzz/${target}_fuzz" -max_total_time="$seconds" -runs="$runs" \
      -artifact_prefix="$work/" -print_final_stats=1 "$work" "$root/tests/fuzz/corpus/$target" \
      2>"$work/log.txt"; then
    echo "${target}_fuzz FOUND A PROBLEM: see $work/log.txt and the crash-* file beside it"
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|Done [0-9]+ runs" "$work/log.txt" || true
done
exit $status
