#!/usr/bin/env bash
# Fuzzing (docs/validation/RELIABILITY.md). Builds fuzz/ with clang into build-fuzz/: the libFuzzer targets
# under ASan + UBSan (-fno-sanitize-recover, so any UB report aborts), and runs them. A crash, a
# leak, an UB report, a hang or a failing gtest gives a non-zero exit status.
#   run_fuzz.sh build                    configure and build the fuzz targets in build-fuzz/
#   run_fuzz.sh fuzz TARGET [SECONDS] [SEED]
#                                        run one fuzz target (default 30 s) from its seed corpus,
#                                        with libFuzzer's random seed or the SEED given
#   run_fuzz.sh gtest NAME [ARGS...]     run one core gtest (test/core/NAME.cpp) built under ASan + UBSan,
#                                        with gtest ARGS (ctest passes the --gtest_filter of
#                                        test/sanitizer_selection.cmake) and its own TEST_TMPDIR, so
#                                        that it can run beside the plain build's test of that name
#   run_fuzz.sh all [SECONDS]            build, then every target
# scripts/run_tests.sh builds it and ctest runs the fuzz_* tests and every core gtest a second time
# under ASan + UBSan as asan_test_* (the same build-fuzz/, DS_SANITIZE_TESTS=ON). The core gtests
# alone under ASan/UBSan, without the fuzz targets: scripts/run_sanitizers.sh (build-sanitize/).
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${DRIFT_SEAKEEPING_FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
JOBS="${JOBS:-$(nproc)}"
TARGETS=(fuzz_hull_yaml fuzz_contour_csv fuzz_section_geometry fuzz_request_validation)
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

build() {
  local launcher=()
  if command -v ccache > /dev/null 2>&1; then
    export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$ROOT")}"
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  mkdir -p "$BUILD"
  CXX=clang++-14 cmake -S "$ROOT/fuzz" -B "$BUILD" -DDS_FUZZ=ON -DDS_SANITIZE_TESTS=ON \
    "${launcher[@]}" > "$BUILD/configure.log" 2>&1 || { cat "$BUILD/configure.log"; exit 1; }
  cmake --build "$BUILD" -- -j"$JOBS"
}

fuzz() {
  local target="$1" seconds="${2:-30}" seed="${3:-}"
  local work="$BUILD/corpus/$target" artifacts="$BUILD/artifacts/$target/"
  mkdir -p "$work" "$artifacts"
  local options=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=1024 -max_len=4096 -print_final_stats=1
                 -artifact_prefix="$artifacts")
  local run=()
  if [ -n "$seed" ]; then
    # A given seed makes the run repeatable (ctest passes one: docs/validation/RELIABILITY.md). libFuzzer's
    # mutations then still depend on the address layout, so it runs with address-space
    # randomisation off where the kernel allows it (setarch -R; containers may refuse it).
    options+=(-seed="$seed")
    if setarch "$(uname -m)" -R true > /dev/null 2>&1; then run=(setarch "$(uname -m)" -R); fi
  fi
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb: one input over 1 GB is a bug
  "${run[@]}" "$BUILD/$target" "${options[@]}" "$work" "$ROOT/fuzz/corpus/$target"
}

case "${1:-all}" in
  build) build ;;
  fuzz) fuzz "${2:?target}" "${3:-30}" "${4:-}" ;;
  gtest)
    name="${2:?test name}"
    export TEST_TMPDIR="$BUILD/tmp/$name"
    mkdir -p "$TEST_TMPDIR"
    cd "$BUILD" && exec "$BUILD/$name" "${@:3}"
    ;;
  all)
    build
    for t in "${TARGETS[@]}"; do fuzz "$t" "${2:-30}"; done
    ;;
  *) echo "usage: $0 build | fuzz TARGET [SECONDS] [SEED] | gtest NAME [ARGS...] | all [SECONDS]" >&2; exit 2 ;;
esac
