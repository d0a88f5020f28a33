#!/usr/bin/env bash
# The main job on an embedded default: installs what is missing, builds, then brings
# up the AQUA-like room of deploy/aqua-room.json on loopback (aquapoold, the
# animator, one render node per display), shows state propagating to a subscriber,
# and runs a short coherence measurement in every sync mode.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

if [ "$(id -u)" -eq 0 ]; then
  deploy/install-deps.sh
else
  deploy/install-deps.sh || { echo "quickstart: run as root (or install the packages above) first" >&2; exit 1; }
fi
deploy/build.sh
build="$root/build"
bin="$build/bin"
out="$root/out"
mkdir -p "$out"

echo
echo "== 1. aquapoold on loopback, a writer, a subscriber =="
port_file=$(mktemp)
"$bin/aquapoold" --port 0 --port-file "$port_file" --log-level warn &
server_pid=$!
trap 'kill $server_pid 2>/dev/null || true; wait 2>/dev/null || true; rm -f "$port_file"' EXIT
for _ in $(seq 100); do [ -s "$port_file" ] && break; sleep 0.05; done
server="127.0.0.1:$(cat "$port_file")"
"$bin/aquapool-animator" --server "$server" --rate 5 --seconds 2 &
sleep 0.5
"$bin/aquapool-ctl" --server "$server" watch fan --count 5 --seconds 5
wait %2 2>/dev/null || true
"$bin/aquapool-ctl" --server "$server" list
kill $server_pid; wait $server_pid 2>/dev/null || true
trap - EXIT
rm -f "$port_file"

echo
echo "== 2. the AQUA room: one node per display of deploy/aqua-room.json, users head-tracked by a synthetic walk =="
"$bin/aquapool-bench" cluster --config deploy/aqua-room.json --seconds 3 --out "$out/cluster"

echo
echo "== 3. frame coherence, Test B at 30 Hz, free / locked / barrier =="
"$bin/aquapool-bench" coherence --quick --grabs 100 --out "$out/coherence-quick"

echo
echo "== 4. head tracking: motion-to-photon per sync mode, the eyes of each user's displays =="
"$bin/aquapool-bench" tracking --seconds 3 --out "$out/tracking"

echo
echo "== 5. the simulation scenes, one frame each, no server: snow after 25 minutes, droplets, the lit figure =="
mkdir -p "$out/scenes"
"$bin/aquapool-render" --scene scenes/snow.json --tick 15000 --out "$out/scenes/snow.png"
"$bin/aquapool-render" --scene scenes/droplet.json --tick 1200 --out "$out/scenes/droplet.png"
"$bin/aquapool-render" --scene scenes/lit-object.json --tick 0 --out "$out/scenes/lit-object.png"

echo
echo "Frames of each display: $out/cluster/*.png"
echo "Coherence table and CSV: $out/coherence-quick/, out of sync per mode: $out/coherence-quick/out-of-sync-by-mode.png"
echo "Head-tracking tables, CSV and plots: $out/tracking/"
echo "Scene frames: $out/scenes/"
