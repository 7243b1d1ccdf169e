// Checks of the viscous roll damping (Ikeda's components, fraction of critical, linearisation)
// against independent references; docs/validation/ROLL_DAMPING_VALIDATION.md lists the references and the results:
//  * Ikeda (1978) Table 1 rectangular cylinder: eddy damping B*_E from his experiments;
//  * VERES 4.02 (commercial strip theory) S-175 viscous roll damping, columns decoded in the data
//    file header: Kato friction, the bilge-keel normal-force linear term, the linearised total;
//  * an independent implementation (rolldecay-estimators, S-175 Matlab port) for the hull lift and
//    the bilge-keel normal force per metre;
//  * exact properties: the semicircle's gamma = 1, the Lewis contour reproduces B, d, S, the
//    closed-form bilge-keel pressure integrals against a direct integration over the hull
//    contour, the amplitude / frequency / speed laws of each component;
//  * the equal-energy identity by integrating the nonlinear work over a cycle, and the logarithmic
//    decrement of a 1-DOF oscillator with the fraction-of-critical damping.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <stdexcept>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/ikeda_roll_damping.hpp"
#include "drift_seakeeping/viscous_roll_damping.hpp"
#include "test_data.hpp"
#include "test_models.hpp"

using namespace drift_seakeeping::core;
using drift_seakeeping_test::dataPath;
using drift_seakeeping_test::readCsv;

namespace {

constexpr double kKnot = 1852.0 / 3600.0;  // [m/s]

// S-175 as run by VERES (s175_particulars.md section A): KG 9.55 m, so G is 0.05 m above the WL.
IkedaInput s175(double speed) {
  IkedaInput in;
  const auto table = readCsv(dataPath("s175_roll_sections.csv"));
  for (size_t r = 0; r < table.rows.size(); ++r) {
    RollDampingSection s;
    s.x = table.number(r, "x_from_AP_m");
    s.spacing = table.number(r, "spacing_m");
    s.waterline_breadth = table.number(r, "waterline_breadth_m");
    s.draft = table.number(r, "draft_m");
    s.area = table.number(r, "area_m2");
    s.bilge_keel_width = table.number(r, "bilge_keel_width_m");
    s.bilge_keel_radius = table.number(r, "bilge_keel_radius_m");
    in.sections.push_back(s);
  }
  in.length = 175.0;
  in.breadth = 25.4;
  in.draft = 9.5;
  in.block_coefficient = 0.570;
  in.midship_coefficient = 0.967;
  in.roll_axis_below_waterline = 9.5 - 9.55;  // OG < 0: G above the waterline
  in.speed = speed;
  return in;
}

// Composite Simpson rule of fn over [a, b] with an even number of intervals.
double simpson(const std::function<double(double)>& fn, double a, double b, int intervals) {
  const double h = (b - a) / intervals;
  double sum = fn(a) + fn(b);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 ? 4.0 : 2.0) * fn(a + i * h);
  return sum * h / 3.0;
}

// VERES rows at one speed [kn]: omega -> (v1, v2, v3).
struct VeresRow {
  double omega, linear, quadratic;
};
std::vector<VeresRow> veres(double speed_kn) {
  const auto table = readCsv(dataPath("s175_veres_roll_viscous_damping.csv"));
  std::vector<VeresRow> rows;
  for (size_t r = 0; r < table.rows.size(); ++r)
    if (std::fabs(table.number(r, "speed_kn") - speed_kn) < 1e-9)
      rows.push_back({table.number(r, "omega_rad_s"), table.number(r, "v1"), table.number(r, "v2")});
  return rows;
}

}  // namespace

// ---- Eddy component ------------------------------------------------------------------------------

// A semicircle rolling about its centre slips uniformly over its surface: V_max = V_mean, gamma = 1
// exactly (the grouping r_max + (2M/H) sqrt(A^2 + B^2) in [I78 A-10]; the other reading of the
// formula, (r_max + 2M/H) sqrt(A^2 + B^2), would give 0).
TEST(IkedaEddy, SemicircleAboutItsCentreHasVelocityRatioOne) {
  const LewisForm f = lewisForm(2.0, 1.0, kPi / 2.0);
  EXPECT_NEAR(f.a1, 0.0, 1e-14);
  EXPECT_NEAR(f.a3, 0.0, 1e-14);
  EXPECT_NEAR(ikedaVelocityRatio(2.0, 1.0, kPi / 2.0, 0.0), 1.0, 1e-12);
}

// Ikeda (1978), Table 1: rectangular cylinder B = 0.28 m, d = 0.112 m (sigma = 1, sharp bilge),
// length 0.8 m, rolling about O at omega_hat = 1, phi_a = 0.175 rad: experimental B*_E = 0.042, with
// B*_E = (3 pi / 8) B_E / (rho V B^2) sqrt(B / 2g). Value as quoted in rolldecay-estimators
// (tests/test_ikeda_eddy.py) from Alexandersson's digitisation (Mendeley data 10.17632/p3r9nmtvyj.1).
// Tolerance 10 %: two significant digits read off a plot, and Ikeda's empirical C_R fit itself
// scatters by about that much around his measurements.
TEST(IkedaEddy, Ikeda1978RectangularCylinder) {
  IkedaInput in;
  in.length = 0.8, in.breadth = 0.28, in.draft = 0.112;
  in.block_coefficient = 1.0, in.midship_coefficient = 1.0;
  in.roll_axis_below_waterline = 0.0, in.speed = 0.0;
  in.water.density = 1000.0;
  in.sections = {{0.4, 0.8, 0.28, 0.112, 0.28 * 0.112}};
  const double g = in.water.gravity;
  const double omega = 1.0 / std::sqrt(in.breadth / (2.0 * g));
  const double eddy = ikedaRollDamping(in, omega, 0.175).eddy;
  const double volume = 0.28 * 0.112 * 0.8;
  const double b_star = 3.0 * kPi / 8.0 * eddy / (1000.0 * volume * 0.28 * 0.28) * std::sqrt(0.28 / (2.0 * g));
  EXPECT_NEAR(b_star, 0.042, 0.1 * 0.042) << "B*_E = " << b_star;
}

// The Lewis contour must have the section's breadth, draft and area (area by the trapezoid rule on
// 20000 points along the mapped contour), and clamp sigma into Journee's bounds.
TEST(IkedaEddy, LewisFormReproducesTheSection) {
  struct Case {
    double b, d, sigma;
  };
  for (const Case c : {Case{25.4, 9.5, 0.966}, Case{14.04, 9.5, 0.461}, Case{6.14, 1.3, 0.572}, Case{3.1, 9.5, 0.92},
                       Case{8.92, 9.5, 0.277}}) {
    const LewisForm f = lewisForm(c.b, c.d, c.sigma * c.b * c.d);
    auto y = [&](double p) { return f.scale * ((1 + f.a1) * std::sin(p) - f.a3 * std::sin(3 * p)); };
    auto z = [&](double p) { return f.scale * ((1 - f.a1) * std::cos(p) + f.a3 * std::cos(3 * p)); };
    EXPECT_NEAR(2.0 * y(kPi / 2), c.b, 1e-12 * c.b);
    EXPECT_NEAR(z(0.0), c.d, 1e-12 * c.d);
    double area = 0.0;  // 2 * integral of y dz from the keel (psi = 0) to the waterline (psi = pi/2)
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double p0 = 0.5 * kPi * i / n, p1 = 0.5 * kPi * (i + 1) / n;
      area += (y(p0) + y(p1)) * (z(p0) - z(p1));
    }
    EXPECT_NEAR(area, f.area_coefficient * c.b * c.d, 1e-6 * c.b * c.d);
    const double h0 = c.b / (2 * c.d);
    const double sigma_min = 3 * kPi / 32 * (h0 <= 1 ? 2 - h0 : 2 - 1 / h0);
    EXPECT_NEAR(f.area_coefficient, std::max(c.sigma, sigma_min), 1e-12);
  }
}

// B'_E0 = (4/(3pi)) rho d^4 omega phi_a C_R: linear in omega phi_a at zero speed, and reduced by
// (0.04K)^2 / (1 + (0.04K)^2), K = omega L / U, with speed [IHT].
TEST(IkedaEddy, FrequencyAmplitudeAndSpeedLaws) {
  const IkedaInput in = s175(0.0);
  const double base = ikedaRollDamping(in, 0.35, 0.1).eddy;
  ASSERT_GT(base, 0.0);
  EXPECT_NEAR(ikedaRollDamping(in, 0.70, 0.1).eddy / base, 2.0, 1e-12);
  EXPECT_NEAR(ikedaRollDamping(in, 0.35, 0.3).eddy / base, 3.0, 1e-12);
  EXPECT_EQ(ikedaRollDamping(in, 0.35, 0.0).eddy, 0.0);
  for (double u : {2.0, 7.7, 12.0}) {
    const double k = 0.04 * 0.35 * 175.0 / u;
    EXPECT_NEAR(ikedaRollDamping(s175(u), 0.35, 0.1).eddy / base, k * k / (1 + k * k), 1e-12);
  }
}

// The precomputed C_R (withEddyCoefficients) is the same number as the one computed per call, so
// the results agree exactly; sections outside the method stay skipped.
TEST(IkedaEddy, PrecomputedCoefficientsGiveTheSameDamping) {
  IkedaInput in = s175(5.0);
  in.sections.push_back({90.0, 5.0, 25.0, 9.5, std::nan(""), 0.0, 0.0});
  const IkedaInput cached = withEddyCoefficients(in);
  ASSERT_EQ(cached.eddy_coefficients.size(), in.sections.size());
  EXPECT_FALSE(cached.eddy_coefficients.back().has_value());
  for (double omega : {0.2, 0.45, 1.1})
    for (double amplitude : {0.0, 0.05, 0.3}) {
      const RollDampingComponents direct = ikedaRollDamping(in, omega, amplitude);
      const RollDampingComponents fast = ikedaRollDamping(cached, omega, amplitude);
      EXPECT_EQ(fast.eddy, direct.eddy);
      EXPECT_EQ(fast.total(), direct.total());
      EXPECT_EQ(fast.skipped_sections, direct.skipped_sections);
    }
}

// The cache remembers the roll axis it was computed for: after a change of OG the coefficients are
// recomputed (same result as an input that never had a cache), not served stale.
TEST(IkedaEddy, ChangedRollAxisIsNotServedStaleCoefficients) {
  const IkedaInput in = s175(0.0);
  IkedaInput moved = withEddyCoefficients(in);
  moved.roll_axis_below_waterline = 2.0;  // G 2 m below the waterline instead of 0.05 m above
  IkedaInput fresh = in;
  fresh.roll_axis_below_waterline = 2.0;
  const double stale = ikedaRollDamping(withEddyCoefficients(in), 0.35, 0.1).eddy;
  const RollDampingComponents served = ikedaRollDamping(moved, 0.35, 0.1);
  const RollDampingComponents direct = ikedaRollDamping(fresh, 0.35, 0.1);
  EXPECT_EQ(served.eddy, direct.eddy);
  EXPECT_EQ(served.total(), direct.total());
  EXPECT_GT(std::fabs(served.eddy - stale), 0.01 * stale);  // the axis matters: stale C_R would show
  EXPECT_EQ(ikedaRollDamping(withEddyCoefficients(fresh), 0.35, 0.1).eddy, direct.eddy);
}

// ---- Friction and lift -----------------------------------------------------------------------

// Laminar Kato friction: B_F does not depend on phi_a (the damping moment B_F omega phi_a is
// linear in phi_a), B_F ~ omega^0.5 (moment ~ omega^1.5), times 1 + 4.1 U / (omega L) [IHT].
TEST(IkedaFriction, AmplitudeFrequencyAndSpeedLaws) {
  const IkedaInput in = s175(0.0);
  const double base = ikedaRollDamping(in, 0.35, 0.1).friction;
  EXPECT_NEAR(ikedaRollDamping(in, 0.35, 0.02).friction / base, 1.0, 1e-14);
  EXPECT_NEAR(ikedaRollDamping(in, 1.40, 0.1).friction / base, 2.0, 1e-12);
  EXPECT_NEAR(ikedaRollDamping(s175(7.7), 0.35, 0.1).friction / base, 1.0 + 4.1 * 7.7 / (0.35 * 175.0), 1e-12);
  // Kato's turbulent term 0.00814 Re^0.386, Re = r_f^2 phi_a^2 omega / nu, grows as phi_a^0.772.
  IkedaInput turbulent = in;
  turbulent.turbulent_friction = true;
  const double extra1 = ikedaRollDamping(turbulent, 0.35, 0.05).friction / base - 1.0;
  const double extra2 = ikedaRollDamping(turbulent, 0.35, 0.10).friction / base - 1.0;
  EXPECT_NEAR(extra2 / extra1, std::pow(2.0, 0.772), 1e-12);
}

// VERES's linear column v1 grows with speed exactly as Kato + Ikeda's 4.1 U/(omega L), so
// B_F0,VERES = (v1(5 kn) - v1(0)) omega L / (4.1 U). Ours must follow the same sqrt(omega) law (ratio
// constant over 0.1-3.1 rad/s within 0.5 %) and agree within 7 %: VERES's viscosity is not in its
// output (the constant ratio 0.943 found corresponds to nu = 1.34e-6 instead of our 1.19e-6 m^2/s).
TEST(IkedaFriction, MatchesVeresS175) {
  const auto zero = veres(0.0), five = veres(5.0);
  ASSERT_EQ(zero.size(), 36u);
  const double u = 5.0 * kKnot;
  const IkedaInput in = s175(0.0);
  double ratio_min = 1e9, ratio_max = 0.0;
  for (size_t i = 0; i < zero.size(); ++i) {
    const double w = zero[i].omega;
    const double veres_friction = (five[i].linear - zero[i].linear) * w * 175.0 / (4.1 * u);
    const double ratio = ikedaRollDamping(in, w, 0.1).friction / veres_friction;
    ratio_min = std::min(ratio_min, ratio), ratio_max = std::max(ratio_max, ratio);
  }
  EXPECT_LT(ratio_max / ratio_min - 1.0, 0.005);
  EXPECT_NEAR(ratio_min, 1.0, 0.07);
  EXPECT_NEAR(ratio_max, 1.0, 0.07);
}

// Hull lift [IHT] against the S-175 reference of an independent implementation (rolldecay-
// estimators tests/test_ikeda_speed_S175.py, Carl-Johan's Matlab): L 175, B 25.4, d 9.5 m, C_M 0.95,
// KG 9.52 m (OG = -0.02 m), rho 1025: B_L = 4.595742e6 U (its own tolerance 1e-3). Also linear in U.
TEST(IkedaLift, MatchesIndependentImplementationAndIsLinearInSpeed) {
  IkedaInput in;
  in.length = 175.0, in.breadth = 25.4, in.draft = 9.5;
  in.block_coefficient = 0.58, in.midship_coefficient = 0.95;
  in.roll_axis_below_waterline = -0.02;
  for (double u : {1.0, 5.0, 17.0}) {
    in.speed = u;
    EXPECT_NEAR(ikedaRollDamping(in, 0.3142, 0.0873).lift, 4595742.29457220 * u, 1e-3 * 4595742.3 * u);
  }
  in.speed = 0.0;
  EXPECT_EQ(ikedaRollDamping(in, 0.3142, 0.0873).lift, 0.0);
  in.speed = 6.0;
  EXPECT_EQ(ikedaRollDamping(in, 0.3, 0.05).lift, ikedaRollDamping(in, 0.9, 0.2).lift);
}

// ---- Bilge keels ------------------------------------------------------------------------------

// The closed-form integrals A, B [H81 eqs. 2.31-2.33] against a direct integration of the same
// pressure model over the hull contour (flat bottom, bilge circle, vertical side; lengths in d):
// B = int p+ tau over the side - int p+ tau over the bottom, p+ rising linearly from 0 at the
// waterline / centreline to 1 at the keel (45 deg on the bilge circle); A = the same with p = 1 over
// a length S0 on each side of the keel. tau = moment arm about G of the inward pressure force.
// Tolerance 2e-3: the published constants (0.414, 0.0651, 0.382, 0.0106, 0.215) have 3 digits.
TEST(IkedaBilgeKeel, PressureIntegralsMatchContourIntegration) {
  struct Case {
    double h0, m1, m2, s0;
  };
  for (const Case c : {Case{1.337, 0.454, -0.005, 0.2}, Case{1.337, 0.454, -0.005, 0.6}, Case{1.2, 0.3, 0.2, 0.5},
                       Case{1.5, 0.0, 0.0, 0.3}, Case{0.9, 0.6, -0.5, 0.1}}) {
    const double m4 = c.h0 - c.m1, arc = 0.25 * kPi * c.m1;
    const double keel_from_centreline = m4 + arc, keel_from_waterline = (1 - c.m1) + arc;
    // A point on the contour at arc length s from the centreline: (y, depth, normal y, normal z).
    auto point = [&](double s, double& y, double& z, double& ny, double& nz) {
      if (s <= m4) {
        y = s, z = 1, ny = 0, nz = 1;
      } else if (s <= m4 + 2 * arc) {
        const double t = (s - m4) / c.m1;  // angle from the downward normal
        ny = std::sin(t), nz = std::cos(t), y = m4 + c.m1 * ny, z = 1 - c.m1 + c.m1 * nz;
      } else {
        y = c.h0, z = 1 - c.m1 - (s - m4 - 2 * arc), ny = 1, nz = 0;
      }
    };
    auto tau = [&](double s) {
      double y, z, ny, nz;
      point(s, y, z, ny, nz);
      return -y * nz + (z - c.m2) * ny;  // (P - G) x (-n), z downward
    };
    const double s_keel = keel_from_centreline, s_top = m4 + 2 * arc + (1 - c.m1);
    const int n = 20000;
    const double b_side =
        simpson([&](double s) { return (s_top - s) / keel_from_waterline * tau(s); }, s_keel, s_top, n);
    const double b_bottom = simpson([&](double s) { return s / keel_from_centreline * tau(s); }, 0.0, s_keel, n);
    const double a_side = simpson(tau, s_keel, s_keel + c.s0, n);
    const double a_bottom = simpson(tau, s_keel - c.s0, s_keel, n);
    const BilgeKeelPressureIntegrals closed = bilgeKeelPressureIntegrals(c.h0, c.m1, c.m2, c.s0);
    EXPECT_NEAR(closed.positive, b_side - b_bottom, 2e-3 * std::fabs(b_side - b_bottom)) << c.h0 << " " << c.m1;
    EXPECT_NEAR(closed.negative, a_side - a_bottom, 2e-3 * std::fabs(a_side - a_bottom) + 1e-6) << c.s0;
  }
}

// Normal force per metre against the independent implementation (rolldecay-estimators
// tests/test_ikeda_speed_S175.py): B 25.4, d 9.5 m, sigma 0.95, R 3 m, b 0.4 m, OG 0.02 m (its
// sign), omega 2 pi/20, phi_a 5 deg, rho 1025: 1.384980e5 N m s per m, with its keel distance
// l = d sqrt((H0 - 0.293 R/d)^2 + (1 - OG/d - 0.293 R/d)^2). Tolerance 1e-3 (its own); f = 1.0001
// here, so this checks the constants, not the exponent of f.
TEST(IkedaBilgeKeel, NormalForceMatchesIndependentImplementation) {
  const double d = 9.5, h0 = 25.4 / (2 * d), r = 3.0 / d * (1 - std::sqrt(0.5)), og = 0.02 / d;
  const double radius = d * std::hypot(h0 - r, 1 - og - r);
  const double value = bilgeKeelNormalDampingPerLength(0.4, radius, 0.95, 2 * kPi / 20, 5 * kPi / 180, 1025.0);
  EXPECT_NEAR(value, 1.384980250651594e5, 1e-3 * 1.384980250651594e5);
}

// The normal-force component is affine in phi_a (C_D = 22.5 b/(pi r phi_a f) + 2.4) and its
// phi_a -> 0 limit is VERES's bilge-keel linear term v1(0) - B_F0,VERES (see the data file),
// which is proportional to omega. Tolerance 2 %: VERES integrates the same 7 keel sections.
TEST(IkedaBilgeKeel, NormalForceLinearTermMatchesVeresS175) {
  const IkedaInput in = s175(0.0);
  const double n0 = ikedaRollDamping(in, 0.35, 0.0).bilge_keel_normal;
  const double n1 = ikedaRollDamping(in, 0.35, 0.1).bilge_keel_normal;
  const double n2 = ikedaRollDamping(in, 0.35, 0.2).bilge_keel_normal;
  EXPECT_NEAR(n2 - 2 * n1 + n0, 0.0, 1e-9 * n2);
  const auto zero = veres(0.0), five = veres(5.0);
  for (size_t i = 0; i < zero.size(); i += 5) {
    const double w = zero[i].omega;
    const double veres_friction = (five[i].linear - zero[i].linear) * w * 175.0 / (4.1 * 5.0 * kKnot);
    const double veres_keel_linear = zero[i].linear - veres_friction;
    EXPECT_NEAR(ikedaRollDamping(in, w, 0.0).bilge_keel_normal / veres_keel_linear, 1.0, 0.02) << "omega " << w;
  }
}

// Hull pressure: finite linear limit at phi_a -> 0 (the Cp- term 22.5 b/(pi r phi_a f) times
// phi_a), continuous there, and growing faster than phi_a (S0, hence A, grows with phi_a).
TEST(IkedaBilgeKeel, HullPressureAmplitudeDependence) {
  const IkedaInput in = s175(0.0);
  const double h0 = ikedaRollDamping(in, 0.35, 0.0).bilge_keel_hull_pressure;
  EXPECT_GT(h0, 0.0);
  EXPECT_NEAR(ikedaRollDamping(in, 0.35, 1e-9).bilge_keel_hull_pressure, h0, 1e-6 * h0);
  const double h1 = ikedaRollDamping(in, 0.35, 0.1).bilge_keel_hull_pressure - h0;
  const double h2 = ikedaRollDamping(in, 0.35, 0.2).bilge_keel_hull_pressure - h0;
  EXPECT_GT(h2 / h1, 2.0);
  EXPECT_NEAR(ikedaRollDamping(in, 0.70, 0.1).bilge_keel_hull_pressure / (h1 + h0), 2.0, 1e-12);
  EXPECT_EQ(ikedaRollDamping(s175(7.7), 0.35, 0.1).bilge_keel_hull_pressure, h1 + h0);
}

// The per-length building blocks, summed over the strips with each strip's own r_b and spacing,
// give the bilge-keel components of ikedaRollDamping(); a strip outside the eddy method (sigma > 1)
// that carries a keel is counted once as skipped and keeps its keel damping.
TEST(IkedaBilgeKeel, PerLengthTermsSumToTheComponents) {
  IkedaInput in = s175(0.0);
  const double og = in.roll_axis_below_waterline, omega = 0.35, phi = 0.1, rho = in.water.density;
  double normal = 0.0, pressure = 0.0;
  for (const RollDampingSection& s : in.sections) {
    if (!(s.bilge_keel_width > 0.0)) continue;
    ASSERT_GT(s.bilge_keel_radius, 0.0);
    const double sigma = s.area / (s.waterline_breadth * s.draft);
    normal += bilgeKeelNormalDampingPerLength(s.bilge_keel_width, s.bilge_keel_radius, sigma, omega, phi, rho) *
              s.spacing;
    pressure += bilgeKeelHullPressureDampingPerLength(s.waterline_breadth, s.draft, s.area, s.bilge_keel_width,
                                                      s.bilge_keel_radius, og, omega, phi, rho) *
                s.spacing;
  }
  const RollDampingComponents c = ikedaRollDamping(in, omega, phi);
  ASSERT_GT(normal, 0.0);
  EXPECT_NEAR(c.bilge_keel_normal, normal, 1e-12 * normal);
  EXPECT_NEAR(c.bilge_keel_hull_pressure, pressure, 1e-12 * pressure);
  RollDampingSection bulb{90.0, 2.0, 10.0, 9.5, 1.05 * 10.0 * 9.5, 0.35, 6.0};  // sigma 1.05, with a keel
  in.sections.push_back(bulb);
  const RollDampingComponents more = ikedaRollDamping(in, omega, phi);
  EXPECT_EQ(more.skipped_sections, c.skipped_sections + 1);
  EXPECT_EQ(more.eddy, c.eddy);
  const double bulb_normal = bilgeKeelNormalDampingPerLength(0.35, 6.0, 1.05, omega, phi, rho) * bulb.spacing;
  EXPECT_NEAR(more.bilge_keel_normal - c.bilge_keel_normal, bulb_normal, 1e-9 * bulb_normal);
}

// ---- S-175 totals ------------------------------------------------------------------------------

// Viscous damping near roll resonance against VERES's own linearisation v1 + (8/(3pi)) omega phi_a v2
// (VERES lists no lift term, so ours is compared without lift). The component split differs by
// construction (VERES's eddy term grows as omega^2, its bilge-keel quadratic term is 34 % larger;
// table in docs), so the bound is +-25 %: it allows those documented model differences and catches
// factor-of-two errors (one keel side lost, 4/(3pi) for 8/(3pi), a missing d^2 or f).
TEST(IkedaS175, TotalNearResonanceMatchesVeres) {
  for (double kn : {0.0, 15.0}) {
    const auto rows = veres(kn);
    const IkedaInput in = s175(kn * kKnot);
    for (const VeresRow& row : rows) {
      if (row.omega < 0.3 || row.omega > 0.41) continue;
      for (double phi : {0.05, 0.1, 0.15}) {
        const RollDampingComponents c = ikedaRollDamping(in, row.omega, phi);
        const double ours = c.total() - c.lift;
        const double theirs = equivalentLinearDamping(row.linear, row.quadratic, row.omega, phi);
        EXPECT_NEAR(ours / theirs, 1.0, 0.25) << kn << " kn, omega " << row.omega << ", phi_a " << phi;
      }
    }
  }
}

// The numbers quoted in docs/validation/ROLL_DAMPING_VALIDATION.md (omega 0.35 rad/s, phi_a 0.1 rad), printed and bounded
// by their physics: the bulb sections (sigma > 1) are the only ones skipped, lift is the largest term
// at 7.7 m/s, eddy is suppressed by speed.
TEST(IkedaS175, ComponentsAtTheReportedCondition) {
  for (double u : {0.0, 7.7}) {
    const RollDampingComponents c = ikedaRollDamping(s175(u), 0.35, 0.1);
    std::cout << "S-175 omega 0.35 phi_a 0.1 U " << u << ": friction " << c.friction << " eddy " << c.eddy << " lift "
              << c.lift << " BK normal " << c.bilge_keel_normal << " BK hull pressure " << c.bilge_keel_hull_pressure
              << " total " << c.total() << " N m s/rad\n";
    EXPECT_EQ(c.skipped_sections, 2);
    EXPECT_EQ(c.bilge_keel_wave, 0.0);
    EXPECT_DOUBLE_EQ(c.total(), c.friction + c.eddy + c.lift + c.bilge_keel_normal + c.bilge_keel_hull_pressure);
    if (u > 0) {
      EXPECT_GT(c.lift, c.bilge_keel_normal + c.bilge_keel_hull_pressure);
    }
  }
}

TEST(IkedaInputChecks, BadInputsThrowAndDegenerateSectionsAreSkipped) {
  IkedaInput in = s175(0.0);
  EXPECT_THROW(ikedaRollDamping(in, 0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(ikedaRollDamping(in, -0.3, 0.1), std::invalid_argument);
  EXPECT_THROW(ikedaRollDamping(in, std::nan(""), 0.1), std::invalid_argument);
  EXPECT_THROW(ikedaRollDamping(in, 0.3, std::nan("")), std::invalid_argument);
  IkedaInput bad = in;
  bad.speed = -1.0;
  EXPECT_THROW(ikedaRollDamping(bad, 0.3, 0.1), std::invalid_argument);
  bad = in, bad.length = 0.0;
  EXPECT_THROW(ikedaRollDamping(bad, 0.3, 0.1), std::invalid_argument);
  const RollDampingComponents base = ikedaRollDamping(in, 0.35, 0.1);
  in.sections.push_back({90.0, 5.0, 25.0, 0.0, 0.0, 0.35, 14.0});  // zero draft and area
  in.sections.push_back({90.0, 5.0, 25.0, 9.5, std::nan(""), 0.0, 0.0});
  const RollDampingComponents more = ikedaRollDamping(in, 0.35, 0.1);
  EXPECT_EQ(more.skipped_sections, base.skipped_sections + 2);
  EXPECT_DOUBLE_EQ(more.total(), base.total());
  EXPECT_EQ(ikedaRollDamping(in, 0.35, -0.1).eddy, 0.0);  // amplitude <= 0 is taken as 0
}

// ---- Linearisation, fraction of critical, amplitude iteration ----------------------------------

// Equal energy per cycle: for phi = phi_a sin(omega t) the work of B1 phi' + B2 phi'|phi'| over one
// period, integrated numerically (Simpson, 20000 steps), equals that of B_eq phi' (pi B_eq omega phi_a^2).
TEST(RollLinearisation, EqualEnergyPerCycle) {
  const double b1 = 2.0e6, b2 = 5.0e8;
  for (double omega : {0.3, 0.6}) {
    for (double phi : {0.05, 0.2}) {
      auto rate = [&](double t) { return phi * omega * std::cos(omega * t); };
      const double work =
          simpson([&](double t) { return (b1 * rate(t) + b2 * rate(t) * std::fabs(rate(t))) * rate(t); }, 0.0,
                  2 * kPi / omega, 20000);
      const double b_eq = equivalentLinearDamping(b1, b2, omega, phi);
      EXPECT_NEAR(work, kPi * b_eq * omega * phi * phi, 1e-9 * work);
    }
  }
}

// A free 1-DOF oscillator (I+A) phi'' + B phi' + C phi = 0 with B from the fraction-of-critical
// model decays with the logarithmic decrement 2 pi kappa / sqrt(1 - kappa^2). Integrated by RK4
// (T/4000 steps), peaks located by parabolic interpolation; tolerance 1e-6.
TEST(RollFractionOfCritical, LogarithmicDecrementOfTheOscillator) {
  const double c44 = 2.405e8, inertia = 2.1e9;
  for (double kappa : {0.03, 0.1, 0.3}) {
    const double b = fractionOfCriticalRollDamping(kappa, c44, inertia, 0.0);
    const double period = 2 * kPi / std::sqrt(c44 / inertia), h = period / 4000;
    auto accel = [&](double phi, double rate) { return -(b * rate + c44 * phi) / inertia; };
    double phi = 1.0, rate = 0.0, prev2 = 0.0, prev1 = phi;
    std::vector<double> peaks;
    for (int step = 0; step < 20000 && peaks.size() < 3; ++step) {
      const double k1 = rate, l1 = accel(phi, rate);
      const double k2 = rate + 0.5 * h * l1, l2 = accel(phi + 0.5 * h * k1, k2);
      const double k3 = rate + 0.5 * h * l2, l3 = accel(phi + 0.5 * h * k2, k3);
      const double k4 = rate + h * l3, l4 = accel(phi + h * k3, k4);
      phi += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      rate += h / 6 * (l1 + 2 * l2 + 2 * l3 + l4);
      if (step > 1 && prev1 > prev2 && prev1 >= phi) {  // parabola through the last three samples
        const double denom = prev2 - 2 * prev1 + phi;
        const double shift = 0.5 * (prev2 - phi) / denom;
        peaks.push_back(prev1 - 0.25 * (prev2 - phi) * shift);
      }
      prev2 = prev1, prev1 = phi;
    }
    ASSERT_EQ(peaks.size(), 3u);
    const double expected = 2 * kPi * kappa / std::sqrt(1 - kappa * kappa);
    EXPECT_NEAR(std::log(peaks[0] / peaks[1]), expected, 1e-6);
    EXPECT_NEAR(std::log(peaks[1] / peaks[2]), expected, 1e-6);
  }
  // viscous part = total - wave damping, never negative
  const double total = fractionOfCriticalRollDamping(0.05, c44, inertia, 0.0);
  EXPECT_NEAR(fractionOfCriticalRollDamping(0.05, c44, inertia, 0.3 * total), 0.7 * total, 1e-9 * total);
  EXPECT_EQ(fractionOfCriticalRollDamping(0.05, c44, inertia, 2.0 * total), 0.0);
  EXPECT_THROW(fractionOfCriticalRollDamping(1.0, c44, inertia, 0.0), std::invalid_argument);
  EXPECT_THROW(fractionOfCriticalRollDamping(0.05, -c44, inertia, 0.0), std::invalid_argument);
}

// At resonance a 1-DOF roller with B1 + B2 quadratic damping has phi_a = M / (omega B_eq(phi_a)), a
// quadratic equation with the closed-form root below; also without linear damping (B1 = 0, where
// the response at phi_a = 0 is infinite and the solver must bracket by expansion).
TEST(RollAmplitudeIteration, ResonantOscillatorWithQuadraticDamping) {
  const double omega = 0.35, moment = 3.0e6;
  for (double b1 : {0.0, 2.0e6}) {
    const double b2 = 4.0e8;
    auto damping = [&](double phi) { return equivalentLinearDamping(b1, b2, omega, phi); };
    auto amplitude = [&](double b) { return b > 0 ? moment / (omega * b) : std::numeric_limits<double>::infinity(); };
    const RollAmplitudeSolution s = solveRollAmplitude(damping, amplitude);
    const double qa = 8.0 / (3 * kPi) * omega * omega * b2, qb = b1 * omega;
    const double exact = (-qb + std::sqrt(qb * qb + 4 * qa * moment)) / (2 * qa);
    EXPECT_TRUE(s.converged);
    EXPECT_NEAR(s.roll_amplitude, exact, 1e-6 * exact);
    EXPECT_NEAR(s.damping, damping(exact), 1e-5 * damping(exact));
    EXPECT_LT(s.iterations, 80);
  }
}

// When the iteration runs out of its evaluation budget, solveRollAmplitude() says so
// (converged false) and still returns the damping at its last estimate; the model's
// solveWithEquivalentRollDamping() passes this on as roll_damping_not_converged. Two ways to run
// out: a response that is unbounded whatever the damping (the bracket never closes: 200 doublings
// of the amplitude), and a budget too small for an ordinary problem.
TEST(RollAmplitudeIteration, ReportsAnExhaustedBudget) {
  const double omega = 0.35, moment = 3.0e6, b2 = 4.0e8;
  auto damping = [&](double phi) { return equivalentLinearDamping(2.0e6, b2, omega, phi); };
  const RollAmplitudeSolution unbounded =
      solveRollAmplitude(damping, [](double) { return std::numeric_limits<double>::infinity(); });
  EXPECT_FALSE(unbounded.converged);
  EXPECT_EQ(unbounded.iterations, 200);
  EXPECT_EQ(unbounded.damping, damping(unbounded.roll_amplitude));
  auto amplitude = [&](double b) { return moment / (omega * b); };
  const RollAmplitudeSolution cut_short = solveRollAmplitude(damping, amplitude, 1e-6, 3);
  EXPECT_FALSE(cut_short.converged);
  EXPECT_EQ(cut_short.damping, damping(cut_short.roll_amplitude));
  EXPECT_TRUE(solveRollAmplitude(damping, amplitude).converged);
}

// solveWithEquivalentRollDamping() takes the equations of one frequency as data and returns the
// motions, the damping and the convergence of its amplitude iteration in one call:
// the motions are those of the equations at the damping returned, bit for bit, and the damping
// is self-consistent (Ikeda's at the roll amplitude it gives, checked through a fixed
// roll_amplitude). The fraction-of-critical model solves once with the linear damping given.
namespace {

TEST(ViscousRollDamping, SolveReturnsMotionsDampingAndConvergence) {
  SeakeepingModel& model = drift_seakeeping_test::s175();  // model.formulation.roll_damping.model: ikeda
  ASSERT_EQ(model.options().roll_damping.model, RollDampingModel::kIkeda);
  const StripSet strips = model.strips(StripMethod::kStrip, 0.0);
  const ViscousRollDamping damping(model.description(), model.options().roll_damping, model.hydrostatics(), strips);
  MotionEquations equations;  // mass and restoring only, no wave damping; a roll moment
  equations.mass = model.hydrostatics().mass_matrix;
  equations.restoring = model.hydrostatics().restoring;
  equations.encounter_frequency = 0.3;
  equations.force(kMotionRoll) = 0.05 * model.hydrostatics().restoring(kRoll, kRoll);  // 0.05 rad of static heel
  const RollDampedMotions ikeda = damping.solveWithEquivalentRollDamping(equations, 0.0, 5.0);
  EXPECT_TRUE(ikeda.converged);
  EXPECT_GT(ikeda.damping, 0.0);
  EXPECT_EQ(ikeda.motions, solveMotions(equations, ikeda.damping));
  // the same damping at the amplitude found, given as the fixed roll_amplitude (1 m waves):
  // within the iteration's relative tolerance 1e-6 on the amplitude
  RollDampingOptions fixed = model.options().roll_damping;
  fixed.roll_amplitude = std::abs(ikeda.motions(kMotionRoll));
  const RollDampedMotions at_fixed = ViscousRollDamping(model.description(), fixed, model.hydrostatics(), strips)
                                         .solveWithEquivalentRollDamping(equations, 0.0, 5.0);
  EXPECT_TRUE(at_fixed.converged);
  EXPECT_NEAR(at_fixed.damping, ikeda.damping, 1e-5 * ikeda.damping);
  // fraction_of_critical: one solve at the linear damping
  RollDampingOptions fraction = model.options().roll_damping;
  fraction.model = RollDampingModel::kFractionOfCritical;
  const RollDampedMotions linear = ViscousRollDamping(model.description(), fraction, model.hydrostatics(), strips)
                                       .solveWithEquivalentRollDamping(equations, 1.5e8, 5.0);
  EXPECT_TRUE(linear.converged);
  EXPECT_EQ(linear.damping, 1.5e8);
  EXPECT_EQ(linear.motions, solveMotions(equations, 1.5e8));
  // the model's results carry the flag; the S-175 converges everywhere here
  ShipCondition condition;
  condition.speed = 5.0;
  for (const FrequencyMotions& f : model.motions(StripMethod::kStrip, condition, {0.3, 0.5, 0.7}).frequencies)
    EXPECT_FALSE(f.roll_damping_not_converged) << f.omega;
}

}  // namespace
