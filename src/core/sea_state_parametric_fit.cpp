// Parametric sea-state fit (sea_state_parametric_fit.hpp; docs/theory/SEA_STATE_ESTIMATION.md,
// "Parametric fit").
#include "drift_seakeeping/sea_state_parametric_fit.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/request_limits.hpp"

namespace drift_seakeeping::core {
namespace {

constexpr int kParametersPerPartition = 4;  // ln Hs, ln Tp, mean direction, ln s

struct Bounds {
  double ln_tp_low, ln_tp_high, ln_s_low, ln_s_high;
};

std::vector<SeaSpectrum> partitionsOf(const Eigen::VectorXd& p, double gamma) {
  std::vector<SeaSpectrum> out;
  for (Eigen::Index k = 0; k + kParametersPerPartition <= p.size(); k += kParametersPerPartition) {
    SeaSpectrum s{std::exp(p(k)), std::exp(p(k + 1)), wrapAngle(p(k + 2))};
    s.gamma = gamma;
    s.spreading_exponent = std::exp(p(k + 3));
    out.push_back(s);
  }
  return out;
}

void clampToBounds(Eigen::VectorXd& p, const Bounds& b) {
  for (Eigen::Index k = 0; k < p.size(); k += kParametersPerPartition) {
    p(k) = std::clamp(p(k), std::log(1e-3), std::log(kMaxSignificantWaveHeight) - 1e-9);  // exp stays <= 30 m
    p(k + 1) = std::clamp(p(k + 1), b.ln_tp_low, b.ln_tp_high);
    p(k + 3) = std::clamp(p(k + 3), b.ln_s_low, b.ln_s_high);
  }
}

struct FitResult {
  Eigen::VectorXd p;
  double misfit = std::numeric_limits<double>::infinity();
  int iterations = 0;
};

/// Levenberg-Marquardt on misfit(E(p)) with the Gauss-Newton Hessian 2 J'QJ.
FitResult levenbergMarquardt(const CrossSpectrumFit& problem, Eigen::VectorXd p, const Bounds& bounds,
                             const ParametricFitOptions& options) {
  auto spectrum = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    try {
      return sampleDirectionalSpectrum(partitionsOf(x, options.gamma), problem.grid);
    } catch (const std::invalid_argument&) {  // a parameter set the spectrum refuses: no step there
      return Eigen::VectorXd::Constant(problem.grid.size(), std::numeric_limits<double>::quiet_NaN());
    }
  };
  clampToBounds(p, bounds);
  FitResult r;
  r.p = p;
  Eigen::VectorXd e = spectrum(p);
  r.misfit = problem.misfit(e);
  double lambda = 1e-3;
  const Eigen::Index k = p.size();
  for (int it = 0; it < options.max_iterations; ++it) {
    ++r.iterations;
    Eigen::MatrixXd jacobian(e.size(), k);  // central differences
    for (Eigen::Index c = 0; c < k; ++c) {
      const double h = 1e-4;
      Eigen::VectorXd plus = r.p, minus = r.p;
      plus(c) += h;
      minus(c) -= h;
      jacobian.col(c) = (spectrum(plus) - spectrum(minus)) / (2.0 * h);
    }
    const Eigen::VectorXd gradient = 2.0 * jacobian.transpose() * (problem.q * e - problem.gy);
    const Eigen::MatrixXd hessian = 2.0 * jacobian.transpose() * problem.q * jacobian;
    bool improved = false;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
      Eigen::MatrixXd damped = hessian;
      damped.diagonal() += lambda * hessian.diagonal().cwiseMax(1e-12 * hessian.diagonal().maxCoeff());
      Eigen::VectorXd trial = r.p - Eigen::LDLT<Eigen::MatrixXd>(damped).solve(gradient);
      clampToBounds(trial, bounds);
      if (!trial.allFinite()) {
        lambda *= 10.0;
        continue;
      }
      const Eigen::VectorXd e_trial = spectrum(trial);
      const double f = problem.misfit(e_trial);
      if (std::isfinite(f) && f < r.misfit) {
        const double decrease = r.misfit - f;
        r.p = trial;
        e = e_trial;
        r.misfit = f;
        lambda = std::max(lambda / 3.0, 1e-9);
        improved = true;
        if (decrease <= 1e-12 * std::max(f, 1e-300)) return r;
      } else {
        lambda *= 4.0;
      }
    }
    if (!improved) break;
  }
  return r;
}

Eigen::VectorXd parametersOf(const std::vector<SeaSpectrum>& partitions, const ParametricFitOptions& options) {
  Eigen::VectorXd p(kParametersPerPartition * static_cast<Eigen::Index>(partitions.size()));
  for (std::size_t i = 0; i < partitions.size(); ++i) {
    const SeaSpectrum& s = partitions[i];
    const double spreading = s.spreading_exponent > 0.0 ? s.spreading_exponent : options.max_spreading;
    p.segment(kParametersPerPartition * i, kParametersPerPartition) << std::log(s.significant_wave_height),
        std::log(s.peak_period), s.mean_direction,
        std::log(std::clamp(spreading, options.min_spreading, options.max_spreading));
  }
  return p;
}

}  // namespace

CrossSpectrumFit crossSpectrumFit(const CrossSpectrumModel& model, const std::vector<Eigen::MatrixXcd>& measured,
                                  const std::vector<std::size_t>& bins, const std::vector<double>& scale) {
  const int nc = model.channels;
  if (static_cast<int>(scale.size()) != nc) throw std::invalid_argument("crossSpectrumFit: one scale per channel");
  const int rows = nc * nc * static_cast<int>(bins.size());
  const int n = model.grid.size();
  Eigen::MatrixXd g(rows, n);
  Eigen::VectorXd y(rows);
  int row = 0;
  for (std::size_t m : bins) {
    const Eigen::MatrixXcd& kernel = model.kernels.at(m);
    const Eigen::MatrixXcd& data = measured.at(m);
    for (int j = 0; j < nc; ++j)
      for (int k = j; k < nc; ++k) {
        if (!(scale[j] > 0.0) || !(scale[k] > 0.0)) {
          g.row(row).setZero();  // a zero equation: no effect on Q, G'y, the misfit
          y(row++) = 0.0;
          if (k != j) {
            g.row(row).setZero();
            y(row++) = 0.0;
          }
          continue;
        }
        const double w = 1.0 / std::sqrt(scale[j] * scale[k]);
        g.row(row) = w * kernel.row(j * nc + k).real();
        y(row++) = w * data(j, k).real();
        if (k == j) continue;
        g.row(row) = w * kernel.row(j * nc + k).imag();
        y(row++) = w * data(j, k).imag();
      }
  }
  CrossSpectrumFit fit;
  fit.grid = model.grid;
  fit.q = g.transpose() * g;
  fit.gy = g.transpose() * y;
  fit.yy = y.squaredNorm();
  fit.rows = rows;
  return fit;
}

ParametricSeaFit fitParametricSea(const CrossSpectrumFit& problem, const std::vector<SeaSpectrum>& start,
                                  const ParametricFitOptions& options) {
  if (start.empty()) throw std::invalid_argument("parametric fit: no start partition");
  if (options.max_partitions < 1 || options.max_partitions > 2)
    throw std::invalid_argument("parametric fit: max_partitions must be 1 or 2");
  if (!(options.min_spreading > 0.0 && options.min_spreading < options.max_spreading) ||
      !(options.min_peak_period > 0.0 && options.min_peak_period < options.max_peak_period) ||
      !(options.gamma >= 1.0) || options.max_iterations < 1)
    throw std::invalid_argument("parametric fit: bounds, gamma or iterations out of range");
  const Bounds bounds{std::log(options.min_peak_period), std::log(options.max_peak_period),
                      std::log(options.min_spreading), std::log(options.max_spreading)};
  ParametricSeaFit out;
  double best_bic = std::numeric_limits<double>::infinity();
  const int most = std::min<int>(options.max_partitions, static_cast<int>(start.size()));
  for (int count = 1; count <= most; ++count) {
    std::vector<SeaSpectrum> first(start.begin(), start.begin() + count);
    if (count == 1) {  // one partition carrying the start's total energy
      double m0 = 0.0;
      for (const SeaSpectrum& s : start) m0 += s.significant_wave_height * s.significant_wave_height;
      first[0].significant_wave_height = std::sqrt(m0);
    }
    const FitResult r = levenbergMarquardt(problem, parametersOf(first, options), bounds, options);
    out.iterations += r.iterations;
    if (!std::isfinite(r.misfit)) continue;
    const int k = kParametersPerPartition * count;
    const double bic = problem.rows * std::log(std::max(r.misfit, 1e-300) / problem.rows) + k * std::log(problem.rows);
    if (bic < best_bic) {
      best_bic = bic;
      out.valid = true;
      out.partitions = partitionsOf(r.p, options.gamma);
      out.misfit = r.misfit;
      out.bic = bic;
      out.flags.clear();
      for (Eigen::Index i = 0; i < r.p.size(); i += kParametersPerPartition) {
        if (r.p(i + 3) <= bounds.ln_s_low + 1e-9 || r.p(i + 3) >= bounds.ln_s_high - 1e-9)
          out.flags.push_back("spreading_at_bound");
        if (r.p(i + 1) <= bounds.ln_tp_low + 1e-9 || r.p(i + 1) >= bounds.ln_tp_high - 1e-9)
          out.flags.push_back("peak_period_at_bound");
      }
    }
  }
  std::sort(out.partitions.begin(), out.partitions.end(), [](const SeaSpectrum& a, const SeaSpectrum& b) {
    return a.significant_wave_height > b.significant_wave_height;
  });
  out.flags.erase(std::unique(out.flags.begin(), out.flags.end()), out.flags.end());
  return out;
}

}  // namespace drift_seakeeping::core
