// Unsymmetrical sections (FORMULATION.md §6.3): two quarter-ellipses with a common draft T = 1, one
// half-beam 1 and the other 0.8 ("small" asymmetry) or 0.5 ("large"), roll about the origin on
// the waterline, rho = g = 1. Checks, each against an independent relation or computation:
//  * symmetry of the added-mass and damping matrices (reciprocity), to the discretisation error;
//  * damping from the pressure integral equal to the radiated energy (Kochin functions);
//  * Haskind exciting forces equal to the direct diffraction solution, for both wave directions;
//  * the mirrored section gives the mirrored coefficients: 23- and 34-couplings flip sign, 24 keeps
//    it; forces towards +y of the mirror are the mirrored forces towards -y of the original;
//  * the regression values of FORMULATION.md §6.3 (an independent Python BEM prototype, 64 panels),
//    converted from its axes (y starboard, z down) to ours (y port, z up): sway and heave change
//    sign, roll does not, so A23 keeps its sign and A24, A34 flip.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "drift_seakeeping/section_solver.hpp"
#include "test_sections.hpp"

using namespace drift_seakeeping::core;
using drift_seakeeping_test::quarterEllipses;
using drift_seakeeping_test::unitWater;

namespace {

SectionContour mirrored(const SectionContour& c) {
  SectionContour out = c;
  for (auto& piece : out.pieces)
    for (auto& p : piece.points) p.x() = -p.x();
  return out;
}

// FORMULATION.md §6.3 rows: b_P, K, A22 A23 A24 A33 A34 A44, B22/w B23/w B24/w B33/w B34/w B44/w (its axes)
struct Row {
  double narrow, K, a[6], b[6];
};
const Row kTheoryTable[] = {
    {0.8, 0.5, {1.6140, 0.0720, -0.1198, 0.8156, 0.0595, 0.0168}, {1.3469, 0.0163, -0.0995, 1.0630, 0.1141, 0.0199}},
    {0.8, 1.0, {0.6013, 0.0520, -0.0466, 0.7582, 0.0504, 0.0100}, {1.2081, 0.0258, -0.0809, 0.5193, 0.0583, 0.0124}},
    {0.8, 1.5, {0.3444, 0.0425, -0.0320, 0.8359, 0.0568, 0.0095}, {0.8456, 0.0214, -0.0518, 0.2761, 0.0322, 0.0073}},
    {0.5, 0.5, {1.7096, 0.1940, -0.2726, 0.5777, 0.0736, 0.0774}, {1.3722, 0.0523, -0.2319, 0.7707, 0.2003, 0.0961}},
    {0.5, 1.0, {0.5993, 0.1303, -0.0918, 0.5293, 0.0637, 0.0407}, {1.2726, 0.0780, -0.1905, 0.3779, 0.0970, 0.0601}},
    {0.5, 1.5, {0.3237, 0.1031, -0.0582, 0.5842, 0.0779, 0.0385}, {0.8782, 0.0615, -0.1185, 0.2000, 0.0519, 0.0345}},
};

// In THEORY's axes the narrow side is port = +y there; in ours port is +y too, but the axes
// differ by a rotation of pi about x: their starboard half-beam 1 is on our -y side... their
// y_starboard = -y_ours, so the same physical body (narrow side to port) is quarterEllipses(1, b_P).
const int kPairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
const double kAxisSign[6] = {1, 1, -1, 1, -1, 1};  // (-1)^(number of sway/heave indices)

}  // namespace

TEST(UnsymmetricalSection, MatchesTheoryRegressionValuesInOurAxes) {
  for (const Row& row : kTheoryTable) {
    const SectionSolver solver(quarterEllipses(1.0, row.narrow));
    const double omega = std::sqrt(row.K);
    const SectionHydrodynamics h = solver.solve(omega, unitWater());
    for (int k = 0; k < 6; ++k) {
      const int l = kPairs[k][0], m = kPairs[k][1];
      // the prototype used 64 panels, we use 48: both carry ~0.3 % discretisation error on the
      // main terms; 1 % relative plus 1.5e-3 absolute for the small couplings
      EXPECT_NEAR(h.added_mass(l, m), kAxisSign[k] * row.a[k], 0.01 * std::abs(row.a[k]) + 1.5e-3)
          << "A" << l + 2 << m + 2 << " bP=" << row.narrow << " K=" << row.K;
      EXPECT_NEAR(h.damping(l, m) / omega, kAxisSign[k] * row.b[k], 0.01 * std::abs(row.b[k]) + 1.5e-3)
          << "B" << l + 2 << m + 2 << " bP=" << row.narrow << " K=" << row.K;
    }
  }
}

TEST(UnsymmetricalSection, DirectionalExcitingForcesMatchTheory) {
  // FORMULATION.md §6.3, b_P = 0.5, K = 1: waves hitting the narrow (port) side first, i.e. travelling
  // towards our -y, give |f2| 1.151, |f3| 0.529, |f4| 0.345; the other direction 1.105, 0.690, 0.036.
  const SectionSolver solver(quarterEllipses(1.0, 0.5));
  const SectionHydrodynamics h = solver.solve(1.0, unitWater());
  const double towards_minus[3] = {1.151, 0.529, 0.345}, towards_plus[3] = {1.105, 0.690, 0.036};
  for (int m = 0; m < 3; ++m) {
    EXPECT_NEAR(std::abs(h.exciting_force_towards_minus_y(m)), towards_minus[m], 0.01 * towards_minus[m] + 2e-3);
    EXPECT_NEAR(std::abs(h.exciting_force_towards_plus_y(m)), towards_plus[m], 0.01 * towards_plus[m] + 2e-3);
  }
}

TEST(UnsymmetricalSection, ReciprocityEnergyAndHaskind) {
  for (double narrow : {0.8, 0.5}) {
    const SectionSolver solver(quarterEllipses(1.0, narrow));
    for (double K : {0.3, 1.0, 2.0}) {
      const double omega = std::sqrt(K);
      const SectionHydrodynamics h = solver.solve(omega, unitWater());
      const double scale_a = h.added_mass.cwiseAbs().maxCoeff(), scale_b = h.damping.cwiseAbs().maxCoeff();
      // reciprocity holds for the exact solution; the discretised matrices are symmetric to ~1e-3
      EXPECT_LT((h.added_mass - h.added_mass.transpose()).cwiseAbs().maxCoeff(), 2e-3 * scale_a);
      EXPECT_LT((h.damping - h.damping.transpose()).cwiseAbs().maxCoeff(), 2e-3 * scale_b);
      // energy: b = (rho omega/2) Re(H+ H+* + H- H-*), all nine entries
      EXPECT_LT((h.damping - h.damping_from_kochin).cwiseAbs().maxCoeff(), 3e-3 * scale_b);
      for (int direction : {+1, -1}) {
        const Vector3cd direct = solver.solveDiffraction(omega, unitWater(), direction).exciting_force;
        const Vector3cd& haskind = direction > 0 ? h.exciting_force_towards_plus_y : h.exciting_force_towards_minus_y;
        const double scale = haskind.cwiseAbs().maxCoeff();
        EXPECT_LT((direct - haskind).cwiseAbs().maxCoeff(), 3e-3 * scale) << "K " << K << " dir " << direction;
      }
    }
  }
}

TEST(UnsymmetricalSection, MirrorImageGivesMirroredCoefficients) {
  const SectionContour original = quarterEllipses(1.0, 0.5);
  const SectionSolver a(original), b(mirrored(original));
  const SectionHydrodynamics ha = a.solve(1.1, unitWater()), hb = b.solve(1.1, unitWater());
  // mirror y -> -y: T = diag(-1, 1, -1) for (sway, heave, roll); M' = T M T
  const Eigen::Vector3d t(-1.0, 1.0, -1.0);
  const Eigen::Matrix3d expected_a = t.asDiagonal() * ha.added_mass * t.asDiagonal();
  const Eigen::Matrix3d expected_b = t.asDiagonal() * ha.damping * t.asDiagonal();
  // the mirrored contour is resampled identically up to the order of its points: round-off only
  EXPECT_LT((hb.added_mass - expected_a).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((hb.damping - expected_b).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(std::abs(ha.added_mass(0, 1)), 1e9);  // keep the sign expectations explicit:
  EXPECT_NEAR(hb.added_mass(0, 1), -ha.added_mass(0, 1), 1e-9);  // 23 flips
  EXPECT_NEAR(hb.added_mass(0, 2), ha.added_mass(0, 2), 1e-9);   // 24 keeps
  EXPECT_NEAR(hb.added_mass(1, 2), -ha.added_mass(1, 2), 1e-9);  // 34 flips
  for (int m = 0; m < 3; ++m) {
    EXPECT_LT(std::abs(hb.exciting_force_towards_plus_y(m) - t(m) * ha.exciting_force_towards_minus_y(m)), 1e-9);
    EXPECT_LT(std::abs(hb.exciting_force_towards_minus_y(m) - t(m) * ha.exciting_force_towards_plus_y(m)), 1e-9);
  }
}

TEST(UnsymmetricalSection, RollAxisTransferMatchesTheoryFormula) {
  // FORMULATION.md §2.5: moving the roll axis on the centre line. In z-down axes with G at depth
  // z_G it reads z24^G = z24 + zG z22 etc.; in our axes (z up, sway to port) the axis at height h has
  // n4^h = n4 + h n_y, hence z24^h = z24 + h z22, z44^h = z44 + h (z24 + z42) + h^2 z22,
  // z34^h = z34 + h z32 (the same physical relation: both sway and the axis offset change sign).
  const SectionContour contour = quarterEllipses(1.0, 0.5);
  const double h = -0.35;  // roll axis 0.35 below the waterline
  SectionSolverOptions moved;
  moved.roll_axis = Eigen::Vector2d(0.0, h);
  const SectionHydrodynamics o = SectionSolver(contour).solve(1.0, unitWater());
  const SectionHydrodynamics g = SectionSolver(contour, moved).solve(1.0, unitWater());
  const Matrix3cd zo = o.complexCoefficients(), zg = g.complexCoefficients();
  EXPECT_LT(std::abs(zg(0, 2) - (zo(0, 2) + h * zo(0, 0))), 1e-9);
  EXPECT_LT(std::abs(zg(2, 2) - (zo(2, 2) + h * (zo(0, 2) + zo(2, 0)) + h * h * zo(0, 0))), 1e-9);
  EXPECT_LT(std::abs(zg(1, 2) - (zo(1, 2) + h * zo(1, 0))), 1e-9);
}
