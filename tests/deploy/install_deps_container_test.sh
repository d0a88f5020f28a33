#!/usr/bin/env bash
# deploy/install-deps.sh on a host without systemd as init (a container), with
# stand-ins for dpkg-query, apt-get, systemctl and invoke-rc.d on PATH:
#   dpkg-query   says redis-server and prometheus are missing (the two packages
#                that come with a service), every other package installed;
#   apt-get      records what it was asked to install and succeeds;
#   systemctl    answers is-enabled (it only reads unit files) and fails every
#                other verb as systemd does when it is not PID 1;
#   invoke-rc.d  records the SysV call.
# The script must install, leave the services alone through systemctl, and exit 0.
set -euo pipefail
script=${1:?usage: install_deps_container_test.sh PATH/TO/install-deps.sh}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/bin"

cat > "$work/bin/dpkg-query" <<'STUB'
#!/bin/sh
for last; do :; done
case "$last" in redis-server|prometheus) exit 1 ;; esac
printf 'install ok installed'
STUB
cat > "$work/bin/apt-get" <<STUB
#!/bin/sh
echo "apt-get \$*" >> "$work/calls"
STUB
cat > "$work/bin/systemctl" <<STUB
#!/bin/sh
echo "systemctl \$*" >> "$work/calls"
[ "\$1" = is-enabled ] && { echo enabled; exit 0; }
echo "System has not been booted with systemd as init system (PID 1). Can't operate." >&2
exit 1
STUB
cat > "$work/bin/invoke-rc.d" <<STUB
#!/bin/sh
echo "invoke-rc.d \$*" >> "$work/calls"
STUB
cat > "$work/bin/id" <<'STUB'
#!/bin/sh
echo 0
STUB
chmod +x "$work/bin/"*

fail() { echo "FAIL: $*" >&2; echo "--- calls:" >&2; cat "$work/calls" >&2 2>/dev/null || true; exit 1; }

if ! PATH="$work/bin:$PATH" bash "$script" > "$work/out" 2>&1; then
  cat "$work/out" >&2
  fail "install-deps.sh exited non-zero on a host without systemd"
fi
for package in redis-server prometheus; do
  grep -q "^apt-get install .*$package" "$work/calls" || fail "$package was not installed"
done
if [ ! -d /run/systemd/system ]; then
  # This host is itself without systemd: the script must not have asked systemctl to act.
  ! grep -q '^systemctl disable' "$work/calls" || fail "systemctl disable was called on a host without systemd"
  for service in redis-server prometheus; do
    grep -q "^invoke-rc.d $service stop" "$work/calls" || fail "the SysV service $service was not stopped"
  done
fi
echo "install-deps.sh on a host without systemd: ok"
