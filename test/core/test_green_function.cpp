// Checks of the free-surface Green function against independent evaluations:
//  * its definition as a principal-value wave-number integral (FORMULATION.md §2.2), by quadrature;
//  * the linear free-surface condition G_z = K G on z = 0, reciprocity G(P;Q) = G(Q;P), and the
//    outgoing far field 2 pi i exp(K(z+zeta)) exp(-iK|X|);
//  * the closed-form panel integrals against brute-force Gauss quadrature of the point values,
//    including panels that pass under the field point (split at X = 0).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/green_function.hpp"

using namespace drift_seakeeping::core;
using cd = std::complex<double>;
using Eigen::Vector2d;

namespace {

// Composite Gauss-Legendre (8 points per interval) of a complex function over [a, b].
cd integrate(const std::function<cd(double)>& fn, double a, double b, int intervals) {
  static const double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                              0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                              0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  cd sum = 0.0;
  const double h = (b - a) / intervals;
  for (int i = 0; i < intervals; ++i) {
    const double mid = a + (i + 0.5) * h;
    for (int j = 0; j < 8; ++j) sum += w[j] * 0.5 * h * fn(mid + 0.5 * h * x[j]);
  }
  return sum;
}

// G from its definition: ln r - ln r1 - 2 PV int_0^inf e^{-kY} cos(kX)/(k-K) dk + 2 pi i e^{-KY} cos(KX).
cd greenByQuadrature(const Vector2d& p, const Vector2d& q, double K) {
  const double X = p.x() - q.x();
  const double Y = -(p.y() + q.y());
  auto g = [&](double k) { return std::exp(-k * Y) * std::cos(k * X); };
  // PV: subtract g(K) on the symmetric interval [0, 2K] (its PV integral vanishes there)
  const cd near = integrate([&](double k) { return cd((g(k) - g(K)) / (k - K)); }, 0.0, 2.0 * K, 400);
  const double tail_end = 2.0 * K + 60.0 / Y;  // e^{-60} beyond
  const cd far = integrate([&](double k) { return cd(g(k) / (k - K)); }, 2.0 * K, tail_end, 4000);
  const double r = (p - q).norm();
  const double r1 = (p - Vector2d(q.x(), -q.y())).norm();
  return std::log(r) - std::log(r1) - 2.0 * (near + far) + cd(0.0, 2.0 * kPi) * std::exp(-K * Y) * std::cos(K * X);
}

}  // namespace

TEST(GreenFunction, MatchesWavenumberIntegralDefinition) {
  const double K = 0.7;
  const Vector2d points[][2] = {{{0.3, -0.2}, {-0.4, -0.9}}, {{2.0, -0.05}, {-1.0, -0.3}},
                                {{0.0, -1.5}, {0.0, -0.5}},  {{5.0, -0.5}, {-3.0, -2.0}},
                                {{0.1, -0.01}, {0.12, -0.02}}};
  for (const auto& pq : points) {
    const cd closed = greenFunction(pq[0], pq[1], K);
    const cd reference = greenByQuadrature(pq[0], pq[1], K);
    // quadrature error of the smooth, subtracted integrands is below 1e-10
    EXPECT_LT(std::abs(closed - reference), 1e-9) << pq[0].transpose() << " / " << pq[1].transpose();
  }
}

TEST(GreenFunction, SatisfiesFreeSurfaceConditionAndReciprocity) {
  const double K = 1.3;
  const Vector2d q(0.4, -0.7);
  for (double y : {-3.0, -0.5, 0.2, 1.1, 6.0}) {
    // dG/dz at z = 0 by a one-sided 4th-order difference into the fluid; G_z = K G there (z up)
    const double h = 1e-3;
    auto G = [&](double z) { return greenFunction(Vector2d(y, z), q, K); };
    const cd dGdz = (-25.0 * G(0.0) + 48.0 * G(-h) - 36.0 * G(-2 * h) + 16.0 * G(-3 * h) - 3.0 * G(-4 * h)) /
                    (-12.0 * h);
    EXPECT_LT(std::abs(dGdz - K * G(0.0)), 1e-8 * (1.0 + std::abs(G(0.0)))) << y;
    const Vector2d p(y, -0.3);
    EXPECT_LT(std::abs(greenFunction(p, q, K) - greenFunction(q, p, K)), 1e-13);
  }
}

TEST(GreenFunction, FarFieldIsOutgoingWave) {
  const double K = 0.9;
  const Vector2d q(0.2, -0.5);
  for (double y : {-200.0, 300.0}) {
    const Vector2d p(y, -0.8);
    const cd expected = cd(0.0, 2.0 * kPi) * std::exp(K * (p.y() + q.y())) *
                        std::exp(cd(0.0, -K * std::abs(p.x() - q.x())));
    // the local (non-wave) part decays like 1/(K|X|)^2
    EXPECT_LT(std::abs(greenFunction(p, q, K) - expected), 1e-4);
  }
}

TEST(GreenFunction, PanelIntegralsMatchQuadrature) {
  struct Case {
    Vector2d p, a, b;
  };
  // panels far, near, touching the free surface, and passing under the field point
  const Case cases[] = {{{0.0, -0.5}, {1.0, -0.2}, {1.5, -1.0}},  {{0.0, -0.5}, {-0.6, -1.0}, {0.7, -1.2}},
                        {{0.3, 0.0}, {-1.0, 0.0}, {-0.8, -0.4}},   {{0.3, 0.0}, {-0.5, -0.9}, {1.2, -0.6}},
                        {{2.0, -0.1}, {-3.0, -2.0}, {-2.0, -2.5}}, {{0.0, -0.05}, {0.05, 0.0}, {0.1, -0.3}}};
  for (double K : {0.05, 0.8, 4.0}) {
    for (const auto& c : cases) {
      const Vector2d t = (c.b - c.a).normalized();
      const Vector2d n(t.y(), -t.x());
      const double length = (c.b - c.a).norm();
      auto at = [&](double s) { return Vector2d(c.a + s * t); };
      const cd value = integrate([&](double s) { return greenFunction(c.p, at(s), K); }, 0.0, length, 2000);
      const cd derivative = integrate(
          [&](double s) { return greenFunctionNormalDerivative(c.p, at(s), n, K); }, 0.0, length, 2000);
      const PanelIntegral closed = greenPanelIntegral(c.p, c.a, c.b, K, false);
      // the log singularity at the kink under P limits the brute-force quadrature to ~1e-8
      EXPECT_LT(std::abs(closed.value - value), 2e-8 * (1.0 + std::abs(value)))
          << "K=" << K << " p=" << c.p.transpose();
      EXPECT_LT(std::abs(closed.normal_derivative - derivative), 2e-8 * (1.0 + std::abs(derivative)))
          << "K=" << K << " p=" << c.p.transpose();
    }
  }
}

TEST(GreenFunction, SelfPanelLogIntegral) {
  // int_{-h}^{h} ln|u| du = 2h(ln h - 1); normal derivative principal value 0
  const double h = 0.3;
  const auto self = logPanelIntegral(Vector2d(0.0, -1.0), Vector2d(-h, -1.0), Vector2d(h, -1.0), true);
  EXPECT_NEAR(self.log_distance, 2.0 * h * (std::log(h) - 1.0), 1e-15);
  EXPECT_EQ(self.normal_derivative, 0.0);
}
