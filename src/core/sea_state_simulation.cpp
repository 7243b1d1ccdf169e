// Irregular-sea motion time series (sea_state_simulation.hpp).
#include "drift_seakeeping/sea_state_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <random>
#include <stdexcept>

#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping::core {

std::vector<WaveComponent> waveComponents(const std::vector<SeaSpectrum>& partitions,
                                          const SeaSimulationOptions& options) {
  if (partitions.empty()) throw std::invalid_argument("sea: at least one partition");
  if (options.frequency_count < 1) throw std::invalid_argument("frequency_count must be >= 1");
  if (options.direction_count < 1) throw std::invalid_argument("direction_count must be >= 1");
  double low = 1e300, high = 0.0;
  for (const SeaSpectrum& p : partitions) {
    const SpectralQuadrature q = spectralQuadrature(p, 1, 1);  // checks the fields, gives the range
    low = std::min(low, q.omega_low);
    high = std::max(high, q.omega_high);
  }
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double d_omega = (high - low) / options.frequency_count;
  std::vector<WaveComponent> out;
  for (const SeaSpectrum& p : partitions) {
    // direction bins and their weights (integral of D over the bin, by 16-point midpoints)
    std::vector<std::pair<double, double>> directions;
    if (p.spreading_exponent == 0.0) {
      directions.emplace_back(p.mean_direction, 1.0);
    } else {
      const int n = options.direction_count;
      const double width = 2.0 * kPi / n;
      double total = 0.0;
      for (int d = 0; d < n; ++d) {
        const double centre = d * width;  // relative to the mean
        double w = 0.0;
        for (int s = 0; s < 16; ++s)
          w += spreadingFunction(p.spreading_exponent, centre + width * ((s + 0.5) / 16.0 - 0.5)) * width / 16.0;
        directions.emplace_back(wrapAngle(p.mean_direction + centre), w);
        total += w;
      }
      for (auto& d : directions) d.second /= total;
    }
    for (int i = 0; i < options.frequency_count; ++i) {
      const double omega = low + (i + uniform(rng)) * d_omega;
      const double energy = spectralDensity(p, omega) * d_omega;
      for (const auto& [heading, weight] : directions) {
        const double mean_square = 2.0 * energy * weight;
        const double u = uniform(rng);
        WaveComponent c;
        c.omega = omega;
        c.heading = heading;
        c.amplitude = options.rayleigh_amplitudes ? std::sqrt(-mean_square * std::log(1.0 - u)) : std::sqrt(mean_square);
        c.phase = 2.0 * kPi * uniform(rng);
        if (c.amplitude > 0.0) out.push_back(c);
      }
    }
  }
  return out;
}

Eigen::MatrixXd simulateMotions(const std::vector<WaveComponent>& components, const RaoFunction& raos,
                                std::size_t channel_count, double speed, double drift_angle, double gravity,
                                double rate, int samples) {
  if (!(rate > 0.0)) throw std::invalid_argument("rate must be > 0");
  if (samples < 1) throw std::invalid_argument("samples must be >= 1");
  // RAOs per heading, all frequencies of that heading in one call
  std::map<double, std::vector<std::size_t>> by_heading;
  for (std::size_t c = 0; c < components.size(); ++c) by_heading[components[c].heading].push_back(c);
  // per component: complex coefficient per channel (H times the amplitude factor) and |omega_e|
  Eigen::MatrixXcd coefficient(channel_count, components.size());
  std::vector<double> frequency(components.size());
  for (const auto& [heading, indices] : by_heading) {
    std::vector<double> omegas;
    for (std::size_t c : indices) omegas.push_back(components[c].omega);
    const Eigen::MatrixXcd h = raos(heading, omegas);
    if (static_cast<std::size_t>(h.rows()) != channel_count || static_cast<std::size_t>(h.cols()) != omegas.size())
      throw std::invalid_argument("raos: wrong size");
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const WaveComponent& w = components[indices[k]];
      const double omega_e = encounterFrequency(w.omega, speed, drift_angle, w.heading, gravity);
      // elevation at G Re{a e^{i phase} e^{i omega_e t}}; for omega_e < 0 = Re{a e^{-i phase} e^{i |omega_e| t}}
      const std::complex<double> a = std::polar(w.amplitude, omega_e >= 0.0 ? w.phase : -w.phase);
      coefficient.col(indices[k]) = h.col(k) * a;
      frequency[indices[k]] = std::abs(omega_e);
    }
  }
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(samples, channel_count);
  const double dt = 1.0 / rate;
  const int block = 512;  // exact phasors at the start of each block, rotations inside
  std::vector<std::complex<double>> phasor(components.size()), rotation(components.size());
  for (std::size_t c = 0; c < components.size(); ++c) rotation[c] = std::polar(1.0, frequency[c] * dt);
  for (int first = 0; first < samples; first += block) {
    for (std::size_t c = 0; c < components.size(); ++c) phasor[c] = std::polar(1.0, frequency[c] * first * dt);
    const int last = std::min(samples, first + block);
    std::vector<double> sum(channel_count);
    for (int n = first; n < last; ++n) {
      std::fill(sum.begin(), sum.end(), 0.0);
      for (std::size_t c = 0; c < components.size(); ++c) {
        const std::complex<double> z = phasor[c];
        for (std::size_t j = 0; j < channel_count; ++j) {
          const std::complex<double> q = coefficient(j, c);
          sum[j] += q.real() * z.real() - q.imag() * z.imag();
        }
        phasor[c] = z * rotation[c];
      }
      for (std::size_t j = 0; j < channel_count; ++j) out(n, j) = sum[j];
    }
  }
  return out;
}

void addMeasurementNoise(Eigen::MatrixXd& motions, double snr, std::uint64_t seed) {
  if (!(snr > 0.0) || !std::isfinite(snr)) throw std::invalid_argument("snr must be > 0");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (Eigen::Index j = 0; j < motions.cols(); ++j) {
    const double mean = motions.col(j).mean();
    const double sd = std::sqrt((motions.col(j).array() - mean).square().mean());
    for (Eigen::Index n = 0; n < motions.rows(); ++n) motions(n, j) += sd / snr * normal(rng);
  }
}

}  // namespace drift_seakeeping::core
