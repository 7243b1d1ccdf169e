// Time series of the ship's motions in a short-crested irregular sea: a sum of wave components
// with random, non-equidistant frequencies, Rayleigh-distributed amplitudes and random phases,
// each moving the ship through its RAO (motion_raos.hpp) at the encounter frequency
// omega_e = omega - k U cos(mu - beta). The generator of the sea-state benchmark and of
// `drift_seakeeping_cli simulate-motions` (docs/theory/SEA_STATE_ESTIMATION.md).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "drift_seakeeping/motion_raos.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"

namespace drift_seakeeping::core {

/// One wave component: elevation at G Re{amplitude exp(i (omega_e t + phase))}.
struct WaveComponent {
  double omega = 0.0;      ///< absolute frequency [rad/s]
  double heading = 0.0;    ///< relative heading mu [rad], the direction it travels towards
  double amplitude = 0.0;  ///< [m]
  double phase = 0.0;      ///< [rad]
};

struct SeaSimulationOptions {
  /// Frequency bins over the union of the partitions' ranges (99.9 % of each one's energy,
  /// spectralQuadrature); each component's frequency is uniformly random within its bin.
  int frequency_count = 300;
  /// Direction bins over the full circle for a spread partition (equal bins, the first centred on
  /// its mean direction); a long-crested partition has its components at its mean direction.
  int direction_count = 36;
  /// Rayleigh amplitudes (a^2 exponential with mean 2 S dw D dtheta); false: the deterministic
  /// amplitude sqrt(2 S dw D dtheta) of each component.
  bool rayleigh_amplitudes = true;
  std::uint64_t seed = 1;
};

/// The components of a sea made of one or more partitions (each a SeaSpectrum with its mean
/// direction relative to the ship, mu). The expected variance of the elevation is the sum of the
/// partitions' m0 within the range (an unbiased Monte-Carlo estimate of each bin's energy).
std::vector<WaveComponent> waveComponents(const std::vector<SeaSpectrum>& partitions,
                                          const SeaSimulationOptions& options);

/// Motions (samples x channels, columns in the order of `channels`) at the times t_n = n / rate
/// [s], n = 0 .. samples - 1, of the ship at speed U and drift angle beta in the components.
/// `raos` must be made for the same speed and drift angle. Each component contributes
/// Re{H a exp(i (omega_e t + phase))} for omega_e >= 0 and Re{H a exp(-i phase) exp(i |omega_e| t)}
/// for omega_e < 0 (the RAO convention of motion_raos.hpp).
Eigen::MatrixXd simulateMotions(const std::vector<WaveComponent>& components, const RaoFunction& raos,
                                std::size_t channel_count, double speed, double drift_angle, double gravity,
                                double rate, int samples);

/// Adds independent white Gaussian noise to each column, of standard deviation (the column's
/// standard deviation) / snr; snr = the ratio of the standard deviations (not dB), > 0.
void addMeasurementNoise(Eigen::MatrixXd& motions, double snr, std::uint64_t seed);

}  // namespace drift_seakeeping::core
