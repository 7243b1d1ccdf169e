// Welch cross-spectra (welch_spectra.hpp). Scaling: with the window w_n and X_m = sum_n w_n x_n
// exp(-2 pi i m n / N), the one-sided density per rad/s is 2 dt / (2 pi sum w_n^2) X_j conj(X_k),
// so that by Parseval the sum over the bins times d omega is the windowed variance.
#include "drift_seakeeping/welch_spectra.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/FFT>

#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping::core {

double CrossSpectra::coherence(std::size_t bin, int j, int k) const {
  const Eigen::MatrixXcd& s = density.at(bin);
  const double p = s(j, j).real() * s(k, k).real();
  return p > 0.0 ? std::norm(s(j, k)) / p : 0.0;
}

double welchSpectralWindow(int segment_samples, double offset_bins) {
  const double n = segment_samples;
  auto dirichlet = [n](double nu) {  // |sum_{k<N} exp(-2 pi i nu k / N)|, signed: sin(pi nu) / sin(pi nu / N)
    const double s = std::sin(kPi * nu / n);
    return std::abs(s) < 1e-12 ? n * std::cos(kPi * nu) / std::cos(kPi * nu / n) : std::sin(kPi * nu) / s;
  };
  // D(nu) = exp(-i pi nu (N - 1) / N) sin(pi nu) / sin(pi nu / N); relative to that phase,
  // D(nu -+ 1) carries exp(+-i pi (N - 1) / N) = -exp(-+i pi / N)
  const std::complex<double> lower = -std::polar(1.0, -kPi / n);  // for D(nu - 1)
  const std::complex<double> w = 0.5 * dirichlet(offset_bins) - 0.25 * dirichlet(offset_bins - 1.0) * lower -
                                 0.25 * dirichlet(offset_bins + 1.0) * std::conj(lower);
  const double window_power = 3.0 * n / 8.0;  // sum of the periodic Hann window squared
  return std::norm(w) / (n * window_power);
}

CrossSpectra welchCrossSpectra(const Eigen::MatrixXd& signals, double sample_rate, const WelchOptions& options) {
  if (!(sample_rate > 0.0) || !std::isfinite(sample_rate)) throw std::invalid_argument("sample_rate must be > 0");
  if (!(options.segment_duration > 0.0)) throw std::invalid_argument("segment_duration must be > 0");
  if (!(options.overlap >= 0.0 && options.overlap < 1.0)) throw std::invalid_argument("overlap must be in [0, 1)");
  if (!signals.allFinite()) throw std::invalid_argument("signals: every sample must be finite");
  const double dt = 1.0 / sample_rate;
  // Power of two nearest (in the log) to the requested segment length.
  const double wanted = std::max(8.0, options.segment_duration * sample_rate);
  const int n = 1 << static_cast<int>(std::lround(std::log2(wanted)));
  const Eigen::Index samples = signals.rows();
  const int channels = static_cast<int>(signals.cols());
  if (samples < n || channels < 1)
    throw std::invalid_argument("signals: " + std::to_string(samples) + " samples, fewer than one segment of " +
                                std::to_string(n));
  const int step = std::max(1, static_cast<int>(std::lround(n * (1.0 - options.overlap))));
  const int segments = static_cast<int>((samples - n) / step) + 1;

  Eigen::VectorXd window(n);  // periodic Hann
  for (int i = 0; i < n; ++i) window(i) = 0.5 - 0.5 * std::cos(2.0 * kPi * i / n);
  const double window_power = window.squaredNorm();

  const int bins = n / 2 - 1;  // leave out DC and Nyquist
  CrossSpectra out;
  out.segment_samples = n;
  out.segments = segments;
  out.frequency_step = 2.0 * kPi / (n * dt);
  out.density.assign(bins, Eigen::MatrixXcd::Zero(channels, channels));
  for (int m = 1; m <= bins; ++m) out.frequencies.push_back(m * out.frequency_step);

  Eigen::FFT<double> fft;
  std::vector<double> segment(n);
  std::vector<std::complex<double>> spectrum;
  Eigen::MatrixXcd amplitudes(bins, channels);
  for (int s = 0; s < segments; ++s) {
    const Eigen::Index first = static_cast<Eigen::Index>(s) * step;
    for (int c = 0; c < channels; ++c) {
      const double mean = options.remove_mean ? signals.col(c).segment(first, n).mean() : 0.0;
      for (int i = 0; i < n; ++i) segment[i] = window(i) * (signals(first + i, c) - mean);
      fft.fwd(spectrum, segment);  // X_m = sum x_n exp(-2 pi i m n / N)
      for (int m = 1; m <= bins; ++m) amplitudes(m - 1, c) = spectrum[m];
    }
    for (int m = 0; m < bins; ++m)
      out.density[m] += amplitudes.row(m).transpose() * amplitudes.row(m).conjugate();
  }
  const double scale = 2.0 * dt / (2.0 * kPi * window_power * segments);
  for (auto& d : out.density) d *= scale;
  return out;
}

}  // namespace drift_seakeeping::core
