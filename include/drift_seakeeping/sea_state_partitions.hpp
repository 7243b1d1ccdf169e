// Partitions of a directional wave spectrum: the wind sea and the swells as separate systems
// (docs/theory/SEA_STATE_ESTIMATION.md, "Partitions").
//
// Method: the watershed of the grid spectrum (Gerling 1992; Hanson & Phillips 2001). Every node
// climbs along the steepest ascent among its eight neighbours (frequency open at both ends,
// direction cyclic) to a local maximum; the nodes that reach the same maximum form a partition.
// A smooth estimate still has ripples and maxima at the grid's ends that are not wave systems,
// so partitions are then merged, the clearest case first:
//  * two neighbouring partitions without a clear valley between them: their saddle (the highest
//    value of the lower node over the node pairs that join them) is at least `saddle_fraction`
//    of the lower peak;
//  * two partitions whose peaks lie at frequencies closer than `min_frequency_separation`,
//    whatever their directions: the estimator resolves direction coarsely (24 directions, a
//    smoothness prior, a few degrees of freedom per Welch bin), and a single cos-2s sea comes out
//    as lobes 40-110 deg apart at one frequency, so systems of one frequency are not told apart
//    (a crossing sea of two swells of one period is one partition with a wide spread);
//  * a partition with less than `min_energy_fraction` of the spectrum's m0 goes into the
//    neighbour it shares the highest saddle with.
// Each partition's Hs, Tp, mean direction and spread are those of the spectrum restricted to its
// nodes (summariseGridSpectrum); the partitions' m0 add up to the spectrum's.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "drift_seakeeping/sea_state_forward_model.hpp"

namespace drift_seakeeping::core {

struct PartitionOptions {
  double saddle_fraction = 0.5;       ///< [-] in (0, 1]: merge above this saddle / lower peak
  double min_energy_fraction = 0.15;  ///< [-] in [0, 1): smaller partitions are merged
  double min_frequency_separation = 0.25;  ///< [rad/s] >= 0: closer peak frequencies are merged
};

struct SpectrumPartition {
  GridSpectrumSummary summary;   ///< Hs [m], Tp [s], mean direction [rad], spread [rad] of the partition
  double energy_fraction = 0.0;  ///< its m0 over the spectrum's [-]
  std::vector<int> nodes;        ///< grid nodes (DirectionalGrid::index) of the partition
};

/// The partitions of `spectrum` (E >= 0 at the nodes of `grid`), largest Hs first; one partition
/// for a single-peaked spectrum, none for a spectrum without energy. Throws std::invalid_argument
/// for a size that does not match the grid or options outside their ranges.
std::vector<SpectrumPartition> partitionSpectrum(const DirectionalGrid& grid, const Eigen::VectorXd& spectrum,
                                                 const PartitionOptions& options = {});

}  // namespace drift_seakeeping::core
