// The forward model (sea_state_forward_model.hpp):
//  * the Doppler roots against their closed forms (a omega_e = 3/16: omega = 1/(4a), 3/(4a) and
//    (1 + sqrt(7)/2)/(2a), Jacobians 1/2, 1/2, sqrt(7)/2), the residual |omega - a omega^2| - omega_e
//    and the Jacobian against a central difference, and the number of roots in each regime;
//  * conservation of energy: with a unit RAO the bins' Phi times their width add up to m0 of the
//    grid spectrum, in head seas and in following seas through the caustic; the preimages of bins;
//  * at U = 0 Phi = E integrated over the directions (bin mean of the linear interpolant), exactly;
//  * the mirror property at zero drift with the S-175's RAOs: the mirrored sea gives
//    Phi'_jk = s_j s_k Phi_jk (s = -1 for roll, sway, yaw), and not with drift;
//  * against a direct simulation (sea_state_simulation.hpp) analysed by Welch: band integrals of
//    the auto- and cross-spectra of two closed-form responses, including a following sea at speed
//    where most of the energy is met at omega_e < 0 (the conjugation matters for the cross-spectrum).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/sea_state_forward_model.hpp"
#include "drift_seakeeping/sea_state_simulation.hpp"
#include "drift_seakeeping/welch_spectra.hpp"
#include "test_models.hpp"

using namespace drift_seakeeping::core;

namespace {

constexpr double kG = 9.81;

TEST(DopplerRoots, ClosedFormsAndResiduals) {
  const double a = 0.7;
  const double we = 3.0 / (16.0 * a);
  const auto r = dopplerRoots(we, a);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0].omega, 1.0 / (4 * a), 1e-14);
  EXPECT_NEAR(r[1].omega, 3.0 / (4 * a), 1e-14);
  EXPECT_NEAR(r[2].omega, (1.0 + std::sqrt(7.0) / 2.0) / (2 * a), 1e-14);
  EXPECT_NEAR(r[0].jacobian, 0.5, 1e-14);
  EXPECT_NEAR(r[1].jacobian, 0.5, 1e-14);
  EXPECT_NEAR(r[2].jacobian, std::sqrt(7.0) / 2.0, 1e-14);
  EXPECT_FALSE(r[0].overtaking);
  EXPECT_TRUE(r[2].overtaking);
  for (double aa : {-1.2, -0.3, 0.0, 0.2, 0.9}) {
    for (double w : {0.05, 0.2, 0.3, 0.6, 1.5}) {
      const auto roots = dopplerRoots(w, aa);
      const std::size_t expected = aa <= 0.0 ? 1u : (4.0 * aa * w < 1.0 ? 3u : 1u);
      EXPECT_EQ(roots.size(), expected) << aa << " " << w;
      for (const DopplerRoot& x : roots) {
        auto we_of = [&](double o) { return o - aa * o * o; };
        EXPECT_NEAR(std::abs(we_of(x.omega)), w, 1e-12 * (1 + x.omega));
        EXPECT_EQ(x.overtaking, we_of(x.omega) < 0.0);
        const double h = 1e-6;
        EXPECT_NEAR(x.jacobian, std::abs((we_of(x.omega + h) - we_of(x.omega - h)) / (2 * h)), 1e-7);
      }
    }
  }
}

RaoFunction unitRao() {
  return [](double, const std::vector<double>& o) { return Eigen::MatrixXcd::Ones(1, o.size()).eval(); };
}

TEST(CrossSpectrumModel, ConservesEnergyAndIsExactAtZeroSpeed) {
  const DirectionalGrid grid = makeDirectionalGrid(0.2, 2.0, 91, 24);
  SeaSpectrum sea{3.0, 9.0, kPi};
  sea.spreading_exponent = 3.0;
  const Eigen::VectorXd e = sampleDirectionalSpectrum({sea}, grid);
  const double m0 = gridZerothMoment(grid, e);
  // the sampled grid holds the sea's energy within its range (directions: the bin means of D sum to
  // its integral, 1): a 4000-point midpoint integral of S over [0.2, 2], to the trapezoid's error
  double in_range = 0.0;
  for (int i = 0; i < 4000; ++i) in_range += spectralDensity(sea, 0.2 + 1.8 * (i + 0.5) / 4000) * 1.8 / 4000;
  EXPECT_NEAR(m0 / in_range, 1.0, 0.003);
  std::vector<double> we;
  for (int i = 1; i <= 3000; ++i) we.push_back(0.002 * i);
  {  // U = 0: the bin mean of Phi is the mean of sum_d E dtheta over the bin: for a bin inside one
     // grid interval (centred between two nodes) that of the linear interpolant, the nodes' mean
    const CrossSpectrumModel m = buildCrossSpectrumModel(unitRao(), 1, grid, we, 0.0, 0.0, kG, 0.002);
    for (int i = 5; i < 80; i += 7) {
      const double centre = 0.5 * (grid.frequencies[i] + grid.frequencies[i + 1]);
      const std::size_t b = static_cast<std::size_t>(std::lround(centre / 0.002)) - 1;
      ASSERT_NEAR(we[b], centre, 1e-12);
      double s = 0.0;
      for (int d = 0; d < grid.direction_count; ++d)
        s += 0.5 * (e(grid.index(i, d)) + e(grid.index(i + 1, d))) * grid.directionStep();
      EXPECT_NEAR(m.crossSpectrum(b, e)(0, 0).real(), s, 1e-9 * s);
    }
  }
  for (double heading : {kPi, 0.3}) {  // head seas at speed, and following seas through the caustic
    SeaSpectrum s2 = sea;
    s2.mean_direction = heading;
    const Eigen::VectorXd e2 = sampleDirectionalSpectrum({s2}, grid);
    const CrossSpectrumModel m = buildCrossSpectrumModel(unitRao(), 1, grid, we, 6.0, 0.1, kG, 0.002);
    double integral = 0.0;
    for (std::size_t b = 0; b < we.size(); ++b) integral += m.crossSpectrum(b, e2)(0, 0).real() * 0.002;
    // the bins tile (0.001, 6.001] rad/s of omega_e, so their sum is the integral of E over the
    // grid's frequencies mapped there, to rounding of 3000 bins (head seas); in following seas less the sliver
    // |omega_e| < 0.001 around omega = g / (U cos(mu - beta)) (~1e-4 of m0)
    EXPECT_NEAR(integral / gridZerothMoment(grid, e2), 1.0, heading == kPi ? 1e-7 : 1e-3) << heading;
  }
  // the preimage of a bin below the caustic in following seas: three intervals, whose ends are
  // roots of the bin's edges
  const auto pieces = encounterBinPreimage(0.30, 0.31, 0.7, 0.01, 5.0);
  ASSERT_EQ(pieces.size(), 3u);
  for (const auto& [x0, x1] : pieces) {
    EXPECT_LT(x0, x1);
    for (double x : {x0, x1}) {
      const double g = std::abs(x - 0.7 * x * x);
      EXPECT_TRUE(std::abs(g - 0.30) < 1e-12 || std::abs(g - 0.31) < 1e-12) << x;
    }
  }
  // a bin containing the caustic (1/(4a) = 0.357): the two branches below it merge into one interval
  EXPECT_EQ(encounterBinPreimage(0.35, 0.36, 0.7, 0.01, 5.0).size(), 2u);
}

// The Welch model: each bin is the spectral window's convolution of the point density
// Phi(omega) = sum_d dtheta E(omega_r, theta_d) / |J| (one root per direction in head seas and at
// U = 0; the caustics of the following directions hold 1e-5 of D), here integrated directly on
// 64 points per bin over +-8 bins (K beyond holds < 1e-6).
// The model's sub-bins (3 per bin, K integrated over each, times the sub-bin mean of Phi) differ
// from that by the within-sub-bin covariance of K and Phi, O((h / width)^2) with h = 0.008 rad/s and
// the spectrum's width ~0.1 rad/s: 0.5 %.
TEST(CrossSpectrumModel, WelchModelIsTheWindowConvolution) {
  const DirectionalGrid grid = makeDirectionalGrid(0.2, 2.0, 91, 24);
  SeaSpectrum sea{3.0, 9.0, 2.8};
  sea.spreading_exponent = 3.0;
  const Eigen::VectorXd e = sampleDirectionalSpectrum({sea}, grid);
  const int n = 512;
  const double step = 2.0 * kPi / (n * 0.5);  // 2 Hz
  std::vector<double> bins;
  for (int m = 10; m <= 60; ++m) bins.push_back(m * step);
  auto interpolated = [&](double omega, int d) {
    if (omega < grid.frequencies.front() || omega > grid.frequencies.back()) return 0.0;
    const double x = (omega - grid.frequencies.front()) / grid.frequencyStep();
    const int i = std::min(grid.frequencyCount() - 2, static_cast<int>(x));
    return (1.0 - (x - i)) * e(grid.index(i, d)) + (x - i) * e(grid.index(i + 1, d));
  };
  for (double speed : {0.0, 6.0}) {
    const double beta = 0.1;
    auto point = [&](double we) {
      double s = 0.0;
      for (int d = 0; d < grid.direction_count; ++d) {
        const double a = speed * std::cos(grid.direction(d) - beta) / kG;
        for (const DopplerRoot& r : dopplerRoots(we, a)) s += interpolated(r.omega, d) / r.jacobian;
      }
      return s * grid.directionStep();
    };
    const CrossSpectrumModel m =
        buildWelchCrossSpectrumModel(unitRao(), 1, grid, bins, speed, beta, kG, step, n);
    std::vector<double> reference(bins.size(), 0.0);
    for (std::size_t b = 0; b < bins.size(); b += 5)
      for (int i = 0; i < 16 * 64; ++i) {
        const double nu = -8.0 + (i + 0.5) / 64.0;
        reference[b] += welchSpectralWindow(n, nu) * point(bins[b] + nu * step) / 64.0;
      }
    const double peak = *std::max_element(reference.begin(), reference.end());
    for (std::size_t b = 0; b < bins.size(); b += 5)  // plus K beyond the model's 2.5 bins (2e-4) of the peak
      EXPECT_NEAR(m.crossSpectrum(b, e)(0, 0).real(), reference[b], 0.005 * reference[b] + 1e-3 * peak)
          << "U " << speed << " bin " << b;
  }
}

TEST(CrossSpectrumModel, MirrorPropertyAtZeroDrift) {
  auto& model = drift_seakeeping_test::s175();
  const std::vector<MotionChannel> channels = {kChannelHeave, kChannelRoll, kChannelPitch, kChannelSway, kChannelYaw};
  const DirectionalGrid grid = makeDirectionalGrid(0.3, 1.2, 6, 8);
  SeaSpectrum sea{2.0, 9.0, 2.0};  // waves travelling towards port, forward of the beam
  sea.spreading_exponent = 2.0;
  SeaSpectrum mirror = sea;
  mirror.mean_direction = -sea.mean_direction;
  const std::vector<double> we = {0.4, 0.6, 0.8, 1.0};
  for (double beta : {0.0, 0.15}) {
    const RaoFunction raos = modelRaoFunction(model, StripMethod::kAlternativeStrip, 4.0, beta, channels);
    const CrossSpectrumModel m = buildCrossSpectrumModel(raos, 5, grid, we, 4.0, beta, kG, 0.025);
    const Eigen::VectorXd e = sampleDirectionalSpectrum({sea}, grid);
    const Eigen::VectorXd em = sampleDirectionalSpectrum({mirror}, grid);
    for (int d = 0; d < grid.direction_count; ++d)  // the sampled spectra are mirror images
      for (int i = 0; i < grid.frequencyCount(); ++i)
        ASSERT_NEAR(e(grid.index(i, d)), em(grid.index(i, grid.mirrorDirection(d))), 1e-12);
    double worst = 0.0;
    for (std::size_t b = 0; b < we.size(); ++b) {
      const Eigen::MatrixXcd p = m.crossSpectrum(b, e), q = m.crossSpectrum(b, em);
      for (int j = 0; j < 5; ++j)
        for (int k = 0; k < 5; ++k) {
          const double s = mirrorSign(channels[j]) * mirrorSign(channels[k]);
          const double scale = std::sqrt(p(j, j).real() * p(k, k).real());
          worst = std::max(worst, std::abs(q(j, k) - s * p(j, k)) / scale);
        }
    }
    // zero drift: symmetric hull, mirrored sea: equal to rounding of the section solutions; at
    // beta = 0.15 the port/starboard symmetry is broken (the test's converse)
    if (beta == 0.0) EXPECT_LT(worst, 1e-8);
    else EXPECT_GT(worst, 1e-2);
  }
}

// Two closed-form responses: a damped heave-like oscillator in |omega_e| and a roll-like one
// proportional to sin(mu) k with a heading-dependent phase (exp(+i |omega_e| t) convention).
RaoFunction syntheticRaos(double speed, double beta) {
  return [=](double mu, const std::vector<double>& omegas) {
    Eigen::MatrixXcd h(2, omegas.size());
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      const double we = std::abs(encounterFrequency(omegas[i], speed, beta, mu, kG));
      const double r1 = we / 0.8, r2 = we / 0.55;
      // exp(-k 6 m): short waves move the ship little (Smith factor of a 6 m draft), as real RAOs
      // do; without it waves beyond the grid's 3 rad/s would reach low omega_e in following seas
      const double smith = std::exp(-omegas[i] * omegas[i] / kG * 6.0);
      h(0, i) = smith / std::complex<double>(1.0 - r1 * r1, 0.5 * r1);
      h(1, i) = smith * std::sin(mu) * omegas[i] * omegas[i] / kG * 2.0 * std::polar(1.0, 0.8 * std::cos(mu)) /
                std::complex<double>(1.0 - r2 * r2, 0.3 * r2);
    }
    return h;
  };
}

TEST(CrossSpectrumModel, MatchesDirectSimulation) {
  struct Case {
    double speed, beta, heading, tp, s;
  };
  for (const Case& c : {Case{7.0, 0.1, 2.3, 9.0, 4.0}, Case{10.0, 0.05, 0.35, 7.0, 6.0}}) {
    SeaSpectrum sea{2.0, c.tp, c.heading};
    sea.spreading_exponent = c.s;
    SeaSimulationOptions options;
    // at 10 m/s in following seas omega_e moves by k U sin(mu - beta) dtheta = 0.1 rad/s across 5 deg:
    // the simulation needs fine direction bins for its comb of encounter frequencies to fill the bands
    options.frequency_count = 120;
    options.direction_count = 72;
    options.rayleigh_amplitudes = false;  // the spectrum's own energy: only the estimate's variance remains
    options.seed = 9;
    const RaoFunction raos = syntheticRaos(c.speed, c.beta);
    const double rate = 2.0, duration = 10800.0;
    const Eigen::MatrixXd x = simulateMotions(waveComponents({sea}, options), raos, 2, c.speed, c.beta, kG, rate,
                                              static_cast<int>(duration * rate));
    const CrossSpectra w = welchCrossSpectra(x, rate);
    const DirectionalGrid grid = makeDirectionalGrid(0.2, 3.0, 141, 96);
    const std::vector<double> bins(w.frequencies.begin(), w.frequencies.begin() + 80);
    const CrossSpectrumModel m = buildCrossSpectrumModel(raos, 2, grid, bins, c.speed, c.beta, kG, w.frequency_step);
    const Eigen::VectorXd e = sampleDirectionalSpectrum({sea}, grid);
    const double k_eff = w.segments / 1.06;
    const int band = 12;
    int checked = 0;
    for (std::size_t first = 4; first + band < 80; first += band) {
      Eigen::MatrixXcd measured = Eigen::MatrixXcd::Zero(2, 2), modelled = measured;
      for (std::size_t b = first; b < first + band; ++b) {
        measured += w.density[b] * w.frequency_step;
        modelled += m.crossSpectrum(b, e) * w.frequency_step;
      }
      const double scale = std::sqrt(modelled(0, 0).real() * modelled(1, 1).real());
      if (modelled(0, 0).real() < 0.02 * x.col(0).squaredNorm() / x.rows()) continue;  // a band with little energy
      if (modelled(1, 1).real() < 1e-3 * x.col(1).squaredNorm() / x.rows()) continue;
      ++checked;
      // a band of `band` bins averages K_eff segments: relative standard deviation
      // 1/sqrt(K_eff band / 2) (adjacent Hann bins correlated), 5 sigma, plus 3 % for the grid's
      // discretisation of the spectrum (piecewise linear in omega, 7.5 deg direction bins) and
      // the leakage across the band's edges
      const double tol = 5.0 / std::sqrt(k_eff * band / 2.0) + 0.03;
      EXPECT_NEAR(measured(0, 0).real() / modelled(0, 0).real(), 1.0, tol) << "band " << first << " U " << c.speed;
      EXPECT_NEAR(measured(1, 1).real() / modelled(1, 1).real(), 1.0, tol) << "band " << first;
      EXPECT_NEAR(std::abs(measured(0, 1) - modelled(0, 1)) / scale, 0.0, tol) << "band " << first;
    }
    EXPECT_GE(checked, 2);
  }
}

}  // namespace
