// The drift correction's O(v) couplings against the forward-speed symmetry relations and against
// ASM (docs/theory/DRIFT_METHODS.md "The lateral Tuck theorem").
// Timman-Newman: A_jk(U) = A_kj(-U), B_jk(U) = B_kj(-U). The O(v) sway-heave-roll couplings are
// odd in the speed and carry no lever, so with zero-speed reciprocity the relation reads
// A_jk(U) + A_kj(U) = A_jk(0) + A_kj(0) (likewise B). Beam seas relative to the track keep
// omega_e = omega at every speed. Independent references: zero-speed reciprocity of the strip
// coefficients and the ASM (oblique cuts, STF in track axes, rotated), whose couplings satisfy
// the relation (test_asm_consistency, SpeedCouplingsSatisfyTimmanNewman).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

#include "drift_seakeeping/methods/drift_correction/drift_correction.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_models.hpp"
#include "test_sections.hpp"

using namespace drift_seakeeping::core;

namespace {

const HullDescription& s175Description() {
  static const HullDescription d = loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  return d;
}

double degrees(double d) { return d * kPi / 180.0; }

// The reference case: 8 m/s, beta = 2 deg, mu = 90 deg + beta (omega_e = omega)
ShipCondition drifting() {
  ShipCondition c;
  c.speed = 8.0;
  c.drift_angle = degrees(2.0);
  c.wave_heading = 0.5 * kPi + c.drift_angle;
  return c;
}

// only the body-condition and pressure terms (no free-surface cross flow): the O(v/(omega_e B))
// terms that ASM has as well
SeakeepingOptions pressureAndBodyOnly(bool tuck_form, bool line_terms = false) {
  SeakeepingOptions o = drift_seakeeping_test::s175Options();
  o.drift_terms.free_surface_cross_flow = false;
  o.drift_terms.first_order_diffraction = false;
  o.drift_terms.lateral_tuck_form = tuck_form;
  o.drift_terms.lateral_tuck_line_terms = line_terms;
  return o;
}

struct Pair {
  int j, k;
};
const Pair kPairs[] = {{kHeave, kRoll}, {kSway, kHeave}, {kSway, kRoll}, {kRoll, kRoll}, {kSway, kSway}, {kHeave, kHeave}};

// largest Timman-Newman residual |X_jk(U) + X_kj(U) - X_jk(0) - X_kj(0)| over the pairs, in units
// of the heave-roll O(v) coupling |X34(U)| (X = A or B)
struct Residual {
  double added_mass = 0.0, damping = 0.0;
};

Residual timmanNewmanResidual(SeakeepingModel& model, double omega) {
  ShipCondition still = drifting();
  still.speed = 0.0;
  const auto u = model.coefficients(StripMethod::kDriftCorrection, drifting(), {omega}).frequencies[0];
  const auto z = model.coefficients(StripMethod::kDriftCorrection, still, {omega}).frequencies[0];
  Residual r;
  for (const Pair& p : kPairs) {
    const double a = u.added_mass(p.j, p.k) + u.added_mass(p.k, p.j) - z.added_mass(p.j, p.k) - z.added_mass(p.k, p.j);
    const double b = u.damping(p.j, p.k) + u.damping(p.k, p.j) - z.damping(p.j, p.k) - z.damping(p.k, p.j);
    r.added_mass = std::max(r.added_mass, std::abs(a) / std::abs(u.added_mass(kHeave, kRoll)));
    r.damping = std::max(r.damping, std::abs(b) / std::abs(u.damping(kHeave, kRoll)));
    std::printf("    (%d,%d) A %.3e B %.3e\n", p.j + 1, p.k + 1, a, b);
  }
  return r;
}

}  // namespace

TEST(DriftTimmanNewman, LateralTuckFormIsReciprocalAndTheDirectFormIsNot) {
  // The roll body condition adds (i/K) z_l3 to column 4 of each section's O(tau) matrix, the
  // lateral-Tuck pressure -(i/K) z_3j to row 4: with z_jk = z_kj (zero-speed reciprocity) the sum
  // is antisymmetric section by section, and the strip integration (no lever on sway, heave,
  // roll) keeps it so: the residual is round-off (measured < 1e-12; tolerance 1e-9 of the
  // coupling). The direct convective pressure keeps the stream's flux through the hull (bilge
  // and side-wall terms, which nearly cancel the Tuck term on a wall-sided midbody) and violates
  // the relation by about the coupling itself (A34 + A43 = 2.7e7 with A34 = 2.7e7); the line terms
  // of the theorem (flared waterlines) break it by 5-14 % of the coupling (measured; printed).
  SeakeepingModel tuck(s175Description(), pressureAndBodyOnly(true));
  SeakeepingModel direct(s175Description(), pressureAndBodyOnly(false));
  SeakeepingModel with_lines(s175Description(), pressureAndBodyOnly(true, true));
  for (double omega : {0.4, 0.7}) {
    const Residual t = timmanNewmanResidual(tuck, omega), d = timmanNewmanResidual(direct, omega),
                   l = timmanNewmanResidual(with_lines, omega);
    std::printf("omega %.1f residual / coupling: Tuck form A %.2e B %.2e; direct A %.2f B %.2f; with line terms A %.3f B %.3f\n",
                omega, t.added_mass, t.damping, d.added_mass, d.damping, l.added_mass, l.damping);
    EXPECT_LT(t.added_mass, 1e-9) << omega;
    EXPECT_LT(t.damping, 1e-9) << omega;
    EXPECT_GT(d.added_mass, 0.5) << omega;  // the inconsistency the Tuck form removes
    EXPECT_GT(d.damping, 0.5) << omega;
  }
}

TEST(DriftTimmanNewman, HeaveRollCouplingsAgreeWithAsm) {
  // For a wall-sided midbody both methods have the same O(beta) physics: the uniform stream's
  // m4 = -v n_z on the motion side and its Tuck counterpart on the force side, i.e.
  // A34 = -A43 = v B33/omega^2, B34 = -B43 = -v A33 per strip. ASM gets them from rotating
  // STF's pitch speed terms (sin(b) U = v), the drift correction from the lateral stream directly.
  // They differ by ASM's oblique cuts and U for u (O(beta^2): 0.1 % at 2 deg) and by the strips'
  // ends (ASM cuts along the track). Measured with the pressure and body terms only: <= 1.1 %
  // (omega = 0.7), 0.3 % (0.4): tolerance 2 %. The default adds the free-surface cross flow
  // (O(tau), which ASM has no counterpart of): <= 2.0 % (B43 at 0.7): tolerance 4 %.
  // Before the Tuck form: A43 = +3.7e5 against ASM's -2.72e7, B43 1.0e6 against 8.67e6.
  SeakeepingModel defaults(s175Description(), drift_seakeeping_test::s175Options());
  SeakeepingModel pressure_body(s175Description(), pressureAndBodyOnly(true));
  for (double omega : {0.4, 0.7}) {
    const auto a = defaults.coefficients(StripMethod::kAlternativeStrip, drifting(), {omega}).frequencies[0];
    const auto d = defaults.coefficients(StripMethod::kDriftCorrection, drifting(), {omega}).frequencies[0];
    const auto p = pressure_body.coefficients(StripMethod::kDriftCorrection, drifting(), {omega}).frequencies[0];
    for (const auto& [j, k] : {std::pair<int, int>{kHeave, kRoll}, {kRoll, kHeave}}) {
      std::printf("omega %.1f A%d%d asm %.4g dc %.4g (no cross flow %.4g); B%d%d asm %.4g dc %.4g (%.4g)\n", omega,
                  j + 1, k + 1, a.added_mass(j, k), d.added_mass(j, k), p.added_mass(j, k), j + 1, k + 1,
                  a.damping(j, k), d.damping(j, k), p.damping(j, k));
      EXPECT_NEAR(p.added_mass(j, k), a.added_mass(j, k), 0.02 * std::abs(a.added_mass(j, k))) << omega << j << k;
      EXPECT_NEAR(p.damping(j, k), a.damping(j, k), 0.02 * std::abs(a.damping(j, k))) << omega << j << k;
      EXPECT_NEAR(d.added_mass(j, k), a.added_mass(j, k), 0.04 * std::abs(a.added_mass(j, k))) << omega << j << k;
      EXPECT_NEAR(d.damping(j, k), a.damping(j, k), 0.04 * std::abs(a.damping(j, k))) << omega << j << k;
    }
  }
}

TEST(DriftTimmanNewman, CrossFlowSymmetricPartIsTheWaterlineFlux) {
  // Section level: z1 + z1^T of the free-surface cross flow (body solution) against
  // 2 i rho (phi0_l phi0_j (y_s) - phi0_l phi0_j (y_p)), the waterline values of phi0 from Green's
  // representation on the free surface, extrapolated linearly from 0.02 and 0.04 breadths outside
  // (error ~ (0.02 B)^2 phi'' and the panel error near the waterline: measured 3e-3 at K = 0.3,
  // 1.2e-2 at K = 1 of the largest term; tolerance 3e-2). A wrong sign or a missing end is O(1).
  using cd = std::complex<double>;
  for (const SectionContour& contour : {drift_seakeeping_test::semicircle(100), drift_seakeeping_test::quarterEllipses(1.0, 0.6, 50)}) {
    const SectionSolver solver(contour);
    const Water water = drift_seakeeping_test::unitWater();
    double y_s = 0.0, y_p = 0.0;
    for (const auto& v : solver.panels().vertices)
      if (v.y() == 0.0) {
        y_s = std::min(y_s, v.x());
        y_p = std::max(y_p, v.x());
      }
    const double breadth = y_p - y_s;
    for (double K : {0.3, 1.0}) {
      const SectionSolver::Factorisation f = solver.factorise(K);
      const SectionHydrodynamics h = solver.solve(f, std::sqrt(K), water);
      const Matrix3cd z1 = solveCrossFlow(solver, f, h, water).coefficients;
      auto atEnd = [&](double end, double outward) {
        const Vector3cd near = freeSurfaceValues(solver, h, end + outward * 0.02 * breadth).potential;
        const Vector3cd far = freeSurfaceValues(solver, h, end + outward * 0.04 * breadth).potential;
        return Vector3cd(2.0 * near - far);
      };
      const Vector3cd starboard = atEnd(y_s, -1.0), port = atEnd(y_p, +1.0);
      const Matrix3cd expected =
          cd(0.0, 2.0 * water.density) * (starboard * starboard.transpose() - port * port.transpose());
      const Matrix3cd symmetric = z1 + z1.transpose();
      const double scale = expected.cwiseAbs().maxCoeff();
      std::printf("K %.1f: |z1 + z1^T - waterline flux| = %.2e of %.3e\n", K,
                  (symmetric - expected).cwiseAbs().maxCoeff() / scale, scale);
      EXPECT_LT((symmetric - expected).cwiseAbs().maxCoeff(), 3e-2 * scale) << "K " << K;
    }
  }
}

TEST(DriftTimmanNewman, FreeSurfaceCrossFlowLeavesOnlyItsWaterlineFlux) {
  // With the free-surface cross flow (default) the relation is not exact: the cross flow's
  // symmetric part is its waterline flux (previous test), the uniform stream carried across the
  // waterline into the hull by A&Y's free-surface condition, which no body term balances
  // (DRIFT_METHODS.md). It is O(K B/2) of the cross-flow term. Measured on the S-175, heave-roll:
  // |A34 + A43| = 1.5 % (omega = 0.4), 1.8 % (0.7) of |A34|, |B34 + B43| = 0.4 %, 1.0 % of |B34|:
  // tolerance 3 % (the direct convective pressure's violation, about 100 %, stays far outside).
  // The sway-heave pair is the cross flow's own coupling and carries the flux in full
  // (A23 + A32 = 1.4e6 at both frequencies; printed, not asserted); without the cross flow it
  // vanishes exactly (LateralTuckFormIsReciprocalAndTheDirectFormIsNot).
  SeakeepingModel defaults(s175Description(), drift_seakeeping_test::s175Options());
  ShipCondition still = drifting();
  still.speed = 0.0;
  for (double omega : {0.4, 0.7}) {
    timmanNewmanResidual(defaults, omega);  // prints every pair
    const auto u = defaults.coefficients(StripMethod::kDriftCorrection, drifting(), {omega}).frequencies[0];
    const auto z = defaults.coefficients(StripMethod::kDriftCorrection, still, {omega}).frequencies[0];
    const double a = u.added_mass(kHeave, kRoll) + u.added_mass(kRoll, kHeave) - 2.0 * z.added_mass(kHeave, kRoll);
    const double b = u.damping(kHeave, kRoll) + u.damping(kRoll, kHeave) - 2.0 * z.damping(kHeave, kRoll);
    std::printf("omega %.1f defaults, heave-roll: |A34 + A43| / |A34| %.4f, |B34 + B43| / |B34| %.4f\n", omega,
                std::abs(a) / std::abs(u.added_mass(kHeave, kRoll)), std::abs(b) / std::abs(u.damping(kHeave, kRoll)));
    EXPECT_LT(std::abs(a), 0.03 * std::abs(u.added_mass(kHeave, kRoll))) << omega;
    EXPECT_LT(std::abs(b), 0.03 * std::abs(u.damping(kHeave, kRoll))) << omega;
  }
}

TEST(DriftTimmanNewman, RollExcitationAgreesWithAsm) {
  // The reference case: 10 deg, 15 kn, mu = 135 deg, omega = 0.4. ASM's F4 contains the rotated Tuck
  // speed term of the pitch diffraction moment, sin(b) theta f_D3 = (v/(i omega_e)) f_D3; the
  // drift correction's lateral-Tuck stream pressure is the same term, +rho v int n_3 phi_D ds
  // (v/(i omega_e) times the sectional heave diffraction force). Measured |F4|: ASM 1.622e7,
  // drift correction 1.641e7 (1.623e7 without the cross flow), 4.03e6 without drift; before the
  // Tuck form 3.7e6 (the direct stream pressure's bilge terms cancelled the Tuck term). As complex
  // numbers |F4(dc) - F4(asm)| = 3.1 % of |F4(asm)| (0.8 % at mu = 100). Tolerance 6 % (the
  // O(beta^2) differences of the methods at 10 deg and the cross flow's O(tau) diffraction).
  ShipCondition c;
  c.speed = 15.0 * 1852.0 / 3600.0;
  c.drift_angle = degrees(10.0);
  c.wave_heading = degrees(135.0);
  SeakeepingModel defaults(s175Description(), drift_seakeeping_test::s175Options());
  const auto d = defaults.coefficients(StripMethod::kDriftCorrection, c, {0.4}).frequencies[0];
  const auto a = defaults.coefficients(StripMethod::kAlternativeStrip, c, {0.4}).frequencies[0];
  ShipCondition straight = c;
  straight.drift_angle = 0.0;
  const auto s = defaults.coefficients(StripMethod::kDriftCorrection, straight, {0.4}).frequencies[0];
  std::printf("|F4| asm %.4g dc %.4g no drift %.4g; |F3| asm %.4g dc %.4g\n", std::abs(a.exciting_force(kRoll)),
              std::abs(d.exciting_force(kRoll)), std::abs(s.exciting_force(kRoll)), std::abs(a.exciting_force(kHeave)),
              std::abs(d.exciting_force(kHeave)));
  EXPECT_LT(std::abs(d.exciting_force(kRoll) - a.exciting_force(kRoll)), 0.06 * std::abs(a.exciting_force(kRoll)));
  EXPECT_GT(std::abs(d.exciting_force(kRoll)), 2.0 * std::abs(s.exciting_force(kRoll)));  // the drift term is the larger part
}

TEST(DriftTimmanNewman, LeverPairsSatisfyTimmanNewman) {
  // The pairs with a pitch or yaw lever carry the O(v) section terms through STF's levers
  // (x + theta on the force side, x - theta on the motion side, theta = -i u/omega_e), so their
  // O(v) part is v (P0 + u P1 + u^2 P2) and Timman-Newman (u, v -> -u, -v) asks P0 and P2 to be
  // antisymmetric, P1 symmetric. The O(v) part is the odd part in beta at fixed u, (X(b) - X(-b))/2;
  // three forward speeds u at the same v give P0, P1, P2 (exact: X is a quadratic in u). Pressure
  // and body terms only (the cross flow adds its waterline flux, see above): they couple heave
  // and roll in each section, so heave-roll and, through the heave's pitch lever, roll-pitch are
  // the non-zero pairs (measured at omega = 0.5: A45 P0 = -+1.197e8, u P1 = -2.25e8 both; the
  // others vanish exactly). Tolerance 1e-6 of the largest |P| entry of each pair (round-off of the
  // differences; measured below 1e-14).
  SeakeepingModel model(s175Description(), pressureAndBodyOnly(true));
  const double v = 8.0 * std::sin(degrees(2.0)), omega = 0.5;
  const double speeds[3] = {2.0, 5.0, 8.0};
  std::array<Matrix6d, 3> odd_a, odd_b;
  for (int i = 0; i < 3; ++i) {
    for (double sign : {1.0, -1.0}) {
      ShipCondition c;
      c.drift_angle = std::atan2(sign * v, speeds[i]);
      c.speed = std::hypot(v, speeds[i]);
      c.wave_heading = 0.5 * kPi + c.drift_angle;
      const auto f = model.coefficients(StripMethod::kDriftCorrection, c, {omega}).frequencies[0];
      if (sign > 0) {
        odd_a[i] = 0.5 * f.added_mass;
        odd_b[i] = 0.5 * f.damping;
      } else {
        odd_a[i] -= 0.5 * f.added_mass;
        odd_b[i] -= 0.5 * f.damping;
      }
    }
  }
  // quadratic in u through the three speeds: coefficients of 1, u, u^2 (Lagrange)
  auto coefficients = [&](const std::array<Matrix6d, 3>& x) {
    const double a = speeds[0], b = speeds[1], c = speeds[2];
    const Matrix6d l0 = x[0] / ((a - b) * (a - c)), l1 = x[1] / ((b - a) * (b - c)), l2 = x[2] / ((c - a) * (c - b));
    std::array<Matrix6d, 3> p;
    p[0] = l0 * b * c + l1 * a * c + l2 * a * b;
    p[1] = -(l0 * (b + c) + l1 * (a + c) + l2 * (a + b));
    p[2] = l0 + l1 + l2;
    return p;
  };
  for (const auto& x : {odd_a, odd_b}) {
    const std::array<Matrix6d, 3> p = coefficients(x);
    for (const auto& [j, k] : {std::pair<int, int>{kHeave, kYaw}, {kSway, kPitch}, {kRoll, kPitch}, {kPitch, kYaw},
                               {kHeave, kRoll}, {kSway, kYaw}}) {
      const double scale = std::max({std::abs(p[0](j, k)), std::abs(p[0](k, j)), speeds[2] * std::abs(p[1](j, k)),
                                     speeds[2] * speeds[2] * std::abs(p[2](j, k)), 1e-300});
      std::printf("(%d,%d): P0 %.3e %.3e  u P1 %.3e %.3e  u^2 P2 %.3e %.3e\n", j + 1, k + 1, p[0](j, k), p[0](k, j),
                  speeds[2] * p[1](j, k), speeds[2] * p[1](k, j), speeds[2] * speeds[2] * p[2](j, k),
                  speeds[2] * speeds[2] * p[2](k, j));
      EXPECT_LT(std::abs(p[0](j, k) + p[0](k, j)), 1e-6 * scale) << j << k;
      EXPECT_LT(speeds[2] * std::abs(p[1](j, k) - p[1](k, j)), 1e-6 * scale) << j << k;
      EXPECT_LT(speeds[2] * speeds[2] * std::abs(p[2](j, k) + p[2](k, j)), 1e-6 * scale) << j << k;
    }
  }
}
