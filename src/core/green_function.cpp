// Free-surface Green function and its panel integrals; formulas in green_function.hpp.
#include "drift_seakeeping/green_function.hpp"

#include <cmath>

#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping::core {
namespace {

using cd = std::complex<double>;
using Eigen::Vector2d;

inline Vector2d mirrorInFreeSurface(const Vector2d& p) { return {p.x(), -p.y()}; }

// Wave-part integral over a piece of a panel on which sgn(X) = s is constant.
PanelIntegral waveSubPanel(const Vector2d& tangent, double s, const WaveFunctionTerms& at_a,
                           const WaveFunctionTerms& at_b, double wavenumber) {
  const cd weight(tangent.y(), -s * tangent.x());  // t_z - i s t_y (vectors hold (y, z))
  const cd delta_f_plus_log = at_b.f_plus_log - at_a.f_plus_log;
  const cd delta_exp = at_b.exp_minus_z - at_a.exp_minus_z;
  PanelIntegral out;
  out.value = (-2.0 * (weight * delta_f_plus_log).real() + cd(0.0, 2.0 * kPi) * weight * delta_exp) / wavenumber;
  out.normal_derivative = 2.0 * s * (at_b.f - at_a.f).imag() - 2.0 * kPi * s * delta_exp;
  return out;
}

}  // namespace

LogPanelIntegral logPanelIntegral(const Vector2d& p, const Vector2d& a, const Vector2d& b, bool self) {
  const Vector2d edge = b - a;
  const double length = edge.norm();
  const Vector2d t = edge / length;
  const Vector2d n(t.y(), -t.x());
  const Vector2d ap = p - a;
  const double xi = ap.dot(t);
  const double eta = ap.dot(n);
  const double u1 = -xi;
  const double u2 = length - xi;
  // angle subtended: atan(u2/eta) - atan(u1/eta), valid for either sign of eta
  const double subtended = self ? 0.0 : std::atan2(eta * (u2 - u1), eta * eta + u1 * u2);
  auto primitive = [eta](double u) {
    const double q = u * u + eta * eta;
    return (q > 0.0 ? 0.5 * u * std::log(q) : 0.0) - u;
  };
  LogPanelIntegral out;
  out.log_distance = primitive(u2) - primitive(u1) + eta * subtended;
  out.normal_derivative = -subtended;
  return out;
}

WaveFunctionTerms waveTermsBetween(const Vector2d& p, const Vector2d& q, double wavenumber) {
  return waveFunctionTerms(cd(-wavenumber * (p.y() + q.y()), wavenumber * std::abs(p.x() - q.x())));
}

PanelIntegral wavePanelIntegral(const Vector2d& p, const Vector2d& a, const Vector2d& b,
                                const WaveFunctionTerms& at_a, const WaveFunctionTerms& at_b,
                                double wavenumber) {
  const Vector2d tangent = (b - a).normalized();
  const double x_a = p.x() - a.x();
  const double x_b = p.x() - b.x();
  if (x_a * x_b < 0.0) {  // the panel passes under (or over) P: split where X = 0
    const double lambda = x_a / (x_a - x_b);
    const Vector2d crossing = a + lambda * (b - a);
    const WaveFunctionTerms at_crossing = waveTermsBetween(p, Vector2d(p.x(), crossing.y()), wavenumber);
    PanelIntegral first = waveSubPanel(tangent, x_a > 0.0 ? 1.0 : -1.0, at_a, at_crossing, wavenumber);
    const PanelIntegral second = waveSubPanel(tangent, x_b > 0.0 ? 1.0 : -1.0, at_crossing, at_b, wavenumber);
    first.value += second.value;
    first.normal_derivative += second.normal_derivative;
    return first;
  }
  const double s = (x_a + x_b) < 0.0 ? -1.0 : 1.0;  // on a vertical panel through P s is irrelevant
  return waveSubPanel(tangent, s, at_a, at_b, wavenumber);
}

PanelIntegral infiniteFrequencyPanelIntegral(const Vector2d& p, const Vector2d& a, const Vector2d& b,
                                             bool self) {
  const LogPanelIntegral direct = logPanelIntegral(p, a, b, self);
  const LogPanelIntegral image = logPanelIntegral(mirrorInFreeSurface(p), a, b, false);
  PanelIntegral out;
  out.value = direct.log_distance - image.log_distance;
  out.normal_derivative = direct.normal_derivative - image.normal_derivative;
  return out;
}

PanelIntegral greenPanelIntegral(const Vector2d& p, const Vector2d& a, const Vector2d& b, double wavenumber,
                                 bool self) {
  PanelIntegral out = infiniteFrequencyPanelIntegral(p, a, b, self);
  const PanelIntegral wave =
      wavePanelIntegral(p, a, b, waveTermsBetween(p, a, wavenumber), waveTermsBetween(p, b, wavenumber), wavenumber);
  out.value += wave.value;
  out.normal_derivative += wave.normal_derivative;
  return out;
}

std::complex<double> greenFunction(const Vector2d& p, const Vector2d& q, double wavenumber) {
  const double r = (p - q).norm();
  const double r1 = (p - mirrorInFreeSurface(q)).norm();
  const WaveFunctionTerms terms = waveTermsBetween(p, q, wavenumber);
  return std::log(r) - std::log(r1) - 2.0 * terms.f.real() + cd(0.0, 2.0 * kPi) * terms.exp_minus_z;
}

std::complex<double> greenFunctionNormalDerivative(const Vector2d& p, const Vector2d& q, const Vector2d& n,
                                                   double wavenumber) {
  const Vector2d from_p = q - p;
  const Vector2d from_image = q - mirrorInFreeSurface(p);
  const double rankine = from_p.dot(n) / from_p.squaredNorm() - from_image.dot(n) / from_image.squaredNorm();
  const double s = (p.x() - q.x()) < 0.0 ? -1.0 : 1.0;
  const cd z(-wavenumber * (p.y() + q.y()), wavenumber * std::abs(p.x() - q.x()));
  const WaveFunctionTerms terms = waveFunctionTerms(z);
  const cd dz_dn = wavenumber * cd(-n.y(), -s * n.x());
  const cd df_dz = -terms.f - 1.0 / z;
  return rankine - 2.0 * (df_dz * dz_dn).real() - cd(0.0, 2.0 * kPi) * terms.exp_minus_z * dz_dn;
}

}  // namespace drift_seakeeping::core
