#!/usr/bin/env bash
# Builds srmesh with AddressSanitizer + UndefinedBehaviorSanitizer into build-asan/ and runs the
# C++ test suite under them (the Python tests are skipped: Debian's python3 is not built with
# ASan and would need the runtime preloaded). Usage: scripts/sanitize.sh [ctest args...]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSRMESH_SANITIZE=ON >/dev/null
cmake --build build-asan
cd build-asan
# VTK and Mesa leak at exit on their own; leaks are not what this run looks for.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j 2 -E '^python\.' "$@"
