// The drift effect of the two drift methods made consistent with each other and with the ordinary
// strip method (docs/theory/DRIFT_METHODS.md, "The coupled drift correction", "The consistent ASM", "The
// uncertainty band"). Independent references: the strip method at U = 0 (where the drift angle
// has no physical meaning, validated against VERES), each method against the other at speed
// (ASM's cut geometry against the drift correction's O(tau) cross-flow terms: two different
// derivations of the same O(beta) physics), and models built with the options of each variant.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "drift_seakeeping/motion_spread.hpp"
#include "drift_seakeeping/operability.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "test_models.hpp"

using namespace drift_seakeeping::core;

namespace {

using drift_seakeeping_test::s175;
using drift_seakeeping_test::s175Description;
using drift_seakeeping_test::s175Options;

double degrees(double d) { return d * kPi / 180.0; }

bool isRotation(int mode) { return mode == kMotionRoll || mode == kMotionPitch || mode == kMotionYaw; }

// amplitude of a mode, rotations over k [rad/m per m] so that all modes are O(1)
double scaled(const FrequencyMotions& f, int mode) {
  const double k = f.omega * f.omega / 9.81;
  return std::abs(f.amplitude(mode)) / (isRotation(mode) ? k : 1.0);
}

// omega_a:step:omega_b, both included [rad/s]
std::vector<double> grid(double from, double to, double step) {
  std::vector<double> out;
  for (int i = 0; from + i * step <= to + 1e-9; ++i) out.push_back(from + i * step);
  return out;
}

// 0.2-1.2 rad/s every 0.01, and every 0.005 over 0.25-0.45, where the S-175's roll resonance
// lies at 15 kn in these seas (omega 0.29-0.37): the peaks are resolved
std::vector<double> speedGrid() {
  std::vector<double> out = grid(0.2, 0.245, 0.005);
  for (double w : grid(0.25, 0.45, 0.005)) out.push_back(w);
  for (double w : grid(0.46, 1.2, 0.01)) out.push_back(w);
  return out;
}

double peak(const MotionSet& m, int mode) {
  double p = 0.0;
  for (const auto& f : m.frequencies) p = std::max(p, scaled(f, mode));
  return p;
}

// largest |a - b| over the frequencies, in units of a's peak
double largestDifference(const MotionSet& a, const MotionSet& b, int mode) {
  double worst = 0.0;
  for (size_t i = 0; i < a.frequencies.size(); ++i)
    worst = std::max(worst, std::abs(scaled(a.frequencies[i], mode) - scaled(b.frequencies[i], mode)));
  return worst / peak(a, mode);
}

ShipCondition fifteenKnots(double beta_deg, double mu_deg) {
  ShipCondition c;
  c.speed = 7.7;  // 15 kn
  c.drift_angle = degrees(beta_deg);
  c.wave_heading = degrees(mu_deg);
  return c;
}

FormulationChoice perturbation() {
  FormulationChoice choice;
  choice.drift_correction_solution = DriftCorrectionSolution::kPerturbation;
  return choice;
}

const char* const kModeNames[5] = {"sway", "heave", "roll", "pitch", "yaw"};

// The sea of the polar test: JONSWAP Hs [m], Tp [s], long-crested
constexpr double kPolarHs = 5.0;
constexpr double kPolarTp = 12.0;

}  // namespace

TEST(DriftEffect, DefaultsAreTheConsistentAsmAndTheCoupledDriftCorrection) {
  const SeakeepingOptions defaults;
  EXPECT_EQ(defaults.asm_variant, AsmVariant::kConsistent);
  EXPECT_EQ(defaults.drift_correction_solution, DriftCorrectionSolution::kCoupled);
}

TEST(DriftEffect, CoupledDriftCorrectionRollPeakFollowsTheAsm) {
  // 15 kn, the roll peak (roll/(k zeta)) over a grid resolving the resonance. The perturbation
  // solution xi0 + tau xi1 feeds the resonant xi0 through the O(v) couplings (|A43| = 0.56 A44
  // at 10 deg) and gives 10.6-13.3 against the ASM's 4.1-7.6; solved as coupled equations with the
  // same coefficients the O(v) couplings detune the resonance as in the ASM. Measured: coupled /
  // asm 1.002-1.004 at 5 deg, 1.03-1.035 at 10 deg. Tolerance: 10 % of the ASM's peak (the two
  // methods' O(beta^2) geometry and the cross flow, which only the drift correction has, differ
  // by a few per cent; the perturbation solution misses it by 40-190 %).
  const std::vector<double> omegas = grid(0.25, 0.45, 0.005);
  const FormulationChoice expansion = perturbation();
  for (double beta : {5.0, 10.0})
    for (double mu : {100.0, 150.0}) {
      const ShipCondition c = fifteenKnots(beta, mu);
      const double asm_peak = peak(s175().motions(StripMethod::kAlternativeStrip, c, omegas), kMotionRoll);
      const double coupled = peak(s175().motions(StripMethod::kDriftCorrection, c, omegas), kMotionRoll);
      const double expanded =
          peak(s175().motions(StripMethod::kDriftCorrection, c, omegas, nullptr, &expansion), kMotionRoll);
      std::printf("beta %.0f mu %.0f: roll peak asm %.3f, coupled %.3f, perturbation %.3f\n", beta, mu, asm_peak,
                  coupled, expanded);
      EXPECT_NEAR(coupled, asm_peak, 0.10 * asm_peak) << beta << " " << mu;
      EXPECT_GT(std::abs(expanded - asm_peak), 0.3 * asm_peak) << beta << " " << mu;  // what the coupled solve mends
    }
}

TEST(DriftEffect, CoupledDriftCorrectionIsTheStripMethodAtZeroSpeed) {
  // tau = v omega_e / g = 0 at U = 0: the coupled equations are the strip method's to round-off.
  const std::vector<double> omegas = grid(0.2, 1.6, 0.05);
  for (double mu : {90.0, 150.0, 180.0}) {
    ShipCondition c;
    c.drift_angle = degrees(10.0);
    c.wave_heading = degrees(mu);
    const MotionSet dc = s175().motions(StripMethod::kDriftCorrection, c, omegas);
    const MotionSet strip = s175().motions(StripMethod::kStrip, c, omegas);
    for (size_t i = 0; i < omegas.size(); ++i)
      for (int mode = 0; mode < 5; ++mode)
        EXPECT_NEAR(std::abs(dc.frequencies[i].amplitude(mode) - strip.frequencies[i].amplitude(mode)), 0.0,
                    1e-12 * std::max(1.0, std::abs(strip.frequencies[i].amplitude(mode))))
            << mu << " " << omegas[i] << " " << mode;
  }
}

TEST(DriftEffect, PerturbationSolutionIsFlaggedWhereItIsNotUniform) {
  // The reference is the coupled solution with the same coefficients, of which xi0 + tau xi1 are
  // the first two terms of the Neumann series. Where the series' ratio (the spectral radius of
  // tau K0^-1 Z1) exceeds kPerturbationSolutionLimit the perturbation solution is flagged; where
  // it is not flagged (for any reason), it must be within 10 % of the coupled solution (norm of
  // the wave-scaled motion: translations m/m, rotations over k; measured: at most 7 %, against up
  // to 190 % at the flagged roll resonances).
  const FormulationChoice expansion = perturbation();
  const std::vector<double> omegas = grid(0.2, 1.2, 0.025);
  auto scaledNorm = [](const Vector5cd& v, double omega) {
    Vector5cd s = v;
    for (int mode : {kMotionRoll, kMotionPitch, kMotionYaw}) s(mode) /= omega * omega / 9.81;
    return s.norm();
  };
  for (double beta : {5.0, 10.0})
    for (double mu : {100.0, 150.0, 180.0}) {
      const ShipCondition c = fifteenKnots(beta, mu);
      const MotionSet expanded = s175().motions(StripMethod::kDriftCorrection, c, omegas, nullptr, &expansion);
      const MotionSet coupled = s175().motions(StripMethod::kDriftCorrection, c, omegas);
      size_t roll_peak = 0;
      for (size_t i = 0; i < omegas.size(); ++i) {
        const FrequencyMotions& e = expanded.frequencies[i];
        const FrequencyMotions& k = coupled.frequencies[i];
        if (scaled(k, kMotionRoll) > scaled(coupled.frequencies[roll_peak], kMotionRoll)) roll_peak = i;
        EXPECT_EQ(k.first_order.norm(), 0.0);  // the coupled solve has no first-order part
        EXPECT_NE(k.validity_reason, kValidityPerturbation);
        const double error = scaledNorm(e.amplitude - k.amplitude, e.omega) / scaledNorm(k.amplitude, e.omega);
        if (!e.outside_validity) {
          EXPECT_LT(error, 0.10) << "beta " << beta << " mu " << mu << " omega " << e.omega;
        }
      }
      const FrequencyMotions& at_peak = expanded.frequencies[roll_peak];
      EXPECT_TRUE(at_peak.outside_validity) << "beta " << beta << " mu " << mu << " omega " << at_peak.omega;
    }
  // 10 deg, mu = 150 at the roll peak: the solution's first-order part is 0.95 of the zeroth
  const ShipCondition c = fifteenKnots(10.0, 150.0);
  const FrequencyMotions f = s175().motions(StripMethod::kDriftCorrection, c, {0.3}, nullptr, &expansion).frequencies[0];
  EXPECT_EQ(f.validity_reason, kValidityPerturbation);
  EXPECT_GT(std::abs(f.tau * f.first_order(kMotionRoll)), 0.9 * std::abs(f.zeroth_order(kMotionRoll)));
}

TEST(DriftEffect, ConsistentAsmIsTheStripMethodAtZeroSpeed) {
  // At U = 0 the consistent ASM removes exactly what the oblique cuts change: its coefficients
  // and forces are the ordinary strips' at every drift angle. Acceptance: within 0.5 % of each
  // mode's peak at mu = 90-180, |beta| <= 10 deg, on a grid resolving the roll resonance (step
  // 0.005 within 10 % of omega_phi = 0.35 rad/s). Measured: round-off (< 1e-12 of the peak); the
  // seed ASM differs by up to 3.2 % (roll, mu = 150) and 10 % (head-sea roll) there
  // (test_asm_consistency).
  std::vector<double> omegas = grid(0.2, 0.3, 0.025);
  for (double w : grid(0.315, 0.385, 0.005)) omegas.push_back(w);
  for (double w : grid(0.4, 1.6, 0.025)) omegas.push_back(w);
  for (double mu : {90.0, 120.0, 150.0, 180.0}) {
    ShipCondition straight;
    straight.wave_heading = degrees(mu);
    const MotionSet strip = s175().motions(StripMethod::kStrip, straight, omegas);
    double peaks[5];
    for (int mode = 0; mode < 5; ++mode) peaks[mode] = std::max(peak(strip, mode), 1e-6);
    for (double beta : {-10.0, -5.0, 5.0, 10.0}) {
      ShipCondition c = straight;
      c.drift_angle = degrees(beta);
      const MotionSet consistent = s175().motions(StripMethod::kAlternativeStrip, c, omegas);
      for (int mode = 0; mode < 5; ++mode) {
        double worst = 0.0;
        for (size_t i = 0; i < omegas.size(); ++i)
          worst = std::max(worst, std::abs(scaled(consistent.frequencies[i], mode) - scaled(strip.frequencies[i], mode)));
        EXPECT_LT(worst, 0.005 * peaks[mode]) << "mu " << mu << " beta " << beta << " " << kModeNames[mode];
      }
    }
  }
}

TEST(DriftEffect, ConsistentAsmAndCoupledDriftCorrectionAgree) {
  // 15 kn, 10 deg: two derivations of the O(beta) drift effect, the oblique cuts (with the
  // free-surface cross flow, the one O(tau) term their 2D problem lacks) and Adnan and Yasukawa's
  // expansion. Differences are of the wave-scaled RAOs (rotations over k), in per cent of each
  // one's peak; the bounds are the measured values (printed) rounded up. The remainder is what
  // the oblique cuts and the drift correction's body-condition and convective terms give
  // differently for the same O(v) couplings. Without the cross flow in the ASM, sway and yaw
  // differ by 6.8-8.0 % and 2.9-8.9 %: the term is what closes that gap.
  SeakeepingOptions no_cross_flow = s175Options();
  no_cross_flow.asm_free_surface_cross_flow = false;
  SeakeepingModel asm_without(s175Description(), no_cross_flow);
  const std::vector<double> omegas = speedGrid();
  for (double mu : {100.0, 150.0}) {
    const ShipCondition c = fifteenKnots(10.0, mu);
    const MotionSet consistent = s175().motions(StripMethod::kAlternativeStrip, c, omegas);
    const MotionSet coupled = s175().motions(StripMethod::kDriftCorrection, c, omegas);
    const MotionSet consistent_without = asm_without.motions(StripMethod::kAlternativeStrip, c, omegas);
    for (int mode = 0; mode < 5; ++mode) {
      const double with_cross_flow = largestDifference(consistent, coupled, mode);
      const double without_cross_flow = largestDifference(consistent_without, coupled, mode);
      std::printf("mu %.0f %-5s: consistent asm - coupled drift_correction %.2f %% of the peak (%.2f %% without the "
                  "asm's cross flow)\n",
                  mu, kModeNames[mode], 100 * with_cross_flow, 100 * without_cross_flow);
      EXPECT_LT(with_cross_flow, isRotation(mode) ? 0.05 : 0.01) << mu << " " << kModeNames[mode];
    }
  }
}

TEST(DriftEffect, ConsistentAsmAddsTheDriftCorrectionsFreeSurfaceCrossFlow) {
  // What the cross flow adds to the consistent ASM is, to round-off, what it adds to the drift
  // correction: tau times the cross-flow coefficients and the reciprocal first-order diffraction of
  // the ordinary strips (the same database, the lateral-stream frame u = U cos(beta), v = U sin(beta)).
  SeakeepingOptions no_cross_flow = s175Options();
  no_cross_flow.asm_free_surface_cross_flow = false;
  no_cross_flow.drift_terms.free_surface_cross_flow = false;
  no_cross_flow.drift_terms.first_order_diffraction = false;  // its reciprocal form uses the cross flow
  SeakeepingModel without(s175Description(), no_cross_flow);
  const std::vector<double> omegas = {0.3, 0.45, 0.6, 0.9};
  for (double mu : {30.0, 150.0}) {
    const ShipCondition c = fifteenKnots(-8.0, mu);
    const CoefficientSet asm_with = s175().coefficients(StripMethod::kAlternativeStrip, c, omegas);
    const CoefficientSet asm_without = without.coefficients(StripMethod::kAlternativeStrip, c, omegas);
    const CoefficientSet dc_with = s175().coefficients(StripMethod::kDriftCorrection, c, omegas);
    const CoefficientSet dc_without = without.coefficients(StripMethod::kDriftCorrection, c, omegas);
    for (size_t i = 0; i < omegas.size(); ++i) {
      const auto& a = asm_with.frequencies[i];
      const auto& a0 = asm_without.frequencies[i];
      const auto& d = dc_with.frequencies[i];
      const auto& d0 = dc_without.frequencies[i];
      const Matrix6d added = a.added_mass - a0.added_mass, damping = a.damping - a0.damping;
      const Vector6cd force = a.exciting_force - a0.exciting_force;
      ASSERT_GT(added.norm(), 1e-3 * a.added_mass.norm()) << "the cross flow adds nothing at " << omegas[i];
      EXPECT_LT((added - (d.added_mass - d0.added_mass)).norm(), 1e-9 * a.added_mass.norm()) << omegas[i];
      EXPECT_LT((damping - (d.damping - d0.damping)).norm(), 1e-9 * a.damping.norm()) << omegas[i];
      EXPECT_LT((force - (d.exciting_force - d0.exciting_force)).norm(), 1e-9 * a.exciting_force.norm()) << omegas[i];
    }
  }
  // at beta = 0 there is no lateral stream: the ASM is unchanged to the last bit
  const ShipCondition straight = fifteenKnots(0.0, 150.0);
  const MotionSet with = s175().motions(StripMethod::kAlternativeStrip, straight, omegas);
  const MotionSet plain = without.motions(StripMethod::kAlternativeStrip, straight, omegas);
  for (size_t i = 0; i < omegas.size(); ++i) EXPECT_EQ(with.frequencies[i].amplitude, plain.frequencies[i].amplitude);
}

TEST(DriftEffect, SpreadIsTheEnvelopeOfItsVariants) {
  // The band around the default (consistent ASM) at 15 kn, 10 deg, mu = 150: each variant computed
  // independently by a model built with that variant's options lies inside it, the published
  // result too, and each bound is one of them (to round-off). Without drift every variant is the
  // strip method (tau = 0, v = 0, no residue) and the band closes.
  const std::vector<double> omegas = {0.3, 0.35, 0.6, 0.9};
  const ShipCondition c = fifteenKnots(10.0, 150.0);
  const MotionSet primary = s175().motions(StripMethod::kAlternativeStrip, c, omegas);
  const MotionSpread band = motionSpread(s175(), primary);
  ASSERT_EQ(band.omegas.size(), omegas.size());
  std::vector<MotionSet> independent = {primary};
  for (const SpreadVariant& v : spreadVariants()) {
    SeakeepingModel model(s175Description(), withFormulation(s175Options(), v.formulation));
    independent.push_back(model.motions(v.method, c, omegas));
  }
  double widest = 0.0;
  for (size_t i = 0; i < omegas.size(); ++i)
    for (int mode = 0; mode < 5; ++mode) {
      double low = 1e300, high = 0.0;
      for (const MotionSet& m : independent) {
        const double a = std::abs(m.frequencies[i].amplitude(mode));
        low = std::min(low, a);
        high = std::max(high, a);
      }
      const double scale = 1e-9 * std::max(high, 1e-12);
      EXPECT_NEAR(band.minimum[i](mode), low, scale) << omegas[i] << " " << kModeNames[mode];
      EXPECT_NEAR(band.maximum[i](mode), high, scale) << omegas[i] << " " << kModeNames[mode];
      widest = std::max(widest, (high - low) / high);
    }
  EXPECT_GT(widest, 0.1);  // the speed-squared terms alone move the roll at 0.3 rad/s by a factor 2.6
  ShipCondition straight = c;
  straight.drift_angle = 0.0;
  const MotionSet ahead = s175().motions(StripMethod::kAlternativeStrip, straight, omegas);
  const MotionSpread closed = motionSpread(s175(), ahead);
  for (size_t i = 0; i < omegas.size(); ++i)
    for (int mode = 0; mode < 5; ++mode)
      EXPECT_NEAR(closed.maximum[i](mode) - closed.minimum[i](mode), 0.0,
                  1e-12 * std::max(1.0, closed.maximum[i](mode)))
          << omegas[i] << " " << kModeNames[mode];
}

TEST(DriftEffect, PolarMarksTheCellsWhoseVerdictFlipsInsideTheBand) {
  // The S-175's NORDFORSK criteria at 15 kn, 10 deg drift, every 30 deg of heading, in a sea
  // (Hs 5 m, Tp 12 s) where some cells lie close to a limit (mu = 60 deg: worst ratio 1.21). The reference is the polar of each variant computed independently, by a
  // model built with that variant's options: a cell is uncertain exactly where one of them differs
  // from the default's verdict, and there is at least one such cell here (the speed-squared roll
  // terms lower the roll near its resonance 2.6 times).
  const auto& description = s175Description();
  const SeakeepingSetup setup =
      parseSeakeepingSetup(loadYamlFile(std::string(DS_CONFIG_DIR) + "/s175.yaml"), description);
  OperabilityRequest request;
  request.sea.significant_wave_height = kPolarHs;
  request.sea.peak_period = kPolarTp;
  request.drift_angle = degrees(10.0);
  for (double mu = 0.0; mu < 360.0; mu += 30.0) request.grid.headings.push_back(degrees(mu));
  request.grid.speeds = {7.7};
  request.sea_options.frequency_count = 21;
  request.mark_uncertain = true;
  const OperabilityPolar polar = operabilityPolar(s175(), setup.points, setup.criteria, request);
  ASSERT_EQ(polar.uncertain.size(), polar.operable.size());
  std::vector<bool> expected(polar.operable.size(), false);
  for (const SpreadVariant& v : spreadVariants()) {
    SeakeepingModel model(description, withFormulation(s175Options(), v.formulation));
    OperabilityRequest plain = request;
    plain.method = v.method;
    plain.mark_uncertain = false;
    const OperabilityPolar other = operabilityPolar(model, setup.points, setup.criteria, plain);
    for (size_t cell = 0; cell < expected.size(); ++cell)
      if (other.operable[cell] != polar.operable[cell]) expected[cell] = true;
  }
  int flipped = 0;
  for (size_t cell = 0; cell < expected.size(); ++cell) {
    EXPECT_EQ(polar.uncertain[cell], expected[cell]) << "heading " << polar.headings[cell] * 180.0 / kPi;
    flipped += expected[cell] ? 1 : 0;
  }
  std::printf("%d of %zu cells uncertain\n", flipped, expected.size());
  EXPECT_GE(flipped, 1);
}
