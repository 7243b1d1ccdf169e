// The parametric option of the sea-state estimator (docs/theory/SEA_STATE_ESTIMATION.md,
// "Parametric fit"): one or two JONSWAP partitions with cos-2s spreading fitted to the same
// weighted cross-spectrum equations as the non-parametric estimate.
//
// The measured cross-spectra, each channel pair normalised by the channels' variances, are the
// real equations G E = y of the forward model (sea_state_forward_model.hpp) for the grid spectrum
// E; the misfit of a spectrum is |G E - y|^2 = yy - 2 gy.E + E' Q E with Q = G'G, gy = G'y. A
// partition has four parameters (ln Hs, ln Tp, mean direction, ln s; gamma fixed). The grid
// spectrum of a parameter set is sampleDirectionalSpectrum, so the fit and the non-parametric
// estimate see the same discretisation. Levenberg-Marquardt on the Gauss-Newton Hessian
// 2 J'QJ (J = dE/dp by central differences) from a start taken from the non-parametric estimate's
// partitions; one partition and (when the watershed found two or more) two are fitted, and the
// one of smaller BIC = rows ln(misfit / rows) + k ln(rows) is kept.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "drift_seakeeping/sea_state_forward_model.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"

namespace drift_seakeeping::core {

/// The weighted least-squares problem on a grid spectrum: misfit(E) = yy - 2 gy.E + E' Q E.
struct CrossSpectrumFit {
  DirectionalGrid grid;
  Eigen::MatrixXd q;   ///< G'G, grid.size() square
  Eigen::VectorXd gy;  ///< G'y
  double yy = 0.0;     ///< |y|^2
  int rows = 0;        ///< real equations (channels^2 per bin)
  double misfit(const Eigen::VectorXd& spectrum) const { return yy - 2.0 * gy.dot(spectrum) + spectrum.dot(q * spectrum); }
};

/// The equations of the bins `bins` (indices into model.kernels and `measured`, which holds the
/// measured channels x channels cross-spectra of the same bins): for each channel pair j <= k the
/// real part and (j < k) the imaginary part, weighted by 1 / sqrt(scale_j scale_k). A channel with
/// scale <= 0 gives zero equations (it is counted in `rows` all the same).
CrossSpectrumFit crossSpectrumFit(const CrossSpectrumModel& model, const std::vector<Eigen::MatrixXcd>& measured,
                                  const std::vector<std::size_t>& bins, const std::vector<double>& scale);

struct ParametricFitOptions {
  int max_partitions = 2;  ///< 1 or 2
  double gamma = 3.3;      ///< JONSWAP peak enhancement of every partition [-]
  double min_spreading = 0.5, max_spreading = 100.0;  ///< bounds of s [-]
  double min_peak_period = 3.0, max_peak_period = 25.0;  ///< bounds of Tp [s]
  int max_iterations = 80;
};

struct ParametricSeaFit {
  bool valid = false;                ///< false: no fit converged from the start given
  std::vector<SeaSpectrum> partitions;  ///< the fitted partitions, largest Hs first
  double misfit = 0.0;               ///< |G E - y|^2 of the fitted spectrum [-]
  double bic = 0.0;                  ///< of the partition count kept [-]
  int iterations = 0;                ///< Levenberg-Marquardt iterations, all fits
  std::vector<std::string> flags;    ///< "spreading_at_bound", "peak_period_at_bound"
};

/// The fit from the start `start` (one or more partitions, e.g. the non-parametric estimate's; the
/// largest two are used, their spreading exponents clipped to the bounds, 0 taken as the upper
/// bound). Throws std::invalid_argument for an empty start or options outside their ranges.
ParametricSeaFit fitParametricSea(const CrossSpectrumFit& problem, const std::vector<SeaSpectrum>& start,
                                  const ParametricFitOptions& options = {});

}  // namespace drift_seakeeping::core
