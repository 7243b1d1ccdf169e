// What the ASM's 2D flow in a plane perpendicular to the track does at zero speed
// (docs/theory/DRIFT_METHODS.md "What remains, and why"). The ASM solves each cut as a 2D problem in its
// own oblique plane; a slender hull's near field is 2D in the ship's transverse planes. These
// tests show, against closed forms, the two ways the two differ, so that the zero-speed drift-angle
// dependence that test_asm_consistency measures on the S-175 is traced to the method's definition
// and not to the pressure integration:
//   1. stretch (even in beta): the cut of a prism is its section stretched sideways by 1/cos(beta);
//      per unit ship length the cut's heave added mass is then 1/cos(beta) of the section's;
//   2. shear (odd in beta): where the hull tapers, the two halves of a cut come from different x;
//      the cut's 2D heave pressure puts the roll moment at pi/4 of what the transverse sections at
//      those x give (flat section).
// Both follow from the 2D solver alone (validated against Ursell, Vugts and the multipole
// solution in test_section_solver_*), so no hull is needed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "drift_seakeeping/section_solver.hpp"
#include "test_sections.hpp"

using namespace drift_seakeeping::core;
using drift_seakeeping_test::quarterEllipses;
using drift_seakeeping_test::unitWater;

namespace {

double degrees(double d) { return d * kPi / 180.0; }

/// Semi-ellipse of half-breadth `half_breadth` and draft 1 (two equal quarter-ellipses).
SectionContour semiEllipse(double half_breadth) { return quarterEllipses(half_breadth, half_breadth, 200); }

/// Rectangle from y = -starboard to y = port, draft `draft` (starboard waterline end first).
SectionContour rectangle(double starboard, double port, double draft) {
  return SectionContour::singlePiece({{-starboard, 0.0}, {-starboard, -draft}, {port, -draft}, {port, 0.0}});
}

SectionSolver solverFor(const SectionContour& contour, int panels) {
  SectionSolverOptions options;
  options.panels.panels = panels;
  return SectionSolver(contour, options);
}

/// Roll moment about y = z = 0 of the infinite-frequency heave pressure on the panels with
/// side * y > 0 (side = +1 port, -1 starboard): -rho int phi_3 n_4 ds over that half [rho m^3],
/// the solver's own pressure integral of the heave potential with the other half set to zero.
double halfRollMomentOfHeave(const SectionSolver& solver, const SectionHydrodynamics& h, int side) {
  Eigen::MatrixXcd half = h.potentials.col(kSectionHeave);
  for (int p = 0; p < solver.panels().panelCount(); ++p)
    if (side * solver.panels().midpoints[p].x() <= 0.0) half(p, 0) = 0.0;
  return solver.pressureForceCoefficients(half, 1.0)(kSectionRoll, 0).real();  // rho = 1
}

}  // namespace

// 1. Stretch. An ASM cut at drift angle beta through a long prism meets the hull's sides 1/cos(beta)
// further apart than the section does (the box barge's cuts are exactly such rectangles,
// test_strip_sections BoxBargeCutsAreExact); the cut of a semicircular prism of radius R is the
// semi-ellipse R/cos(beta) x R. At infinite frequency (phi = 0 on the free surface) the heave
// added mass of a semi-ellipse of half-breadth a is rho pi a^2 / 2 (half the ellipse translating
// across its a-axis in unbounded fluid), so the cut has rho pi R^2 / (2 cos^2 beta). The strips
// are spaced along the track, and a ship length L spans L cos(beta) of track, so per unit ship
// length the ASM carries cos(beta) of a cut: rho pi R^2 / (2 cos beta), 1/cos(beta) of the
// transverse section's rho pi R^2 / 2 (+0.38 % at 5 deg, +1.54 % at 10 deg). In long waves the
// heave damping follows the waterline breadth squared (Haskind: b33 -> rho omega B_wl^2), which
// gives the same 1/cos(beta). Strip theory has no term that removes this: it is the 2D flow of
// the oblique plane, which neglects d2/dxi2 = sin^2(beta) d2/dy2 of the transverse flow.
TEST(AsmObliqueCutFlow, CutOfAPrismCarriesSecantBetaOfTheSectionsHeaveAddedMass) {
  const double radius = 1.0;
  const SectionSolver section = solverFor(semiEllipse(radius), 192);
  const SectionHydrodynamics transverse = section.solveInfiniteFrequency(unitWater());
  // the section itself against rho pi R^2 / 2 (192 constant panels: the semicircle test's 48
  // panels give 0.1 %, this is 16 times finer in panel area)
  EXPECT_NEAR(transverse.added_mass(kSectionHeave, kSectionHeave) / (kPi / 2.0), 1.0, 1e-3);
  for (double beta_deg : {5.0, 10.0}) {
    const double beta = degrees(beta_deg);
    const SectionSolver cut = solverFor(semiEllipse(radius / std::cos(beta)), 192);
    const double cut_heave = cut.solveInfiniteFrequency(unitWater()).added_mass(kSectionHeave, kSectionHeave);
    // the cut against the closed form rho pi (R / cos b)^2 / 2: same discretisation error as above
    EXPECT_NEAR(cut_heave / (kPi / 2.0 / std::pow(std::cos(beta), 2)), 1.0, 1e-3) << beta_deg;
    // per unit ship length, against the transverse section: 1/cos(beta). The two discretisation
    // errors are nearly the same (same panels, a 1.5 % stretch), so the ratio is much closer than
    // either (measured: within 1e-5); 2e-4 allowed.
    const double per_ship_length = std::cos(beta) * cut_heave / transverse.added_mass(kSectionHeave, kSectionHeave);
    std::printf("beta %4.1f deg: ASM heave added mass per ship length / section's = %.5f (1/cos beta = %.5f)\n",
                beta_deg, per_ship_length, 1.0 / std::cos(beta));
    EXPECT_NEAR(per_ship_length, 1.0 / std::cos(beta), 2e-4) << beta_deg;
    EXPECT_GT(per_ship_length - 1.0, 0.9 * (1.0 / std::cos(beta) - 1.0)) << "the excess is the secant, not round-off";
  }
}

TEST(AsmObliqueCutFlow, CutOfAPrismCarriesSecantBetaOfTheSectionsLongWaveHeaveDamping) {
  const double radius = 1.0;
  const double omega = std::sqrt(0.001);  // K R = 0.001 (g = 1)
  const SectionSolver section = solverFor(semiEllipse(radius), 96);
  const double transverse = section.solve(omega, unitWater()).damping(kSectionHeave, kSectionHeave);
  // the long-wave limit b33 -> rho omega B_wl^2 of the section (Haskind with the Froude-Krylov
  // force rho g B_wl); at K R = 0.001 the correction, O(K R ln K R), is allowed for by 3 %
  EXPECT_NEAR(transverse / (omega * 4.0 * radius * radius), 1.0, 0.03);
  std::printf("section: b33 / (rho omega B_wl^2) = %.4f at K R = 0.001\n", transverse / (omega * 4.0 * radius * radius));
  for (double beta_deg : {5.0, 10.0}) {
    const double beta = degrees(beta_deg);
    const SectionSolver cut = solverFor(semiEllipse(radius / std::cos(beta)), 96);
    const double cut_damping = cut.solve(omega, unitWater()).damping(kSectionHeave, kSectionHeave);
    const double per_ship_length = std::cos(beta) * cut_damping / transverse;
    std::printf("beta %4.1f deg: ASM long-wave heave damping per ship length / section's = %.5f (1/cos beta = %.5f)\n",
                beta_deg, per_ship_length, 1.0 / std::cos(beta));
    // the long-wave corrections of the two nearly cancel in the ratio (measured: 1.2e-4 off)
    EXPECT_NEAR(per_ship_length, 1.0 / std::cos(beta), 5e-4) << beta_deg;
  }
}

// 2. Shear. Where the hull tapers, a cut's port half comes from x_p and its starboard half from
// x_s != x_p (the port side of a cut lies forward of its centre-line crossing, FORMULATION.md
// §3.5), so the cut is unsymmetrical by delta = (b_p - b_s)/2 ~ tan(beta) b db/dx even though the
// hull is symmetric. Strip theory's pressure on each half is that of the transverse section at
// its own x: for a flat section (draft -> 0) at infinite frequency the heave potential on a
// half-width c is sqrt(c^2 - y^2), so the two halves give the roll moment
// rho [b_p^3 - b_s^3] / 3 = 2 rho c^2 delta (+ O(delta^3)), c = (b_p + b_s)/2. The cut's 2D
// problem instead solves one flat plate of half-width c centred at delta: rho pi c^2 delta / 2,
// pi/4 of it. The missing 21 % of this heave-roll moment is what leaves the O(beta) ship-axis
// roll-pitch coupling in head seas at zero speed (test_asm_consistency).
TEST(AsmObliqueCutFlow, ShearedCutPutsPiOverFourOfTheTransverseHeaveRollMoment) {
  const double half_width = 1.0;
  const double draft = 0.005;  // flat: draft / breadth = 1/400
  const int panels = 400;
  for (double delta : {0.02, 0.05}) {
    const double port = half_width + delta, starboard = half_width - delta;
    const SectionSolver cut = solverFor(rectangle(starboard, port, draft), panels);
    const SectionHydrodynamics cut_heave = cut.solveInfiniteFrequency(unitWater());
    const double cut_moment = cut_heave.added_mass(kSectionRoll, kSectionHeave);
    const SectionSolver port_section = solverFor(rectangle(port, port, draft), panels);
    const SectionSolver starboard_section = solverFor(rectangle(starboard, starboard, draft), panels);
    const double transverse_moment =
        halfRollMomentOfHeave(port_section, port_section.solveInfiniteFrequency(unitWater()), +1) +
        halfRollMomentOfHeave(starboard_section, starboard_section.solveInfiniteFrequency(unitWater()), -1);
    const double c = half_width;
    std::printf("delta %.2f: cut %.5f (flat plate %.5f), transverse halves %.5f (flat plate %.5f), ratio %.4f (pi/4 %.4f)\n",
                delta, cut_moment, kPi * c * c * delta / 2.0, transverse_moment,
                (std::pow(port, 3) - std::pow(starboard, 3)) / 3.0, cut_moment / transverse_moment, kPi / 4.0);
    // each against its flat-plate closed form: the finite draft (1/400 of the breadth, whose side
    // walls carry pressure too) puts both 1.6-1.7 % above it (measured); 3 % allowed
    EXPECT_NEAR(cut_moment / (kPi * c * c * delta / 2.0), 1.0, 0.03) << delta;
    EXPECT_NEAR(transverse_moment / ((std::pow(port, 3) - std::pow(starboard, 3)) / 3.0), 1.0, 0.03) << delta;
    // and their ratio, where the draft effect nearly cancels (measured 0.785, 0.784)
    EXPECT_NEAR(cut_moment / transverse_moment, kPi / 4.0, 0.005) << delta;
  }
}
