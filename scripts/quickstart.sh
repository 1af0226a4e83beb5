#!/usr/bin/env bash
# Set up, build and remesh a bundled mesh: writes out/kitten_remeshed.vtp, its picture
# out/kitten_remeshed.png and its statistics out/kitten_remeshed.json.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
mkdir -p out
# Rendering needs an X server: Debian's VTK has no OSMesa/EGL, so run under a virtual one.
xvfb-run -a -s "-screen 0 1280x1024x24" build/bin/srmesh remesh testing_data/kitten.ply \
  -o out/kitten_remeshed.vtp --render out/kitten_remeshed.png --stats out/kitten_remeshed.json
cat out/kitten_remeshed.json
