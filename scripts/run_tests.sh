#!/usr/bin/env bash
# README command 2: installs what is missing (apt-get), builds the package and its tests from this
# checkout into ./build, and runs every test (core gtests, node rostests, fuzz runs) through ctest.
# Exit status: ctest's (non-zero when any test fails).
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH   # Debian's python3 (pyenv's lacks catkin_pkg)
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/install_dependencies.sh"
"$ROOT/scripts/build.sh" --tests
# the libFuzzer targets and the core gtests under ASan/UBSan (build-fuzz/); ctest runs each fuzz
# target for a bounded time as fuzz_* and each instrumented gtest as asan_test_* (docs/RELIABILITY.md).
"$ROOT/scripts/run_fuzz.sh" build
cd "${DRIFT_SEAKEEPING_BUILD_DIR:-$ROOT/build}"
ctest --output-on-failure --timeout 600
