// Deep-water pulsating-source Green function in a section plane and its panel integrals
// (FORMULATION.md §2.2-2.3), in the section axes of conventions.hpp: y horizontal, z up, fluid z < 0.
//
// For a field point P = (y, z) and a source point Q = (eta, zeta), both in z <= 0,
//   G(P;Q) = ln r - ln r1 - 2 Re f(Z) + 2 pi i exp(-Z),
//   r = |P - Q|, r1 = |P - Q'| with Q' = (eta, -zeta) the mirror image in the free surface,
//   Z = K (Y + i|X|), X = y - eta, Y = -(z + zeta) >= 0, f(Z) = exp(-Z) E1(-Z).
// G satisfies G_z - K G = 0 on z = 0 (z up), decays with depth and behaves like
// 2 pi i exp(K(z+zeta)) exp(-iK|X|) far away: outgoing waves for the time factor exp(+i omega t).
// K = omega^2/g [1/m] is the wave number of the 2D problem.
//
// Panel integrals (straight panel A -> B, unit tangent t, normal n = (t_z, -t_y)):
//   * the Rankine parts ln r and ln r1 and their normal derivatives in closed form;
//   * the wave part exactly through the antiderivative of f: along a straight panel on which
//     sgn X = s is constant, dZ/ds = -K (t_z + i s t_y), and because df/dZ = -f - 1/Z,
//         int f ds        = (t_z - i s t_y) [f + ln Z]_A^B / K,
//         int exp(-Z) ds  = (t_z - i s t_y) [exp(-Z)]_A^B / K,
//         int d/dn_Q (-2 Re f + 2 pi i exp(-Z)) ds = 2 s Im[f]_A^B - 2 pi s [exp(-Z)]_A^B,
//     (the last from dZ/dn_Q / (dZ/ds) = i s, Cauchy-Riemann). A panel that passes under or over
//     P (X changes sign) is split there. No quadrature, no tabulation: the only transcendental
//     work is one f(Z) per panel vertex and field point.
#pragma once

#include <complex>

#include <Eigen/Core>

#include "drift_seakeeping/exponential_integral.hpp"

namespace drift_seakeeping::core {

/// Value and normal derivative (with respect to the source point, along the panel normal) of a
/// kernel integrated over one panel.
struct PanelIntegral {
  std::complex<double> value{0.0, 0.0};
  std::complex<double> normal_derivative{0.0, 0.0};
};

/// Integrals over the straight panel A -> B of ln|P - Q| and d/dn_Q ln|P - Q| ds [m, -].
/// `self` marks P as the panel's own midpoint: the principal value of the normal derivative is 0.
struct LogPanelIntegral {
  double log_distance = 0.0;
  double normal_derivative = 0.0;
};
LogPanelIntegral logPanelIntegral(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                  const Eigen::Vector2d& b, bool self);

/// Terms of f at Z(P, Q) = K (-(z_P + z_Q) + i |y_P - y_Q|).
WaveFunctionTerms waveTermsBetween(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double wavenumber);

/// Wave part G_w = -2 Re f(Z) + 2 pi i exp(-Z) and its normal derivative integrated over panel
/// A -> B, from the terms already evaluated at the two panel ends (the panel is split, with one
/// more evaluation, where it crosses the vertical through P).
PanelIntegral wavePanelIntegral(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                const WaveFunctionTerms& at_a, const WaveFunctionTerms& at_b, double wavenumber);

/// Full free-surface Green function integrated over panel A -> B (Rankine + image + wave parts).
PanelIntegral greenPanelIntegral(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                 double wavenumber, bool self);

/// Infinite-frequency (phi = 0 on z = 0) Green function ln r - ln r1 integrated over a panel.
PanelIntegral infiniteFrequencyPanelIntegral(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                             const Eigen::Vector2d& b, bool self);

/// Point value G(P;Q) (used for checks and far-field evaluation).
std::complex<double> greenFunction(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double wavenumber);

/// Derivative of G(P;Q) with respect to Q along the unit vector n (pointwise, Q != P).
std::complex<double> greenFunctionNormalDerivative(const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                                                   const Eigen::Vector2d& n, double wavenumber);

}  // namespace drift_seakeeping::core
