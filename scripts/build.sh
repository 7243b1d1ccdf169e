#!/usr/bin/env bash
# Configures and builds the package (core library, CLI, node, benchmarks, test binaries) with
# plain CMake into ./build; catkin creates ./build/devel. Used by run_demo.sh and run_tests.sh.
set -euo pipefail
# pyenv's python3 comes first on PATH on this image and lacks catkin_pkg: use Debian's.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${DRIFT_SEAKEEPING_BUILD_DIR:-$ROOT/build}"
JOBS="${JOBS:-$(nproc)}"
# ccache, when installed, shares objects between checkouts (CCACHE_BASEDIR makes paths relative)
LAUNCHER=()
if command -v ccache > /dev/null 2>&1; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$ROOT")}"
  LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release "${LAUNCHER[@]}" \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DCATKIN_ENABLE_TESTING=ON > /tmp/drift_seakeeping_configure.log 2>&1 || { cat /tmp/drift_seakeeping_configure.log; exit 1; }
cmake --build "$BUILD" -- -j"$JOBS"
if [ "${1:-}" = "--tests" ]; then
  # catkin does not build test binaries in the default target
  cmake --build "$BUILD" --target tests -- -j"$JOBS"
fi
