// Complex exponential integral, see exponential_integral.hpp for the branches and accuracy.
#include "drift_seakeeping/exponential_integral.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping::core {
namespace {

using cd = std::complex<double>;

constexpr double kAsymptoticRadius = 40.0;      // |u| beyond which the asymptotic series is used
constexpr double kContinuedFractionImag = 5.0;  // |Im u| beyond which the continued fraction is used
constexpr int kMaxTerms = 400;

// 1/n for n = 0..kMaxTerms (index 0 unused): divisions are the slowest part of the series loops.
// Built at compile time, so no static-initialisation order can see it empty.
struct Reciprocals {
  double value[kMaxTerms + 2];
  constexpr Reciprocals() : value() {
    for (int n = 1; n < kMaxTerms + 2; ++n) value[n] = 1.0 / n;
  }
};
constexpr Reciprocals kReciprocal;

// exp(-Z) without the overhead of std::exp's general branch handling.
inline cd expMinus(cd z) {
  const double scale = std::exp(-z.real());
  return {scale * std::cos(z.imag()), -scale * std::sin(z.imag())};
}


// Asymptotic series of g(u) = e^u E1(u) ~ sum_n (-1)^n n! / u^(n+1), u = -Z, for |u| > 40, summed
// by Horner's rule in 1/u to a fixed degree N chosen from |u|: the smallest N with N!/|u|^N below
// 1e-17 (the relative size of the first term left out), or the smallest term of the divergent
// series where that is not reached (|u| < 45: N = 39, 7e-17).
cd asymptoticSeries(cd u) {
  static const struct Coefficients {
    double c[40];  // (-1)^n n!
    Coefficients() {
      double factorial = 1.0;
      for (int n = 0; n < 40; ++n) {
        if (n > 0) factorial *= n;
        c[n] = n % 2 == 0 ? factorial : -factorial;
      }
    }
  } coefficients;
  const double radius = std::abs(u);
  const int degree = radius < 45.0 ? 39 : radius < 50.0 ? 30 : radius < 60.0 ? 25 : radius < 70.0 ? 20
                   : radius < 80.0 ? 18 : radius < 100.0 ? 16 : radius < 130.0 ? 14 : radius < 170.0 ? 13
                   : radius < 250.0 ? 12 : radius < 400.0 ? 10 : radius < 1000.0 ? 9 : 7;
  const double scale = 1.0 / (radius * radius);
  const double wr = u.real() * scale, wi = -u.imag() * scale;  // 1/u
  double sr = coefficients.c[degree], si = 0.0;
  for (int n = degree - 1; n >= 0; --n) {  // s = s / u + c_n
    const double t = sr * wr - si * wi + coefficients.c[n];
    si = sr * wi + si * wr;
    sr = t;
  }
  return {sr * wr - si * wi, sr * wi + si * wr};  // sum_n c_n / u^(n+1)
}

// Continued fraction g(u) = 1/(u+1- 1/(u+3- 4/(u+5- ...))) by the modified Lentz method
// (Numerical Recipes 3rd ed., section 6.3); converges well away from the negative real axis.
cd continuedFraction(cd u) {
  constexpr double tiny = 1e-300;
  cd b = u + 1.0;
  cd c = 1.0 / tiny;
  cd d = 1.0 / b;
  cd h = d;
  for (int n = 1; n < kMaxTerms; ++n) {
    const double an = -static_cast<double>(n) * n;
    b += 2.0;
    d = 1.0 / (an * d + b);
    c = b + an / c;
    const cd delta = c * d;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return h;
}

// Power series: with S = sum_{n>=1} Z^n/(n n!) and ln(-Z) = ln Z - i pi (lower side of the cut),
//   f(Z) = e^{-Z} (-gamma - ln Z + i pi - S),
//   f(Z) + ln Z = -e^{-Z} (gamma + S - i pi) + (1 - e^{-Z}) ln Z.
// Real arithmetic in the loop: this is the hot path of the section solver.
WaveFunctionTerms powerSeries(cd z, cd log_z, cd exp_minus_z) {
  // S = Z P(Z) with P(Z) = sum_{m>=0} c_{m+1} Z^m, c_n = 1/(n n!), evaluated to a fixed degree
  // chosen from |Z| (truncation error < 1e-17 |Z|, table below) as two interleaved Horner chains
  // in Z^2 (even and odd coefficients), which halves the dependency chain of the loop.
  static const struct Coefficients {
    double c[34];
    Coefficients() {
      double factorial = 1.0;
      c[0] = 0.0;
      for (int n = 1; n < 34; ++n) {
        factorial *= n;
        c[n] = 1.0 / (n * factorial);
      }
    }
  } coefficients;
  const double zr = z.real(), zi = z.imag();
  const double abs2 = zr * zr + zi * zi;
  // degree N with |Z|^(N+1) / ((N+1)(N+1)!) < 1e-17 at the upper edge of each |Z| band
  const int degree = abs2 <= 0.0625 ? 12 : abs2 <= 0.25 ? 14 : abs2 <= 1.0 ? 17 : abs2 <= 2.25 ? 20
                   : abs2 <= 4.0 ? 23 : abs2 <= 6.25 ? 25 : abs2 <= 9.0 ? 27 : abs2 <= 12.25 ? 29 : 31;
  const double wr = zr * zr - zi * zi, wi = 2.0 * zr * zi;  // Z^2
  // P = E(Z^2) + Z O(Z^2): E holds c_1, c_3, c_5, ...; O holds c_2, c_4, ...
  int top_odd = degree % 2 == 1 ? degree : degree - 1;   // highest odd n <= degree
  int top_even = degree % 2 == 0 ? degree : degree - 1;  // highest even n <= degree
  double er = coefficients.c[top_odd], ei = 0.0, orr = coefficients.c[top_even], oi = 0.0;
  for (int n = top_odd - 2; n >= 1; n -= 2) {
    const double t = er * wr - ei * wi;
    ei = er * wi + ei * wr;
    er = t + coefficients.c[n];
  }
  for (int n = top_even - 2; n >= 2; n -= 2) {
    const double t = orr * wr - oi * wi;
    oi = orr * wi + oi * wr;
    orr = t + coefficients.c[n];
  }
  const double pr = er + (zr * orr - zi * oi), pi = ei + (zr * oi + zi * orr);
  const double sr = zr * pr - zi * pi, si = zr * pi + zi * pr;
  WaveFunctionTerms out;
  out.exp_minus_z = exp_minus_z;
  const cd constant_part(kEulerGamma + sr, si - kPi);
  if (abs2 == 0.0) {
    out.f = cd(std::numeric_limits<double>::infinity(), 0.0);
    out.f_plus_log = -constant_part;
    return out;
  }
  // 1 - e^{-Z}, accurate for small Z
  const cd one_minus_exp = abs2 < 1e-6 ? z * (1.0 - z * (0.5 - z / 6.0)) : cd(1.0) - out.exp_minus_z;
  out.f = out.exp_minus_z * (-constant_part - log_z);
  out.f_plus_log = -out.exp_minus_z * constant_part + one_minus_exp * log_z;
  return out;
}

// f by the power series summed until the terms fall below 1e-17 of the sum (any |Z|; up to
// ~110 terms at |Z| = 40 near the real axis). Only used to fill the Taylor table.
cd adaptivePowerSeries(cd z) {
  cd term = 1.0, sum = 0.0;
  for (int n = 1; n < kMaxTerms; ++n) {
    term *= z * kReciprocal.value[n];
    const cd contribution = term * kReciprocal.value[n];
    sum += contribution;
    if (n * n > std::norm(z) && std::norm(contribution) < 1e-34 * std::norm(sum)) break;
  }
  return expMinus(z) * (-kEulerGamma - logFirstQuadrant(z) + cd(0.0, kPi) - sum);
}

// The branch selection of FORMULATION.md §2.2 (accurate, slower); fills the Taylor table below.
cd accurateF(cd z) {
  const cd u = -z;
  const double radius = std::abs(u);
  if (radius > kAsymptoticRadius) return asymptoticSeries(u);
  if (std::abs(u.imag()) > kContinuedFractionImag) return continuedFraction(u);
  return adaptivePowerSeries(z);
}

// Taylor expansion of f about the nearest node Z0 of a grid with spacing h = 0.5 over
// [0, 40] x [0, 40], used for 4 < |Z| <= 40 where the series and continued fraction need up to
// ~100 terms. From f' = -f - 1/Z the Taylor coefficients a_n = f^(n)(Z0)/n! obey
//   a_{n+1} = -(a_n + (-1)^n Z0^-(n+1)) / (n + 1),
// so only f(Z0) needs the accurate evaluation. With |Z - Z0| <= h/sqrt(2) and |Z0| > 3.6 the terms
// fall at least as fast as 0.1^n: 16 terms give full double precision (checked against mpmath in
// the tests), 11 beyond |Z0| = 10. The coefficients a_0..a_16 of every node are computed once
// (1.8 MB) and the polynomial in Z - Z0 is evaluated by Horner's rule: a third of the arithmetic
// of running the recurrence in every evaluation.
class TaylorTable {
 public:
  static constexpr double kStep = 0.5;
  static constexpr int kNodes = 81;  // 0 .. 40 in steps of 0.5
  static constexpr double kSmallRadius = 4.0;
  static constexpr int kTerms = 16;  // highest power kept (|Z0|^2 <= 100; 11 beyond)

  TaylorTable() : coefficients_(static_cast<size_t>(kNodes) * kNodes * (kTerms + 1), cd(0.0)) {
    for (int i = 0; i < kNodes; ++i)
      for (int j = 0; j < kNodes; ++j) {
        const cd z0(i * kStep, j * kStep);
        if (!(std::abs(z0) > kSmallRadius - kStep)) continue;  // inside: the power series is used
        cd* a = &coefficients_[index(i, j)];
        a[0] = accurateF(z0);
        const cd inverse = 1.0 / z0;
        cd power = inverse;  // Z0^-(n+1)
        double sign = 1.0;   // (-1)^n
        for (int n = 0; n < kTerms; ++n) {
          a[n + 1] = -(a[n] + sign * power) * kReciprocal.value[n + 1];
          power *= inverse;
          sign = -sign;
        }
      }
  }

  cd evaluate(cd z) const {
    const int i = static_cast<int>(z.real() / kStep + 0.5);
    const int j = static_cast<int>(z.imag() / kStep + 0.5);
    const double z0r = i * kStep, z0i = j * kStep;
    const double dr = z.real() - z0r, di = z.imag() - z0i;
    const int terms = (z0r * z0r + z0i * z0i) > 100.0 ? 11 : kTerms;
    const cd* a = &coefficients_[index(i, j)];
    double sr = a[terms].real(), si = a[terms].imag();
    for (int n = terms - 1; n >= 0; --n) {  // s = s (Z - Z0) + a_n
      const double t = sr * dr - si * di + a[n].real();
      si = sr * di + si * dr + a[n].imag();
      sr = t;
    }
    return {sr, si};
  }

 private:
  static size_t index(int i, int j) { return (static_cast<size_t>(i) * kNodes + j) * (kTerms + 1); }
  std::vector<cd> coefficients_;
};

const TaylorTable& taylorTable() {
  static const TaylorTable table;  // thread-safe initialisation, about 10 ms once per process
  return table;
}

}  // namespace

WaveFunctionTerms waveFunctionTerms(std::complex<double> z) {
  return waveFunctionTermsGiven(z, std::norm(z) > 0.0 ? logFirstQuadrant(z) : cd(0.0), expMinus(z));
}

WaveFunctionTerms waveFunctionTermsGiven(std::complex<double> z, std::complex<double> log_z,
                                         std::complex<double> exp_minus_z) {
  const double radius2 = std::norm(z);
  if (radius2 <= TaylorTable::kSmallRadius * TaylorTable::kSmallRadius) return powerSeries(z, log_z, exp_minus_z);
  WaveFunctionTerms out;
  out.f = radius2 > kAsymptoticRadius * kAsymptoticRadius ? asymptoticSeries(-z) : taylorTable().evaluate(z);
  out.exp_minus_z = exp_minus_z;
  out.f_plus_log = out.f + log_z;
  return out;
}

std::complex<double> scaledExponentialIntegralThirdQuadrant(std::complex<double> u) {
  return waveFunctionTerms(-u).f;
}

}  // namespace drift_seakeeping::core
