// Gauss-Legendre quadrature (see quadrature.hpp).
#include "drift_seakeeping/quadrature.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping::core {

GaussLegendreRule gaussLegendreRule(int n) {
  if (n < 1) throw std::invalid_argument("Gauss-Legendre rule: at least 1 point, got " + std::to_string(n));
  GaussLegendreRule rule;
  rule.nodes.resize(n);
  rule.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    double x = -std::cos(kPi * (i + 0.75) / (n + 0.5)), derivative = 1.0;  // ascending start values
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;  // P_{k-1}(x), P_k(x)
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);  // P_n'(x)
      const double dx = p1 / derivative;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    rule.nodes[i] = x;
    rule.weights[i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
  return rule;
}

double integrateComposite(const std::function<double(double)>& fn, double a, double b, int intervals,
                          const GaussLegendreRule& rule) {
  const double h = (b - a) / intervals;
  double sum = 0.0;
  for (int i = 0; i < intervals; ++i) {
    const double mid = a + (i + 0.5) * h;
    for (size_t j = 0; j < rule.nodes.size(); ++j) sum += rule.weights[j] * fn(mid + 0.5 * h * rule.nodes[j]);
  }
  return 0.5 * h * sum;
}

}  // namespace drift_seakeeping::core
