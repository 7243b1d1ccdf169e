// The request limits of the core (request_limits.hpp, docs/validation/RELIABILITY.md): every physically
// meaningless or unresolvable input is refused with a message naming the field, in the one
// check the CLI, the services and the topics share; degenerate hulls are refused at start-up.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/method_limits.hpp"
#include "drift_seakeeping/request_limits.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_models.hpp"
#include "test_helpers.hpp"

namespace drift_seakeeping::core {
namespace {

using drift_seakeeping_test::errorOf;

const HullDescription& s175() {
  static const HullDescription d = loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  return d;
}

SeakeepingModel& model() {
  static SeakeepingModel m(s175(), drift_seakeeping_test::s175Options());
  return m;
}

ShipCondition headSeas(double speed, double drift = 0.0) {
  ShipCondition c;
  c.speed = speed;
  c.drift_angle = drift;
  c.wave_heading = kPi;
  return c;
}

std::string refusal(StripMethod method, const ShipCondition& c, const std::vector<double>& omegas) {
  return errorOf([&] { model().checkRequest(method, c, omegas); });
}

TEST(RequestLimits, SpeedAboveTheFroudeLimitIsRefusedNamingSpeed) {
  // speed 1e300 used to overflow the lattice index (SectionDatabase::stencilStart) and fail with
  // a message about the wave frequency; it is refused at the boundary now
  for (double speed : {1e300, 1e6}) {
    const std::string error = refusal(StripMethod::kDriftCorrection, headSeas(speed), {0.5});
    EXPECT_EQ(error.rfind("speed must be at most", 0), 0u) << error;
  }
  // Fn = 1 exactly: U = sqrt(g L) (the limit itself is accepted at a low frequency)
  const double limit = std::sqrt(Water().gravity * 175.0);
  EXPECT_EQ(refusal(StripMethod::kStrip, headSeas(limit * (1.0 - 1e-12)), {0.05}), "");
  EXPECT_NE(refusal(StripMethod::kStrip, headSeas(limit * (1.0 + 1e-9)), {0.05}), "");
  EXPECT_NE(refusal(StripMethod::kStrip, headSeas(-1.0), {0.5}).find("speed"), std::string::npos);
}

TEST(RequestLimits, DriftAngleLimitDependsOnTheMethod) {
  const double nearly_beam = 89.99 * kPi / 180.0;
  for (StripMethod m : {StripMethod::kAlternativeStrip, StripMethod::kDriftCorrection}) {
    const std::string error = refusal(m, headSeas(5.0, nearly_beam), {0.5});
    EXPECT_EQ(error.rfind("drift_angle must satisfy |beta| <= ", 0), 0u) << error;
    EXPECT_EQ(refusal(m, headSeas(5.0, 30.0 * kPi / 180.0), {0.5}), "");
    EXPECT_NE(refusal(m, headSeas(5.0, -30.01 * kPi / 180.0), {0.5}), "");
  }
  // strip ignores the drift angle: only |beta| < pi/2
  EXPECT_EQ(refusal(StripMethod::kStrip, headSeas(5.0, nearly_beam), {0.5}), "");
  EXPECT_NE(refusal(StripMethod::kStrip, headSeas(5.0, 0.5 * kPi), {0.5}), "");
}

TEST(RequestLimits, FrequenciesAreUniqueAndCounted) {
  const ShipCondition c = headSeas(5.0);
  // any order is accepted (results come in request order); a repeated frequency is refused
  EXPECT_EQ(refusal(StripMethod::kStrip, c, {0.5, 0.4}), "");
  std::string error = refusal(StripMethod::kStrip, c, {0.5, 0.3, 0.5});
  EXPECT_EQ(error, "wave_frequencies[2] = 0.5 rad/s repeats wave_frequencies[0] (each frequency at most once)");
  EXPECT_NE(refusal(StripMethod::kStrip, c, {}).find("must not be empty"), std::string::npos);
  std::vector<double> many;
  for (int i = 0; i < 1001; ++i) many.push_back(0.05 + 1e-4 * i);
  error = refusal(StripMethod::kStrip, c, many);
  EXPECT_EQ(error, "wave_frequencies has 1001 values, at most 1000 are allowed per request");
  // the cap is an option of the model
  SeakeepingOptions options = drift_seakeeping_test::s175Options();
  options.limits.max_frequencies = 2000;
  const SeakeepingModel relaxed(s175(), options);
  EXPECT_EQ(errorOf([&] { relaxed.checkRequest(StripMethod::kStrip, c, many); }), "");
}

TEST(RequestLimits, WaveFrequenciesBelowTheLowestAreRefusedNamingTheField) {
  // 1e-200 rad/s (or the smallest denormal) used to pass and fail deep in the roll solve with
  // "solveRollAmplitude: NaN from the callbacks": omega^2 / g underflows
  for (double omega : {1e-200, 5e-324, 0.0099}) {
    const std::string error = errorOf([&] { model().motions(StripMethod::kStrip, headSeas(5.0), {0.5, omega}); });
    EXPECT_EQ(error.rfind("wave_frequencies[1] must be a finite number >= 0.01 rad/s", 0), 0u) << error;
  }
  // the lowest accepted frequency gives finite motions
  const MotionSet lowest = model().motions(StripMethod::kStrip, headSeas(5.0), {0.01});
  ASSERT_EQ(lowest.frequencies.size(), 1u);
  EXPECT_TRUE(lowest.frequencies[0].amplitude.allFinite());
}

TEST(RequestLimits, AnglesBeyondTheWrappingLimitAreRefusedNamingTheField) {
  // wave_heading 1e17 rad used to be accepted and wrapped to an arbitrary angle
  ShipCondition c = headSeas(5.0);
  for (double heading : {1e17, -1e300, 10000.5}) {
    c.wave_heading = heading;
    const std::string error = refusal(StripMethod::kStrip, c, {0.5});
    EXPECT_EQ(error.rfind("wave_heading: must be a finite angle of at most 10000 rad", 0), 0u) << error;
  }
  c.wave_heading = 9999.0;  // unwrapped but within the limit: accepted
  EXPECT_EQ(refusal(StripMethod::kStrip, c, {0.5}), "");
  EXPECT_NE(errorOf([] { checkAngle(std::nan(""), "heading"); }).find("heading: must be a finite angle"),
            std::string::npos);
}

TEST(RequestLimits, EncounterFrequenciesBeyondThePanelResolutionAreRefused) {
  // limit: lambda_e = 2 pi g / omega_e^2 >= 3.5 panels of (B + 2T) / 24, B = 25.4 m, T = 9.5 m
  const double panel = (model().hydrostatics().max_waterline_breadth + 2.0 * 9.5) / 24.0;
  const double expected = std::sqrt(Water().gravity * 2.0 * kPi / (3.5 * panel));
  EXPECT_NEAR(model().maxEncounterFrequency(), expected, 1e-12 * expected);
  // at 8 m/s in head seas omega = 3 rad/s meets the ship at omega_e = 10.3 rad/s (the request that
  // took 4 s per frequency in drift_correction): refused, naming the frequency and omega_e
  const std::string error = refusal(StripMethod::kDriftCorrection, headSeas(8.0), {0.5, 3.0});
  EXPECT_EQ(error.rfind("wave_frequencies[1] = 3.000000 rad/s meets the ship at |omega_e| = 10.3", 0), 0u) << error;
  // just inside and just outside: omega_e = omega + omega^2 U / g = limit
  const double u = 8.0, limit = model().maxEncounterFrequency();
  const double omega_top = (-1.0 + std::sqrt(1.0 + 4.0 * u / Water().gravity * limit)) / (2.0 * u / Water().gravity);
  EXPECT_EQ(refusal(StripMethod::kStrip, headSeas(u), {omega_top * (1.0 - 1e-9)}), "");
  EXPECT_NE(refusal(StripMethod::kStrip, headSeas(u), {omega_top * (1.0 + 1e-9)}), "");
  // twice the panels resolve sqrt(2) times the frequency
  SeakeepingOptions fine;
  fine.section.panels.panels = 48;
  EXPECT_NEAR(SeakeepingModel(s175(), fine).maxEncounterFrequency(), std::sqrt(2.0) * limit, 1e-12 * limit);
}

// 1000 frequencies from 0.05 rad/s to where omega_e leaves the resolved range, U 41.4 m/s (Fn 1),
// beta 30 deg, following seas: 306 of them meet the ship below two lattice steps and would each be
// solved exactly on every strip (20 s of wall time on the node before the cost bound).
std::vector<double> followingSeasAtTheFroudeLimit(StripMethod method, const ShipCondition& c) {
  std::vector<double> omegas;
  for (int i = 0; i < 1000; ++i) {
    const double omega = 0.05 + 0.00115 * i;
    if (std::abs(model().encounterFrequency(method, c, omega)) <= model().maxEncounterFrequency()) omegas.push_back(omega);
  }
  return omegas;
}

TEST(RequestLimits, ExactSolveCostIsBoundedPerMethod) {
  const RequestLimits limits;
  // 30 strips of 24 panels: 15 exact frequencies of drift_correction, 60 of asm, 150 of strip
  const std::pair<StripMethod, std::size_t> allowed[] = {
      {StripMethod::kDriftCorrection, 15}, {StripMethod::kAlternativeStrip, 60}, {StripMethod::kStrip, 150}};
  for (const auto& entry : allowed) {
    const StripMethod method = entry.first;  // named copies: lambdas may not capture structured bindings in C++17
    const std::size_t count = entry.second;
    EXPECT_EQ(errorOf([&] { checkExactSolveCost(method, count, 0.19, 30, 24, 1, limits); }), "") << methodName(method);
    const std::string error = errorOf([&] { checkExactSolveCost(method, count + 1, 0.19, 30, 24, 1, limits); });
    EXPECT_EQ(error.rfind("wave_frequencies: " + std::to_string(count + 1) + " frequencies meet the ship", 0), 0u)
        << error;
    EXPECT_NE(error.find("allows " + std::to_string(count) + " per request"), std::string::npos) << error;
    EXPECT_NE(error.find("at most 4500 strip solves"), std::string::npos) << error;
  }
  // linear in the strips and the drift lattice's strip sets, quadratic in the panels
  EXPECT_DOUBLE_EQ(exactSolveCost(stripMethod().exactSolveWeight(), 10, 60, 24, 1), 2.0 * exactSolveCost(stripMethod().exactSolveWeight(), 10, 30, 24, 1));
  EXPECT_DOUBLE_EQ(exactSolveCost(stripMethod().exactSolveWeight(), 10, 30, 48, 1), 4.0 * exactSolveCost(stripMethod().exactSolveWeight(), 10, 30, 24, 1));
  EXPECT_DOUBLE_EQ(exactSolveCost(alternativeStripMethod().exactSolveWeight(), 10, 30, 24, 4),
                   4.0 * exactSolveCost(alternativeStripMethod().exactSolveWeight(), 10, 30, 24, 1));
}

TEST(RequestLimits, ManyFrequenciesNearZeroEncounterAreRefusedNamingWaveFrequencies) {
  ShipCondition c;
  c.speed = 41.4;
  c.drift_angle = 30.0 * kPi / 180.0;
  c.wave_heading = 0.0;
  for (StripMethod method : {StripMethod::kDriftCorrection, StripMethod::kAlternativeStrip, StripMethod::kStrip}) {
    const std::vector<double> omegas = followingSeasAtTheFroudeLimit(method, c);
    EXPECT_EQ(refusal(method, c, omegas), "") << "inside the request limits";
    EXPECT_GT(model().exactSolveFrequencies(method, c, omegas), 150u) << methodName(method);
    const std::string error = errorOf([&] { model().checkRequestCost(method, c, omegas); });
    EXPECT_EQ(error.rfind("wave_frequencies: ", 0), 0u) << error;
    EXPECT_NE(error.find("below 0.186"), std::string::npos) << error;
  }
  EXPECT_EQ(model().exactSolveFrequencies(StripMethod::kDriftCorrection, c,
                                          followingSeasAtTheFroudeLimit(StripMethod::kDriftCorrection, c)),
            306u);
  // frequencies within 2e-6 rad/s of omega_e = 0 share one floored section frequency but are
  // each solved once: every one counts
  std::vector<double> at_zero;
  const double root = Water().gravity / (c.speed * std::cos(c.drift_angle));  // omega_e = 0
  for (int k = 0; k < 20; ++k) at_zero.push_back(root + 1e-7 * k);
  for (double w : at_zero) ASSERT_LT(std::abs(model().encounterFrequency(StripMethod::kDriftCorrection, c, w)), 1e-5);
  EXPECT_EQ(model().exactSolveFrequencies(StripMethod::kDriftCorrection, c, at_zero), 20u);
  EXPECT_NE(errorOf([&] { model().checkRequestCost(StripMethod::kDriftCorrection, c, at_zero); }), "");
  // head seas: every frequency interpolates, 1000 of them are accepted
  std::vector<double> head;
  for (int i = 0; i < 1000; ++i) head.push_back(0.3 + 0.0007 * i);
  EXPECT_EQ(model().exactSolveFrequencies(StripMethod::kDriftCorrection, headSeas(10.0, 0.5), head), 0u);
  EXPECT_EQ(errorOf([&] { model().checkRequestCost(StripMethod::kDriftCorrection, headSeas(10.0, 0.5), head); }), "");
  // every frequency is exact without a lattice
  SeakeepingOptions exact = drift_seakeeping_test::s175Options();
  exact.frequency_step = 0.0;
  const SeakeepingModel without_lattice(s175(), exact);
  const std::vector<double> sixteen(head.begin(), head.begin() + 16);
  EXPECT_EQ(without_lattice.exactSolveFrequencies(StripMethod::kDriftCorrection, headSeas(10.0, 0.5), sixteen), 16u);
  EXPECT_NE(errorOf([&] { without_lattice.checkRequestCost(StripMethod::kDriftCorrection, headSeas(10.0, 0.5), sixteen); }),
            "");
  EXPECT_EQ(errorOf([&] {
              without_lattice.checkRequestCost(StripMethod::kDriftCorrection, headSeas(10.0, 0.5),
                                               std::vector<double>(head.begin(), head.begin() + 15));
            }),
            "");
}

TEST(RequestLimits, SeaStateLimitsNameTheField) {
  EXPECT_EQ(errorOf([] { checkSeaState(2.0, 8.0, 0.0, "sea_state"); }), "");
  std::string error = errorOf([] { checkSeaState(1e308, 8.0, 0.0, "sea_state"); });
  EXPECT_EQ(error.rfind("sea_state.significant_wave_height: ", 0), 0u) << error;
  error = errorOf([] { checkSeaState(2.0, 1e-6, 0.0, "sea_state"); });
  EXPECT_EQ(error.rfind("sea_state.peak_period: ", 0), 0u) << error;
  error = errorOf([] { checkSeaState(2.0, 8.0, 1e300, "sea_state"); });
  EXPECT_EQ(error.rfind("sea_state.spreading_exponent: ", 0), 0u) << error;
  EXPECT_NE(errorOf([] { checkSeaState(0.0, 8.0, 0.0, "sea"); }), "");
  EXPECT_NE(errorOf([] { checkSeaState(std::nan(""), 8.0, 0.0, "sea"); }), "");
  // the core's spectra use the same limits
  SeaSpectrum sea{1e308, 8.0, 0.0};
  EXPECT_NE(errorOf([&] { spectralDensity(sea, 0.5); }).find("significant_wave_height"), std::string::npos);
}

TEST(RequestLimits, ModelOptionsAreErrorsNotClamped) {
  SeakeepingOptions options;
  options.threads = 0;  // used to be clamped to 1 silently
  EXPECT_EQ(errorOf([&] { SeakeepingModel(s175(), options); }), "threads: must be an integer in [1, 64], got 0");
  options = SeakeepingOptions();
  options.section.panels.panels = 100000;  // dense panels^2 matrices per strip
  EXPECT_EQ(errorOf([&] { SeakeepingModel(s175(), options); }).rfind("panels: ", 0), 0u);
  options = SeakeepingOptions();
  options.strip_count = 3;
  EXPECT_EQ(errorOf([&] { SeakeepingModel(s175(), options); }).rfind("strip_count: ", 0), 0u);
}

TEST(RequestLimits, SectionLatticeRefusesFrequenciesBeyondItsIndexRange) {
  // the lattice index is an int: |omega_e| / step beyond 1e8 is refused instead of overflowing
  SectionSolverOptions options;
  options.panels.panels = 12;
  const StripSet strips = model().strips(StripMethod::kStrip, 0.0);
  SectionDatabase db(strips, options, Water(), 0.1, 1);
  const std::string error = errorOf([&] { db.at(1e300); });
  EXPECT_EQ(error.rfind("section frequency", 0), 0u) << error;
  EXPECT_NE(errorOf([&] { db.prepare({1e300}); }), "");
}

// A box hull (half-breadth b, draft T) whose KG can be set: KB = T/2, BM = B^2/(12 T).
HullDescription box(double half_breadth, double kg) {
  HullGeometry hull;
  hull.length_between_perpendiculars = 50.0;
  hull.draft = 2.0;
  for (double x : {0.0, 25.0, 50.0}) hull.sections.push_back({x, {half_breadth, half_breadth}, {0.0, 4.0}});
  MassProperties mass;
  mass.lcg = 25.0;
  mass.kg = kg;
  mass.radius_roll = 4.0;
  mass.radius_pitch = 12.0;
  mass.radius_yaw = 12.0;
  return completeHullDescription(hull, mass, Water());
}

TEST(RequestLimits, DegenerateHullsAreRefusedAtStartUp) {
  // all half-breadths 0: zero volume (used to start and report "model valid")
  std::string error = errorOf([] { box(0.0, 1.0); });
  EXPECT_EQ(error.rfind("hull: the displaced volume is 0", 0), 0u) << error;
  // GM_T = KB + BM - KG = 1 + 16/(12 * 2) - KG = 0 at KG = 5/3 m
  const double km = 1.0 + 4.0 * 4.0 / (12.0 * 2.0);
  error = errorOf([&] { box(2.0, km); });
  EXPECT_EQ(error.rfind("mass.kg: the transverse metacentric height GM_T = ", 0), 0u) << error;
  // negative GM: a warning (statically unstable), the model is built
  const HullDescription unstable = box(2.0, km + 0.5);
  bool warned = false;
  const SeakeepingModel model{unstable};  // the model computes the consistency warnings
  for (const auto& w : model.warnings()) warned = warned || w.find("unstable in roll") != std::string::npos;
  EXPECT_TRUE(warned);
  // a stable box is accepted without warnings about GM
  EXPECT_NO_THROW(box(2.0, 1.0));
}

TEST(RequestLimits, HullWithoutWaterplaneIsRefused) {
  // a diamond section closing to zero breadth exactly at the draft has volume but no waterplane
  HullGeometry hull;
  hull.length_between_perpendiculars = 50.0;
  hull.draft = 2.0;
  for (double x : {0.0, 25.0, 50.0}) hull.sections.push_back({x, {0.0, 2.0, 0.0}, {0.0, 1.0, 2.0}});
  MassProperties mass;
  mass.lcg = 25.0;
  mass.kg = 0.5;
  mass.radius_roll = 1.0;
  mass.radius_pitch = 12.0;
  mass.radius_yaw = 12.0;
  const std::string error = errorOf([&] { completeHullDescription(hull, mass, Water()); });
  EXPECT_NE(error, "");
  EXPECT_TRUE(error.find("waterplane") != std::string::npos || error.find("returns to 0") != std::string::npos)
      << error;
}

}  // namespace
}  // namespace drift_seakeeping::core

namespace drift_seakeeping::core {
namespace {

// The two inputs fuzz_section_geometry found (docs/validation/RELIABILITY.md, fuzz/corpus seeds
// collinear_closed_triangle and huge_coordinates): both used to pass validatedContour, then the
// solver threw "singular" or returned NaN coefficients.
TEST(RequestLimits, FuzzFoundSectionsAreRefusedByTheGeometryCheck) {
  SectionContour sliver;
  sliver.pieces.push_back({{{-2.0, 0.0}, {2.0, -1.0}, {2.0, 0.0}}, false});
  sliver.pieces.push_back({{{0.0, -3.0}, {1.0, -4.000000002852175}, {-1.0, -2.0000000000000853}}, true});
  std::string error = errorOf<GeometryError>([&] { validatedContour(sliver); });
  // a collinear triangle folds back on itself at a vertex (checked before its fullness)
  EXPECT_EQ(error.rfind("the closed contour piece 1 folds back on itself at point", 0), 0u) << error;
  const SectionContour huge = SectionContour::singlePiece({{-2.0, 0.0}, {2.0, -2.0}, {-4.5e100, -4.5e100}, {-4.5e100, 0.0}});
  error = errorOf<GeometryError>([&] { validatedContour(huge); });
  EXPECT_NE(error.find("is more than 1e5 m from the origin"), std::string::npos) << error;
  // the hull file refuses the same sizes
  HullGeometry hull;
  hull.length_between_perpendiculars = 50.0;
  hull.draft = 2.0;
  for (double x : {0.0, 50.0}) hull.sections.push_back({x, {2.0, 2e100}, {0.0, 4.0}});
  error = errorOf([&] { validateHullGeometry(hull); });
  EXPECT_NE(error.find("more than 1e5 m from the origin"), std::string::npos) << error;
}

}  // namespace
}  // namespace drift_seakeeping::core
