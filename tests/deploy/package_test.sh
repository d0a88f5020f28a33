#!/usr/bin/env bash
# `cpack -G DEB` of BUILD_DIR gives one package that installs the programs, aquapoold's
# systemd unit, the data files and the client library's CMake package under /usr, and
# depends on the libraries the programs link (found by dpkg-shlibdeps).
#   package_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
work=$(mktemp -d /tmp/aquapool-package-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "package_test: $*" >&2; exit 1; }

command -v dpkg-deb >/dev/null || { echo "package_test: skipped: no dpkg-deb on this host"; exit 0; }
cpack -G DEB -B "$work" --config "$build/CPackConfig.cmake" >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; fail "cpack failed"; }
deb=$(ls "$work"/aquapool_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || fail "cpack made no aquapool_*.deb"
contents=$(dpkg-deb -c "$deb" | awk '{print $6}')
for path in ./usr/bin/aquapoold ./usr/bin/aquapool-node ./usr/bin/aquapool-ctl ./usr/lib/systemd/system/aquapoold.service \
            ./usr/bin/aquapool-agent ./usr/lib/systemd/system/aquapool-agent.service \
            ./usr/share/aquapool/deploy/cyclonedds-loopback.xml ./usr/share/aquapool/scenes/fan.json \
            ./usr/lib/cmake/aquapool/aquapoolConfig.cmake ./usr/include/aquapool/client/client.hpp; do
  grep -qxF "$path" <<<"$contents" || fail "the package lacks $path"
done
depends=$(dpkg-deb -f "$deb" Depends)
for library in libosmesa6 libglfw3 libssl3; do
  grep -q "$library" <<<"$depends" || fail "the package does not depend on $library: $depends"
done
# Read whole before it is searched: a grep -q that stops early would break the pipe
# under dpkg-deb, which pipefail reports as a failure.
unit=$(dpkg-deb --fsys-tarfile "$deb" | tar -xO ./usr/lib/systemd/system/aquapoold.service)
grep -q "^ExecStart=/usr/bin/aquapoold " <<<"$unit" || fail "the packaged unit does not start /usr/bin/aquapoold: $unit"
echo "package_test: $(basename "$deb"), $(wc -l <<<"$contents") entries, Depends: $depends"
