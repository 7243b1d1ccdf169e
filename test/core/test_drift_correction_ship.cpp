// The drift-correction method on the S-175 as a whole:
//  * negative encounter frequencies: the full problem at -|omega_e| is the conjugate of the one at
//    +|omega_e| with the same lateral speed, so the added mass and damping (real, even in
//    omega_e) at two wave frequencies with opposite omega_e of equal size must be equal; this
//    holds only if the first-order data at -|omega_e| are minus their conjugates per unit of the
//    signed tau;
//  * the section lattice interpolates the first-order terms (which carry 1/K) as accurately as the
//    zeroth-order ones: against exact section solves within 1 % of the largest coupling.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_models.hpp"

using namespace drift_seakeeping::core;

namespace {

const HullDescription& s175() {
  static const HullDescription d = loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  return d;
}

}  // namespace

TEST(DriftCorrectionShip, OppositeEncounterFrequenciesGiveTheSameCoefficients) {
  SeakeepingModel model(s175(), drift_seakeeping_test::s175Options());
  ShipCondition c;
  c.speed = 7.0;
  c.drift_angle = 5.0 * kPi / 180.0;
  c.wave_heading = 30.0 * kPi / 180.0;  // following seas: omega_e changes sign at omega = 1/a
  const double a = c.speed * std::cos(c.wave_heading - c.drift_angle) / 9.81;  // omega_e = omega - a omega^2
  for (double target : {0.2, 0.35}) {  // omega_e <= 1/(4a) = 0.39 on the positive branch
    const double positive = (1.0 - std::sqrt(1.0 - 4.0 * a * target)) / (2.0 * a);
    const double negative = (1.0 + std::sqrt(1.0 + 4.0 * a * target)) / (2.0 * a);
    const CoefficientSet k = model.coefficients(StripMethod::kDriftCorrection, c, {positive, negative});
    ASSERT_NEAR(k.frequencies[0].encounter_frequency, target, 1e-12);
    ASSERT_NEAR(k.frequencies[1].encounter_frequency, -target, 1e-12);
    const Matrix6d& a_plus = k.frequencies[0].added_mass;
    const Matrix6d& a_minus = k.frequencies[1].added_mass;
    const Matrix6d& b_plus = k.frequencies[0].damping;
    const Matrix6d& b_minus = k.frequencies[1].damping;
    // same sections, same lattice nodes: round-off only
    EXPECT_LT((a_plus - a_minus).cwiseAbs().maxCoeff(), 1e-9 * a_plus.cwiseAbs().maxCoeff()) << "omega_e " << target;
    EXPECT_LT((b_plus - b_minus).cwiseAbs().maxCoeff(), 1e-9 * b_plus.cwiseAbs().maxCoeff()) << "omega_e " << target;
    // and the drift does couple: heave-roll damping is there
    EXPECT_GT(std::abs(b_plus(kHeave, kRoll)), 1e-4 * b_plus(kHeave, kHeave));
  }
}

TEST(DriftCorrectionShip, LatticeInterpolatesTheFirstOrderTerms) {
  SeakeepingModel lattice(s175(), drift_seakeeping_test::s175Options());
  SeakeepingOptions exact_options = drift_seakeeping_test::s175Options();
  exact_options.frequency_step = 0.0;
  SeakeepingModel exact(s175(), exact_options);
  ShipCondition c;
  c.speed = 7.0;
  c.drift_angle = 5.0 * kPi / 180.0;
  c.wave_heading = 0.5 * kPi;  // omega_e = omega - k u cos(90 - 5 deg): close to omega
  std::vector<double> omegas;
  for (int i = 0; i < 17; ++i) omegas.push_back(0.22 + 0.04 * i);
  const CoefficientSet a = lattice.coefficients(StripMethod::kDriftCorrection, c, omegas);
  const CoefficientSet b = exact.coefficients(StripMethod::kDriftCorrection, c, omegas);
  for (auto [row, col] : {std::pair<int, int>{kHeave, kRoll}, {kSway, kHeave}, {kRoll, kHeave}}) {
    double largest_a = 0.0, largest_b = 0.0, worst_a = 0.0, worst_b = 0.0;
    for (size_t i = 0; i < omegas.size(); ++i) {
      largest_a = std::max(largest_a, std::abs(b.frequencies[i].added_mass(row, col)));
      largest_b = std::max(largest_b, std::abs(b.frequencies[i].damping(row, col)));
      worst_a = std::max(worst_a, std::abs(a.frequencies[i].added_mass(row, col) - b.frequencies[i].added_mass(row, col)));
      worst_b = std::max(worst_b, std::abs(a.frequencies[i].damping(row, col) - b.frequencies[i].damping(row, col)));
    }
    EXPECT_LT(worst_a, 0.01 * largest_a) << "A" << row + 1 << col + 1;
    EXPECT_LT(worst_b, 0.01 * largest_b) << "B" << row + 1 << col + 1;
  }
}

TEST(DriftCorrectionShip, FirstOrderDiffractionNeedsTheCrossFlow) {
  // the reciprocal first-order diffraction is built from the cross-flow potentials phi1: without
  // them only its waterline half would remain, so the combination is refused by name
  SeakeepingOptions options = drift_seakeeping_test::s175Options();
  options.drift_terms.free_surface_cross_flow = false;
  try {
    SeakeepingModel model(s175(), options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("first_order_diffraction"), std::string::npos) << e.what();
  }
  options.drift_terms.first_order_diffraction = false;
  EXPECT_NO_THROW(SeakeepingModel(s175(), options));
}
