// Validation of the 2D section solver on the half-immersed circular cylinder (semicircle),
// radius R = 1, rho = g = 1, at the DEFAULT panel count, against independent references:
//  * Ursell's multipole solution for heave (test/data/semicircle_heave_ursell_multipole.csv,
//    third-party, 3-4 digits, KR 0.01-2.5);
//  * our own multipole solution for heave and sway (test/data/semicircle_multipole_reference.csv,
//    scripts/reference/semicircle_multipole.py, mpmath, independent of the C++ Green function),
//    over xi = omega^2 R/g = 0.05-3.5 including the irregular-frequency bands xi = 1.818 (heave)
//    and 3.252 (sway) where a BEM without the lid remedy fails;
//  * Vugts (1968) theory curves digitised from his figures (1-3 % read-off error);
//  * the exact infinite-frequency limits C33 = 1, C22 = 4/pi^2, zero roll about the centre, the
//    energy (Kochin) identity and the direct diffraction solution against Haskind.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "drift_seakeeping/section_solver.hpp"
#include "test_data.hpp"
#include "test_sections.hpp"

using namespace drift_seakeeping::core;
using drift_seakeeping_test::dataPath;
using drift_seakeeping_test::readCsv;
using drift_seakeeping_test::semicircle;
using drift_seakeeping_test::unitWater;

namespace {

constexpr double kHalfDiskArea = kPi / 2.0;  // pi R^2 / 2 with R = 1

// Non-dimensional coefficients at xi = omega^2 R / g.
struct Coefficients {
  double c33, n33, a3, c22, n22, a2;
};

Coefficients nondimensional(const SectionSolver& solver, double xi) {
  const double omega = std::sqrt(xi);
  const SectionHydrodynamics h = solver.solve(omega, unitWater());
  Coefficients c;
  c.c33 = h.added_mass(kSectionHeave, kSectionHeave) / kHalfDiskArea;
  c.n33 = h.damping(kSectionHeave, kSectionHeave) / (omega * kHalfDiskArea);
  c.a3 = h.wavenumber * std::abs(h.kochin_plus(kSectionHeave));
  c.c22 = h.added_mass(kSectionSway, kSectionSway) / kHalfDiskArea;
  c.n22 = h.damping(kSectionSway, kSectionSway) / (omega * kHalfDiskArea);
  c.a2 = h.wavenumber * std::abs(h.kochin_plus(kSectionSway));
  return c;
}

const SectionSolver& defaultSolver() {
  static const SectionSolver solver(semicircle(400));
  return solver;
}

}  // namespace

TEST(SemicircleSection, HeaveMatchesUrsellMultipole) {
  const auto table = readCsv(dataPath("semicircle_heave_ursell_multipole.csv"));
  double worst_a = 0.0, worst_b = 0.0;
  int compared = 0;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const double xi = table.number(i, "KR");
    if (xi < 0.05 || xi > 3.5) continue;
    const Coefficients c = nondimensional(defaultSolver(), xi);
    const double a_ref = table.number(i, "a_star");
    // b_star = B33 sqrt(R/g)/(rho pi R^2/2) = N33 omega sqrt(R/g)
    const double b_ref = table.number(i, "b_star");
    const double b = c.n33 * std::sqrt(xi);
    worst_a = std::max(worst_a, std::abs(c.c33 - a_ref) / a_ref);
    worst_b = std::max(worst_b, std::abs(b - b_ref) / b_ref);
    ++compared;
  }
  EXPECT_GT(compared, 200);
  // Issue target 0.5 %; the reference itself carries 3-4 digits (its own energy check 2e-4).
  EXPECT_LT(worst_a, 0.005);
  EXPECT_LT(worst_b, 0.005);
  std::printf("heave vs Ursell multipole (%d points, KR 0.05-2.5): max rel. diff added mass %.2e, damping %.2e\n",
              compared, worst_a, worst_b);
}

TEST(SemicircleSection, HeaveAndSwayMatchOwnMultipoleIncludingIrregularBands) {
  const auto table = readCsv(dataPath("semicircle_multipole_reference.csv"));
  double worst[6] = {0, 0, 0, 0, 0, 0};
  int compared = 0;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const double xi = table.number(i, "xi");
    if (xi < 0.05 - 1e-12 || xi > 3.5 + 1e-12) continue;
    const Coefficients c = nondimensional(defaultSolver(), xi);
    const double got[6] = {c.c33, c.n33, c.a3, c.c22, c.n22, c.a2};
    const char* names[6] = {"C33", "N33", "A3", "C22", "N22", "A2"};
    for (int k = 0; k < 6; ++k) {
      const double ref = table.number(i, names[k]);
      // pointwise relative difference (the reference converges to 1e-7, so this is our error)
      const double error = std::abs(got[k] - ref) / std::abs(ref);
      worst[k] = std::max(worst[k], error);
    }
    ++compared;
  }
  EXPECT_GT(compared, 60);
  // issue target: 0.5 % at the default panel count, irregular bands included (48 panels: <= 0.34 %)
  for (int k = 0; k < 6; ++k) EXPECT_LT(worst[k], 0.005) << "coefficient " << k;
  std::printf("vs multipole (%d points, xi 0.05-3.5): C33 %.1e N33 %.1e A3 %.1e C22 %.1e N22 %.1e A2 %.1e\n",
              compared, worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]);
}

TEST(SemicircleSection, MatchesVugtsTheoryCurves) {
  const auto table = readCsv(dataPath("semicircle_vugts1968_digitized.csv"));
  int compared = 0;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    if (table.text(i, "kind") != "analytical") continue;
    const double omega_star = table.number(i, "omega_star");
    const double xi = omega_star * omega_star;
    if (xi < 0.05 || xi > 3.5) continue;
    const std::string mode = table.text(i, "mode"), quantity = table.text(i, "quantity");
    const SectionHydrodynamics h = defaultSolver().solve(omega_star, unitWater());
    const int m = mode == "heave" ? kSectionHeave : kSectionSway;
    double got = 0.0, scale = 1.0;
    if (quantity == "added_mass") {
      got = h.added_mass(m, m) / kHalfDiskArea;
      scale = mode == "heave" ? 1.0 : 1.3;
    } else if (quantity == "damping") {
      got = h.damping(m, m) / kHalfDiskArea;  // B sqrt(R/g)/(rho pi R^2/2) with R = g = 1
      scale = mode == "heave" ? 0.62 : 0.76;
    } else if (quantity == "exciting_force") {
      const double force = std::abs(h.exciting_force_towards_plus_y(m));
      got = mode == "heave" ? force / 2.0 : force / (kHalfDiskArea * h.wavenumber);
      scale = mode == "heave" ? 1.0 : 2.0;
    } else if (quantity == "radiated_wave_ratio") {
      got = h.wavenumber * std::abs(h.kochin_plus(m));
      scale = 1.0;
    } else {
      continue;
    }
    // digitised curves: 1-3 % read-off error in value and abscissa; allow 4 % of the curve's peak
    EXPECT_NEAR(got, table.number(i, "value"), 0.04 * scale) << mode << " " << quantity << " at xi " << xi;
    ++compared;
  }
  EXPECT_GT(compared, 150);
}

TEST(SemicircleSection, InfiniteFrequencyLimits) {
  const SectionHydrodynamics h = defaultSolver().solveInfiniteFrequency(unitWater());
  // exact: C33 = 1, C22 = 4/pi^2 (FORMULATION.md §6.1); 48 constant panels: ~1e-3
  EXPECT_NEAR(h.added_mass(kSectionHeave, kSectionHeave) / kHalfDiskArea, 1.0, 0.002);
  EXPECT_NEAR(h.added_mass(kSectionSway, kSectionSway) / kHalfDiskArea, 4.0 / (kPi * kPi), 0.002);
  // and the finite-frequency solution approaches them: at xi = 400 within 1 % (heave)
  const Coefficients c = nondimensional(defaultSolver(), 400.0);
  EXPECT_NEAR(c.c33, 1.0, 0.01);
}

TEST(SemicircleSection, RollAboutCentreIsZeroAndSymmetryDecouples) {
  for (double xi : {0.2, 1.0, 1.818, 3.0}) {
    const SectionHydrodynamics h = defaultSolver().solve(std::sqrt(xi), unitWater());
    // n_4 = 0 on a circle about its centre; the resampled vertices lie within ~1e-8 R of the
    // circle, so the roll terms are at that level relative to rho R^4 (or rho R^3) ~ 1
    EXPECT_LT(std::abs(h.added_mass(kSectionRoll, kSectionRoll)), 1e-7);
    EXPECT_LT(std::abs(h.damping(kSectionRoll, kSectionRoll)), 1e-7);
    EXPECT_LT(std::abs(h.added_mass(kSectionSway, kSectionRoll)), 1e-6);
    // heave decouples from sway and roll for a symmetric section (to round-off)
    EXPECT_LT(std::abs(h.added_mass(kSectionHeave, kSectionSway)), 1e-12);
    EXPECT_LT(std::abs(h.damping(kSectionHeave, kSectionSway)), 1e-12);
  }
}

TEST(SemicircleSection, EnergyHaskindAndDiffractionAgree) {
  for (double xi : {0.1, 0.5, 1.0, 1.818, 2.5, 3.252}) {
    const double omega = std::sqrt(xi);
    const SectionHydrodynamics h = defaultSolver().solve(omega, unitWater());
    for (int m : {kSectionSway, kSectionHeave}) {
      // radiated energy = damping work. The two are different discretisations of the same
      // quantity (constant potential per panel in both); their difference falls from 3e-3 at 40
      // panels to 7e-4 at 80 at xi = 3.25 (second order in K h), so 4e-3 bounds the default count.
      EXPECT_NEAR(h.damping_from_kochin(m, m), h.damping(m, m), 4e-3 * h.damping(m, m) + 1e-6) << "xi " << xi;
      // symmetric body: |f| = rho g A / K (FORMULATION.md §6.1)
      const double amplitude_ratio = h.wavenumber * std::abs(h.kochin_plus(m));
      EXPECT_NEAR(std::abs(h.exciting_force_towards_plus_y(m)), amplitude_ratio / h.wavenumber, 1e-10);
    }
    for (int direction : {+1, -1}) {
      const SectionDiffraction d = defaultSolver().solveDiffraction(omega, unitWater(), direction);
      const Vector3cd& haskind =
          direction > 0 ? h.exciting_force_towards_plus_y : h.exciting_force_towards_minus_y;
      for (int m : {kSectionSway, kSectionHeave})
        EXPECT_LT(std::abs(d.exciting_force(m) - haskind(m)), 2e-3 * std::abs(haskind(m))) << "xi " << xi;
    }
  }
}

TEST(SemicircleSection, ResultsDoNotDependOnInputPointDensity) {
  // The same circle given by 24 or by 400 points: the solver resamples both into its own panels
  // along a monotone cubic, so they differ only by the cubic's shape error (~1e-4 R for 24 points).
  const SectionSolver coarse(semicircle(24));
  for (double xi : {0.3, 1.0, 2.5}) {
    const Coefficients a = nondimensional(coarse, xi);
    const Coefficients b = nondimensional(defaultSolver(), xi);
    EXPECT_NEAR(a.c33, b.c33, 2e-3 * b.c33);
    EXPECT_NEAR(a.n33, b.n33, 2e-3 * b.n33);
    EXPECT_NEAR(a.c22, b.c22, 2e-3 * b.c22);
    EXPECT_NEAR(a.n22, b.n22, 2e-3 * b.n22);
  }
}

TEST(SemicircleSection, SmoothThroughIrregularFrequencies) {
  // With the lid points the coefficients are smooth through xi = 1.818 and 3.252: the second
  // difference on a 0.01 grid stays at the level of the curvature of the smooth curve (~1e-4),
  // whereas the plain method jumps by O(1) there (see the rectangle test).
  for (double centre : {1.818, 3.252}) {
    std::vector<Coefficients> c;
    for (int i = -10; i <= 10; ++i) c.push_back(nondimensional(defaultSolver(), centre + 0.01 * i));
    for (size_t i = 1; i + 1 < c.size(); ++i) {
      EXPECT_LT(std::abs(c[i + 1].c33 - 2 * c[i].c33 + c[i - 1].c33), 2e-4) << centre;
      EXPECT_LT(std::abs(c[i + 1].n33 - 2 * c[i].n33 + c[i - 1].n33), 2e-4) << centre;
      EXPECT_LT(std::abs(c[i + 1].c22 - 2 * c[i].c22 + c[i - 1].c22), 2e-4) << centre;
      EXPECT_LT(std::abs(c[i + 1].n22 - 2 * c[i].n22 + c[i - 1].n22), 2e-4) << centre;
    }
  }
}

TEST(SemicircleSection, RejectsBadFrequencies) {
  EXPECT_THROW(defaultSolver().solve(0.0, unitWater()), std::invalid_argument);
  EXPECT_THROW(defaultSolver().solve(-1.0, unitWater()), std::invalid_argument);
  EXPECT_THROW(defaultSolver().solve(std::nan(""), unitWater()), std::invalid_argument);
}

// Short waves (panels distributed by wave length). Beyond xi = 3.5 the waterline
// region, where the potential varies over 1/K, needs shorter panels than the default 48 give:
// plain 48 panels leave N33 1.1 % and 1.3 % off at xi = 5 and 10 (N22 1.2 % at 10; N33 is 1e-3 of
// its peak there, so its relative error is the strictest measure). With the request's shortest
// wave (PanelOptions::shortest_wave_number, set by the `section` command from its --omega list)
// the panels near the surface are limited to wave_resolution / K exp(K |z| / 2), and every
// coefficient is back within the 0.5 % of the range below xi = 3.5.
TEST(SemicircleSection, WaveLengthRefinementResolvesShortWaves) {
  const auto table = readCsv(dataPath("semicircle_multipole_reference.csv"));
  int compared = 0;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const double xi = table.number(i, "xi");
    if (xi < 4.0) continue;
    SectionSolverOptions options;
    options.panels.shortest_wave_number = xi;  // K = omega^2/g = xi with R = g = 1
    const SectionSolver refined(semicircle(400), options);
    const Coefficients plain = nondimensional(defaultSolver(), xi), got = nondimensional(refined, xi);
    const double plain_values[6] = {plain.c33, plain.n33, plain.a3, plain.c22, plain.n22, plain.a2};
    const double values[6] = {got.c33, got.n33, got.a3, got.c22, got.n22, got.a2};
    const char* names[6] = {"C33", "N33", "A3", "C22", "N22", "A2"};
    double worst_plain = 0.0;
    for (int k = 0; k < 6; ++k) {
      const double ref = table.number(i, names[k]);
      const double error = std::abs(values[k] - ref) / std::abs(ref);
      worst_plain = std::max(worst_plain, std::abs(plain_values[k] - ref) / std::abs(ref));
      std::printf("xi %4.1f %s: plain 48 %+.3f %%, %d panels %+.3f %%\n", xi, names[k],
                  100 * (plain_values[k] - ref) / ref, refined.panels().panelCount(), 100 * (values[k] - ref) / ref);
      EXPECT_LT(error, 0.005) << names[k] << " at xi " << xi;
    }
    EXPECT_GT(worst_plain, 0.01) << "the plain default is what needs the rule at xi " << xi;
    EXPECT_LE(refined.panels().panelCount(), 3 * 48 + 4) << "within the refinement's bound";
    ++compared;
  }
  EXPECT_EQ(compared, 2);  // xi = 5 and 10
  // a long wave asks for nothing: the panels are the default ones to the bit
  SectionSolverOptions long_wave;
  long_wave.panels.shortest_wave_number = 0.05;
  const SectionSolver untouched(semicircle(400), long_wave);
  ASSERT_EQ(untouched.panels().panelCount(), defaultSolver().panels().panelCount());
  for (int p = 0; p < untouched.panels().panelCount(); ++p)
    EXPECT_EQ(untouched.panels().midpoints[p], defaultSolver().panels().midpoints[p]);
}

// Bad or absurd wave numbers neither crash nor hang: the wave-length refinement stays bounded and
// finite (infinite, 1e300 and NaN wave numbers), and a frequency whose omega^2/g overflows is
// refused by name (it used to reach the Green function as K = inf and crash).
TEST(SemicircleSection, AbsurdWaveNumbersAreBoundedOrRefused) {
  for (double wavenumber : {std::numeric_limits<double>::infinity(), 1e300, std::nan(""), -1.0}) {
    SectionSolverOptions options;
    options.panels.shortest_wave_number = wavenumber;
    const SectionSolver solver(semicircle(400), options);
    EXPECT_LE(solver.panels().panelCount(), 3 * 48 + 4) << wavenumber;
    for (const Eigen::Vector2d& m : solver.panels().midpoints) ASSERT_TRUE(m.allFinite()) << wavenumber;
    for (double length : solver.panels().lengths) ASSERT_GT(length, 0.0) << wavenumber;
  }
  try {
    defaultSolver().solve(1e200, unitWater());
    ADD_FAILURE() << "omega = 1e200 rad/s was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wave number"), std::string::npos) << e.what();
  }
}
