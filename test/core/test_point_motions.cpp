// Responses at points (point_motions.hpp) and their statistics in a sea state.
//  * accelerations are -omega_e^2 times the rigid-body displacement xi + eta x r, written out
//    component by component from conventions.hpp, and a hand-computed case;
//  * relative motion -> 0 at zero speed in long waves (the ship follows the wave);
//  * sea-state statistics against a dense, independent integration of the response spectrum, and
//    the most probable maximum against the mode of the distribution of the largest of N Rayleigh
//    maxima found numerically.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "drift_seakeeping/point_motions.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_helpers.hpp"

using namespace drift_seakeeping::core;
using Complex = std::complex<double>;

namespace {

SeakeepingModel& s175() {
  static std::unique_ptr<SeakeepingModel> model =
      std::make_unique<SeakeepingModel>(loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml"), loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml"));
  return *model;
}

std::vector<ResponsePoint> s175Points() {
  return parseResponsePoints(*loadYamlFile(std::string(DS_CONFIG_DIR) + "/s175.yaml").find("points"), "points");
}

void expectComplexNear(Complex a, Complex b, double tolerance, const std::string& what) {
  EXPECT_NEAR(a.real(), b.real(), tolerance) << what;
  EXPECT_NEAR(a.imag(), b.imag(), tolerance) << what;
}

}  // namespace

TEST(PointMotions, AccelerationIsMinusOmegaSquaredTimesRigidBodyDisplacement) {
  ShipCondition condition;
  condition.speed = 6.0;
  condition.drift_angle = 5.0 * kPi / 180.0;
  condition.wave_heading = 150.0 * kPi / 180.0;
  const MotionSet motions = s175().motions(StripMethod::kAlternativeStrip, condition, {0.3, 0.5, 0.7, 0.9});
  const ResponsePoint bridge{"bridge", 26.25, 3.0, 27.4, true};  // off the centre plane: all terms
  const Eigen::Vector3d r = offsetFromCentreOfGravity(bridge, s175().description().mass);
  EXPECT_DOUBLE_EQ(r.x(), 26.25 - 84.95);
  EXPECT_DOUBLE_EQ(r.z(), 27.4 - 9.55);
  for (const FrequencyMotions& m : motions.frequencies) {
    const PointRao rao = pointRao(m, r, condition.wave_heading, 9.81);
    const Vector5cd& a = m.amplitude;  // sway, heave, roll, pitch, yaw
    // conventions.hpp: vertical xi3 + y xi4 - x xi5, transverse xi2 + x xi6 - z xi4,
    // longitudinal (no surge) z xi5 - y xi6.
    const Complex sx = r.z() * a(3) - r.y() * a(4);
    const Complex sy = a(0) + r.x() * a(4) - r.z() * a(2);
    const Complex sz = a(1) + r.y() * a(2) - r.x() * a(3);
    const double w2 = m.encounter_frequency * m.encounter_frequency;
    const double scale = w2 * (std::abs(sz) + std::abs(sy) + std::abs(sx));
    // Same arithmetic in another order: rounding only (1e-12 of the magnitudes).
    expectComplexNear(rao.acceleration.x(), -w2 * sx, 1e-12 * scale, "a_x");
    expectComplexNear(rao.acceleration.y(), -w2 * sy, 1e-12 * scale, "a_y");
    expectComplexNear(rao.acceleration.z(), -w2 * sz, 1e-12 * scale, "a_z");
  }
}

TEST(PointMotions, HandComputedCase) {
  FrequencyMotions m;
  m.omega = 0.7;
  m.encounter_frequency = 0.8;
  m.amplitude << Complex(0.1, 0.0), Complex(0.5, 0.0), Complex(0.02, 0.0), Complex(0.0, 0.01), Complex(0.0, 0.0);
  const Eigen::Vector3d r(10.0, 2.0, 5.0);
  // By hand: s_z = 0.5 + 2 (0.02) - 10 (0.01 i) = 0.54 - 0.1 i;  s_y = 0.1 + 0 - 5 (0.02) = 0;
  // s_x = 5 (0.01 i) - 0 = 0.05 i.  a = -0.64 s,  v = 0.8 i s.
  const PointRao rao = pointRao(m, r, kPi, 9.81);
  expectComplexNear(rao.displacement.z(), Complex(0.54, -0.1), 1e-15, "s_z");
  expectComplexNear(rao.displacement.y(), Complex(0.0, 0.0), 1e-15, "s_y");
  expectComplexNear(rao.displacement.x(), Complex(0.0, 0.05), 1e-15, "s_x");
  expectComplexNear(rao.acceleration.z(), Complex(-0.3456, 0.064), 1e-15, "a_z");
  expectComplexNear(rao.acceleration.x(), Complex(0.0, -0.032), 1e-15, "a_x");
  expectComplexNear(rao.velocity.z(), Complex(0.08, 0.432), 1e-15, "v_z");
  // Head seas (mu = pi): wave at x = 10 m ahead of G is exp(+i k 10), k = 0.49/9.81.
  const double k = 0.49 / 9.81;
  expectComplexNear(rao.relative_motion, std::polar(1.0, k * 10.0) - Complex(0.54, -0.1), 1e-15, "relative");
  // Accelerometer (specific force): a_x - g pitch = -0.032 i - 9.81 (0.01 i); a_y + g roll = 0 + 9.81 (0.02).
  expectComplexNear(rao.specific_force_x, Complex(0.0, -0.032 - 0.0981), 1e-15, "f_x");
  expectComplexNear(rao.specific_force_y, Complex(0.1962, 0.0), 1e-15, "f_y");
  // Negative omega_e: the motions are already conjugated (exp(+i |omega_e| t)), so velocity and
  // acceleration use |omega_e| and the incident wave is conjugated too.
  m.encounter_frequency = -0.8;
  const PointRao negative = pointRao(m, r, kPi, 9.81);
  expectComplexNear(negative.acceleration.z(), Complex(-0.3456, 0.064), 1e-15, "a_z, omega_e < 0");
  expectComplexNear(negative.relative_motion, std::polar(1.0, -k * 10.0) - Complex(0.54, -0.1), 1e-15,
                    "relative, omega_e < 0");
}

TEST(PointMotions, RelativeMotionVanishesAtZeroSpeedInLongWaves) {
  const std::vector<ResponsePoint> points = s175Points();
  const size_t bow = findPoint(points, "bow", "test");
  const Eigen::Vector3d r = offsetFromCentreOfGravity(points[bow], s175().description().mass);
  for (double heading_deg : {180.0, 150.0, 90.0}) {
    ShipCondition condition;
    condition.wave_heading = heading_deg * kPi / 180.0;
    const MotionSet motions = s175().motions(StripMethod::kStrip, condition, {0.4, 0.2, 0.1});
    double previous = 1e9;
    for (const FrequencyMotions& m : motions.frequencies) {
      const double relative = std::abs(pointRao(m, r, condition.wave_heading, 9.81).relative_motion);
      // Long-wave limit: the ship heaves and pitches with the wave surface, so the relative
      // motion falls with the wave length; at omega = 0.1 rad/s (lambda = 35 Lpp) the residual is
      // of order (k x_bow)^2 + (omega/omega_n)^2 ~ 0.03 of the wave amplitude.
      EXPECT_LT(relative, previous) << "mu " << heading_deg << " omega " << m.omega;
      previous = relative;
    }
    EXPECT_LT(previous, 0.03) << "mu " << heading_deg;
  }
}

TEST(PointMotions, SeaStatisticsMatchDenseIntegrationOfTheResponseSpectrum) {
  SeaSpectrum sea;
  sea.significant_wave_height = 3.0;
  sea.peak_period = 10.0;
  sea.mean_direction = 160.0 * kPi / 180.0;
  ShipCondition condition;
  condition.speed = 5.0;
  condition.drift_angle = 3.0 * kPi / 180.0;
  const std::vector<ResponsePoint> points = s175Points();
  PointSeaOptions options;
  options.frequency_count = 120;
  options.maximum_frequency = 0.0;  // every component, like the dense integral
  const PointSeaResponse response =
      pointSeaResponse(s175(), StripMethod::kAlternativeStrip, condition, sea, points, options);
  // Independent: trapezoid over 2000 absolute frequencies 0.05-4.5 rad/s (beyond the quadrature's
  // 7.07 w_p = 4.44 rad/s: accelerations weight the tail by w_e^4 and their m2 by w_e^6) of
  // |H|^2 S and |H|^2 w_e^2 S.
  std::vector<double> omegas;
  for (int i = 0; i <= 2000; ++i) omegas.push_back(0.05 + 4.45 * i / 2000.0);
  ShipCondition c = condition;
  c.wave_heading = sea.mean_direction;
  // components met above the resolved encounter frequency produce no motion in both integrals
  // (request_limits.hpp: the sections do not resolve those waves; they carry < 0.1 % of m0 here)
  const std::vector<double> resolved = s175().resolvedFrequencies(StripMethod::kAlternativeStrip, c, omegas);
  for (size_t i = 0; i < resolved.size(); ++i) ASSERT_EQ(resolved[i], omegas[i]);  // omega_e grows with omega
  ASSERT_GT(resolved.size(), 500u);
  const MotionSet raos = s175().motions(StripMethod::kAlternativeStrip, c, resolved);
  const size_t bow = findPoint(points, "bow", "test"), bridge = findPoint(points, "bridge", "test");
  for (auto [p, which] : {std::pair<size_t, int>{bow, kAccelerationZ}, {bow, kRelativeMotion},
                          {bridge, kAccelerationY}, {bridge, kVelocityZ}}) {
    const int quantity = which;  // a structured binding cannot be captured by the lambda in C++17
    const Eigen::Vector3d r = offsetFromCentreOfGravity(points[p], s175().description().mass);
    auto value = [&](const FrequencyMotions& m) {
      const PointRao rao = pointRao(m, r, c.wave_heading, 9.81);
      switch (quantity) {
        case kAccelerationZ: return rao.acceleration.z();
        case kAccelerationY: return rao.acceleration.y();
        case kVelocityZ: return rao.velocity.z();
        default: return rao.relative_motion;
      }
    };
    double m0 = 0.0, m2 = 0.0;
    for (size_t i = 0; i + 1 < omegas.size(); ++i) {
      const double dw = omegas[i + 1] - omegas[i];
      for (size_t j : {i, i + 1}) {
        if (j >= raos.frequencies.size()) continue;  // resolved is the leading part of omegas here
        const double power = std::norm(value(raos.frequencies[j])) * spectralDensity(sea, omegas[j]) * 0.5 * dw;
        m0 += power;
        m2 += power * std::pow(raos.frequencies[j].encounter_frequency, 2);
      }
    }
    // 1 %: the quadrature covers 99.9 % of the energy on 120 midpoints (second order in d omega);
    // m2 weights the high-frequency tail more, hence 2 % there.
    const ResponseStatisticsOne& s = response.points[p][quantity];
    EXPECT_NEAR(s.m0, m0, 0.01 * m0) << pointResponseName(quantity) << " at " << points[p].name;
    EXPECT_NEAR(s.m2, m2, 0.02 * m2) << pointResponseName(quantity) << " at " << points[p].name;
    EXPECT_NEAR(s.zero_crossing_period, 2.0 * kPi * std::sqrt(m0 / m2), 0.015 * 2.0 * kPi * std::sqrt(m0 / m2));
    EXPECT_DOUBLE_EQ(s.significant, 2.0 * std::sqrt(s.m0));
  }
  // Velocity moments follow from displacement ones: m0(v_z) = m2(s_z).
  EXPECT_NEAR(response.points[bow][kVelocityZ].m0, response.points[bow][kDisplacementZ].m2,
              1e-12 * response.points[bow][kVelocityZ].m0);
  EXPECT_NEAR(response.points[bow][kRelativeVelocity].m0, response.points[bow][kRelativeMotion].m2,
              1e-12 * response.points[bow][kRelativeVelocity].m0);
}

TEST(PointMotions, MostProbableMaximumIsTheModeOfTheLargestRayleighPeak) {
  const double m0 = 2.25, tz = 8.0;
  const double m2 = m0 * std::pow(2.0 * kPi / tz, 2);
  for (double duration : {800.0, 10800.0, 80000.0}) {
    const ResponseStatisticsOne s = statisticsFromMoments(m0, m2, duration);
    EXPECT_NEAR(s.zero_crossing_period, tz, 1e-12);
    const double n = duration / tz;
    // Mode of the density of the largest of N independent Rayleigh maxima, N f F^(N-1), by a fine
    // scan (step 1e-5 sqrt(m0)).
    double best = 0.0, mode = 0.0;
    for (double x = 1e-5; x < 8.0; x += 1e-5) {
      const double e = std::exp(-x * x / 2.0);
      const double log_density = std::log(x) - x * x / 2.0 + (n - 1.0) * std::log1p(-e);
      if (mode == 0.0 || log_density > best) best = log_density, mode = x;
    }
    mode *= std::sqrt(m0);
    // sqrt(2 m0 ln N) is the large-N form of that mode; it is low by about 1/(4 ln^2 N) (0.3-1.2 %
    // here), so the tolerance is 1.3 times that.
    const double relative = 1.0 / (4.0 * std::pow(std::log(n), 2));
    EXPECT_LT(s.most_probable_maximum, mode);
    EXPECT_NEAR(s.most_probable_maximum, mode, 1.3 * relative * mode) << "N = " << n;
  }
  EXPECT_EQ(statisticsFromMoments(1.0, 1.0, 1.0).most_probable_maximum, 0.0);  // fewer than one cycle
}

TEST(PointMotions, BadPointsNameTheField) {
  using drift_seakeeping_test::errorOf;
  auto parse = [](const std::string& yaml) { return parseResponsePoints(parseYamlString(yaml), "points"); };
  EXPECT_NE(errorOf<ConfigError>([&] { parse("- {name: a, x: 1, y: 0}"); }).find("points[0].z: missing"),
            std::string::npos);
  EXPECT_NE(errorOf<ConfigError>([&] { parse("- {name: a, x: .nan, y: 0, z: 1}"); }).find("points[0].x"),
            std::string::npos);
  EXPECT_NE(errorOf<ConfigError>([&] { parse("- {name: a, x: 1, y: 0, z: 1}\n- {name: a, x: 2, y: 0, z: 1}"); })
                .find("points[1].name: duplicate"),
            std::string::npos);
  EXPECT_NE(errorOf<ConfigError>([&] { parse("- {name: a, x: 1, y: 0, z: 1, height: 2}"); }).find("points[0].height"),
            std::string::npos);
  EXPECT_NE(errorOf<ConfigError>([&] { findPoint(s175Points(), "mast", "criteria[2].point"); })
                .find("criteria[2].point: unknown point 'mast'"),
            std::string::npos);
}

TEST(PointMotions, LocalDraftFromTheHullOffsets) {
  HullGeometry hull;
  hull.draft = 5.0;
  hull.sections = {{0.0, {0.0, 3.0}, {2.0, 6.0}}, {10.0, {0.0, 3.0}, {0.0, 6.0}}};
  EXPECT_DOUBLE_EQ(localDraft(hull, 0.0), 3.0);
  EXPECT_DOUBLE_EQ(localDraft(hull, 5.0), 4.0);  // keel linear between the stations
  EXPECT_DOUBLE_EQ(localDraft(hull, 10.0), 5.0);
  EXPECT_DOUBLE_EQ(localDraft(hull, 11.0), 0.0);  // outside the hull
}
