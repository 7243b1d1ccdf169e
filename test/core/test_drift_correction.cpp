// First-order lateral-drift terms (drift_correction.hpp), checked by relations independent of
// the way they are computed:
//  * the zeroth-order potential on the free surface (Green's representation) tends to its far
//    field i H^+- exp(-+iK eta) and its slope equals a finite difference of the potential;
//  * the O(tau) cross-flow coefficients from the body solution (BEM with the inhomogeneous
//    free-surface forcing) equal the reciprocal free-surface form 2 i rho int phi0_l dphi0_j/deta
//    (Green's identity between phi1_j and phi0_l: no phi1 needed);
//  * parity (FORMULATION.md §4.2): for a symmetric section the O(tau) terms only couple heave with sway
//    and roll; the diagonal terms vanish;
//  * the roll body-condition term is exactly (i/K) times the heave column.
#include <gtest/gtest.h>

#include <cmath>

#include "drift_seakeeping/methods/drift_correction/drift_correction.hpp"
#include "test_sections.hpp"

using namespace drift_seakeeping::core;
using cd = std::complex<double>;
using drift_seakeeping_test::quarterEllipses;
using drift_seakeeping_test::unitWater;

namespace {
drift_seakeeping::core::SectionContour semicircle() { return drift_seakeeping_test::semicircle(100); }
}  // namespace

TEST(DriftCorrection, FreeSurfacePotentialMatchesFarFieldAndFiniteDifferences) {
  const SectionSolver solver(semicircle());
  const SectionHydrodynamics h = solver.solve(1.0, unitWater());  // K = 1
  for (int m : {kSectionSway, kSectionHeave}) {
    // far away only the wave remains: phi -> i H^+ exp(-iK eta); the local part decays like 1/eta^2
    const double eta = 60.0;
    const FreeSurfaceValues far = freeSurfaceValues(solver, h, eta);
    const cd expected = cd(0.0, 1.0) * h.kochin_plus(m) * std::exp(cd(0.0, -eta));
    EXPECT_LT(std::abs(far.potential(m) - expected), 2e-3 * std::abs(expected));
    const FreeSurfaceValues far_minus = freeSurfaceValues(solver, h, -eta);
    const cd expected_minus = cd(0.0, 1.0) * h.kochin_minus(m) * std::exp(cd(0.0, -eta));
    EXPECT_LT(std::abs(far_minus.potential(m) - expected_minus), 2e-3 * std::abs(expected_minus));
    // slope against a central difference (step 1e-4: truncation ~1e-8)
    for (double y : {1.05, 1.7, 3.0, -2.2}) {
      const double step = 1e-4;
      const cd difference = (freeSurfaceValues(solver, h, y + step).potential(m) -
                             freeSurfaceValues(solver, h, y - step).potential(m)) / (2.0 * step);
      EXPECT_LT(std::abs(freeSurfaceValues(solver, h, y).slope(m) - difference), 1e-6) << "y " << y;
    }
  }
}

TEST(DriftCorrection, CrossFlowBodySolutionMatchesReciprocalFreeSurfaceForm) {
  for (const SectionContour& contour : {semicircle(), quarterEllipses(1.0, 0.6, 50)}) {
    const SectionSolver solver(contour);
    for (double K : {0.3, 1.0, 2.0}) {
      const double omega = std::sqrt(K);
      const SectionSolver::Factorisation f = solver.factorise(K);
      const SectionHydrodynamics h = solver.solve(f, omega, unitWater());
      const CrossFlowSolution cross = solveCrossFlow(solver, f, h, unitWater());
      const double scale = cross.coefficients.cwiseAbs().maxCoeff();
      ASSERT_GT(scale, 0.0);
      // two discretisations of the same identity: they share only phi0 on the free surface;
      // they agree to ~5e-4 of the largest term at 48 panels (the truncated near field and the
      // panel error of phi0 enter them differently); 2e-3 leaves room without hiding a sign slip,
      // which changes terms at O(1)
      std::printf("K %.1f body vs reciprocal: %.2e of the largest term\n", K, (cross.coefficients - cross.reciprocal_coefficients).cwiseAbs().maxCoeff() / scale);
      EXPECT_LT((cross.coefficients - cross.reciprocal_coefficients).cwiseAbs().maxCoeff(), 2e-3 * scale)
          << "K " << K << "\n" << cross.coefficients << "\nvs\n" << cross.reciprocal_coefficients;
    }
  }
}

TEST(DriftCorrection, FreeSurfaceQuadratureConverges) {
  // The cross-flow forcing is integrated numerically out to `extent` and in closed form beyond
  // from the far fields only, so what is left out is the body's local near field, which decays
  // like eta^-2: the truncation error falls like extent^-2. Against a finer quadrature (first step
  // 0.001 breadths, growth 1.2, 16 wave lengths) the default (4 wave lengths) is within 5e-3 of
  // the largest first-order coefficient at K B/2 = 0.3 and 2 (measured 4.6e-4 - 5.1e-4 and
  // 3.0e-3 - 3.6e-3), 8 wave lengths at least twice closer (2.5 and 4.5 times measured), and a
  // forcing truncated at a quarter wave length is off by more than 1e-2.
  FreeSurfaceQuadratureOptions reference_quadrature{0.001, 1.2, 16.0};
  FreeSurfaceQuadratureOptions longer;
  longer.extent = 8.0;
  FreeSurfaceQuadratureOptions truncated;
  truncated.extent = 0.25;
  for (const SectionContour& contour : {semicircle(), quarterEllipses(1.0, 0.6, 50)}) {
    const SectionSolver solver(contour);
    for (double K : {0.3, 2.0}) {
      const SectionSolver::Factorisation f = solver.factorise(K);
      const SectionHydrodynamics h = solver.solve(f, std::sqrt(K), unitWater());
      const Matrix3cd reference = solveCrossFlow(solver, f, h, unitWater(), reference_quadrature).coefficients;
      auto error = [&](const FreeSurfaceQuadratureOptions& q) {
        return (solveCrossFlow(solver, f, h, unitWater(), q).coefficients - reference).cwiseAbs().maxCoeff() /
               reference.cwiseAbs().maxCoeff();
      };
      const double at_default = error({}), at_longer = error(longer), at_truncated = error(truncated);
      std::printf("K %.1f: quadrature error %.1e (default), %.1e (8 wave lengths), %.1e (truncated)\n", K, at_default,
                  at_longer, at_truncated);
      EXPECT_LT(at_default, 5e-3);
      EXPECT_LT(at_longer, at_default / 2.0);
      EXPECT_GT(at_truncated, 1e-2);
    }
  }
  FreeSurfaceQuadratureOptions bad;
  bad.growth = 0.5;
  const SectionSolver solver(semicircle());
  const SectionSolver::Factorisation f = solver.factorise(1.0);
  EXPECT_THROW(solveCrossFlow(solver, f, solver.solve(f, 1.0, unitWater()), unitWater(), bad), std::invalid_argument);
}

TEST(DriftCorrection, SymmetricSectionCouplesOnlyHeaveWithSwayAndRoll) {
  const SectionSolver solver(semicircle());
  const Water water = unitWater();
  DriftCorrectionTerms terms;
  terms.roll_body_condition = false;  // tested separately below
  const SectionFrequencyData node = solveFirstOrderNode(solver, 1.0, water, terms);
  const Matrix3cd& z1 = node.first_order_coefficients;
  const double coupling = std::abs(z1(kSectionHeave, kSectionSway)) + std::abs(z1(kSectionSway, kSectionHeave));
  EXPECT_GT(coupling, 1e-3);
  // heave potential even, its y-derivative odd: the O(tau) heave-heave and sway-sway terms vanish
  // up to the asymmetry of the discretisation (~1e-10 of the coupling)
  EXPECT_LT(std::abs(z1(kSectionHeave, kSectionHeave)), 1e-8 * coupling);
  EXPECT_LT(std::abs(z1(kSectionSway, kSectionSway)), 1e-8 * coupling);
  EXPECT_LT(std::abs(z1(kSectionSway, kSectionRoll)), 1e-6 * coupling);
}

TEST(DriftCorrection, RollBodyConditionIsHeaveColumnTimesIOverK) {
  const SectionSolver solver(quarterEllipses(1.0, 0.6, 50));
  const Water water = unitWater();
  DriftCorrectionTerms only_roll;
  only_roll.free_surface_cross_flow = false;
  only_roll.convective_pressure = false;
  const double omega = 1.2, K = omega * omega;
  const SectionFrequencyData node = solveFirstOrderNode(solver, omega, water, only_roll);
  const Matrix3cd z = solver.solve(omega, water).complexCoefficients();
  for (int l = 0; l < 3; ++l) {
    EXPECT_LT(std::abs(node.first_order_coefficients(l, kSectionRoll) - cd(0.0, 1.0 / K) * z(l, kSectionHeave)), 1e-12);
    EXPECT_EQ(node.first_order_coefficients(l, kSectionSway), cd(0.0));
    EXPECT_EQ(node.first_order_coefficients(l, kSectionHeave), cd(0.0));
  }
}

namespace {

SectionSolverOptions withPanels(int panels) {
  SectionSolverOptions options;
  options.panels.panels = panels;
  return options;
}

// The oblique-wave case of both first-order diffraction checks (omega_e = 0.9 so K = 0.81,
// omega = 1.1 so k = 1.21 != K, mu = 60 deg, unit water): the result from the stored node data,
// and the incident wave's normal velocity dphi_I/dn at the panel mid-points for the direct forms,
// phi_I = (i g/omega) e^{kz - i k y sin mu}.
struct FirstOrderCase {
  static constexpr double omega_e = 0.9, omega = 1.1, k = omega * omega, mu = 60.0 * kPi / 180.0;
  const Water water = unitWater();
  const SectionSolver solver;
  const SectionSolver::Factorisation f;
  FirstOrderDiffraction result;
  Eigen::VectorXcd incident_normal;

  FirstOrderCase(const SectionContour& contour, int panels)
      : solver(contour, withPanels(panels)), f(solver.factorise(omega_e * omega_e)) {
    const SectionHydrodynamics h = solver.solve(f, omega_e, water);
    SectionFrequencyData data;
    data.potentials = h.potentials;
    data.first_order_potentials = solveCrossFlow(solver, f, h, water).potentials;
    data.diffraction_functionals = diffractionFunctionals(solver, f);
    result = firstOrderDiffraction(solver, data, k, mu, omega, omega_e, water);
    const SectionPanels& p = solver.panels();
    incident_normal.resize(p.panelCount());
    for (int j = 0; j < p.panelCount(); ++j) {
      const auto& m = p.midpoints[j];
      const auto& n = p.normals[j];
      incident_normal(j) =
          cd(0.0, 1.0 / omega) * k * cd(n.y(), -n.x() * std::sin(mu)) * std::exp(cd(k * m.y(), -k * m.x() * std::sin(mu)));
    }
  }
  // phi_D0 solved directly from the mid-point incident wave
  Eigen::VectorXcd diffractionPotential() const { return solver.solveRows(f, f.source * (-incident_normal)); }
};

// |reciprocal - direct| / |direct| of the first-order diffraction force of a section at `panels`:
// direct = i omega_e rho int phi_D1 n_l ds with phi_D1 from the cross-flow forcing of phi_D0.
double firstOrderDiffractionError(const SectionContour& contour, int panels) {
  const FirstOrderCase c(contour, panels);
  const SectionPanels& p = c.solver.panels();
  const Eigen::MatrixXcd phi_d0 = c.diffractionPotential();
  const Eigen::MatrixXcd phi_d1 = crossFlowPotentials(c.solver, c.f, phi_d0, -c.incident_normal);
  Vector3cd direct = Vector3cd::Zero();
  for (int j = 0; j < p.panelCount(); ++j)
    for (int l = 0; l < 3; ++l)
      direct(l) += cd(0.0, c.omega_e) * phi_d1(j, 0) * c.solver.generalisedNormals()(j, l) * p.lengths[j];
  return (c.result.reciprocal - direct).cwiseAbs().maxCoeff() / direct.cwiseAbs().maxCoeff();
}

// |stream pressure - direct| / |direct| for a one-piece section at `panels`: the direct value is
// -(rho g/omega_e) int n_l d(phi_D0)/dy ds with d/ds from a parabola through three neighbouring
// mid-points in arc length (one-sided at the ends), d/dn = -dphi_I/dn.
double streamPressureError(const SectionContour& contour, int panels) {
  const FirstOrderCase c(contour, panels);
  const SectionPanels& p = c.solver.panels();
  const int n = p.panelCount();
  std::vector<double> arc(n);
  for (int j = 0; j < n; ++j) arc[j] = j == 0 ? 0.5 * p.lengths[0] : arc[j - 1] + 0.5 * (p.lengths[j - 1] + p.lengths[j]);
  const Eigen::VectorXcd phi = c.diffractionPotential();
  Vector3cd direct = Vector3cd::Zero();
  for (int j = 0; j < n; ++j) {
    const int m = std::min(std::max(j, 1), n - 2);  // centre of the three points used
    const double s0 = arc[m - 1], s1 = arc[m], s2 = arc[m + 1], s = arc[j];
    // derivative at s of the Lagrange parabola through (s0, s1, s2)
    const cd slope = phi(m - 1) * (2 * s - s1 - s2) / ((s0 - s1) * (s0 - s2)) +
                     phi(m) * (2 * s - s0 - s2) / ((s1 - s0) * (s1 - s2)) +
                     phi(m + 1) * (2 * s - s0 - s1) / ((s2 - s0) * (s2 - s1));
    const cd dy = p.tangents[j].x() * slope - p.normals[j].x() * c.incident_normal(j);
    for (int l = 0; l < 3; ++l)
      direct(l) -= c.water.gravity / c.omega_e * c.solver.generalisedNormals()(j, l) * dy * p.lengths[j];
  }
  return (c.result.stream_pressure - direct).cwiseAbs().maxCoeff() / direct.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(DriftCorrection, FirstOrderDiffractionMatchesDirectSolution) {
  // The reciprocal form (reversed-stream radiation potentials and the waterline term) against a
  // direct solution: phi_D0 from the incident wave, phi_D1 from the cross-flow forcing
  // 2i dphi_D0/dy with d(phi_D1)/dn = 0, force i omega_e rho int phi_D1 n_l ds. Oblique waves with
  // k != K exercise the STF case, the unsymmetrical section all three modes. Both discretise the
  // waterline singularity differently, so they converge to each other at first order in the panel
  // size (2.0-2.2, 1.1, 0.4-0.5 % at 48, 96, 192 panels): the test asserts the convergence; a wrong sign
  // or a missing waterline term leaves an O(1) difference (24-55 %).
  for (const SectionContour& contour : {semicircle(), quarterEllipses(1.0, 0.6, 50)}) {
    const double coarse = firstOrderDiffractionError(contour, 48);
    const double fine = firstOrderDiffractionError(contour, 192);
    std::printf("first-order diffraction, reciprocal vs direct: %.2f %% (48 panels), %.2f %% (192)\n", 100 * coarse,
                100 * fine);
    EXPECT_LT(coarse, 0.04);
    EXPECT_LT(fine, 0.01);
    EXPECT_GT(coarse / fine, 2.5);
  }
}

TEST(DriftCorrection, StreamPressureMatchesTheExplicitLateralSlope) {
  // The stream pressure -rho v int n_l d(phi_D0)/dy ds (per unit tau) from the stored functionals
  // against the explicit diffraction potential differentiated independently (parabolic slopes,
  // mid-point incident wave): the two discretisations converge to each other at second order in
  // the panel size (measured 6.2e-4 / 4.6e-4 at 48 panels, 3.9e-5 / 2.9e-5 at 192).
  for (const SectionContour& contour : {semicircle(), quarterEllipses(1.0, 0.6, 50)}) {
    const double coarse = streamPressureError(contour, 48);
    const double fine = streamPressureError(contour, 192);
    std::printf("stream pressure, functionals vs explicit slope: %.2e (48 panels), %.2e (192)\n", coarse, fine);
    EXPECT_LT(coarse, 2e-3);
    EXPECT_LT(fine, 2e-4);
  }
}

TEST(DriftCorrection, DiffractionFunctionalsActOnTheExplicitPotential) {
  // The node keeps F M instead of M: (F M) q must equal F applied to the explicit potential
  // phi = M q, here evaluated directly on the one-piece unsymmetrical section (panels in order
  // from the starboard to the port waterline): rows 0-2 int n_l t_y dphi/ds ds with central
  // differences of the mid-point values, rows 3-4 phi extrapolated linearly to the two waterline
  // ends. Same discretisation, so they agree to round-off (1e-12 relative).
  const SectionSolver solver(quarterEllipses(1.0, 0.6, 50));
  const SectionPanels& p = solver.panels();
  const int n = p.panelCount();
  const SectionSolver::Factorisation f = solver.factorise(0.8);
  Eigen::VectorXcd q(n);
  for (int j = 0; j < n; ++j) q(j) = cd(std::cos(0.3 * j), std::sin(0.7 * j) - 0.2);
  const Eigen::VectorXcd phi = solver.solveRows(f, f.source * q);
  const Eigen::VectorXcd values = diffractionFunctionals(solver, f) * q;
  ASSERT_EQ(values.size(), 5);
  Eigen::VectorXcd expected = Eigen::VectorXcd::Zero(5);
  for (int j = 0; j < n; ++j) {
    const int a = std::max(j - 1, 0), b = std::min(j + 1, n - 1);
    double distance = 0.0;
    if (a != j) distance += 0.5 * (p.lengths[a] + p.lengths[j]);
    if (b != j) distance += 0.5 * (p.lengths[b] + p.lengths[j]);
    const cd slope = (phi(b) - phi(a)) / distance;
    for (int l = 0; l < 3; ++l) expected(l) += solver.generalisedNormals()(j, l) * p.tangents[j].x() * slope * p.lengths[j];
  }
  auto extrapolated = [&](int end, int neighbour) {
    const double r = 0.5 * p.lengths[end] / (0.5 * (p.lengths[end] + p.lengths[neighbour]));
    return phi(end) + r * (phi(end) - phi(neighbour));
  };
  expected(3) = extrapolated(0, 1);
  expected(4) = extrapolated(n - 1, n - 2);
  EXPECT_LT((values - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
}

TEST(DriftCorrection, SubmergedOnlySectionIsHandled) {
  // a transverse cut through a bulb ahead of the stem: one closed piece, no waterline
  SectionContour bulb;
  std::vector<Eigen::Vector2d> ring;
  for (int i = 0; i < 40; ++i) ring.emplace_back(0.5 * std::cos(2 * kPi * i / 40), -1.5 + 0.5 * std::sin(2 * kPi * i / 40));
  bulb.pieces.push_back({ring, true});
  const SectionSolver solver(bulb);
  DriftCorrectionTerms cross_flow_only;
  cross_flow_only.roll_body_condition = false;
  cross_flow_only.convective_pressure = false;
  const SectionFrequencyData node = solveFirstOrderNode(solver, 1.0, unitWater(), cross_flow_only);
  for (int l = 0; l < 3; ++l)
    for (int m = 0; m < 3; ++m) EXPECT_TRUE(std::isfinite(std::abs(node.first_order_coefficients(l, m))));
  const double coupling = std::abs(node.first_order_coefficients(kSectionSway, kSectionHeave));
  EXPECT_GT(coupling, 0.01 * std::abs(node.coefficients(kSectionHeave, kSectionHeave)));
  // parity of the symmetric body: heave-heave vanishes to the discretisation's asymmetry
  EXPECT_LT(std::abs(node.first_order_coefficients(kSectionHeave, kSectionHeave)), 1e-6 * coupling);
}
