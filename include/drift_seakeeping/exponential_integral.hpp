// Complex exponential integral for the deep-water free-surface Green function (FORMULATION.md §2.2).
//
// The wave part of the Green function is written with
//     f(Z) = exp(-Z) E1(-Z),   Z = K (Y + i|X|),   Re Z >= 0, Im Z >= 0,
// where E1 is the exponential integral. -Z lies in the closed third quadrant; on the positive
// real Z axis (|X| = 0, the branch cut of E1) f is taken as the limit from Im Z > 0, so f is
// continuous on the whole closed first quadrant (and the Green function's panel integrals may
// use its antiderivative there).
//
// Evaluation (relative error below 1e-13 against mpmath over |Z| in [1e-4, 160], see
// test/core/test_exponential_integral.cpp):
//   |Z| <= 4        power series E1(u) = -gamma - ln u - sum (-u)^n/(n n!), u = -Z;
//   4 < |Z| <= 40   Taylor expansion about the nearest node of a 0.5-spaced grid, with the
//                   coefficients generated from f' = -f - 1/Z (only f is tabulated, computed
//                   once with the FORMULATION.md §2.2 branches: series, continued fraction for
//                   |Im u| > 5, asymptotic series);
//   |Z| > 40        asymptotic series sum (-1)^n n!/u^(n+1), stopped at the smallest term
//                   (the Stokes term pi e^u is below 1e-17).
#pragma once

#include <cmath>
#include <complex>

namespace drift_seakeeping::core {

/// f(Z), ln Z and exp(-Z) at one point, computed together because the panel integrals of the
/// Green function need all three.
struct WaveFunctionTerms {
  std::complex<double> f;             ///< f(Z) = exp(-Z) E1(-Z)
  std::complex<double> f_plus_log;    ///< f(Z) + ln Z, regular at Z = 0 (-> -gamma + i pi)
  std::complex<double> exp_minus_z;   ///< exp(-Z)
};

/// ln Z for Z != 0 in the closed first quadrant (every Z of the wave terms), as ln|Z|^2 / 2 +
/// i arg Z: the principal value of std::log without its hypot and branch-cut handling.
inline std::complex<double> logFirstQuadrant(std::complex<double> z) {
  return {0.5 * std::log(std::norm(z)), std::atan2(z.imag(), z.real())};
}

/// Evaluates f(Z) = exp(-Z) E1(-Z) with f + ln Z and exp(-Z), for Re Z >= 0 and Im Z >= 0, Z != 0
/// (Z = 0 gives f = inf but a finite f_plus_log).
WaveFunctionTerms waveFunctionTerms(std::complex<double> z);

/// The same when ln Z and exp(-Z) are already known (the section solver caches ln Z per point
/// pair and builds exp(-Z) from per-point factors, which saves the transcendental calls).
WaveFunctionTerms waveFunctionTermsGiven(std::complex<double> z, std::complex<double> log_z,
                                         std::complex<double> exp_minus_z);

/// exp(u) E1(u) for Re u <= 0, Im u <= 0 (the closed third quadrant; on the negative real axis
/// the limit from Im u < 0). This is the function validated against mpmath.
std::complex<double> scaledExponentialIntegralThirdQuadrant(std::complex<double> u);

}  // namespace drift_seakeeping::core
