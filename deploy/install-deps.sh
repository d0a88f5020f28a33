#!/usr/bin/env bash
# Installs every Debian package aquapool needs to build, test and benchmark.
# Idempotent: packages already present are skipped, and apt is only touched when
# something is missing. Run as root on Debian 12.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libboost-dev libssl-dev libspdlog-dev libfmt-dev nlohmann-json3-dev libcli11-dev liburing-dev
  libeigen3-dev libosmesa6-dev libegl-dev libegl-mesa0 libglfw3-dev libx11-dev libxext-dev libxrandr-dev xvfb xauth libstb-dev
  libgtest-dev libgmock-dev libsystemd-dev
  clang libclang-rt-14-dev
  libassimp-dev assimp-testmodels libopenexr-dev blender-data
  gnuplot-nox iproute2 procps ccache
  cyclonedds-dev cyclonedds-tools
  redis-server libhiredis-dev libzmq3-dev
  openssl prometheus prometheus-cpp-dev
  chromium
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing ${missing[*]}; run this script as root to install them" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
# Two packages come with a service nothing here wants running: aquapool-bench compare
# starts its own redis-server on an ephemeral port (the system one would only sit on
# port 6379), and prometheus is installed for its linter, promtool, alone. Only a
# service this script just installed is stopped: one the host already ran is left
# alone. A host without systemd as init (every container) has unit files that
# `systemctl is-enabled` reads but no manager to act on them, so systemctl is used
# only where systemd runs, and the SysV script (invoke-rc.d) otherwise; neither
# failing stops the install.
for service in redis-server prometheus; do
  [[ " ${missing[*]} " == *" $service "* ]] || continue
  if [ -d /run/systemd/system ] && command -v systemctl >/dev/null 2>&1; then
    systemctl disable --now "$service" >/dev/null 2>&1 ||
      echo "install-deps: could not stop the $service service (left running)" >&2
  elif command -v invoke-rc.d >/dev/null 2>&1; then
    invoke-rc.d "$service" stop >/dev/null 2>&1 || true
  fi
done
echo "install-deps: ${#missing[@]} packages installed"
