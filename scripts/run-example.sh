#!/usr/bin/env bash
# Sets up, builds and runs the main example (the dam break), then renders its final state.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/build.sh"
cd "$root"
./build/plunge run examples/dam_break/scene.xml --output output/dam_break "$@"
last=$(ls output/dam_break/particles_*.h5 | tail -n 1)
/usr/bin/python3 scripts/render.py "$last" --field speed --out output/dam_break/final.png
echo "picture: output/dam_break/final.png"
