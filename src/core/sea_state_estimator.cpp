// The Bayesian directional sea-state estimator (sea_state_estimator.hpp).
//
// Data: for each used encounter bin b and channel pair j <= k, Re Phi_jk and (j < k) Im Phi_jk,
// each divided by sqrt(s_j s_k) with s_j the variance of channel j over the whole record (so the
// channels' units and sizes do not weigh, and white measurement noise spread to the Nyquist
// frequency adds little to the used bins). With y the data, G the forward model's rows (same
// weights) and E = exp(x):
//   minimise  |y - G E|^2 + u^2 P(x),   P(x) = |D x - c|^2 + ridge |x - ghost|^2,
// D the second differences in omega (per direction, with ghost nodes at a low level beyond both
// ends, whose values make up c) and in theta (per frequency, cyclic). With R = D^T D + ridge I and
// b = D^T c + ridge ghost, P = x^T R x - 2 b^T x + const. Since only E enters the data term,
// Q = G^T G and G^T y are formed once per update and every Gauss-Newton step costs one n x n
// Cholesky factorisation (n unknowns):
//   (diag(E) Q diag(E) + u^2 R) dx = diag(E) (G^T y - Q E) - u^2 (R x - b).
// ABIC(u) = N ln(sigma^2) + ln det(diag(E) Q diag(E) + u^2 R) - ln det(u^2 R), sigma^2 = the
// minimum of the objective divided by N (Akaike 1980; Iseki & Ohtsu 2000), at the converged linearisation.
#include "drift_seakeeping/sea_state_estimator.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"

namespace drift_seakeeping::core {
namespace {

// The prior's rows: second differences of x in omega per direction, with a ghost node at the
// level `ghost` one step beyond each end (the spectrum dies away outside the grid instead of
// growing along the null space of the differences, x linear in omega), and cyclic second
// differences in theta per frequency. P(x) = |D x - c|^2 + ridge |x - ghost|^2.
struct Prior {
  Eigen::MatrixXd d;
  Eigen::VectorXd c;
};

Prior smoothnessPrior(const DirectionalGrid& grid, double ghost) {
  const int nf = grid.frequencyCount(), nd = grid.direction_count, n = grid.size();
  Prior p;
  p.d = Eigen::MatrixXd::Zero(nd * nf + nf * nd, n);
  p.c = Eigen::VectorXd::Zero(p.d.rows());
  int row = 0;
  for (int dir = 0; dir < nd; ++dir)
    for (int i = 0; i < nf; ++i, ++row) {
      for (int k = -1; k <= 1; ++k) {
        const double coef = k == 0 ? -2.0 : 1.0;
        const int j = i + k;
        if (j < 0 || j >= nf) p.c(row) -= coef * ghost;  // the fixed ghost node moves to the right-hand side
        else p.d(row, grid.index(j, dir)) += coef;
      }
    }
  for (int i = 0; i < nf; ++i)
    for (int dir = 0; dir < nd; ++dir, ++row) {
      p.d(row, grid.index(i, (dir + nd - 1) % nd)) += 1.0;
      p.d(row, grid.index(i, dir)) -= 2.0;
      p.d(row, grid.index(i, (dir + 1) % nd)) += 1.0;
    }
  return p;
}

// The flat spectrum E = level that fits `fit` best: the minimiser of |G E - y|^2 along E = 1.
double bestFlatLevel(const CrossSpectrumFit& fit) {
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(fit.q.rows());
  return fit.gy.sum() / ones.dot(fit.q * ones);
}

// Each channel's variance over the used bins in the isotropic sea of the flat level that fits
// `fit` best (zero when that level is not positive): Phi_jj of E = level summed over the bins.
std::vector<double> isotropicChannelVariances(const CrossSpectrumModel& model, const CrossSpectrumFit& fit,
                                              const std::vector<std::size_t>& used, double bin_step) {
  const int nc = model.channels;
  const double level = bestFlatLevel(fit);
  std::vector<double> out(nc, 0.0);
  if (!(level > 0.0)) return out;
  for (int j = 0; j < nc; ++j)
    for (std::size_t m : used) out[j] += level * model.kernels[m].row(j * nc + j).sum().real() * bin_step;
  return out;
}

}  // namespace

std::string joinFlags(const std::vector<std::string>& flags) {
  std::string out;
  for (const std::string& f : flags) out += (out.empty() ? "" : ";") + f;
  return out;
}

std::vector<int> observedFrequencyCutoffs(const DirectionalGrid& grid, const std::vector<double>& used_encounter_frequencies,
                                          double bin_step, double speed, double drift_angle, double gravity) {
  std::vector<int> cutoffs(grid.direction_count, -1);
  if (used_encounter_frequencies.empty()) return cutoffs;
  const auto [low_it, high_it] = std::minmax_element(used_encounter_frequencies.begin(), used_encounter_frequencies.end());
  const double low = *low_it - 0.5 * bin_step, high = *high_it + 0.5 * bin_step;
  for (int d = 0; d < grid.direction_count; ++d) {
    for (int i = grid.frequencyCount() - 1; i >= 0; --i) {
      const double encounter =
          std::abs(encounterFrequency(grid.frequencies[i], speed, drift_angle, grid.direction(d), gravity));
      if (encounter >= low && encounter <= high) {
        cutoffs[d] = i;
        break;
      }
    }
  }
  return cutoffs;
}

void completeSpectralTail(const DirectionalGrid& grid, const std::vector<int>& cutoffs, double exponent,
                          Eigen::VectorXd& spectrum) {
  const int nf = grid.frequencyCount();
  for (int d = 0; d < grid.direction_count; ++d) {
    const int c = cutoffs.at(d);
    if (c < 0 || c + 1 >= nf) continue;
    // the cutoff node, at the edge of the data where small RAOs let its value stray, is held to at
    // most the omega^-p continuation of the node below it
    double level = spectrum(grid.index(c, d));
    if (c > 0)
      level = std::min(level, spectrum(grid.index(c - 1, d)) * std::pow(grid.frequencies[c - 1] / grid.frequencies[c], exponent));
    spectrum(grid.index(c, d)) = level;
    for (int i = c + 1; i < nf; ++i)
      spectrum(grid.index(i, d)) = level * std::pow(grid.frequencies[c] / grid.frequencies[i], exponent);
  }
}

void summariseSpectrum(const DirectionalGrid& grid, const Eigen::VectorXd& spectrum, SeaStateEstimate& out) {
  const GridSpectrumSummary summary = summariseGridSpectrum(grid, spectrum);
  out.significant_wave_height = summary.significant_wave_height;
  out.peak_period = summary.peak_period;
  out.mean_direction = summary.mean_direction;
  out.directional_spread = summary.directional_spread;
}

SeaStateEstimator::SeaStateEstimator(RaoFunction raos, std::vector<MotionChannel> channels, double speed,
                                     double drift_angle, double gravity, SeaStateEstimatorOptions options)
    : raos_(std::move(raos)),
      channels_(std::move(channels)),
      speed_(speed),
      drift_angle_(drift_angle),
      gravity_(gravity),
      options_(std::move(options)) {
  if (channels_.empty()) throw std::invalid_argument("estimator: at least one channel");
  if (options_.hyperparameters.empty()) throw std::invalid_argument("estimator: empty hyperparameter grid");
  grid_ = makeDirectionalGrid(options_.omega_low, options_.omega_high, options_.frequency_count,
                              options_.direction_count);
}

void SeaStateEstimator::ensureModel(const CrossSpectra& spectra) {
  std::vector<std::size_t> bins;
  std::vector<double> frequencies;
  for (std::size_t b = 0; b < spectra.frequencies.size(); ++b)
    if (spectra.frequencies[b] >= options_.min_encounter_frequency &&
        spectra.frequencies[b] <= options_.max_encounter_frequency) {
      bins.push_back(b);
      frequencies.push_back(spectra.frequencies[b]);
    }
  if (model_ && bins == model_bins_ && spectra.frequency_step == model_step_ &&
      spectra.segment_samples == model_segment_samples_)
    return;
  if (frequencies.empty()) throw std::invalid_argument("estimator: no Welch bin in the encounter-frequency range");
  const int nc = static_cast<int>(channels_.size());
  model_ = std::make_unique<CrossSpectrumModel>(
      options_.model_spectral_window
          ? buildWelchCrossSpectrumModel(raos_, nc, grid_, frequencies, speed_, drift_angle_, gravity_,
                                         spectra.frequency_step, spectra.segment_samples)
          : buildCrossSpectrumModel(raos_, nc, grid_, frequencies, speed_, drift_angle_, gravity_,
                                    spectra.frequency_step));
  model_bins_ = bins;
  model_step_ = spectra.frequency_step;
  model_segment_samples_ = spectra.segment_samples;
}

// The whitened power ratio of the record's halves (SeaStateEstimate::stationarity_ratio): each
// half's Welch density over the whole window's, at the bins of the encounter-frequency range where
// the whole window holds at least min_relative_power of the channel's largest bin. Whitening
// makes the sum one over many roughly independent bins (the raw variance is carried by the few
// bins of the peak, so its ratio scatters much more). When a half is shorter than one Welch
// segment, the plain variance ratio of the channels summed, each over its whole-window variance.
double SeaStateEstimator::stationarityRatio(const Eigen::MatrixXd& motions, double sample_rate,
                                            const CrossSpectra& whole) const {
  const Eigen::Index half = motions.rows() / 2;
  const int nc = static_cast<int>(motions.cols());
  CrossSpectra first, second;
  try {
    first = welchCrossSpectra(motions.topRows(half), sample_rate, options_.welch);
    second = welchCrossSpectra(motions.bottomRows(motions.rows() - half), sample_rate, options_.welch);
  } catch (const std::invalid_argument&) {
    first.frequencies.clear();
  }
  if (first.frequencies.size() == whole.frequencies.size() && second.frequencies.size() == whole.frequencies.size()) {
    std::vector<double> peak(nc, 0.0);
    for (const auto& d : whole.density)
      for (int j = 0; j < nc; ++j) peak[j] = std::max(peak[j], d(j, j).real());
    double p1 = 0.0, p2 = 0.0;
    for (std::size_t b = 0; b < whole.frequencies.size(); ++b) {
      const double w = whole.frequencies[b];
      if (w < options_.min_encounter_frequency || w > options_.max_encounter_frequency) continue;
      for (int j = 0; j < nc; ++j) {
        const double level = whole.density[b](j, j).real();
        if (!(peak[j] > 0.0) || level < options_.min_relative_power * peak[j]) continue;
        p1 += first.density[b](j, j).real() / level;
        p2 += second.density[b](j, j).real() / level;
      }
    }
    if (p1 > 0.0 && p2 > 0.0) return p2 / p1;
  }
  auto variance = [](const Eigen::VectorXd& v) { return (v.array() - v.mean()).square().mean(); };
  double v1 = 0.0, v2 = 0.0;
  for (int j = 0; j < nc; ++j) {
    const double all = variance(motions.col(j));
    if (!(all > 0.0)) continue;
    v1 += variance(motions.col(j).head(half)) / all;
    v2 += variance(motions.col(j).tail(motions.rows() - half)) / all;
  }
  return v1 > 0.0 && v2 > 0.0 ? v2 / v1 : std::numeric_limits<double>::quiet_NaN();
}

SeaStateEstimate SeaStateEstimator::estimate(const Eigen::MatrixXd& motions, double sample_rate) {
  if (motions.cols() != static_cast<Eigen::Index>(channels_.size()))
    throw std::invalid_argument("estimator: the record has " + std::to_string(motions.cols()) +
                                " columns, expected " + std::to_string(channels_.size()));
  const CrossSpectra whole = welchCrossSpectra(motions, sample_rate, options_.welch);
  SeaStateEstimate out = estimate(whole);
  out.stationarity_ratio = stationarityRatio(motions, sample_rate, whole);
  const double r = out.stationarity_ratio;
  if (r > 0.0 && std::isfinite(r) && std::max(r, 1.0 / r) > options_.max_variance_ratio) {
    out.flags.push_back("non_stationary");
    if (out.valid) {
      out.valid = false;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      out.significant_wave_height = out.peak_period = out.mean_direction = out.directional_spread = nan;
    }
  }
  return out;
}

SeaStateEstimate SeaStateEstimator::estimate(const CrossSpectra& spectra) {
  const int nc = static_cast<int>(channels_.size());
  if (spectra.density.empty() || spectra.density.front().rows() != nc)
    throw std::invalid_argument("estimator: cross-spectra of " + std::to_string(nc) + " channels expected");
  ensureModel(spectra);
  SeaStateEstimate out;
  out.grid = grid_;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto no_estimate = [&](const std::string& flag) {
    out.flags.push_back(flag);
    out.valid = false;
    out.significant_wave_height = out.peak_period = out.mean_direction = out.directional_spread = out.abic = nan;
    out.spectrum = Eigen::VectorXd::Zero(grid_.size());
    return out;
  };
  // channel scales: the variance over all bins
  std::vector<double> scale(nc, 0.0);
  for (const auto& d : spectra.density)
    for (int j = 0; j < nc; ++j) scale[j] += d(j, j).real() * spectra.frequency_step;
  // a channel without motion (roll in long-crested head seas simulated without noise: its variance
  // below 1e-12 of the largest) is inactive: it chooses no bins, and normalised by its own tiny
  // variance it would outweigh every other channel, so its equations are weighted by the quiet-
  // channel floor below (or, without the floor, it gives none)
  const double largest = *std::max_element(scale.begin(), scale.end());
  if (!(largest > 0.0)) return no_estimate("low_response");
  std::vector<bool> active(nc);
  for (int j = 0; j < nc; ++j) active[j] = scale[j] > 1e-12 * largest;
  // bins: energy and coherence
  std::vector<double> peak(nc, 0.0);
  for (std::size_t b : model_bins_)
    for (int j = 0; j < nc; ++j) peak[j] = std::max(peak[j], spectra.density[b](j, j).real());
  // coherence threshold: at most a fraction `coherence_false_alarm` of the bins of independent
  // noise passes, for the largest of the P = nc (nc - 1) / 2 pair coherences. With K_eff independent
  // segments an estimated coherence of independent signals exceeds g with probability
  // (1 - g)^(K_eff - 1) (Carter 1973), so g = 1 - (alarm / P)^(1 / (K_eff - 1)).
  const int pairs = nc * (nc - 1) / 2;
  const double k_eff = spectra.segments / 1.06;  // Hann, 50 % overlap
  const double coherence_threshold =
      pairs == 0 ? 0.0
                 : std::max(options_.min_coherence,
                            k_eff > 1.0 ? 1.0 - std::pow(options_.coherence_false_alarm / pairs, 1.0 / (k_eff - 1.0))
                                        : 1.0);
  std::vector<std::size_t> used;  // indices into the model's bins
  for (std::size_t m = 0; m < model_bins_.size(); ++m) {
    const std::size_t b = model_bins_[m];
    double power = 0.0, coherence = nc == 1 ? 1.0 : 0.0;
    for (int j = 0; j < nc; ++j) {  // the active channels only: an inactive one's residue is its own peak
      if (!active[j]) continue;
      power = std::max(power, peak[j] > 0.0 ? spectra.density[b](j, j).real() / peak[j] : 0.0);
      for (int k = j + 1; k < nc; ++k)
        if (active[k]) coherence = std::max(coherence, spectra.coherence(b, j, k));
    }
    if (power >= options_.min_relative_power && coherence >= coherence_threshold) used.push_back(m);
  }
  out.used_bins = static_cast<int>(used.size());
  out.excluded_bins = static_cast<int>(model_bins_.size() - used.size());
  if (out.used_bins < options_.min_bins) return no_estimate("few_bins");

  // the weighted real equations (crossSpectrumFit; an inactive channel has scale 0)
  std::vector<double> equation_scale(nc);
  for (int j = 0; j < nc; ++j) equation_scale[j] = active[j] ? scale[j] : 0.0;
  std::vector<Eigen::MatrixXcd> measured(model_bins_.size());
  for (std::size_t m : used) measured[m] = spectra.density[model_bins_[m]];
  CrossSpectrumFit fit = crossSpectrumFit(*model_, measured, used, equation_scale);
  // a quiet channel (SeaStateEstimatorOptions::quiet_channel_floor) is weighted by the floor
  if (options_.quiet_channel_floor > 0.0) {
    const std::vector<double> reference = isotropicChannelVariances(*model_, fit, used, spectra.frequency_step);
    bool changed = false;
    for (int j = 0; j < nc; ++j) {
      const double floor = options_.quiet_channel_floor * reference[j];
      if (floor > equation_scale[j]) {
        equation_scale[j] = floor;
        changed = true;
      }
    }
    if (changed) fit = crossSpectrumFit(*model_, measured, used, equation_scale);
  }
  const int rows = fit.rows;
  const int n = grid_.size();
  const Eigen::MatrixXd& q = fit.q;
  const Eigen::VectorXd& gy = fit.gy;
  const double yy = fit.yy;
  // flat start: the level that fits the data best
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  const double level = bestFlatLevel(fit);
  if (!(level > 0.0)) return no_estimate("low_response");
  const double ghost = std::log(level) + options_.ghost_log_level;
  const Prior prior = smoothnessPrior(grid_, ghost);
  Eigen::MatrixXd r = prior.d.transpose() * prior.d;
  r.diagonal().array() += options_.ridge;
  const Eigen::VectorXd prior_b = prior.d.transpose() * prior.c + options_.ridge * ghost * ones;  // P = x'Rx - 2b'x + .
  const double log_det_r = 2.0 * Eigen::MatrixXd(Eigen::LLT<Eigen::MatrixXd>(r).matrixL()).diagonal().array().log().sum();
  Eigen::VectorXd x = Eigen::VectorXd::Constant(n, std::log(level));

  auto data_misfit = [&](const Eigen::VectorXd& e) { return yy - 2.0 * gy.dot(e) + e.dot(q * e); };
  auto prior_value = [&](const Eigen::VectorXd& xx) {
    return (prior.d * xx - prior.c).squaredNorm() + options_.ridge * (xx.array() - ghost).square().sum();
  };
  auto objective = [&](const Eigen::VectorXd& xx, double u2) {
    const Eigen::VectorXd e = xx.array().exp().matrix();
    return data_misfit(e) + u2 * prior_value(xx);
  };

  double best_abic = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x = x;
  double best_u = options_.hyperparameters.front();
  int iterations = 0;
  const Eigen::VectorXd flat = x;
  // Gauss-Newton from `x`, returning the objective reached
  auto descend = [&](Eigen::VectorXd& xx, double u2) {
    double f = objective(xx, u2);
    Eigen::LLT<Eigen::MatrixXd> llt;
    for (int it = 0; it < options_.max_iterations; ++it) {
      ++iterations;
      const Eigen::VectorXd e = xx.array().exp().matrix();
      const Eigen::MatrixXd h = e.asDiagonal() * q * e.asDiagonal() + u2 * r;
      const Eigen::VectorXd rhs = e.cwiseProduct(gy - q * e) - u2 * (r * xx - prior_b);
      llt.compute(h);
      if (llt.info() != Eigen::Success) break;
      const Eigen::VectorXd step = llt.solve(rhs);
      double t = 1.0, f_new = f;
      Eigen::VectorXd x_new = xx;
      for (int k = 0; k < 30; ++k, t *= 0.5) {
        x_new = xx + t * step;
        f_new = objective(x_new, u2);
        if (std::isfinite(f_new) && f_new <= f) break;
      }
      if (!(std::isfinite(f_new) && f_new <= f)) break;
      const double decrease = f - f_new;
      xx = x_new;
      f = f_new;
      if (decrease <= 1e-9 * f) break;
    }
    return f;
  };
  for (double u : options_.hyperparameters) {
    const double u2 = u * u;
    // continuation from the previous hyperparameter's solution; if that has collapsed (the fit
    // explains less than half of |y|^2: where exp(x) is near 0 its gradient vanishes, and a strong
    // prior can pull the whole spectrum down before the data shape it), a second descent from the
    // flat level, kept if its objective is lower. Restarting every u from the flat level instead
    // lets small u reach rougher minima, which the ABIC then prefers (worse estimates in the
    // benchmark).
    double f = descend(x, u2);
    if (data_misfit(x.array().exp().matrix()) > 0.5 * yy) {
      Eigen::VectorXd cold = flat;
      const double f_cold = descend(cold, u2);
      if (f_cold < f) {
        x = cold;
        f = f_cold;
      }
    }
    Eigen::LLT<Eigen::MatrixXd> llt;
    // ABIC at the converged linearisation
    const Eigen::VectorXd e = x.array().exp().matrix();
    const Eigen::MatrixXd h = e.asDiagonal() * q * e.asDiagonal() + u2 * r;
    llt.compute(h);
    if (llt.info() != Eigen::Success) continue;
    const double log_det_h = 2.0 * Eigen::MatrixXd(llt.matrixL()).diagonal().array().log().sum();
    const double sigma2 = std::max(f, 1e-300) / rows;
    const double abic = rows * std::log(sigma2) + log_det_h - (n * std::log(u2) + log_det_r);
    if (abic < best_abic) {
      best_abic = abic;
      best_x = x;
      best_u = u;
    }
  }
  if (!std::isfinite(best_abic)) return no_estimate("not_converged");
  out.iterations = iterations;
  out.abic = best_abic;
  out.hyperparameter = best_u;
  out.spectrum = best_x.array().exp().matrix();
  if (options_.tail_exponent > 0.0) {  // SeaStateEstimatorOptions::tail_exponent
    std::vector<double> used_frequencies;
    for (std::size_t m : used) used_frequencies.push_back(model_->encounter_frequencies[m]);
    completeSpectralTail(grid_,
                         observedFrequencyCutoffs(grid_, used_frequencies, spectra.frequency_step, speed_,
                                                  drift_angle_, gravity_),
                         options_.tail_exponent, out.spectrum);
  }
  summariseSpectrum(grid_, out.spectrum, out);
  out.valid = true;
  // flags
  {
    const int nf = grid_.frequencyCount();
    std::vector<double> s(nf, 0.0);
    for (int d = 0; d < grid_.direction_count; ++d)
      for (int i = 0; i < nf; ++i) s[i] += out.spectrum(grid_.index(i, d));
    const double top = *std::max_element(s.begin(), s.end());
    if (s.front() > 0.2 * top || s.back() > 0.2 * top) out.flags.push_back("spectrum_at_grid_edge");
  }
  // following-sea ambiguity (SeaStateEstimatorOptions::max_folded_energy)
  if (speed_ > 1.0) {
    double folded = 0.0, total = 0.0;
    for (int d = 0; d < grid_.direction_count; ++d) {
      const double a = speed_ * std::cos(grid_.direction(d) - drift_angle_) / gravity_;
      for (int i = 0; i < grid_.frequencyCount(); ++i) {
        const double v = out.spectrum(grid_.index(i, d));
        total += v;
        if (a * grid_.frequencies[i] > 0.25) folded += v;
      }
    }
    if (std::cos(out.mean_direction - drift_angle_) > 0.5 || folded > options_.max_folded_energy * total)
      out.flags.push_back("following_sea_ambiguity");
  }
  if (out.significant_wave_height < options_.min_significant_wave_height) {
    out.flags.push_back("low_response");
    out.valid = false;
  } else if (options_.max_steepness_ratio > 0.0 && out.peak_period > 0.0 &&
             significantSteepness(out.significant_wave_height, out.peak_period, gravity_) >
                 options_.max_steepness_ratio * limitingSignificantSteepness(out.peak_period)) {
    out.flags.push_back("implausible_steepness");  // SeaStateEstimatorOptions::max_steepness_ratio
    out.valid = false;
  }
  if (!out.valid) out.significant_wave_height = out.peak_period = out.mean_direction = out.directional_spread = nan;
  if (out.valid) out.partitions = partitionSpectrum(grid_, out.spectrum, options_.partitions);
  if (out.valid && options_.parametric_fit) {  // started from the watershed's partitions
    std::vector<SeaSpectrum> start;
    for (const SpectrumPartition& p : out.partitions) {
      SeaSpectrum s{p.summary.significant_wave_height, p.summary.peak_period, p.summary.mean_direction};
      s.spreading_exponent = spreadingExponentOfSpread(p.summary.directional_spread);  // clipped by the fit
      start.push_back(s);
    }
    try {  // the option's failure leaves the non-parametric estimate standing
      out.parametric = fitParametricSea(fit, start, options_.parametric);
    } catch (const std::exception&) {
      out.parametric = ParametricSeaFit();
      out.flags.push_back("parametric_fit_failed");
    }
  }
  return out;
}

}  // namespace drift_seakeeping::core
