#!/usr/bin/env bash
# README command 2: installs what is missing (apt-get), builds the package and its tests from this
# checkout into ./build, and runs every test (core gtests, node rostests, fuzz runs, sanitizer
# re-runs) through ctest, $(nproc) at a time (JOBS=N for another count).
#   run_tests.sh            everything (what CI's .ci/run calls)
#   run_tests.sh --quick    the everyday subset: no installation, no clang build, and ctest without
#                           the labels fuzz, sanitizer and slow (DEVELOPERS.md, "Build and test")
# Further arguments go to ctest (e.g. run_tests.sh --quick -R drift).
# Exit status: ctest's (non-zero when any test fails).
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH   # Debian's python3 (pyenv's lacks catkin_pkg)
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${JOBS:-$(nproc)}"
quick=0
if [ "${1:-}" = "--quick" ]; then quick=1; shift; fi
if [ "$quick" -eq 0 ]; then "$ROOT/scripts/install_dependencies.sh"; fi
"$ROOT/scripts/build.sh" --tests
selection=()
if [ "$quick" -eq 0 ]; then
  # the libFuzzer targets and the core gtests under ASan/UBSan (build-fuzz/); ctest runs each fuzz
  # target for a bounded time as fuzz_* and each instrumented gtest as asan_test_* (docs/validation/RELIABILITY.md).
  "$ROOT/scripts/run_fuzz.sh" build
else
  selection=(-LE 'fuzz|sanitizer|slow')
fi
cd "${DRIFT_SEAKEEPING_BUILD_DIR:-$ROOT/build}"
ctest --output-on-failure --timeout 600 -j"$JOBS" "${selection[@]}" "$@"
