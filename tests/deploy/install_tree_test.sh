#!/usr/bin/env bash
# The installed tree stands alone: `cmake --install` of BUILD_DIR into a fresh prefix
# holds no path of SOURCE_DIR or BUILD_DIR, its programs find their data files there
# (an installed aquapool-ctl opens the DDS config, aquapool-bench names its default
# room under the prefix), and a program outside the project built against it with
# find_package(aquapool) writes and reads a pool through the installed aquapoold.
#   install_tree_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
work=$(mktemp -d /tmp/aquapool-install-test.XXXXXX)
server_pid=
cleanup() {
  [ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
prefix="$work/prefix"
fail() { echo "install_tree_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" --strip >"$work/install.log" || { cat "$work/install.log"; fail "cmake --install failed"; }

for path in bin/aquapoold bin/aquapool-agent bin/aquapool-console bin/aquapool-node bin/aquapool-ctl bin/aquapool-bench share/aquapool/deploy/cyclonedds-loopback.xml \
            share/aquapool/deploy/aqua-room.json share/aquapool/scenes/fan.json lib/systemd/system/aquapoold.service \
            lib/systemd/system/aquapool-agent.service \
            lib/cmake/aquapool/aquapoolConfig.cmake include/aquapool/client/client.hpp share/doc/aquapool/README.md; do
  [ -e "$prefix/$path" ] || fail "the installed tree lacks $path"
done
if leaked=$(grep -rlF -e "$source" -e "$build" "$prefix"); then
  fail "installed files name the source or build tree: $leaked"
fi

grep -qxF "ExecStart=$prefix/bin/aquapoold --journal-dir /var/lib/aquapool --token-file \${CREDENTIALS_DIRECTORY}/token" \
  "$prefix/lib/systemd/system/aquapoold.service" || fail "aquapoold.service does not start the installed aquapoold"
grep -q "^ExecStart=$prefix/bin/aquapool-agent --token-file " "$prefix/lib/systemd/system/aquapool-agent.service" \
  || fail "aquapool-agent.service does not start the installed aquapool-agent"

# The installed programs find their data under the prefix, not in the build tree.
bench_help=$("$prefix/bin/aquapool-bench" cluster --help)
grep -qF "$prefix/share/aquapool/deploy/aqua-room.json" <<<"$bench_help" \
  || fail "aquapool-bench cluster's default room is not under the prefix: $bench_help"
if ls "$prefix"/lib*/libaquapool_client_dds.a >/dev/null 2>&1 || ls "$prefix"/lib/*/libaquapool_client_dds.a >/dev/null 2>&1; then
  "$prefix/bin/aquapool-ctl" --transport dds --dds-domain 201 list >"$work/ctl.log" 2>&1 \
    || { cat "$work/ctl.log"; fail "the installed aquapool-ctl could not open the installed DDS config"; }
fi

# A lab's program against the installed package. The archives of a sanitizer build
# need the sanitizer's runtime at link time.
sanitizer=$(sed -n 's/^AQUAPOOL_SANITIZER:STRING=//p' "$build/CMakeCache.txt")
flags=()
[ -n "$sanitizer" ] && flags=("-DCMAKE_CXX_FLAGS=-fsanitize=$sanitizer" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=$sanitizer")
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$source/tests/consumer" -B "$work/consumer" "${generator[@]}" -DCMAKE_PREFIX_PATH="$prefix" "${flags[@]}" \
  >"$work/consumer-configure.log" 2>&1 || { cat "$work/consumer-configure.log"; fail "find_package(aquapool) failed"; }
cmake --build "$work/consumer" >"$work/consumer-build.log" 2>&1 \
  || { cat "$work/consumer-build.log"; fail "the consumer did not build against the installed package"; }

"$prefix/bin/aquapoold" --port 0 --port-file "$work/port" --log-level warn &
server_pid=$!
for _ in $(seq 100); do [ -s "$work/port" ] && break; sleep 0.05; done
[ -s "$work/port" ] || fail "the installed aquapoold did not start"
output=$("$work/consumer/aquapool-consumer" "127.0.0.1:$(cat "$work/port")") || fail "the consumer failed: $output"
grep -q "^read back 1 2 3 4 at version" <<<"$output" || fail "the consumer read back something else: $output"
echo "install_tree_test: $output"
