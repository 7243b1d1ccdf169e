// Shape-preserving interpolation (see interpolation.hpp).
#include "drift_seakeeping/interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace drift_seakeeping::core {

MonotoneCubic::MonotoneCubic(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  const size_t n = x_.size();
  if (n < 2 || y_.size() != n) throw std::invalid_argument("MonotoneCubic: need at least two (x, y) pairs");
  for (size_t i = 1; i < n; ++i)
    if (!(x_[i] > x_[i - 1])) throw std::invalid_argument("MonotoneCubic: abscissae must increase strictly");
  std::vector<double> h(n - 1), delta(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    delta[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  slope_.assign(n, 0.0);
  if (n == 2) {
    slope_[0] = slope_[1] = delta[0];
    return;
  }
  // interior slopes: weighted harmonic mean where the secants agree in sign (Fritsch-Butland form)
  for (size_t i = 1; i + 1 < n; ++i) {
    if (delta[i - 1] * delta[i] > 0.0) {
      const double w1 = 2.0 * h[i] + h[i - 1];
      const double w2 = h[i] + 2.0 * h[i - 1];
      slope_[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
    }
  }
  // end slopes: shape-preserving three-point formula (as in MATLAB/SciPy pchip)
  auto end_slope = [](double h0, double h1, double d0, double d1) {
    double d = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (d * d0 <= 0.0) {
      d = 0.0;
    } else if (d0 * d1 <= 0.0 && std::abs(d) > std::abs(3.0 * d0)) {
      d = 3.0 * d0;
    }
    return d;
  };
  slope_[0] = end_slope(h[0], h[1], delta[0], delta[1]);
  slope_[n - 1] = end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
}

size_t MonotoneCubic::interval(double x) const {
  if (x <= x_.front()) return 0;
  if (x >= x_.back()) return x_.size() - 2;
  return static_cast<size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
}

double MonotoneCubic::operator()(double x) const {
  if (x <= x_.front()) return y_.front() + slope_.front() * (x - x_.front());
  if (x >= x_.back()) return y_.back() + slope_.back() * (x - x_.back());
  return evaluate(interval(x), x);
}

double MonotoneCubic::evaluate(std::size_t i, double x, double* derivative) const {
  const double h = x_[i + 1] - x_[i];
  const double t = (x - x_[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  if (derivative)
    *derivative = (6 * t2 - 6 * t) / h * y_[i] + (3 * t2 - 4 * t + 1) * slope_[i] + (-6 * t2 + 6 * t) / h * y_[i + 1] +
                  (3 * t2 - 2 * t) * slope_[i + 1];
  return (2 * t3 - 3 * t2 + 1) * y_[i] + (t3 - 2 * t2 + t) * h * slope_[i] + (-2 * t3 + 3 * t2) * y_[i + 1] +
         (t3 - t2) * h * slope_[i + 1];
}

double MonotoneCubic::derivative(double x) const {
  if (x <= x_.front()) return slope_.front();
  if (x >= x_.back()) return slope_.back();
  double d = 0.0;
  evaluate(interval(x), x, &d);
  return d;
}

double MonotoneCubic::maxAbsDerivative(std::size_t i) const {
  // the derivative on the interval is the quadratic p(t) = a t^2 + b t + d_i, t in [0, 1]
  const double delta = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
  const double a = -6.0 * delta + 3.0 * slope_[i] + 3.0 * slope_[i + 1];
  const double b = 6.0 * delta - 4.0 * slope_[i] - 2.0 * slope_[i + 1];
  double largest = std::max(std::abs(slope_[i]), std::abs(slope_[i + 1]));
  if (a != 0.0) {
    const double t = -b / (2.0 * a);
    if (t > 0.0 && t < 1.0) largest = std::max(largest, std::abs((a * t + b) * t + slope_[i]));
  }
  return largest;
}

double interpolateLinear(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (xq <= x.front()) return y.front();
  if (xq >= x.back()) return y.back();
  const size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), xq) - x.begin()) - 1;
  const double t = (xq - x[i]) / (x[i + 1] - x[i]);
  return y[i] + t * (y[i + 1] - y[i]);
}

}  // namespace drift_seakeeping::core
