# The core gtests' sanitizer re-run (ctest's asan_test_*, built in build-fuzz/ by
# scripts/run_fuzz.sh) leaves out the heavy physics sweeps that only repeat, at many more points,
# code that other gtests run under ASan + UBSan; docs/validation/RELIABILITY.md ("Sanitizer gtests") says
# which and why. Read by CMakeLists.txt (ctest registration) and fuzz/CMakeLists.txt (build).
# The plain build runs every one of them (ctest's unit label).

# Binaries neither built nor run under the sanitizers.
set(DS_SANITIZER_SKIP_BINARIES
  test_asm_drift_continuity)   # exact ASM at 89 drift angles x 3 headings; ASM: test_asm_*, test_strip_methods

# Single tests left out of a binary's sanitizer run (gtest names; DS_SANITIZER_SKIP_<binary>).
set(DS_SANITIZER_SKIP_test_drift_lattice
  DriftLattice.InterpolatedRaosAgainstExactCutsBetweenTheNodes)   # 63 lattice-vs-exact comparisons; the lattice: the other DriftLattice tests
set(DS_SANITIZER_SKIP_test_bounded_cost
  BoundedCost.ThousandFrequenciesWithTheMostExactSolvesStayWithinTimeAndMemory)   # 1000-frequency requests at the exact-solve limit; the limit: test_request_limits, worst requests: the other BoundedCost test
set(DS_SANITIZER_SKIP_test_irregular_sea
  IrregularSea.MatchesDenseIntegrationOfTheRaos)   # a 2001-frequency reference; irregularSeaResponse: the other IrregularSea tests
