// Gauss-Legendre quadrature (quadrature.hpp): the n-point rule integrates every polynomial of
// degree 2n - 1 exactly and no higher degree, on [-1, 1] and in composite form on any interval.
#include <gtest/gtest.h>

#include <cmath>

#include "drift_seakeeping/quadrature.hpp"

using drift_seakeeping::core::gaussLegendreRule;
using drift_seakeeping::core::integrateComposite;

namespace {

// Integral of x^k over [a, b].
double monomialIntegral(int k, double a, double b) {
  return (std::pow(b, k + 1) - std::pow(a, k + 1)) / (k + 1);
}

}  // namespace

TEST(Quadrature, NodesAscendSymmetricallyInsideTheIntervalWithPositiveWeightsSummingToTwo) {
  for (int n = 1; n <= 24; ++n) {
    const auto rule = gaussLegendreRule(n);
    ASSERT_EQ(rule.nodes.size(), static_cast<size_t>(n));
    ASSERT_EQ(rule.weights.size(), static_cast<size_t>(n));
    double weight_sum = 0.0;
    for (int i = 0; i < n; ++i) {
      EXPECT_GT(rule.nodes[i], -1.0);
      EXPECT_LT(rule.nodes[i], 1.0);
      if (i > 0) {
        EXPECT_GT(rule.nodes[i], rule.nodes[i - 1]) << "n = " << n;
      }
      EXPECT_NEAR(rule.nodes[i], -rule.nodes[n - 1 - i], 1e-15) << "n = " << n;
      EXPECT_NEAR(rule.weights[i], rule.weights[n - 1 - i], 1e-14) << "n = " << n;
      EXPECT_GT(rule.weights[i], 0.0);
      weight_sum += rule.weights[i];
    }
    EXPECT_NEAR(weight_sum, 2.0, 1e-14) << "n = " << n;
  }
}

TEST(Quadrature, ExactForEveryMonomialUpToDegreeTwoNMinusOne) {
  for (int n = 1; n <= 16; ++n) {
    const auto rule = gaussLegendreRule(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += rule.weights[i] * std::pow(rule.nodes[i], k);
      EXPECT_NEAR(sum, monomialIntegral(k, -1.0, 1.0), 1e-14) << "n = " << n << ", x^" << k;
    }
  }
}

TEST(Quadrature, NotExactForDegreeTwoN) {
  // int x^2n dx over [-1, 1] = 2 / (2n + 1); the rule's error is
  // 2^(2n+1) (n!)^4 / ((2n + 1) ((2n)!)^3) times (2n)! (Abramowitz and Stegun 25.4.30)
  for (int n = 1; n <= 10; ++n) {
    const auto rule = gaussLegendreRule(n);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += rule.weights[i] * std::pow(rule.nodes[i], 2 * n);
    const double factorial_n = std::tgamma(n + 1.0), factorial_2n = std::tgamma(2.0 * n + 1.0);
    const double error = std::pow(2.0, 2 * n + 1) * std::pow(factorial_n, 4) / ((2 * n + 1) * std::pow(factorial_2n, 2));
    EXPECT_NEAR(monomialIntegral(2 * n, -1.0, 1.0) - sum, error, 1e-12 * error + 1e-15) << "n = " << n;
  }
}

TEST(Quadrature, CompositeRuleIsExactForPolynomialsOnAnyInterval) {
  // p(x) = sum_k c_k x^k of degree 2n - 1 over [a, b], for several interval counts
  for (int n : {1, 2, 4, 6, 8, 12}) {
    const auto rule = gaussLegendreRule(n);
    const int degree = 2 * n - 1;
    auto coefficient = [](int k) { return 1.0 / (1.0 + k) * (k % 2 == 0 ? 1.0 : -0.5); };
    auto p = [&](double x) {
      double value = 0.0;
      for (int k = degree; k >= 0; --k) value = value * x + coefficient(k);
      return value;
    };
    for (double a : {-0.7, 0.5}) {
      const double b = a + 2.3;
      double exact = 0.0;
      for (int k = 0; k <= degree; ++k) exact += coefficient(k) * monomialIntegral(k, a, b);
      for (int intervals : {1, 3, 10}) {
        const double got = integrateComposite(p, a, b, intervals, rule);
        EXPECT_NEAR(got, exact, 1e-13 * (1.0 + std::abs(exact))) << "n = " << n << ", [" << a << ", " << b << "], "
                                                                   << intervals << " intervals";
      }
    }
  }
}

TEST(Quadrature, CompositeRuleConvergesAtOrderTwoNForSmoothFunctions) {
  // int_0^1 exp(x) dx = e - 1 with the 2-point rule: the error falls by 2^4 per halving of h
  const auto rule = gaussLegendreRule(2);
  auto error = [&](int intervals) {
    return std::abs(integrateComposite([](double x) { return std::exp(x); }, 0.0, 1.0, intervals, rule) -
                    (std::exp(1.0) - 1.0));
  };
  const double ratio = error(4) / error(8);
  EXPECT_NEAR(ratio, 16.0, 0.5);
}

TEST(Quadrature, RefusesARuleWithoutPoints) {
  EXPECT_THROW(gaussLegendreRule(0), std::invalid_argument);
}
