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
  DriftLattice.InterpolatedRaosAgainstExactCutsBetweenTheNodes   # 63 lattice-vs-exact comparisons; the lattice: the other DriftLattice tests
  DriftLattice.ThePolarLeavesThePredictionsNodeResultsInTheMemo)   # a whole polar beside the lattice; the memo's recall path: RequestsDuringTheBackgroundFill
set(DS_SANITIZER_SKIP_test_bounded_cost
  BoundedCost.ThousandFrequenciesWithTheMostExactSolvesStayWithinTimeAndMemory   # 1000-frequency requests at the exact-solve limit; the limit: test_request_limits, worst requests: AtTheSpeedLimits
  BoundedCost.EveryAcceptedS175RequestAtAServiceSpeedStaysWithinTimeAndMemory)   # Fn 0.3, between the extremes of AtTheSpeedLimits
set(DS_SANITIZER_SKIP_test_irregular_sea
  IrregularSea.MatchesDenseIntegrationOfTheRaos)   # a 2001-frequency reference; irregularSeaResponse: the other IrregularSea tests
set(DS_SANITIZER_SKIP_test_sea_state_estimator
  SeaStateEstimator.HeadQuarteringSeaAtSpeedWithDrift   # a 1200 s record at speed and drift; the estimator: MirroredSea, Doppler roots at speed: test_sea_state_forward_model
  SeaStateEstimator.NoEstimateForLowSeasNonStationaryRecordsAndNoise)   # four records refused; the refusals are branches before the solve, the solve: MirroredSea
set(DS_SANITIZER_SKIP_test_motion_raos
  MotionRaos.SeaStateFromAnImuAtTheBridge)   # a whole IMU record estimated; IMU channels: the other MotionRaos tests, the estimator: test_sea_state_estimator
set(DS_SANITIZER_SKIP_test_drift_effect
  DriftEffect.PolarMarksTheCellsWhoseVerdictFlipsInsideTheBand)   # a spread polar of 3 methods; the polar: test_operability, the spread: SpreadIsTheEnvelopeOfItsVariants
set(DS_SANITIZER_SKIP_test_operability
  Operability.HookBeforeEachModelCallLeavesThePolarUnchanged   # two whole polars compared; the polar: DriftTableOfOneValueEqualsTheHeldDrift (the hook is one call before each model call)
  Operability.PolarAtZeroDriftIsMirrorSymmetricInHeading)   # a 36-heading polar; the polar: DriftTableOfOneValueEqualsTheHeldDrift
set(DS_SANITIZER_SKIP_test_strip_convergence
  StripConvergence.AlternativeStripMethodDrifting)   # exact ASM at 4 strip counts; ASM: test_asm_*, strip counts: the other StripConvergence tests
set(DS_SANITIZER_SKIP_test_point_motions
  PointMotions.SeaStatisticsMatchDenseIntegrationOfTheResponseSpectrum)   # a dense-integration reference; point statistics: the other PointMotions tests
