#!/bin/sh
# Regenerates the golden frame of tests/render/golden_gl_test.cpp with aquapool-render.
# Look at the new image before committing it.
#   tests/render/regenerate_golden.sh [BUILD_DIR]     (default: build)
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-"$root/build"}
tool="$build/bin/aquapool-render"
[ -x "$tool" ] || { echo "regenerate_golden.sh: $tool not found; build aquapool-render first" >&2; exit 1; }
out="$root/tests/render/golden/fan_30deg_800x600.png"
"$tool" --scene "$root/scenes/fan.json" --size 800x600 --angle 30 --out "$out"
echo "wrote $out"
