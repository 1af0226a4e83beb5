#!/usr/bin/env bash
# Set up, build and run the whole test suite (the README's test command; CI runs it verbatim).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
# Debian's VTK renders through X only (no OSMesa/EGL): the tests run under a virtual X server.
cd build
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j 2 --timeout 900
