#!/usr/bin/env bash
# Builds srmesh with AddressSanitizer + UndefinedBehaviorSanitizer into build-asan/ and runs
# 1. the C++ test suite under them (the Python tests that load the srmesh Python module are
#    skipped: Debian's python3 is not built with ASan and would need the runtime preloaded; so
#    is the install test, which imports the installed module);
# 2. the command-line robustness harness (tests/python/test_robustness.py, ~90 bad inputs) and
#    the randomised full-pipeline test with the ASan build of `srmesh`: the harness is plain
#    Python (vtk + numpy) and only starts the instrumented program. An ASan/UBSan report aborts
#    srmesh (abort_on_error), which the harness reports as "killed by signal 6" with the report.
# Usage: scripts/sanitize.sh [ctest args...]   (SRMESH_SANITIZE_SKIP_CLI=1 skips part 2)
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSRMESH_SANITIZE=ON >/dev/null
cmake --build build-asan -j "${SRMESH_JOBS:-2}"
cd build-asan
# VTK and Mesa leak at exit on their own; leaks are not what this run looks for.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
start=$(date +%s)
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j 2 --repeat until-pass:2 -E '^(python|install)\.' "$@"
echo "sanitize: C++ tests took $(( $(date +%s) - start )) s"
if [[ "${SRMESH_SANITIZE_SKIP_CLI:-0}" != 1 ]]; then
  start=$(date +%s)
  export SRMESH_BINARY="$root/build-asan/bin/srmesh" SRMESH_TESTING_DATA="$root/testing_data"
  SRMESH_ROBUSTNESS_TIMEOUT=600 SRMESH_ROBUSTNESS_TABLE="$root/build-asan/robustness_table.md" \
    /usr/bin/python3 "$root/tests/python/test_robustness.py"
  SRMESH_RANDOM_VARIANTS="${SRMESH_RANDOM_VARIANTS:-12}" \
    /usr/bin/python3 "$root/tests/python/test_random_pipeline.py"
  echo "sanitize: command-line runs under ASan took $(( $(date +%s) - start )) s"
fi
