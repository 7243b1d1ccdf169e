// Validates exp(u) E1(u) (the kernel of the free-surface Green function) against 20 000 values
// computed with mpmath at 40 digits (scripts/reference/generate_e1_reference.py), over the whole
// closed third quadrant that the Green function uses: |u| from 1e-4 to 160, both axes and the
// switching lines between the series, continued fraction and asymptotic branches.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/exponential_integral.hpp"
#include "test_data.hpp"

using drift_seakeeping::core::scaledExponentialIntegralThirdQuadrant;
using drift_seakeeping::core::waveFunctionTerms;
using cd = std::complex<double>;

TEST(ExponentialIntegral, MatchesMpmathOverThirdQuadrant) {
  const auto table = drift_seakeeping_test::readCsv(drift_seakeeping_test::dataPath("e1_reference.csv"));
  ASSERT_GT(table.rows.size(), 20000u);
  double worst = 0.0;
  cd worst_u;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const cd u(table.number(i, "u_re"), table.number(i, "u_im"));
    const cd expected(table.number(i, "g_re"), table.number(i, "g_im"));
    const cd got = scaledExponentialIntegralThirdQuadrant(u);
    const double error = std::abs(got - expected) / std::abs(expected);
    if (error > worst) {
      worst = error;
      worst_u = u;
    }
  }
  // Tolerance 1e-13: double rounding of ~40 series terms or continued-fraction levels gives a few
  // 1e-15; the issue asks for "near machine precision" and the prototype of the original formulation note reached 1.2e-14.
  EXPECT_LT(worst, 1e-13) << "worst at u = " << worst_u;
  std::printf("max relative error of exp(u)E1(u): %.2e at u = (%g, %g)\n", worst, worst_u.real(),
              worst_u.imag());
}

TEST(ExponentialIntegral, FPlusLogIsRegularAtTheOrigin) {
  // f(Z) + ln Z -> -gamma + i pi as Z -> 0 (power series with S = 0).
  const auto t = waveFunctionTerms(cd(1e-12, 1e-12));
  EXPECT_NEAR(t.f_plus_log.real(), -drift_seakeeping::core::kEulerGamma, 1e-10);
  EXPECT_NEAR(t.f_plus_log.imag(), drift_seakeeping::core::kPi, 1e-10);
  const auto t0 = waveFunctionTerms(cd(0.0, 0.0));
  EXPECT_NEAR(t0.f_plus_log.real(), -drift_seakeeping::core::kEulerGamma, 1e-15);
}

TEST(ExponentialIntegral, SatisfiesItsDifferentialEquation) {
  // df/dZ = -f - 1/Z (FORMULATION.md §2.2), checked by a central difference in the interior of the
  // quadrant on each branch; the difference step error is ~h^2 |f'''| < 1e-9.
  const double h = 1e-5;
  for (cd z : {cd(0.3, 0.2), cd(3.0, 1.0), cd(2.0, 7.0), cd(20.0, 3.0), cd(45.0, 10.0)}) {
    const cd derivative = (waveFunctionTerms(z + h).f - waveFunctionTerms(z - h).f) / (2.0 * h);
    const cd expected = -waveFunctionTerms(z).f - 1.0 / z;
    EXPECT_LT(std::abs(derivative - expected), 1e-8 * std::abs(expected)) << z;
  }
}

TEST(ExponentialIntegral, ContinuousOntoThePositiveRealAxis) {
  // On Im Z = 0 the value is the limit from Im Z > 0: Im f = pi e^{-Z} there (E1(-x - i0) =
  // -Ei(x) + i pi).
  for (double x : {0.01, 1.0, 7.0, 30.0, 60.0}) {
    const auto on_axis = waveFunctionTerms(cd(x, 0.0));
    const auto above = waveFunctionTerms(cd(x, 1e-9));
    EXPECT_NEAR(on_axis.f.imag(), drift_seakeeping::core::kPi * std::exp(-x), 1e-13 * (1 + std::exp(-x)));
    EXPECT_LT(std::abs(on_axis.f - above.f), 1e-7 * std::abs(on_axis.f));
  }
}
