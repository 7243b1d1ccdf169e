// Gauss-Legendre quadrature: the n-point rule on [-1, 1], exact for polynomials of degree 2n - 1,
// and its composite form over equal intervals. Used by the free-surface integrals of the
// drift correction (drift_correction.cpp) and the spectral integrals (wave_spectrum.cpp).
#pragma once

#include <functional>
#include <vector>

namespace drift_seakeeping::core {

/// Nodes (ascending, in (-1, 1)) and weights (positive, summing to 2) of a rule on [-1, 1].
struct GaussLegendreRule {
  std::vector<double> nodes, weights;
};

/// The `points`-point Gauss-Legendre rule (points >= 1): the nodes are the roots of the Legendre
/// polynomial P_n, found by Newton's method on its three-term recurrence, and the weights are
/// 2 / ((1 - x_i^2) P_n'(x_i)^2) (Abramowitz and Stegun 25.4.29).
GaussLegendreRule gaussLegendreRule(int points);

/// Integral of fn over [a, b] split into `intervals` equal intervals, each integrated by `rule`.
double integrateComposite(const std::function<double(double)>& fn, double a, double b, int intervals,
                          const GaussLegendreRule& rule);

}  // namespace drift_seakeeping::core
