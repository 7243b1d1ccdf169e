// Properties of the three strip methods on the S-175 that hold exactly (or as a limit) and do not
// depend on the section solver's details:
//  * all three methods coincide at zero drift (same strips, same lattice, T = I, tau = 0);
//  * long waves: heave -> 1 and pitch -> k in head seas; roll -> k in beam seas at zero speed
//    (the ship follows the wave surface);
//  * head seas without drift decouple {heave, pitch} from {sway, roll, yaw} (symmetric sections);
//  * zero speed: added mass and damping matrices are symmetric (reciprocity), for ASM too
//    (T Z T^T of a symmetric Z);
//  * mirror symmetry: drift +beta at heading mu gives the amplitudes of -beta at -mu;
//  * drift couples all five modes (ASM and the drift correction) in head seas;
//  * the encounter frequency includes the drift (omega - k U cos(mu - beta)) and results near
//    omega_e = 0 are flagged;
//  * the section lattice reproduces exact (un-interpolated) section solves to 0.1 % of the peak;
//  * ASM's rotation to ship axes cancels the large sway-induced track-axis roll inertia
//    (FORMULATION.md §3.5); the "no rotation" variant keeps it and its roll resonance moves down.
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

std::vector<double> frequencies(double first, double last, int count) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(first + (last - first) * i / (count - 1));
  return out;
}

double degrees(double d) { return d * kPi / 180.0; }

double maxAmplitude(const MotionSet& m, int mode) {
  double peak = 0.0;
  for (const auto& f : m.frequencies) peak = std::max(peak, std::abs(f.amplitude(mode)));
  return peak;
}

}  // namespace

TEST(StripMethods, IdenticalAtZeroDrift) {
  const std::vector<double> omegas = frequencies(0.25, 1.5, 12);
  ShipCondition c;
  c.speed = 7.0;
  c.wave_heading = degrees(135.0);
  const MotionSet strip = s175().motions(StripMethod::kStrip, c, omegas);
  const CoefficientSet strip_coefficients = s175().coefficients(StripMethod::kStrip, c, omegas);
  for (StripMethod other : {StripMethod::kAlternativeStrip, StripMethod::kDriftCorrection}) {
    const MotionSet m = s175().motions(other, c, omegas);
    const CoefficientSet k = s175().coefficients(other, c, omegas);
    for (size_t i = 0; i < omegas.size(); ++i) {
      const double scale = strip.frequencies[i].amplitude.cwiseAbs().maxCoeff();
      // same strips and lattice, identity rotation, tau = 0: only the order of floating-point
      // operations may differ
      EXPECT_LT((m.frequencies[i].amplitude - strip.frequencies[i].amplitude).cwiseAbs().maxCoeff(), 1e-12 * scale)
          << methodName(other) << " at omega " << omegas[i];
      const double a_scale = strip_coefficients.frequencies[i].added_mass.cwiseAbs().maxCoeff();
      EXPECT_LT((k.frequencies[i].added_mass - strip_coefficients.frequencies[i].added_mass).cwiseAbs().maxCoeff(),
                1e-12 * a_scale);
    }
  }
}

TEST(StripMethods, LongWaveLimits) {
  const std::vector<double> omegas = {0.08, 0.1, 0.12};  // lambda/L = 55, 35, 24
  ShipCondition head;
  head.wave_heading = kPi;
  for (StripMethod method : {StripMethod::kStrip, StripMethod::kAlternativeStrip}) {
    const MotionSet m = s175().motions(method, head, omegas);
    for (const auto& f : m.frequencies) {
      const double k = f.omega * f.omega / 9.81;
      // heave -> 1 (ship rises with the crest, phase 0) and pitch -> k zeta, with errors O(kL)^2
      // and O(omega^2 (m + a)/C): < 1.5 % at lambda/L >= 24
      EXPECT_NEAR(std::abs(f.amplitude(kMotionHeave)), 1.0, 0.015) << f.omega;
      EXPECT_NEAR(std::arg(f.amplitude(kMotionHeave)), 0.0, 0.05);
      EXPECT_NEAR(std::abs(f.amplitude(kMotionPitch)) / k, 1.0, 0.02) << f.omega;
    }
  }
  ShipCondition beam;
  beam.wave_heading = 0.5 * kPi;  // waves travelling towards port
  const MotionSet m = s175().motions(StripMethod::kStrip, beam, {0.06, 0.08});
  for (const auto& f : m.frequencies) {
    const double k = f.omega * f.omega / 9.81;
    // roll -> k zeta: far below the roll resonance (omega_phi = 0.35) the ship follows the slope;
    // the dynamic amplification 1/(1 - (omega/omega_phi)^2) is 5 % at omega = 0.08
    EXPECT_NEAR(std::abs(f.amplitude(kMotionRoll)) / k, 1.0, 0.08) << f.omega;
  }
}

TEST(StripMethods, ClassicalStripPitchTendsToBmOverGm) {
  // Without the longitudinal Froude-Krylov moments (classical STF) the long-wave pitch moment is
  // rho g k zeta times the waterplane's longitudinal inertia only, while C55 also holds
  // rho g V (z_B - z_G); solving the static heave-pitch system gives pitch / (k zeta) -> I_LF /
  // (I_LF + V (z_B - z_G)) = BM_L / GM_L (1.0214 for the S-175; VERES, which drops them, tends to
  // 1.023). The hydrodynamic terms, O(omega^2 ln omega), leave 0.5 % at lambda/L = 35.
  SeakeepingOptions classical = drift_seakeeping_test::s175Options();
  classical.longitudinal_froude_krylov = false;
  SeakeepingModel model(s175Description(), classical);
  const double limit = model.hydrostatics().bm_longitudinal / model.hydrostatics().gm_longitudinal;
  ShipCondition head;
  head.wave_heading = kPi;
  for (const auto& f : model.motions(StripMethod::kStrip, head, {0.08, 0.1}).frequencies) {
    const double pitch = std::abs(f.amplitude(kMotionPitch)) / (f.omega * f.omega / 9.81);
    EXPECT_NEAR(pitch, limit, 0.01 * limit) << f.omega;
    EXPECT_GT(pitch, 1.015) << "indistinguishable from the consistent limit 1";
  }
}

TEST(StripMethods, EquivalentDepthDiffractionApproachesTheExactSectionalForce) {
  // Yasukawa's equivalent-depth shortcut (heave at the mean draft, sway and roll at half the
  // draft, lateral phase neglected) against the exact sectional diffraction integral, heave and
  // pitch at 0 and 10 m/s: in head seas, where the lateral phase vanishes, within 3 % of their
  // peaks (measured 0.9-2.4 %); in bow seas (137.5 deg) the neglected lateral phase costs more,
  // within 10 % (measured 1.1-9.0 %); in beam seas heave differs by tens of per cent (28 %
  // measured), which the test also asserts so that the shortcut is not mistaken for the default.
  SeakeepingOptions shortcut = drift_seakeeping_test::s175Options();
  shortcut.diffraction = DiffractionModel::kEquivalentDepth;
  SeakeepingModel equivalent(s175Description(), shortcut);
  const std::vector<double> omegas = frequencies(0.25, 1.12, 30);
  auto difference = [&](const ShipCondition& c, int mode) {
    const MotionSet a = equivalent.motions(StripMethod::kStrip, c, omegas);
    const MotionSet b = s175().motions(StripMethod::kStrip, c, omegas);
    double largest = 0.0;
    for (size_t i = 0; i < omegas.size(); ++i)
      largest = std::max(largest, std::abs(std::abs(a.frequencies[i].amplitude(mode)) -
                                            std::abs(b.frequencies[i].amplitude(mode))));
    return largest / maxAmplitude(b, mode);
  };
  for (double speed : {0.0, 10.0})
    for (double heading : {180.0, 137.5}) {
      ShipCondition c;
      c.speed = speed;
      c.wave_heading = degrees(heading);
      const double heave = difference(c, kMotionHeave), pitch = difference(c, kMotionPitch);
      std::printf("equivalent depth vs exact, %.0f m/s, %.1f deg: heave %.3f, pitch %.3f of the peak\n", speed, heading,
                  heave, pitch);
      const double tolerance = heading == 180.0 ? 0.03 : 0.10;
      EXPECT_LT(heave, tolerance) << speed << " m/s, " << heading << " deg";
      EXPECT_LT(pitch, tolerance) << speed << " m/s, " << heading << " deg";
    }
  ShipCondition beam;
  beam.wave_heading = degrees(90.0);
  EXPECT_GT(difference(beam, kMotionHeave), 0.1);
}

TEST(StripMethods, HeadSeasWithoutDriftDecouple) {
  const std::vector<double> omegas = frequencies(0.3, 1.2, 10);
  ShipCondition c;
  c.speed = 10.0;
  c.wave_heading = kPi;
  const MotionSet m = s175().motions(StripMethod::kStrip, c, omegas);
  const CoefficientSet k = s175().coefficients(StripMethod::kStrip, c, omegas);
  const int symmetric[] = {kHeave, kPitch}, antisymmetric[] = {kSway, kRoll, kYaw};
  for (size_t i = 0; i < omegas.size(); ++i) {
    const auto& f = m.frequencies[i];
    const double vertical = std::max(std::abs(f.amplitude(kMotionHeave)), std::abs(f.amplitude(kMotionPitch)));
    for (int mode : {kMotionSway, kMotionRoll, kMotionYaw}) EXPECT_LT(std::abs(f.amplitude(mode)), 1e-9 * vertical);
    const double scale = k.frequencies[i].added_mass.cwiseAbs().maxCoeff();
    for (int a : symmetric)
      for (int b : antisymmetric) {
        EXPECT_LT(std::abs(k.frequencies[i].added_mass(a, b)), 1e-12 * scale);
        EXPECT_LT(std::abs(k.frequencies[i].added_mass(b, a)), 1e-12 * scale);
        EXPECT_LT(std::abs(k.frequencies[i].damping(a, b)), 1e-12 * k.frequencies[i].damping.cwiseAbs().maxCoeff());
      }
  }
}

TEST(StripMethods, ZeroSpeedMatricesAreSymmetric) {
  const std::vector<double> omegas = frequencies(0.3, 1.2, 6);
  for (double drift : {0.0, degrees(5.0)}) {
    ShipCondition c;
    c.drift_angle = drift;
    for (StripMethod method : {StripMethod::kStrip, StripMethod::kAlternativeStrip}) {
      const CoefficientSet k = s175().coefficients(method, c, omegas);
      for (const auto& f : k.frequencies) {
        // reciprocity of each section holds to its discretisation error (~1e-3, see
        // test_section_solver_unsymmetrical); the strip sum keeps that level
        EXPECT_LT((f.added_mass - f.added_mass.transpose()).cwiseAbs().maxCoeff(),
                  2e-3 * f.added_mass.cwiseAbs().maxCoeff())
            << methodName(method) << " drift " << drift;
        EXPECT_LT((f.damping - f.damping.transpose()).cwiseAbs().maxCoeff(), 2e-3 * f.damping.cwiseAbs().maxCoeff());
      }
    }
  }
}

TEST(StripMethods, MirrorSymmetryOfDriftAndHeading) {
  const std::vector<double> omegas = frequencies(0.3, 1.3, 9);
  for (StripMethod method : {StripMethod::kAlternativeStrip, StripMethod::kDriftCorrection}) {
    ShipCondition plus, minus;
    plus.speed = minus.speed = 8.0;
    plus.drift_angle = degrees(6.0);
    minus.drift_angle = -plus.drift_angle;
    plus.wave_heading = degrees(140.0);
    minus.wave_heading = -plus.wave_heading;
    const MotionSet a = s175().motions(method, plus, omegas);
    const MotionSet b = s175().motions(method, minus, omegas);
    // y -> -y flips sway, roll and yaw and keeps heave and pitch (the phase reference, the wave
    // crest above G, is on the mirror plane)
    Vector5cd mirror;
    mirror << -1.0, 1.0, -1.0, 1.0, -1.0;
    for (size_t i = 0; i < omegas.size(); ++i) {
      const double scale = a.frequencies[i].amplitude.cwiseAbs().maxCoeff();
      // the mirrored strips are bitwise mirror images; the complex amplitudes agree to round-off
      EXPECT_LT((a.frequencies[i].amplitude - mirror.cwiseProduct(b.frequencies[i].amplitude)).cwiseAbs().maxCoeff(),
                1e-9 * scale)
          << methodName(method) << " omega " << omegas[i];
    }
  }
}

TEST(StripMethods, DriftCouplesAllFiveModes) {
  const std::vector<double> omegas = frequencies(0.3, 1.2, 10);
  ShipCondition c;
  c.speed = 8.0;
  c.drift_angle = degrees(5.0);
  c.wave_heading = kPi;  // head seas: without drift only heave and pitch would move
  for (StripMethod method : {StripMethod::kAlternativeStrip, StripMethod::kDriftCorrection}) {
    const MotionSet m = s175().motions(method, c, omegas);
    // non-dimensional amplitudes (rotations over k): without drift sway, roll and yaw are at
    // round-off (1e-13, HeadSeasWithoutDriftDecouple); with 5 deg they reach a few per cent
    double lateral[5] = {0, 0, 0, 0, 0};
    for (const auto& f : m.frequencies) {
      const double k = f.omega * f.omega / 9.81;
      for (int mode = 0; mode < 5; ++mode) {
        const double scale = (mode == kMotionSway || mode == kMotionHeave) ? 1.0 : k;
        lateral[mode] = std::max(lateral[mode], std::abs(f.amplitude(mode)) / scale);
      }
    }
    for (int mode : {kMotionRoll, kMotionYaw})
      EXPECT_GT(lateral[mode], 1e-2 * lateral[kMotionHeave]) << methodName(method) << " mode " << mode;
    // sway in head seas comes only from the speed couplings: in long waves it tends to sin(mu) = 0
    // at any drift angle. (Before ASM's along-track pressure force was added, its sway followed the
    // slicing artefact cos(b) sin(mu - b) ~ b, 1.5 % of heave here; now 0.3 %.)
    EXPECT_GT(lateral[kMotionSway], 1e-3 * lateral[kMotionHeave]) << methodName(method) << " sway";
    const CoefficientSet k = s175().coefficients(method, c, omegas);
    // heave-sway, heave-roll and pitch-yaw couplings appear
    double couplings = 0.0;
    for (const auto& f : k.frequencies)
      couplings = std::max(couplings, std::abs(f.added_mass(kHeave, kSway)) + std::abs(f.added_mass(kPitch, kYaw)));
    EXPECT_GT(couplings, 1e-4 * k.frequencies[0].added_mass(kHeave, kHeave)) << methodName(method);
  }
}

TEST(StripMethods, EncounterFrequencyWithDriftAndNearZeroFlag) {
  ShipCondition c;
  c.speed = 8.0;
  c.drift_angle = degrees(5.0);
  c.wave_heading = degrees(30.0);  // quartering following seas
  const double omega = 0.6, k = omega * omega / 9.81;
  EXPECT_NEAR(s175().encounterFrequency(StripMethod::kAlternativeStrip, c, omega),
              omega - k * 8.0 * std::cos(degrees(25.0)), 1e-14);
  EXPECT_NEAR(s175().encounterFrequency(StripMethod::kStrip, c, omega), omega - k * 8.0 * std::cos(degrees(30.0)), 1e-14);
  // omega_e = 0 at omega = g / (U cos(mu - beta)) = 1.352 rad/s: flagged, finite, not NaN
  const double critical = 9.81 / (8.0 * std::cos(degrees(25.0)));
  const MotionSet m = s175().motions(StripMethod::kAlternativeStrip, c, {critical, 0.5});
  EXPECT_TRUE(m.frequencies[0].near_zero_encounter);
  EXPECT_FALSE(m.frequencies[1].near_zero_encounter);
  for (int mode = 0; mode < 5; ++mode) EXPECT_TRUE(std::isfinite(std::abs(m.frequencies[0].amplitude(mode))));
  // beyond it omega_e < 0 (overtaking waves): still finite
  const MotionSet beyond = s175().motions(StripMethod::kAlternativeStrip, c, {1.6});
  EXPECT_LT(beyond.frequencies[0].encounter_frequency, 0.0);
  for (int mode = 0; mode < 5; ++mode) EXPECT_TRUE(std::isfinite(std::abs(beyond.frequencies[0].amplitude(mode))));
}

TEST(StripMethods, LatticeInterpolationMatchesExactSectionSolves) {
  SeakeepingOptions exact = drift_seakeeping_test::s175Options();
  exact.frequency_step = 0.0;
  SeakeepingModel reference(s175Description(), exact);
  const std::vector<double> omegas = frequencies(0.25, 1.4, 24);
  ShipCondition c;
  c.speed = 8.0;
  c.drift_angle = degrees(5.0);
  c.wave_heading = degrees(150.0);
  const MotionSet a = s175().motions(StripMethod::kAlternativeStrip, c, omegas);
  const MotionSet b = reference.motions(StripMethod::kAlternativeStrip, c, omegas);
  for (int mode = 0; mode < 5; ++mode) {
    double worst = 0.0;
    for (size_t i = 0; i < omegas.size(); ++i)
      worst = std::max(worst, std::abs(std::abs(a.frequencies[i].amplitude(mode)) - std::abs(b.frequencies[i].amplitude(mode))));
    // cubic interpolation on the 0.15 sqrt(g/B) lattice: ~h^4 error, measured <= 8e-4 of the peak
    EXPECT_LT(worst, 2e-3 * maxAmplitude(b, mode)) << "mode " << mode;
  }
}

TEST(StripMethods, AsmRotationCancelsTheTrackAxisRollInertia) {
  // FORMULATION.md §3.5: about the track axis the end strips lie up to (L/2) tan(beta) off the axis, so
  // the track-axis A44' gains a large sway-induced part; rotated back to ship axes it cancels
  // against sin^2 b A55' and -2 sin b cos b A45', leaving the ship's roll inertia nearly unchanged.
  const double beta = degrees(5.0);
  ShipCondition c;
  c.drift_angle = beta;
  c.wave_heading = 0.5 * kPi;
  const std::vector<double> omega = {0.35};  // near the roll resonance
  const double a44_straight = s175().coefficients(StripMethod::kStrip, c, omega).frequencies[0].added_mass(kRoll, kRoll);
  // the ASM as defined (seed): the consistent variant takes the zero-speed part, where this
  // cancellation happens, from the ordinary strips
  SeakeepingOptions seed_options = drift_seakeeping_test::s175Options();
  seed_options.asm_variant = AsmVariant::kSeed;
  SeakeepingModel seed(s175Description(), seed_options);
  const double a44_rotated =
      seed.coefficients(StripMethod::kAlternativeStrip, c, omega).frequencies[0].added_mass(kRoll, kRoll);
  SeakeepingOptions no_rotation = seed_options;
  no_rotation.asm_rotate_to_ship_axes = false;
  SeakeepingModel track(s175Description(), no_rotation);
  const double a44_track =
      track.coefficients(StripMethod::kAlternativeStrip, c, omega).frequencies[0].added_mass(kRoll, kRoll);
  // the rotated value stays within 1 % of the straight-ahead one (the hull cut is different, the
  // roll inertia of the ship is not); the unrotated one is more than 1.5 times larger
  EXPECT_NEAR(a44_rotated, a44_straight, 0.01 * a44_straight);
  EXPECT_GT(a44_track, 1.5 * a44_straight);
  // so the no-rotation variant puts the beam-sea roll resonance at a visibly lower frequency
  const std::vector<double> omegas = frequencies(0.25, 0.45, 81);
  c.wave_heading = 0.5 * kPi + beta;  // beam seas relative to the track
  auto peak_frequency = [&](SeakeepingModel& model) {
    const MotionSet m = model.motions(StripMethod::kAlternativeStrip, c, omegas);
    size_t best = 0;
    for (size_t i = 0; i < omegas.size(); ++i)
      if (std::abs(m.frequencies[i].amplitude(kMotionRoll)) > std::abs(m.frequencies[best].amplitude(kMotionRoll))) best = i;
    return omegas[best];
  };
  const double rotated = peak_frequency(seed), unrotated = peak_frequency(track);
  EXPECT_NEAR(rotated, 0.347, 0.01);  // the ship's own roll period, about 18 s
  // omega ~ sqrt(C44 / (I44 + A44)): (I44 + A44') / (I44 + A44) = 1.16 gives a 7 % lower frequency
  EXPECT_LT(unrotated, rotated - 0.015);
}

TEST(StripMethods, AsmRollDampingGainsTheLateralSpeedTerm) {
  // Rotated to ship axes, ASM's track-axis pitch speed term (U/omega_e)^2 B33^0 contributes
  // sin^2(b) (U/omega_e)^2 B33^0 = (v/omega_e)^2 B33^0 to the ship's roll damping: the damping of
  // the roll potential's lateral-speed part (i v/omega_e) phi3, the same term the drift
  // correction's roll body condition carries at O(tau) in the couplings. The remainder of the
  // change (asymmetric cuts, O(b^2) geometry) stays below 6 % of it. The term is kept only when
  // asked for (asm_lateral_speed_squared_damping, default off: docs/theory/DRIFT_METHODS.md).
  SeakeepingOptions keep = drift_seakeeping_test::s175Options();
  keep.asm_lateral_speed_squared_damping = true;
  SeakeepingModel kept(s175Description(), keep);
  for (double beta_deg : {2.0, 5.0, 10.0}) {
    for (double speed : {4.0, 8.0}) {
      ShipCondition drifting;
      drifting.speed = speed;
      drifting.drift_angle = degrees(beta_deg);
      drifting.wave_heading = 0.5 * kPi + drifting.drift_angle;  // omega_e = omega
      ShipCondition straight = drifting;
      straight.drift_angle = 0.0;
      straight.wave_heading = 0.5 * kPi;
      for (double omega : {0.3, 0.5}) {
        const auto a = kept.coefficients(StripMethod::kAlternativeStrip, drifting, {omega}).frequencies[0];
        const auto s = s175().coefficients(StripMethod::kStrip, straight, {omega}).frequencies[0];
        const double v = speed * std::sin(drifting.drift_angle);
        const double expected = std::pow(v / omega, 2) * s.damping(kHeave, kHeave);
        EXPECT_NEAR(a.damping(kRoll, kRoll) - s.damping(kRoll, kRoll), expected, 0.06 * expected)
            << "beta " << beta_deg << " U " << speed << " omega " << omega;
      }
    }
  }
}
