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
  /// Value at x on the data interval i (x_i <= x <= x_i+1, no extrapolation), and the first
  /// derivative there when `derivative` is given; operator() gives bitwise the same value.
  double evaluate(std::size_t i, double x, double* derivative = nullptr) const;
  /// Largest |first derivative| over the data interval [x_i, x_i+1].
  double maxAbsDerivative(std::size_t i) const;
  /// The slope at the data point i (the Hermite data of the intervals next to it).
  double knotSlope(std::size_t i) const { return slope_[i]; }
  bool empty() const { return x_.empty(); }
  const std::vector<double>& abscissae() const { return x_; }

 private:
  std::size_t interval(double x) const;
  std::vector<double> x_, y_, slope_;
};

/// Piecewise-linear interpolation of (x, y) at xq (x strictly increasing), clamped at the ends.
double interpolateLinear(const std::vector<double>& x, const std::vector<double>& y, double xq);

}  // namespace drift_seakeeping::core
