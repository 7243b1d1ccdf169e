// The forward model of the sea-state estimator: the cross-spectra of the ship's motions on the
// (positive) encounter frequency from a directional wave spectrum on absolute frequency x relative
// direction (docs/theory/SEA_STATE_ESTIMATION.md section 2):
//
//   Phi_jk(omega_e) = sum_theta dtheta sum over the roots omega_r of |omega - a omega^2| = omega_e
//                     of H_j(omega_r, theta) conj(H_k(omega_r, theta)) E(omega_r, theta) / |1 - 2 a omega_r|,
//   a = U cos(theta - beta) / g   (omega_e = omega - k U cos(mu - beta), deep water).
//
// The Doppler term uses theta - beta (the track), the RAOs use theta (body axes). In following
// seas at speed there are up to three roots, two of which merge at the caustic
// omega_e = 1/(4a) where the Jacobian vanishes and the density has an integrable 1/sqrt
// singularity. The model therefore gives what a spectral estimate measures, the mean of Phi over
// each encounter bin [omega_e - d/2, omega_e + d/2]: by the change of variables omega_e -> omega
// (the Jacobian cancels) it is (1/d) times the integral of H_j conj(H_k) E d omega over the
// absolute frequencies whose |omega_e| falls in the bin, a union of intervals whose ends are the
// Doppler roots of the bin's edges (and the caustic's turning point 1/(2a)). Each interval is
// split at the grid's frequency nodes and integrated by Gauss-Legendre.
//
// The unknown spectrum lives on a DirectionalGrid: piecewise linear in omega between the frequency
// nodes (zero outside them), piecewise constant in theta over equal bins centred on the nodes.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "drift_seakeeping/motion_raos.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"
#include "drift_seakeeping/welch_spectra.hpp"

namespace drift_seakeeping::core {

/// A root of |omega - a omega^2| = omega_e: the absolute frequency omega > 0 [rad/s] and the
/// Jacobian |d omega_e / d omega| = |1 - 2 a omega|.
struct DopplerRoot {
  double omega = 0.0;
  double jacobian = 0.0;
  bool overtaking = false;  ///< omega_e = omega - a omega^2 < 0 (the waves overtake the ship)
};

/// Every root omega > 0 of |omega - a omega^2| = encounter_frequency (> 0), ascending, with
/// a = U cos(mu - beta) / g [s/rad]: one for a <= 0 (head and beam seas), three for
/// 0 < a omega_e < 1/4 and one beyond the caustic (following seas at speed). Computed in the
/// stable forms 2 omega_e / (1 + sqrt(1 - 4 a omega_e)), (1 + sqrt(1 - 4 a omega_e)) / (2a) and
/// (1 + sqrt(1 + 4 a omega_e)) / (2a).
std::vector<DopplerRoot> dopplerRoots(double encounter_frequency, double a);

/// Nodes of a directional spectrum: uniform absolute frequencies, and directions theta_d =
/// wrap(2 pi d / n) over the full circle (0 and, for even n, pi are nodes, so the grid is its own
/// mirror image theta -> -theta). Unknowns are ordered direction-major: index(i, d) = d nf + i.
struct DirectionalGrid {
  std::vector<double> frequencies;  ///< [rad/s] ascending, uniform
  int direction_count = 0;
  double frequencyStep() const { return frequencies.size() > 1 ? frequencies[1] - frequencies[0] : 0.0; }
  double directionStep() const;
  double direction(int d) const;
  int frequencyCount() const { return static_cast<int>(frequencies.size()); }
  int size() const { return frequencyCount() * direction_count; }
  int index(int i, int d) const { return d * frequencyCount() + i; }
  /// The direction node mirrored (theta_d -> -theta_d).
  int mirrorDirection(int d) const { return (direction_count - d) % direction_count; }
};

/// `frequency_count` (>= 2) uniform nodes on [low, high] and `direction_count` (>= 2) directions.
DirectionalGrid makeDirectionalGrid(double low, double high, int frequency_count, int direction_count);

/// The directional spectrum E [m^2 s/rad^2] of the sum of `partitions` at the grid's nodes: S(omega_i)
/// times the mean of D over the direction bin (a long-crested partition puts S / dtheta into the
/// bin of its mean direction). Ordered as DirectionalGrid::index.
Eigen::VectorXd sampleDirectionalSpectrum(const std::vector<SeaSpectrum>& partitions, const DirectionalGrid& grid);

/// m0 [m^2] of a grid spectrum: trapezoid in omega, dtheta per direction.
double gridZerothMoment(const DirectionalGrid& grid, const Eigen::VectorXd& spectrum);

/// The integral parameters of a grid spectrum.
struct GridSpectrumSummary {
  double significant_wave_height = 0.0;  ///< Hs = 4 sqrt(m0) [m]
  double peak_period = 0.0;               ///< Tp [s] of the direction-integrated spectrum (parabolic peak)
  double mean_direction = 0.0;            ///< circular mean of E [rad] in (-pi, pi]
  double directional_spread = 0.0;        ///< circular standard deviation sqrt(2 (1 - R)) [rad]
};
GridSpectrumSummary summariseGridSpectrum(const DirectionalGrid& grid, const Eigen::VectorXd& spectrum);

/// The forward model at fixed speed, drift angle and encounter frequencies: a linear map from the
/// grid spectrum to the cross-spectra.
struct CrossSpectrumModel {
  DirectionalGrid grid;
  std::vector<double> encounter_frequencies;  ///< [rad/s] > 0
  int channels = 0;
  /// kernels[b] is (channels^2) x grid.size(): row j channels + k gives the bin mean of Phi_jk [unit^2 s/rad]
  /// as kernels[b].row(j channels + k) * E.
  std::vector<Eigen::MatrixXcd> kernels;
  /// Phi (channels x channels, Hermitian) at bin b for the grid spectrum E.
  Eigen::MatrixXcd crossSpectrum(std::size_t bin, const Eigen::VectorXd& spectrum) const;
};

/// The absolute frequencies in [omega_min, omega_max] with low <= |omega - a omega^2| <= high
/// (0 < low < high), as disjoint ascending intervals.
std::vector<std::pair<double, double>> encounterBinPreimage(double low, double high, double a, double omega_min,
                                                            double omega_max);

/// Builds the model: for each direction node, the preimage of every encounter bin (width
/// `bandwidth` [rad/s] > 0, the frequency step of the measured spectra) and the RAOs at
/// `points_per_piece` Gauss points of each piece (one call of `raos` per direction).
CrossSpectrumModel buildCrossSpectrumModel(const RaoFunction& raos, int channel_count, const DirectionalGrid& grid,
                                           const std::vector<double>& encounter_frequencies, double speed,
                                           double drift_angle, double gravity, double bandwidth,
                                           int points_per_piece = 2);

/// The model of a Welch estimate (welch_spectra.hpp): at each bin, the cross-spectrum convolved with
/// the Hann estimate's spectral window K (welchSpectralWindow: 60 % of a bin's power stays in it,
/// 19.7 % goes to each neighbour), which matters where the spectrum changes within a few bins, as
/// at a lightly damped roll resonance. `encounter_frequencies` are Welch bins (spaced by
/// `bandwidth`) of segments of `segment_samples`. The convolution is a sum over sub-bins of width
/// bandwidth / subdivisions out to `reach` bins on each side (K beyond 2.5 bins holds 2e-4), each
/// sub-bin mean (buildCrossSpectrumModel, one Gauss point per piece) weighted by the integral of K
/// over it.
CrossSpectrumModel buildWelchCrossSpectrumModel(const RaoFunction& raos, int channel_count,
                                                const DirectionalGrid& grid,
                                                const std::vector<double>& encounter_frequencies, double speed,
                                                double drift_angle, double gravity, double bandwidth,
                                                int segment_samples, int subdivisions = 3, int reach = 2);

}  // namespace drift_seakeeping::core
