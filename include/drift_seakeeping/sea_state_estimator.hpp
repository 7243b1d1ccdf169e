// The ship as a wave buoy: the directional wave spectrum estimated from the ship's measured
// motions and its RAOs at the present speed and drift angle (docs/theory/SEA_STATE_ESTIMATION.md).
//
// Method (the non-parametric Bayesian estimator of Iseki & Ohtsu 2000 and Nielsen 2006, 2017,
// with the drift angle in the Doppler shift): Welch cross-spectra of the motions
// (welch_spectra.hpp) are fitted by the forward model (sea_state_forward_model.hpp) of an unknown
// spectrum E = exp(x) on absolute frequency x direction over the full circle, with a
// second-difference smoothness prior on x in frequency and (cyclically) in direction. For each
// hyperparameter u of a grid the posterior mode is found by Gauss-Newton with a backtracking line
// search; the u of the smallest ABIC (Akaike's Bayesian information criterion of the linearised
// problem) is kept. Bins at near-zero encounter frequency, outside the resolved range, with little
// energy or low coherence between the motions are left out.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <limits>
#include <string>
#include <vector>

#include "drift_seakeeping/motion_raos.hpp"
#include "drift_seakeeping/sea_state_forward_model.hpp"
#include "drift_seakeeping/sea_state_parametric_fit.hpp"
#include "drift_seakeeping/sea_state_partitions.hpp"
#include "drift_seakeeping/welch_spectra.hpp"

namespace drift_seakeeping::core {

struct SeaStateEstimatorOptions {
  WelchOptions welch;
  /// The unknown spectrum's grid: absolute frequencies [rad/s] and directions over the full circle.
  double omega_low = 0.25, omega_high = 1.6;
  int frequency_count = 20;
  int direction_count = 24;
  /// Encounter-frequency bins used [rad/s]: below the lower bound the encounter frequency is near
  /// zero (the Doppler map folds, and roll and sway respond quasi-statically to drift and steering).
  double min_encounter_frequency = 0.2, max_encounter_frequency = 2.0;
  /// A bin is used when some channel holds at least this fraction of that channel's largest bin...
  double min_relative_power = 0.01;
  /// ... and the largest coherence between two channels reaches the larger of this and the level
  /// that independent noise exceeds in at most `coherence_false_alarm` of the bins (which depends on
  /// the number of segments: 0.65 for 8 segments and 5 channels).
  double min_coherence = 0.5;
  double coherence_false_alarm = 0.01;
  /// Model the Welch estimate's spectral window (buildWelchCrossSpectrumModel) rather than plain bin
  /// means (buildCrossSpectrumModel).
  bool model_spectral_window = true;
  /// The hyperparameter grid, searched from the smoothest (largest u) down.
  std::vector<double> hyperparameters = {3.0, 1.0, 0.3, 0.1, 0.03, 0.01};
  int max_iterations = 40;
  /// Ridge on x - ghost relative to the smoothness prior (makes the prior proper).
  double ridge = 1e-3;
  /// ln of the level, relative to the flat spectrum that fits the data best, of the ghost nodes one
  /// frequency step beyond both ends of the grid (and of the ridge's centre): the second
  /// differences across the ends pull the spectrum down there, so it does not grow along the
  /// differences' null space (x linear in omega) where the motions say little, as at short waves.
  double ghost_log_level = -6.0;
  /// The high-frequency tail where the motions say nothing (the ship filters short waves): in each
  /// direction the grid nodes above the highest one whose encounter frequency falls in the used
  /// bins (observedFrequencyCutoffs) get E_c (omega_c / omega)^tail_exponent, E_c that node's value
  /// held to at most the continuation of the node below it (completeSpectralTail). 5: the omega^-5
  /// asymptote of the design spectra (Pierson-Moskowitz, JONSWAP, DNV-RP-C205); <= 0 leaves the
  /// prior's tail, which falls to the ghost level.
  double tail_exponent = 5.0;
  /// A channel quieter than this fraction of its variance in the isotropic sea of the best flat
  /// level (over the used bins) is weighted as if it had that variance: its near-silence is data
  /// (no roll in a head sea rules out oblique waves) and gives equations, where normalised by its
  /// own tiny variance it would outweigh every other channel. <= 0: a channel is weighted by its own
  /// variance, and one below 1e-12 of the largest gives no equations.
  double quiet_channel_floor = 1e-2;
  /// No estimate below this significant wave height [m] (the motions are then mostly noise): 0.5 m
  /// plus the estimate's own scatter there (15-20 % in 20 minutes), so that seas below 0.5 m give
  /// no estimate ...
  double min_significant_wave_height = 0.6;
  /// ... or when the motions' power in the two halves of the window differs by more than this
  /// factor: the whitened band-power ratio of SeaStateEstimate::stationarity_ratio. The default,
  /// sqrt(3), lies midway (in ln) between a stationary window (ratio 1) and a variance step of 3
  /// between the halves.
  double max_variance_ratio = 1.7320508075688772;
  /// Fewer usable bins than this: no estimate.
  int min_bins = 6;
  /// No estimate (implausible_steepness) when the estimate's significant steepness 2 pi Hs /
  /// (g Tp^2) exceeds this multiple of the breaking limit of wind seas
  /// (limitingSignificantSteepness, wave_spectrum.hpp): no sea is that steep, so the estimate has
  /// put the energy at the wrong frequency, the Doppler alias of short waves (small RAOs, hence a
  /// large Hs) that meet the ship at the encounter frequency of the real sea. The default, 1.5,
  /// exceeds the steepness error of a good estimate (the benchmark's 90th percentiles of |Hs| and
  /// |Tp|, 14 % and 7 %, make a sea at the limit 1.3 times as steep); <= 0 turns the rule off.
  double max_steepness_ratio = 1.5;
  /// following_sea_ambiguity when more than this share of the estimated energy lies where
  /// a omega > 1/4, a = U cos(theta - beta) / g: there the same encounter frequency is also met by
  /// waves of frequency 1/a - omega < 3 omega (and by overtaking waves), so the motions cannot tell
  /// them apart; or when the mean direction is within 60 deg of the following direction.
  double max_folded_energy = 0.25;
  /// The wave systems of the estimate (partitionSpectrum, sea_state_partitions.hpp).
  PartitionOptions partitions;
  /// Also fit one or two JONSWAP cos-2s partitions to the same equations, started from the
  /// partitions (fitParametricSea, sea_state_parametric_fit.hpp); SeaStateEstimate::parametric.
  bool parametric_fit = false;
  ParametricFitOptions parametric;
};

struct SeaStateEstimate {
  bool valid = false;  ///< false: "no estimate" (flags say why); the numbers are then NaN
  double significant_wave_height = 0.0;  ///< Hs = 4 sqrt(m0) [m]
  double peak_period = 0.0;               ///< Tp [s] of the direction-integrated spectrum
  double mean_direction = 0.0;            ///< circular mean of E, relative heading mu [rad] in (-pi, pi]
  double directional_spread = 0.0;        ///< circular standard deviation sqrt(2 (1 - R)) [rad]
  double abic = 0.0;                      ///< of the chosen hyperparameter
  double hyperparameter = 0.0;            ///< u chosen
  int used_bins = 0, excluded_bins = 0;
  int iterations = 0;                     ///< Gauss-Newton iterations, all hyperparameters
  /// Stationarity (estimate from a record only): the power of the second half of the window over
  /// that of the first, each channel's Welch density at each bin the whole window's density holds at
  /// least min_relative_power of its largest, divided by that density (whitened, so that every bin
  /// counts alike) and summed over those bins and channels [-]; NaN when not computed.
  double stationarity_ratio = std::numeric_limits<double>::quiet_NaN();
  /// Flags: low_response, non_stationary, few_bins, not_converged, implausible_steepness (no
  /// estimate);
  /// following_sea_ambiguity, spectrum_at_grid_edge (an estimate to be used with care);
  /// parametric_fit_failed (the parametric option threw; the estimate stands without it).
  std::vector<std::string> flags;
  DirectionalGrid grid;
  Eigen::VectorXd spectrum;  ///< E [m^2 s/rad^2] at the grid nodes (DirectionalGrid::index)
  /// The estimate's wave systems, largest Hs first (one for a single-peaked sea; empty without
  /// an estimate).
  std::vector<SpectrumPartition> partitions;
  /// With SeaStateEstimatorOptions::parametric_fit and an estimate: the parametric fit (not valid
  /// otherwise).
  ParametricSeaFit parametric;
};

/// Hs, Tp, mean direction and spread of a grid spectrum (fills those fields of `out`).
void summariseSpectrum(const DirectionalGrid& grid, const Eigen::VectorXd& spectrum, SeaStateEstimate& out);

class SeaStateEstimator {
 public:
  /// `raos` made for the speed U [m/s] and drift angle beta [rad], rows in the order of `channels`
  /// (the columns of the motion records).
  SeaStateEstimator(RaoFunction raos, std::vector<MotionChannel> channels, double speed, double drift_angle,
                    double gravity, SeaStateEstimatorOptions options = {});

  /// Estimate from a record (samples x channels at `sample_rate` [Hz]). The forward model is built on
  /// the first call (the RAOs at the Doppler roots of the Welch bins) and reused while the bins stay
  /// the same.
  SeaStateEstimate estimate(const Eigen::MatrixXd& motions, double sample_rate);
  /// Estimate from cross-spectra (no stationarity check).
  SeaStateEstimate estimate(const CrossSpectra& spectra);

  const SeaStateEstimatorOptions& options() const { return options_; }
  /// The forward model in use (nullptr before the first estimate).
  const CrossSpectrumModel* forwardModel() const { return model_.get(); }

 private:
  void ensureModel(const CrossSpectra& spectra);
  double stationarityRatio(const Eigen::MatrixXd& motions, double sample_rate, const CrossSpectra& whole) const;

  RaoFunction raos_;
  std::vector<MotionChannel> channels_;
  double speed_, drift_angle_, gravity_;
  SeaStateEstimatorOptions options_;
  DirectionalGrid grid_;
  std::unique_ptr<CrossSpectrumModel> model_;
  std::vector<std::size_t> model_bins_;  // Welch bin of each forward-model bin
  double model_step_ = 0.0;
  int model_segment_samples_ = 0;
};

/// Per direction of `grid`, the highest frequency node whose encounter frequency |omega - a omega^2|
/// (a = U cos(theta - beta) / g) lies in [lowest - step/2, highest + step/2] of the used encounter
/// bins `used_encounter_frequencies` [rad/s]: the motions observe the spectrum up to there. -1 for
/// a direction none of whose nodes is observed; the last node when the Doppler fold of following
/// seas at speed brings it back into the band.
std::vector<int> observedFrequencyCutoffs(const DirectionalGrid& grid, const std::vector<double>& used_encounter_frequencies,
                                          double bin_step, double speed, double drift_angle, double gravity);

/// Replaces the spectrum above each direction's cutoff node c (observedFrequencyCutoffs; -1 and the
/// last node: unchanged) by E_c (omega_c / omega)^exponent, where E_c, the cutoff node's value at
/// the edge of the data, is first held to at most the omega^-exponent continuation of the node
/// below it.
void completeSpectralTail(const DirectionalGrid& grid, const std::vector<int>& cutoffs, double exponent,
                          Eigen::VectorXd& spectrum);

/// Flags joined by ';' ("" when none).
std::string joinFlags(const std::vector<std::string>& flags);

}  // namespace drift_seakeeping::core
