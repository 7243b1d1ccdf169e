// The motion simulation (sea_state_simulation.hpp):
//  * phase conventions, against the elevation of an earth-fixed wave evaluated on the ship's track
//    (an independent formula): a unit RAO reproduces the elevation at G, Re{a exp(i(omega t -
//    k . X(t) + phase))} with X(t) = U t (cos beta, sin beta), for omega_e > 0 and omega_e < 0; an
//    RAO exp(i psi) leads that elevation by psi in exp(+i |omega_e| t) (the conjugation for
//    omega_e < 0);
//  * the components: Rayleigh amplitudes (a^2 / (2 S dw D dtheta) exponential with mean 1),
//    uniform phases, and the elevation variance of a realisation = m0 to its sampling variance.
#include <gtest/gtest.h>

#include <cmath>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/sea_state_simulation.hpp"

using namespace drift_seakeeping::core;

namespace {

TEST(SeaStateSimulation, SingleComponentFollowsTheWaveOnTheTrack) {
  const double g = 9.81, psi = 0.7;
  for (double speed : {0.0, 6.0, 12.0}) {
    for (double heading_deg : {150.0, 30.0, -20.0}) {
      const double beta = 0.15, mu = heading_deg * kPi / 180.0;
      WaveComponent w;
      w.omega = 1.1;
      w.heading = mu;
      w.amplitude = 0.8;
      w.phase = 0.4;
      RaoFunction raos = [&](double, const std::vector<double>& omegas) {
        Eigen::MatrixXcd h(2, omegas.size());
        h.row(0).setConstant(1.0);
        h.row(1).setConstant(std::polar(1.0, psi));
        return h;
      };
      const double rate = 5.0;
      const Eigen::MatrixXd x = simulateMotions({w}, raos, 2, speed, beta, g, rate, 200);
      const double k = w.omega * w.omega / g;
      const double omega_e = encounterFrequency(w.omega, speed, beta, mu, g);
      for (int n = 0; n < 200; n += 7) {
        const double t = n / rate;
        const double px = speed * t * std::cos(beta), py = speed * t * std::sin(beta);  // G on the track
        const double eta = w.amplitude * std::cos(w.omega * t - k * (px * std::cos(mu) + py * std::sin(mu)) + w.phase);
        EXPECT_NEAR(x(n, 0), eta, 1e-9) << "U " << speed << " mu " << heading_deg;
        // the motion leads the elevation by psi in the time factor exp(+i |omega_e| t)
        const double elevation_phase = omega_e >= 0.0 ? w.phase : -w.phase;
        EXPECT_NEAR(x(n, 1), w.amplitude * std::cos(std::abs(omega_e) * t + elevation_phase + psi), 1e-9);
      }
      if (speed == 12.0 && heading_deg == 30.0) {
        EXPECT_LT(omega_e, 0.0);  // the case is exercised
      }
    }
  }
}

TEST(SeaStateSimulation, ComponentsAreRayleighWithUniformPhasesAndTheSeaVariance) {
  SeaSpectrum sea{2.0, 9.0, 2.0};
  sea.spreading_exponent = 4.0;
  SeaSimulationOptions options;
  options.frequency_count = 300;
  options.direction_count = 36;
  options.seed = 3;
  const std::vector<WaveComponent> c = waveComponents({sea}, options);
  ASSERT_EQ(c.size(), 300u * 36u);
  const SpectralQuadrature q = spectralQuadrature(sea, 1, 1);
  const double d_omega = (q.omega_high - q.omega_low) / options.frequency_count;
  const double dtheta = 2.0 * kPi / options.direction_count;
  double total = 0.0, expected = 0.0, weight_squares = 0.0, normalised = 0.0, above = 0.0, cosine = 0.0;
  double sum_d = 0.0;
  for (int d = 0; d < options.direction_count; ++d)  // the bins' D weights (as the generator: 16 midpoints)
    for (int s = 0; s < 16; ++s) sum_d += spreadingFunction(4.0, d * dtheta + dtheta * ((s + 0.5) / 16 - 0.5)) * dtheta / 16;
  for (const WaveComponent& w : c) {
    double dw = 0.0;
    const double centre = wrapAngle(w.heading - sea.mean_direction);
    for (int s = 0; s < 16; ++s) dw += spreadingFunction(4.0, centre + dtheta * ((s + 0.5) / 16 - 0.5)) * dtheta / 16;
    const double weight = spectralDensity(sea, w.omega) * d_omega * dw / sum_d;  // E[a^2 / 2]
    total += w.amplitude * w.amplitude / 2.0;
    expected += weight;
    weight_squares += weight * weight;
    normalised += w.amplitude * w.amplitude / (2.0 * weight);
    above += (w.amplitude * w.amplitude / (2.0 * weight) > 1.0) ? 1.0 : 0.0;
    cosine += std::cos(w.phase);
  }
  const double n = static_cast<double>(c.size());
  // exponential a^2/(2w): mean 1, standard deviation 1; P(> 1) = 1/e; 5 sigma
  EXPECT_NEAR(normalised / n, 1.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(above / n, std::exp(-1.0), 5.0 * std::sqrt(std::exp(-1.0) * (1 - std::exp(-1.0)) / n));
  EXPECT_NEAR(cosine / n, 0.0, 5.0 * std::sqrt(0.5 / n));  // uniform phases: var(cos) = 1/2
  // the realisation's variance: mean sum w, standard deviation sqrt(sum w^2) (exponential terms);
  // the weights sum to m0 within the range (99.9 %) to the frequency jitter's sampling error
  EXPECT_NEAR(total, expected, 5.0 * std::sqrt(weight_squares));
  EXPECT_NEAR(expected / (sea.significant_wave_height * sea.significant_wave_height / 16.0), 1.0, 0.02);
  // the time series of a unit RAO at U = 0 has that variance: the sample variance of a Gaussian
  // process over T has the variance (2 pi / T) int S^2 d omega (Parseval on R(tau)^2); 5 sigma
  RaoFunction unit = [](double, const std::vector<double>& omegas) {
    return Eigen::MatrixXcd::Ones(1, omegas.size()).eval();
  };
  const double duration = 21600.0;
  const Eigen::MatrixXd eta = simulateMotions(c, unit, 1, 0.0, 0.0, 9.81, 1.0, static_cast<int>(duration));
  const double variance = (eta.array() - eta.mean()).square().mean();
  double s2 = 0.0;
  for (int i = 0; i < 4000; ++i) {
    const double w = q.omega_low + (q.omega_high - q.omega_low) * (i + 0.5) / 4000;
    s2 += std::pow(spectralDensity(sea, w), 2) * (q.omega_high - q.omega_low) / 4000;
  }
  EXPECT_NEAR(variance, total, 5.0 * std::sqrt(2.0 * kPi * s2 / duration));
}

TEST(SeaStateSimulation, NoiseHasTheRequestedRatio) {
  Eigen::MatrixXd x(20000, 2);
  for (int i = 0; i < x.rows(); ++i) {
    x(i, 0) = 3.0 * std::sin(0.01 * i);
    x(i, 1) = 0.2 * std::cos(0.03 * i);
  }
  const Eigen::MatrixXd clean = x;
  addMeasurementNoise(x, 10.0, 4);
  for (int j = 0; j < 2; ++j) {
    const double sd = std::sqrt((clean.col(j).array() - clean.col(j).mean()).square().mean());
    const double noise = std::sqrt((x.col(j) - clean.col(j)).array().square().mean());
    // sample standard deviation of 20000 normals: relative error 1/sqrt(2 n) = 0.5 %; 5 sigma
    EXPECT_NEAR(noise / (sd / 10.0), 1.0, 0.025);
  }
  EXPECT_THROW(addMeasurementNoise(x, 0.0, 1), std::invalid_argument);
}

}  // namespace
