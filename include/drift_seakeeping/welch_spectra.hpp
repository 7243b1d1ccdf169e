// Welch estimate of the auto- and cross-spectra of sampled signals: Hann-windowed segments with
// 50 % overlap, averaged periodograms, one-sided in angular frequency.
//
// Phase convention (conventions.hpp): a signal x(t) = Re{X exp(+i omega t)} has the complex
// amplitude X, so the cross-spectrum S_jk = E[X_j conj(X_k)] has the phase of channel j minus the
// phase of channel k (positive when j leads k). This is the convention of the RAOs: a response
// with RAO H_j in a sea of spectrum S has S_jk = H_j conj(H_k) S. Units: [unit_j unit_k s/rad],
// with the integral of S_jj over omega from 0 to the Nyquist frequency = the variance of x_j.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace drift_seakeeping::core {

struct WelchOptions {
  double segment_duration = 256.0;  ///< [s]; the segment has the power of two of samples nearest to it
  double overlap = 0.5;             ///< fraction of a segment shared with the next, in [0, 1)
  bool remove_mean = true;          ///< subtract each segment's mean before windowing
};

struct CrossSpectra {
  std::vector<double> frequencies;         ///< omega_m = 2 pi m / (N dt) [rad/s], m = 1 .. N/2 - 1
  std::vector<Eigen::MatrixXcd> density;   ///< [bin] channels x channels, Hermitian [unit^2 s/rad]
  double frequency_step = 0.0;             ///< d omega = 2 pi / (N dt) [rad/s]
  int segment_samples = 0;                 ///< N
  int segments = 0;                        ///< K, the number of averaged segments
  /// Magnitude-squared coherence |S_jk|^2 / (S_jj S_kk) of bin m (1 on the diagonal; 0 where a
  /// channel has no power).
  double coherence(std::size_t bin, int j, int k) const;
};

/// The spectral window of the estimate: the expected Welch density at a bin is the true density
/// convolved with K, E[S_hat(omega_m)] = integral K(nu) S(omega_m - nu d omega) d nu, nu in bins.
/// K(nu) = |W(nu)|^2 / (N sum w^2) for the periodic Hann window of N samples, whose transform is
/// W(nu) = D(nu)/2 - D(nu - 1)/4 - D(nu + 1)/4 with |D(nu)| = |sin(pi nu) / sin(pi nu / N)|;
/// its integral over one period (N bins) is 1 (Parseval). For a smooth spectrum 60 % of a bin's
/// power stays in it and 19.7 % goes to each neighbour.
double welchSpectralWindow(int segment_samples, double offset_bins);

/// Welch cross-spectra of `signals` (samples x channels, uniformly sampled at `sample_rate` [Hz]).
/// Throws std::invalid_argument if the record is shorter than one segment, the rate is not
/// positive or a sample is not finite.
CrossSpectra welchCrossSpectra(const Eigen::MatrixXd& signals, double sample_rate, const WelchOptions& options = {});

}  // namespace drift_seakeeping::core
