// Slicing invariance of the Alternative Strip Method (docs/theory/DRIFT_METHODS.md "Oblique
// cuts: the complete pressure integration"). At zero speed the drift angle has no physical
// meaning, so every ASM result must be the same for every beta up to the genuine O(beta^2)
// approximation of 2D flow in oblique planes; in long waves the ship follows the wave at any beta.
// Independent references: the beta = 0 result (ordinary strips, validated against VERES) and the
// exact long-wave limits heave -> 1, pitch -> k |cos mu|, sway -> |sin mu|, roll -> k |sin mu|.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_models.hpp"

using namespace drift_seakeeping::core;

namespace {

using drift_seakeeping_test::s175;
using drift_seakeeping_test::s175Description;

double degrees(double d) { return d * kPi / 180.0; }

// amplitude of a mode, rotations over k [rad/m per m] so that all modes are O(1)
double scaled(const FrequencyMotions& f, int mode) {
  const double k = f.omega * f.omega / 9.80665;
  const bool rotation = mode == kMotionRoll || mode == kMotionPitch || mode == kMotionYaw;
  return std::abs(f.amplitude(mode)) / (rotation ? k : 1.0);
}

// 0.2-1.6 rad/s every 0.025, and every 0.005 within 10 % of the zero-speed roll resonance
// (omega_phi = 0.35 rad/s), which a 0.025 grid misses
std::vector<double> frequencyGrid() {
  std::vector<double> out;
  for (int i = 0; 0.2 + 0.025 * i <= 1.6 + 1e-9; ++i) {
    const double w = 0.2 + 0.025 * i;
    if (w < 0.315 - 1e-9 || w > 0.385 + 1e-9) out.push_back(w);
    if (std::abs(w - 0.3) < 1e-9)
      for (int j = 0; j <= 14; ++j) out.push_back(0.315 + 0.005 * j);
  }
  return out;
}

// The ASM as the dissertation defines it (the default is the consistent variant, whose zero-speed
// results are the strip method's: test_drift_effect).
const FormulationChoice* seed() {
  static const FormulationChoice choice = [] {
    FormulationChoice c;
    c.asm_variant = AsmVariant::kSeed;
    return c;
  }();
  return &choice;
}

}  // namespace

TEST(AsmConsistency, SeedZeroSpeedResultsDependOnTheDriftAngleOnlyByTheCutResidue) {
  const std::vector<double> omegas = frequencyGrid();
  const std::vector<double> headings = {90.0, 120.0, 150.0, 180.0};
  std::vector<MotionSet> straight;
  double peak[5] = {0, 0, 0, 0, 0};  // each mode's peak over the four headings at beta = 0
  for (double mu : headings) {
    ShipCondition c;
    c.wave_heading = degrees(mu);
    straight.push_back(s175().motions(StripMethod::kAlternativeStrip, c, omegas, nullptr, seed()));
    for (const auto& f : straight.back().frequencies)
      for (int mode = 0; mode < 5; ++mode) peak[mode] = std::max(peak[mode], scaled(f, mode));
  }
  // The seed ASM (asm_variant: seed), as the dissertation defines it. Measured (S-175, 30 strips,
  // 24 panels, omega 0.2-1.6 step 0.025 and 0.005 over 0.315-0.385, the roll resonance), largest
  // |RAO(beta) - RAO(0)| / peak, mu = 90-150 deg:
  //    5 deg: sway 0.24 %, heave 0.32 %, roll 1.07 %, pitch 0.73 %, yaw 0.54 %;
  //   10 deg: sway 0.53 %, heave 1.26 %, roll 3.17 % (mu = 150), pitch 1.48 %, yaw 2.08 %.
  // This is O(beta^2) (x3-4 from 5 to 10 deg): the 2D flow in an oblique plane (the cut's flow
  // neglects d2/dxi2 ~ sin^2(b) d2/dy2). Head seas (mu = 180) add an O(beta) roll: where the hull
  // tapers, the 2D heave pressure of an oblique cut is not symmetric about the ship's centre plane,
  // which leaves a ship-axis roll-pitch coupling (B45 = -4.6e7 kg m^2/s at 5 deg, converged in
  // strips) and a roll moment F4 ~ 4e-4 of the pitch moment. At U = 0 the roll damping is only
  // 0.5 % of critical, so at the roll resonance (omega = 0.35) this gives roll/(k zeta) = 0.9 at
  // 5 deg (6.1 % of the peak), 1.5 at 10 deg (10.3 %), and yaw through the roll-yaw coupling
  // (2.9 %, 5.0 %). Away from the resonance head-sea roll stays below 0.08 k zeta. The tolerances
  // are the measured values rounded up: this test pins the residue the consistent variant
  // removes (test_drift_effect, ConsistentAsmIsTheStripMethodAtZeroSpeed: round-off).
  // test_asm_oblique_cut_flow shows both mechanisms against closed forms (a prism's cut carries
  // 1/cos(beta) of its heave added mass per unit ship length; a sheared flat cut pi/4 of the
  // transverse heave-roll moment).
  struct Case {
    double beta_deg;
    double tolerance[5];       // mu = 90, 120, 150
    double head_tolerance[5];  // mu = 180
  };
  const Case cases[] = {{5.0, {0.005, 0.005, 0.015, 0.01, 0.007}, {0.005, 0.005, 0.08, 0.005, 0.04}},
                        {-10.0, {0.01, 0.015, 0.035, 0.02, 0.025}, {0.005, 0.005, 0.12, 0.005, 0.06}},
                        {10.0, {0.01, 0.015, 0.035, 0.02, 0.025}, {0.005, 0.005, 0.12, 0.005, 0.06}}};
  for (const Case& k : cases) {
    for (size_t h = 0; h < headings.size(); ++h) {
      ShipCondition c;
      c.drift_angle = degrees(k.beta_deg);
      c.wave_heading = degrees(headings[h]);
      const MotionSet m = s175().motions(StripMethod::kAlternativeStrip, c, omegas, nullptr, seed());
      for (int mode = 0; mode < 5; ++mode) {
        double worst = 0.0;
        for (size_t i = 0; i < omegas.size(); ++i)
          worst = std::max(worst, std::abs(scaled(m.frequencies[i], mode) - scaled(straight[h].frequencies[i], mode)));
        std::printf("beta %5.1f mu %5.1f mode %d: %.4f of the peak\n", k.beta_deg, headings[h], mode, worst / peak[mode]);
        const double tolerance = headings[h] == 180.0 ? k.head_tolerance[mode] : k.tolerance[mode];
        EXPECT_LT(worst, tolerance * peak[mode])
            << "beta " << k.beta_deg << " mu " << headings[h] << " mode " << mode;
      }
    }
  }
}

TEST(AsmConsistency, LongWaveLimitsAtAnyDriftAngle) {
  // lambda/L = 55 and 35 (omega = 0.08, 0.1 rad/s): the ship follows the wave. Horizontal
  // particle motion zeta along the wave direction gives sway -> |sin mu| (Gauss: F_FK = rho V a,
  // and the long-wave diffraction force A a cancels the added inertia, so the ship moves with the
  // water); roll -> k |sin mu| times the dynamic amplification 1/(1 - (omega/omega_phi)^2) (1.055,
  // 1.089 with omega_phi = 0.35); heave -> 1, pitch -> k |cos mu| with O(kL)^2 errors. Measured:
  // sway (0.992-0.995) |sin mu|, roll within 0.02 k of the amplified k |sin mu|, pitch (1.004-1.008)
  // k |cos mu|. Before the along-track force, sway followed cos(b) sin(mu - b): 0.17 in head seas
  // at 10 deg. In head seas the O(beta) roll-pitch coupling of the oblique cuts (see above) leaves
  // roll/(k zeta) up to 0.039 (5 deg, omega = 0.08; 0.027 at 10 deg); it grows as omega -> 0
  // (0.068 at 0.06, 10 deg) because the 2D heave damping it carries diverges in long waves.
  for (double beta : {0.0, 5.0, 10.0, -10.0}) {
    for (double mu : {90.0, 120.0, 150.0, 180.0}) {
      ShipCondition c;
      c.drift_angle = degrees(beta);
      c.wave_heading = degrees(mu);
      const MotionSet m = s175().motions(StripMethod::kAlternativeStrip, c, {0.08, 0.1});
      const double s = std::abs(std::sin(c.wave_heading)), co = std::abs(std::cos(c.wave_heading));
      for (const auto& f : m.frequencies) {
        const double amplification = 1.0 / (1.0 - std::pow(f.omega / 0.35, 2));
        const std::string where = "beta " + std::to_string(beta) + " mu " + std::to_string(mu);
        EXPECT_NEAR(scaled(f, kMotionHeave), 1.0, 0.005) << where;
        EXPECT_NEAR(scaled(f, kMotionSway), s, 0.01) << where;
        if (co > 0.1) {
          EXPECT_NEAR(scaled(f, kMotionPitch) / co, 1.0, 0.015) << where;
        }
        // roll: 3 % of k for the dynamic amplification's uncertainty (omega_phi moves with beta
        // by O(beta^2)); 5 % in head seas for the residue above
        EXPECT_NEAR(scaled(f, kMotionRoll), s * amplification, mu == 180.0 ? 0.05 : 0.03) << where;
      }
    }
  }
}

TEST(AsmConsistency, LateralSpeedSquaredSwitchesDoWhatTheySay) {
  // ASM rotated to ship axes: sin^2(b) (U/omega_e)^2 {A33', B33'} = (v/omega_e)^2 {A33', B33'}
  // enters the ship's roll when kept (docs/theory/DRIFT_METHODS.md); left out (default) the roll
  // coefficients of the consistent ASM stay at their straight-ahead values up to the remaining
  // speed-dependent parts of the rotated pitch terms (u v / omega_e^2; measured 0.14 % of A44 at
  // 5 deg, 2.2 % at 10 deg, <= 0.9 % of the kept increment in B44). The drift-free strip result is
  // the reference; the switches change nothing else.
  SeakeepingOptions keep = drift_seakeeping_test::s175Options();
  keep.asm_lateral_speed_squared_added_mass = true;
  keep.asm_lateral_speed_squared_damping = true;
  SeakeepingModel kept(s175Description(), keep);
  for (double beta_deg : {5.0, 10.0}) {
    ShipCondition drifting;
    drifting.speed = 7.72;  // 15 kn
    drifting.drift_angle = degrees(beta_deg);
    drifting.wave_heading = 0.5 * kPi + drifting.drift_angle;  // omega_e = omega
    ShipCondition straight = drifting;
    straight.drift_angle = 0.0;
    straight.wave_heading = 0.5 * kPi;
    const double omega = 0.35;
    const auto on = kept.coefficients(StripMethod::kAlternativeStrip, drifting, {omega}).frequencies[0];
    const auto off = s175().coefficients(StripMethod::kAlternativeStrip, drifting, {omega}).frequencies[0];
    const auto s = s175().coefficients(StripMethod::kStrip, straight, {omega}).frequencies[0];
    const double factor = std::pow(drifting.speed * std::sin(drifting.drift_angle) / omega, 2);
    // exactly the stated terms, from the track-axis heave coefficients (= the ship's to O(b^2))
    EXPECT_NEAR(on.added_mass(kRoll, kRoll) - off.added_mass(kRoll, kRoll), factor * off.added_mass(kHeave, kHeave),
                1e-9 * on.added_mass(kRoll, kRoll));
    EXPECT_NEAR(on.damping(kRoll, kRoll) - off.damping(kRoll, kRoll), factor * off.damping(kHeave, kHeave),
                1e-9 * on.damping(kRoll, kRoll));
    EXPECT_NEAR(off.added_mass(kRoll, kRoll), s.added_mass(kRoll, kRoll), 0.025 * s.added_mass(kRoll, kRoll)) << beta_deg;
    EXPECT_LT(std::abs(off.damping(kRoll, kRoll) - s.damping(kRoll, kRoll)), 0.02 * factor * s.damping(kHeave, kHeave))
        << beta_deg;
    // nothing else moves
    Matrix6d a = on.added_mass - off.added_mass, b = on.damping - off.damping;
    a(kRoll, kRoll) = b(kRoll, kRoll) = 0.0;
    EXPECT_EQ(a.norm(), 0.0);
    EXPECT_EQ(b.norm(), 0.0);
    EXPECT_EQ((on.exciting_force - off.exciting_force).norm(), 0.0);
    std::printf("beta %.0f: A44 off %.3e on %.3e strip %.3e; B44 off %.3e on %.3e strip %.3e\n", beta_deg,
                off.added_mass(kRoll, kRoll), on.added_mass(kRoll, kRoll), s.added_mass(kRoll, kRoll),
                off.damping(kRoll, kRoll), on.damping(kRoll, kRoll), s.damping(kRoll, kRoll));
  }
}

TEST(AsmConsistency, ValidityFlagsPerMethod) {
  // drift_correction: flagged where v/(|omega_e| B) > 0.15 (DRIFT_METHODS.md). The reference case:
  // 8 m/s, 5 deg, head seas, where yaw/(k zeta) reaches 0.70, 1.65, 3.16 at omega = 0.15, 0.12,
  // 0.10 (about 0 without drift): v/(omega_e B) = 0.163, 0.208, 0.254 there, 0.073 at 0.3.
  ShipCondition c;
  c.speed = 8.0;
  c.drift_angle = degrees(5.0);
  c.wave_heading = kPi;
  const std::vector<double> omegas = {0.10, 0.12, 0.15, 0.3, 0.8};
  const double breadth = s175().hydrostatics().max_waterline_breadth, v = 8.0 * std::sin(c.drift_angle);
  const MotionSet dc = s175().motions(StripMethod::kDriftCorrection, c, omegas);
  const CoefficientSet dc_coefficients = s175().coefficients(StripMethod::kDriftCorrection, c, omegas);
  for (size_t i = 0; i < omegas.size(); ++i) {
    const double ratio = v / (std::abs(dc.frequencies[i].encounter_frequency) * breadth);
    const bool expected = ratio > kDriftCorrectionLateralRatioLimit;
    EXPECT_EQ(dc.frequencies[i].outside_validity, expected) << omegas[i] << " ratio " << ratio;
    EXPECT_EQ(dc.frequencies[i].validity_reason, expected ? kValidityLowEncounter : "");
    EXPECT_EQ(dc_coefficients.frequencies[i].outside_validity, expected);
    EXPECT_EQ(omegas[i] < 0.2, expected);  // the independent count: the three long-wave frequencies
  }
  // the same condition without drift, and the other methods' limits
  ShipCondition straight = c;
  straight.drift_angle = 0.0;
  for (const auto& f : s175().motions(StripMethod::kDriftCorrection, straight, omegas).frequencies)
    EXPECT_FALSE(f.outside_validity);
  for (const auto& f : s175().motions(StripMethod::kStrip, c, omegas).frequencies) EXPECT_FALSE(f.outside_validity);
  for (const auto& f : s175().motions(StripMethod::kAlternativeStrip, c, omegas).frequencies)
    EXPECT_FALSE(f.outside_validity);
  ShipCondition wide = c;
  wide.drift_angle = degrees(12.0);  // beyond ASM's documented 10 deg
  for (const auto& f : s175().coefficients(StripMethod::kAlternativeStrip, wide, {0.5}).frequencies) {
    EXPECT_TRUE(f.outside_validity);
    EXPECT_EQ(f.validity_reason, kValidityDriftAngle);
  }
  wide.drift_angle = degrees(-10.0);  // at the limit: inside
  EXPECT_FALSE(s175().motions(StripMethod::kAlternativeStrip, wide, {0.5}).frequencies[0].outside_validity);
}

TEST(AsmConsistency, SpeedCouplingsSatisfyTimmanNewman) {
  // Timman-Newman: A_jk(U) = A_kj(-U), B_jk(U) = B_kj(-U). The O(v) roll-heave couplings are odd
  // in the speed, so with A_jk(-U) = 2 A_jk(0) - A_jk(U) (the zero-speed part symmetric,
  // reciprocity) the relation reads A34(U) + A43(U) = A34(0) + A43(0), likewise for B. Beam seas
  // relative to the track keep omega_e = omega at every speed. beta = 2 deg, 8 m/s: the oblique
  // cuts give A34 = 2.704e7, A43 = -2.719e7 (zero speed -7.5e4 both), B34 = -8.67e6, B43 = 8.67e6.
  // (The drift correction's direct convective pressure gives A43 = 3.7e5, B43 = 1.0e6; its
  // lateral-Tuck form, the default, is tested in test_drift_timman_newman.) The relation is that of
  // the oblique cuts, so the free-surface cross flow that the consistent ASM adds is off here: its
  // symmetric part is the stream's flux across the waterline (DRIFT_METHODS.md, "Waterline
  // terms"), 1.5-1.8 % of A34, checked below against that bound and in test_drift_timman_newman.
  SeakeepingOptions cuts_only = drift_seakeeping_test::s175Options();
  cuts_only.asm_free_surface_cross_flow = false;
  SeakeepingModel cuts(drift_seakeeping_test::s175Description(), cuts_only);
  ShipCondition moving;
  moving.speed = 8.0;
  moving.drift_angle = degrees(2.0);
  moving.wave_heading = 0.5 * kPi + moving.drift_angle;
  ShipCondition still = moving;
  still.speed = 0.0;
  for (double omega : {0.4, 0.7}) {
    const auto u = cuts.coefficients(StripMethod::kAlternativeStrip, moving, {omega}).frequencies[0];
    const auto z = cuts.coefficients(StripMethod::kAlternativeStrip, still, {omega}).frequencies[0];
    const auto with_cross_flow = s175().coefficients(StripMethod::kAlternativeStrip, moving, {omega}).frequencies[0];
    // the default's heave-roll residual: at most the cross flow's waterline flux, 2 % of A34, B34
    EXPECT_LT(std::abs(with_cross_flow.added_mass(kHeave, kRoll) + with_cross_flow.added_mass(kRoll, kHeave)),
              0.02 * std::abs(u.added_mass(kHeave, kRoll)))
        << omega;
    EXPECT_LT(std::abs(with_cross_flow.damping(kHeave, kRoll) + with_cross_flow.damping(kRoll, kHeave)),
              0.02 * std::abs(u.damping(kHeave, kRoll)))
        << omega;
    for (const auto& [j, k] : {std::pair<int, int>{kHeave, kRoll}, {kSway, kHeave}, {kHeave, kYaw}}) {
      // scale of the pair: sqrt(|A_jj A_kk|); each section's reciprocity holds to its discretisation
      // error (~1e-3, ZeroSpeedMatricesAreSymmetric), so 2e-3 of it. The drift correction's
      // violation (2.7e7 in A34 + A43) is 250 times this tolerance (1.1e5).
      const double a_scale = std::sqrt(std::abs(z.added_mass(j, j) * z.added_mass(k, k)));
      const double b_scale = std::sqrt(std::abs(z.damping(j, j) * z.damping(k, k)));
      EXPECT_NEAR(u.added_mass(j, k) + u.added_mass(k, j), z.added_mass(j, k) + z.added_mass(k, j), 2e-3 * a_scale)
          << omega << " " << j << k;
      EXPECT_NEAR(u.damping(j, k) + u.damping(k, j), z.damping(j, k) + z.damping(k, j), 2e-3 * b_scale)
          << omega << " " << j << k;
      EXPECT_NEAR(z.added_mass(j, k), z.added_mass(k, j), 2e-3 * a_scale);  // zero-speed reciprocity
      EXPECT_NEAR(z.damping(j, k), z.damping(k, j), 2e-3 * b_scale);
      std::printf("omega %.1f (%d,%d): A_jk %.4g A_kj %.4g (U = 0: %.4g %.4g), tolerance %.3g\n", omega, j, k,
                  u.added_mass(j, k), u.added_mass(k, j), z.added_mass(j, k), z.added_mass(k, j), 2e-3 * a_scale);
    }
  }
}
