// Welch cross-spectra (welch_spectra.hpp) against closed forms:
//  * a sinusoid at a bin centre: the Hann-windowed power in its three bins is A^2/2 exactly
//    (Parseval; the periodic Hann window spreads it as N/2, -N/4, -N/4), and the cross-spectrum of
//    two sinusoids has the phase of the leading one minus the lagging one (exp(+i omega t));
//  * white noise of variance s^2 sampled at dt: the one-sided density is s^2 dt / pi;
//  * an AR(1) process and a delayed copy of it: the expected Welch estimate is the window's double
//    sum over the exact autocovariance, E[X_j conj(X_k)] = sum_n sum_n' w_n w_n' R_jk(n - n')
//    exp(-i omega (n - n')), so the test has no leakage bias to allow for, only sampling variance.
// Tolerances come from the chi-square law of an average of K Hann segments at 50 % overlap (the
// variance of a bin is 1/K_eff of its square, K_eff = K / 1.06 for Hann at 50 % overlap, Welch 1967).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <random>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/welch_spectra.hpp"

using namespace drift_seakeeping::core;

namespace {

Eigen::VectorXd ar1(int samples, double phi, double sigma_e, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, sigma_e);
  Eigen::VectorXd x(samples);
  double v = normal(rng) / std::sqrt(1.0 - phi * phi);  // stationary start
  for (int i = 0; i < samples; ++i) {
    v = phi * v + normal(rng);
    x(i) = v;
  }
  return x;
}

// Expected one-sided Welch density [unit^2 s/rad] at bin m for the cross-covariance R(l) =
// E[x_{n+l} y_n] (remove_mean = false), scaled as welchCrossSpectra.
std::complex<double> expectedWelch(int n, int m, double dt, const std::function<double(int)>& covariance) {
  std::vector<double> w(n);
  double power = 0.0;
  for (int i = 0; i < n; ++i) {
    w[i] = 0.5 - 0.5 * std::cos(2.0 * kPi * i / n);
    power += w[i] * w[i];
  }
  // sum over lags l = n1 - n2 of R(l) exp(-i omega l) sum_n2 w_{n2+l} w_{n2}
  std::complex<double> sum = 0.0;
  const double omega_dt = 2.0 * kPi * m / n;
  for (int l = -(n - 1); l <= n - 1; ++l) {
    double lag_window = 0.0;
    for (int i = std::max(0, -l); i < std::min(n, n - l); ++i) lag_window += w[i + l] * w[i];
    sum += covariance(l) * lag_window * std::polar(1.0, -omega_dt * l);
  }
  return 2.0 * dt / (2.0 * kPi * power) * sum;
}

TEST(WelchSpectra, SinusoidPowerAndPhaseAreExact) {
  const double rate = 10.0, dt = 0.1, amplitude = 1.7, lag = 0.6;
  const int samples = 8192;
  WelchOptions options;
  options.segment_duration = 25.6;  // 256 samples
  const double omega0 = 2.0 * kPi * 20 / (256 * dt);  // bin 20
  Eigen::MatrixXd x(samples, 2);
  for (int i = 0; i < samples; ++i) {
    x(i, 0) = amplitude * std::cos(omega0 * i * dt + 0.3);
    x(i, 1) = std::cos(omega0 * i * dt + 0.3 - lag);  // lags channel 0 by `lag`
  }
  const CrossSpectra s = welchCrossSpectra(x, rate, options);
  ASSERT_EQ(s.segment_samples, 256);
  ASSERT_EQ(s.segments, (samples - 256) / 128 + 1);
  EXPECT_NEAR(s.frequencies[19], omega0, 1e-12);
  double power = 0.0;
  for (const auto& d : s.density) power += d(0, 0).real() * s.frequency_step;
  EXPECT_NEAR(power, amplitude * amplitude / 2.0, 1e-10);  // rounding only
  // Hann at a bin centre: the neighbours hold (1/4)^2 / (1/2)^2 = 1/4 of the centre's density.
  EXPECT_NEAR(s.density[18](0, 0).real() / s.density[19](0, 0).real(), 0.25, 1e-10);
  EXPECT_NEAR(std::arg(s.density[19](0, 1)), lag, 1e-10);  // channel 0 leads by `lag`
  EXPECT_NEAR(s.coherence(19, 0, 1), 1.0, 1e-10);
  EXPECT_NEAR(std::norm(s.density[19](1, 0) - std::conj(s.density[19](0, 1))), 0.0, 1e-20);  // Hermitian
}

TEST(WelchSpectra, WhiteNoiseLevel) {
  const double rate = 10.0, dt = 0.1, sigma = 0.8;
  const int samples = 1 << 16;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, sigma);
  Eigen::MatrixXd x(samples, 1);
  for (int i = 0; i < samples; ++i) x(i, 0) = normal(rng);
  WelchOptions options;
  options.segment_duration = 25.6;
  const CrossSpectra s = welchCrossSpectra(x, rate, options);
  const double level = sigma * sigma * dt / kPi;
  const double k_eff = s.segments / 1.06;
  double mean = 0.0;
  for (std::size_t m = 0; m < s.density.size(); ++m) {
    const double v = s.density[m](0, 0).real();
    // one bin: relative standard deviation 1/sqrt(K_eff); 5 sigma
    EXPECT_NEAR(v / level, 1.0, 5.0 / std::sqrt(k_eff)) << "bin " << m;
    mean += v / s.density.size();
  }
  // the mean of M bins, adjacent Hann bins correlated: at most M/2 independent ones; 5 sigma
  EXPECT_NEAR(mean / level, 1.0, 5.0 / std::sqrt(k_eff * s.density.size() / 2.0));
}

TEST(WelchSpectra, Ar1AndDelayedCopyMatchTheirExpectedCrossSpectrum) {
  const double rate = 10.0, dt = 0.1, phi = 0.8, sigma_e = 0.5;
  const int delay = 4;  // samples: the second channel lags the first by 0.4 s
  const int samples = 1 << 16;
  const Eigen::VectorXd a = ar1(samples + delay, phi, sigma_e, 5);
  Eigen::MatrixXd x(samples, 2);
  for (int i = 0; i < samples; ++i) {
    x(i, 0) = a(i + delay);
    x(i, 1) = a(i);  // y_n = x_{n - delay}
  }
  WelchOptions options;
  options.segment_duration = 25.6;
  options.remove_mean = false;
  const CrossSpectra s = welchCrossSpectra(x, rate, options);
  const double variance = sigma_e * sigma_e / (1.0 - phi * phi);
  auto auto_cov = [&](int l) { return variance * std::pow(phi, std::abs(l)); };
  // E[x_{n+l} y_n] = E[x_{n+l} x_{n-delay}] = R(l + delay)
  auto cross_cov = [&](int l) { return auto_cov(l + delay); };
  const double k_eff = s.segments / 1.06;
  for (int m : {1, 3, 8, 20, 40, 80}) {
    const double expected = expectedWelch(256, m, dt, auto_cov).real();
    // closed form of the AR(1) density, to which the expected Welch value is close away from DC
    const double omega = s.frequencies[m - 1];
    const double closed = sigma_e * sigma_e * dt / (kPi * std::norm(1.0 - phi * std::polar(1.0, -omega * dt)));
    if (m >= 3) {
      EXPECT_NEAR(expected / closed, 1.0, 0.02) << "leakage at bin " << m;
    }
    EXPECT_NEAR(s.density[m - 1](0, 0).real() / expected, 1.0, 5.0 / std::sqrt(k_eff)) << "bin " << m;
    const std::complex<double> cross = expectedWelch(256, m, dt, cross_cov);
    // x leads y by delay dt: phase +omega tau, to the window's small shift bias
    EXPECT_NEAR(std::remainder(std::arg(cross) - omega * delay * dt, 2 * kPi), 0.0, 0.05) << "bin " << m;
    // phase of the estimate: standard deviation sqrt((1 - g^2) / (2 K_eff g^2)), g^2 the coherence
    const double g2 = std::norm(cross) / (expected * expected);
    const double phase_sd = std::sqrt((1.0 - g2) / (2.0 * k_eff * g2));
    EXPECT_NEAR(std::remainder(std::arg(s.density[m - 1](0, 1)) - std::arg(cross), 2 * kPi), 0.0,
                5.0 * phase_sd + 1e-3)
        << "bin " << m;
  }
}

TEST(WelchSpectra, SpectralWindowIsTheHannTransformAndPredictsTheExpectedEstimate) {
  const int n = 256;
  // against the transform summed directly, at bin offsets and between them
  for (double nu : {0.0, 0.25, 0.5, 1.0, 1.3, 2.0, 3.7}) {
    std::complex<double> w = 0.0;
    for (int k = 0; k < n; ++k)
      w += (0.5 - 0.5 * std::cos(2.0 * kPi * k / n)) * std::polar(1.0, -2.0 * kPi * nu * k / n);
    EXPECT_NEAR(welchSpectralWindow(n, nu), std::norm(w) / (n * 3.0 * n / 8.0), 1e-12) << nu;
  }
  // bin-centred sinusoid: the neighbours hold 1/4 of the centre (test above)
  EXPECT_NEAR(welchSpectralWindow(n, 1.0) / welchSpectralWindow(n, 0.0), 0.25, 1e-12);
  // unit integral over one period (Parseval), by the midpoint rule on 64 points per bin
  double total = 0.0;
  for (int i = 0; i < 64 * n; ++i) total += welchSpectralWindow(n, -n / 2.0 + (i + 0.5) / 64.0) / 64.0;
  EXPECT_NEAR(total, 1.0, 1e-6);
  // the expected estimate of an AR(1) process (exact double sum over its autocovariance) is the
  // window's convolution of its density, integrated over +-8 bins (the rest of K is < 1e-6)
  const double dt = 0.1, phi = 0.95, sigma_e = 0.5, variance = sigma_e * sigma_e / (1.0 - phi * phi);
  auto cov = [&](int l) { return variance * std::pow(phi, std::abs(l)); };
  auto density = [&](double omega) {
    return sigma_e * sigma_e * dt / (kPi * std::norm(1.0 - phi * std::polar(1.0, -omega * dt)));
  };
  const double step = 2.0 * kPi / (n * dt);
  for (int m : {2, 4, 10, 30}) {
    double conv = 0.0;
    for (int i = 0; i < 16 * 64; ++i) {
      const double nu = -8.0 + (i + 0.5) / 64.0;
      // the one-sided density folded at 0: S(-w) = S(w)
      conv += welchSpectralWindow(n, nu) * density(std::abs(m - nu) * step) / 64.0;
    }
    EXPECT_NEAR(conv / expectedWelch(n, m, dt, cov).real(), 1.0, 1e-4) << "bin " << m;
  }
}

TEST(WelchSpectra, RefusesShortOrInvalidRecords) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(100, 1);
  EXPECT_THROW(welchCrossSpectra(x, 10.0), std::invalid_argument);  // 256 s at 10 Hz
  x(3, 0) = std::nan("");
  WelchOptions o;
  o.segment_duration = 2.0;
  EXPECT_THROW(welchCrossSpectra(x, 10.0, o), std::invalid_argument);
  EXPECT_THROW(welchCrossSpectra(Eigen::MatrixXd::Zero(100, 1), 0.0, o), std::invalid_argument);
}

}  // namespace
