// Rectangle B/T = 2 (half-beam b = 1, draft T = 1), rho = g = 1, roll about the waterline centre.
//  * Irregular frequencies: the interior Dirichlet-sloshing problem has its first symmetric
//    eigenvalue at K b = (pi/2) coth(pi/2) = 1.7127 (exact, FORMULATION.md §2.4). Without the lid the
//    plain boundary integral equation is singular there and the heave damping spikes (it even
//    turns negative); with the lid points the coefficients stay smooth and agree with the plain
//    method away from the band.
//  * Values against FORMULATION.md §6.2 (independent prototype, 64 panels; sharp corners: ~0.5 %).
//  * Infinite-frequency heave added mass 1.513 rho pi b^2/2 (the phi = 0 image is a square,
//    classical value 1.51 rho pi (a/2)^2 halved).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "drift_seakeeping/section_solver.hpp"
#include "test_sections.hpp"

using namespace drift_seakeeping::core;
using drift_seakeeping_test::unitWater;

namespace {

SectionContour rectangle() {
  return SectionContour::singlePiece({{-1.0, 0.0}, {-1.0, -1.0}, {1.0, -1.0}, {1.0, 0.0}});
}

SectionSolver solverWithLid(int lid_points, int panels = 64) {
  SectionSolverOptions options;
  options.panels.panels = panels;
  options.panels.lid_points_per_piece = lid_points;
  return SectionSolver(rectangle(), options);
}

}  // namespace

TEST(RectangleSection, PlainMethodSpikesAtIrregularFrequencyLidDoesNot) {
  const double irregular = 0.5 * kPi / std::tanh(0.5 * kPi);  // K b = 1.7127
  const SectionSolver plain = solverWithLid(0), remedied = solverWithLid(5);
  double worst_plain = 0.0, worst_lid = 0.0;
  double min_plain_damping = 1e9;
  for (int i = -20; i <= 20; ++i) {
    const double K = irregular + 0.001 * i;
    const double omega = std::sqrt(K);
    const double plain_b = plain.solve(omega, unitWater()).damping(1, 1);
    const double lid_b = remedied.solve(omega, unitWater()).damping(1, 1);
    min_plain_damping = std::min(min_plain_damping, plain_b);
    // deviation from the smooth reference: a lid result far outside the band
    worst_plain = std::max(worst_plain, std::abs(plain_b - lid_b) / lid_b);
    if (i > -20 && i < 20) {
      const double before = remedied.solve(std::sqrt(K - 0.001), unitWater()).damping(1, 1);
      const double after = remedied.solve(std::sqrt(K + 0.001), unitWater()).damping(1, 1);
      worst_lid = std::max(worst_lid, std::abs(after - 2 * lid_b + before) / lid_b);
    }
  }
  std::printf("rectangle near Kb = %.4f: plain method deviates by up to %.0f %% (min B33 %.3g), lid second "
              "difference %.1e\n", irregular, 100 * worst_plain, min_plain_damping, worst_lid);
  EXPECT_GT(worst_plain, 0.2);   // the plain method is visibly wrong in the band
  EXPECT_LT(worst_lid, 1e-3);    // smooth: second difference on a 0.001 grid ~ curvature only
  // Away from the band the two agree: the lid does not bias regular results (THEORY 1e-5..6e-4).
  // Their small difference is discretisation error (it falls from 8e-3 of the small damping at
  // K b = 2.5 with 64 panels to 1e-4 with 256), so it is measured against the damping scale of the
  // mode (its value at K b = 0.5) rather than the nearly vanishing local value.
  const double damping_scale = remedied.solve(std::sqrt(0.5), unitWater()).damping(1, 1);
  for (double K : {0.5, 1.0, 2.5}) {
    const auto a = plain.solve(std::sqrt(K), unitWater());
    const auto b = remedied.solve(std::sqrt(K), unitWater());
    EXPECT_NEAR(a.damping(1, 1), b.damping(1, 1), 2e-3 * damping_scale);
    EXPECT_NEAR(a.added_mass(1, 1), b.added_mass(1, 1), 2e-3 * b.added_mass(1, 1));
  }
}

TEST(RectangleSection, MatchesTheoryTableAndSquareLimit) {
  // FORMULATION.md §6.2: Kb, m22, n22/w, m33, n33/w, m44, n44/w, m24, n24/w (raw, rho = b = 1, z down,
  // y starboard; in our axes m24 and n24 flip sign)
  const double table[4][9] = {{0.25, 3.337, 1.381, 1.780, 1.579, 0.5846, 0.1039, -1.051, -0.378},
                              {0.50, 1.797, 2.685, 1.615, 0.781, 0.4700, 0.2235, -0.631, -0.774},
                              {1.00, 0.289, 1.723, 1.845, 0.197, 0.3295, 0.1561, -0.170, -0.518},
                              {1.50, 0.115, 1.084, 2.037, 0.052, 0.3063, 0.0970, -0.105, -0.324}};
  const SectionSolver solver = solverWithLid(5, 64);
  for (const auto& row : table) {
    const double omega = std::sqrt(row[0]);
    const SectionHydrodynamics h = solver.solve(omega, unitWater());
    // both computations carry ~0.5 % corner error: 1.5 % relative plus 3e-3 absolute
    auto near = [](double got, double want) { return std::abs(got - want) <= 0.015 * std::abs(want) + 3e-3; };
    EXPECT_TRUE(near(h.added_mass(0, 0), row[1])) << "m22 at Kb " << row[0] << ": " << h.added_mass(0, 0);
    EXPECT_TRUE(near(h.damping(0, 0) / omega, row[2])) << "n22 at Kb " << row[0] << ": " << h.damping(0, 0) / omega;
    EXPECT_TRUE(near(h.added_mass(1, 1), row[3])) << "m33 at Kb " << row[0] << ": " << h.added_mass(1, 1);
    EXPECT_TRUE(near(h.damping(1, 1) / omega, row[4])) << "n33 at Kb " << row[0] << ": " << h.damping(1, 1) / omega;
    EXPECT_TRUE(near(h.added_mass(2, 2), row[5])) << "m44 at Kb " << row[0] << ": " << h.added_mass(2, 2);
    EXPECT_TRUE(near(h.damping(2, 2) / omega, row[6])) << "n44 at Kb " << row[0] << ": " << h.damping(2, 2) / omega;
    EXPECT_TRUE(near(h.added_mass(0, 2), -row[7])) << "m24 at Kb " << row[0] << ": " << h.added_mass(0, 2);
    EXPECT_TRUE(near(h.damping(0, 2) / omega, -row[8])) << "n24 at Kb " << row[0] << ": " << h.damping(0, 2) / omega;
  }
  const double infinite_heave = solver.solveInfiniteFrequency(unitWater()).added_mass(1, 1) / (kPi / 2.0);
  EXPECT_NEAR(infinite_heave, 1.513, 0.01);  // corner singularity: ~0.5 % at 64 panels
}
