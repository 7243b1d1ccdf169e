// Shape-preserving interpolation shared by the section resampling and the hull model.
#pragma once

#include <cstddef>
#include <vector>

namespace drift_seakeeping::core {

/// Monotone piecewise-cubic Hermite interpolant (Fritsch & Carlson 1980, PCHIP): C1, passes
/// through the data, creates no new extrema (monotone data stay monotone, values stay within the
/// range of their neighbours). Outside [x_front, x_back] it extrapolates linearly with the end
/// slopes. Abscissae must be strictly increasing.
class MonotoneCubic {
 public:
  MonotoneCubic() = default;
  MonotoneCubic(std::vector<double> x, std::vector<double> y);

  double operator()(double x) const;
  /// First derivative at x.
  double derivative(double x) const;
  bool empty() const { return x_.empty(); }
  const std::vector<double>& abscissae() const { return x_; }

 private:
  std::size_t interval(double x) const;
  std::vector<double> x_, y_, slope_;
};

/// Piecewise-linear interpolation of (x, y) at xq (x strictly increasing), clamped at the ends.
double interpolateLinear(const std::vector<double>& x, const std::vector<double>& y, double xq);

}  // namespace drift_seakeeping::core
