#!/usr/bin/env bash
# The core gtests (test/core) built with clang under ASan + UBSan (-fno-sanitize-recover=undefined)
# into build-sanitize/ and run with ctest; any memory error, leak, UB report or failing test gives a
# non-zero exit status. scripts/run_tests.sh runs the same gtests under ASan + UBSan from the fuzz
# build (build-fuzz/, ctest's asan_test_*) without the sweeps of test/sanitizer_selection.cmake;
# this script builds and runs all of them, sweeps included, without the fuzz targets and their
# coverage instrumentation (docs/validation/RELIABILITY.md).
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${DRIFT_SEAKEEPING_SANITIZE_BUILD_DIR:-$ROOT/build-sanitize}"
JOBS="${JOBS:-$(nproc)}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
launcher=()
if command -v ccache > /dev/null 2>&1; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$ROOT")}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
mkdir -p "$BUILD"
CXX=clang++-14 cmake -S "$ROOT/fuzz" -B "$BUILD" -DDS_FUZZ=OFF -DDS_SANITIZE_TESTS=ON -DDS_SANITIZE_ALL=ON "${launcher[@]}" \
  > "$BUILD/configure.log" 2>&1 || { cat "$BUILD/configure.log"; exit 1; }
cmake --build "$BUILD" -- -j"$JOBS"
cd "$BUILD" && ctest --output-on-failure --timeout 3600 "$@"
