#!/usr/bin/env bash
# Set up, build and run the whole test suite (the README's test command; CI runs it verbatim).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
# The ParaView plugin, in its own build tree build-paraview/, and its pvpython/pvbatch tests.
scripts/build-paraview-plugin.sh
# Debian's VTK renders through X only (no OSMesa/EGL): the tests run under a virtual X server.
# The tests that open X windows run one at a time (RESOURCE_LOCK x11); a failing test is run
# once more (--repeat until-pass:2) because Xvfb has been seen to refuse a connection under load.
cd build
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j 2 --repeat until-pass:2 --timeout 900
