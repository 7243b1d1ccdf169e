// The mirror shortcut of the cross-flow forcing (drift_correction.cpp, SectionMirror): a section
// symmetric about its centre line evaluates each free-surface Green function once per mirror pair.
// Reference: the same section with its port half-beam widened by 1e-7 (not symmetric within the
// shortcut's 1e-10 B tolerance, so solved by the general path). The cross-flow coefficients and
// potentials then differ by the geometric perturbation only, O(1e-7) of their size; a wrong
// mirror map or side sign would give differences of order one. Tolerance 1e-5 of the largest
// entry: 100 times the perturbation, to allow for coefficient sensitivities up to that factor.
#include <gtest/gtest.h>

#include "drift_seakeeping/methods/drift_correction/drift_correction.hpp"
#include "test_sections.hpp"

using namespace drift_seakeeping::core;
using drift_seakeeping_test::quarterEllipses;
using drift_seakeeping_test::unitWater;

TEST(CrossFlowMirror, SymmetricShortcutEqualsGeneralPath) {
  const SectionSolver symmetric(quarterEllipses(1.0, 1.0, 40));
  const SectionSolver perturbed(quarterEllipses(1.0, 1.0 + 1e-7, 40));
  for (double K : {0.2, 1.0, 4.0}) {
    SCOPED_TRACE(K);
    const SectionSolver::Factorisation fs = symmetric.factorise(K), fp = perturbed.factorise(K);
    const CrossFlowSolution a = solveCrossFlow(symmetric, fs, symmetric.solve(fs, std::sqrt(K), unitWater()), unitWater());
    const CrossFlowSolution b = solveCrossFlow(perturbed, fp, perturbed.solve(fp, std::sqrt(K), unitWater()), unitWater());
    const double scale = a.coefficients.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    EXPECT_LT((a.coefficients - b.coefficients).cwiseAbs().maxCoeff(), 1e-5 * scale);
    EXPECT_LT((a.potentials - b.potentials).cwiseAbs().maxCoeff(), 1e-5 * a.potentials.cwiseAbs().maxCoeff());
    EXPECT_LT((a.reciprocal_coefficients - b.reciprocal_coefficients).cwiseAbs().maxCoeff(), 1e-5 * scale);
  }
}
