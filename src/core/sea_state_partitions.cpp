// Watershed partitions of a grid spectrum (sea_state_partitions.hpp).
#include "drift_seakeeping/sea_state_partitions.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <stdexcept>
#include <utility>

namespace drift_seakeeping::core {
namespace {

// The eight neighbours of a node: frequency one step either way within the grid, direction one
// step either way around the circle.
std::vector<int> neighbours(const DirectionalGrid& grid, int node) {
  const int nf = grid.frequencyCount();
  const int i = node % nf, d = node / nf;
  std::vector<int> out;
  for (int di = -1; di <= 1; ++di)
    for (int dd = -1; dd <= 1; ++dd) {
      if ((di == 0 && dd == 0) || i + di < 0 || i + di >= nf) continue;
      out.push_back(grid.index(i + di, (d + dd + grid.direction_count) % grid.direction_count));
    }
  return out;
}

// Each node's local maximum along the steepest ascent (the label is the maximum's node).
std::vector<int> watershed(const DirectionalGrid& grid, const Eigen::VectorXd& e) {
  std::vector<int> up(grid.size());
  for (int k = 0; k < grid.size(); ++k) {
    up[k] = k;
    for (int m : neighbours(grid, k))
      if (e(m) > e(up[k])) up[k] = m;
  }
  std::vector<int> label(grid.size());
  for (int k = 0; k < grid.size(); ++k) {
    int top = k;
    while (up[top] != top) top = up[top];  // e rises strictly along the chain
    label[k] = top;
  }
  return label;
}

struct Partitions {
  std::map<int, double> peak;                  // label -> E at its maximum
  std::map<int, int> peak_node;                // label -> the node of its maximum
  std::map<int, double> m0;                    // label -> its zeroth moment [m^2]
  std::map<std::pair<int, int>, double> saddle;  // (label a < label b) -> saddle value
};

Eigen::VectorXd restricted(const Eigen::VectorXd& e, const std::vector<int>& label, int which) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(e.size());
  for (int k = 0; k < e.size(); ++k)
    if (label[k] == which) out(k) = e(k);
  return out;
}

Partitions describe(const DirectionalGrid& grid, const Eigen::VectorXd& e, const std::vector<int>& label) {
  Partitions p;
  for (int k = 0; k < grid.size(); ++k) {
    if (!p.peak.count(label[k]) || e(k) > p.peak[label[k]]) {
      p.peak[label[k]] = e(k);
      p.peak_node[label[k]] = k;
    }
    for (int m : neighbours(grid, k)) {
      if (label[m] == label[k]) continue;
      const std::pair<int, int> key = std::minmax(label[k], label[m]);
      p.saddle[key] = std::max(p.saddle[key], std::min(e(k), e(m)));
    }
  }
  for (const auto& entry : p.peak) p.m0[entry.first] = gridZerothMoment(grid, restricted(e, label, entry.first));
  return p;
}

// The pair without a clear valley (highest saddle over its lower peak), if at or above the fraction.
bool mergeWithoutValley(const Partitions& p, double fraction, std::pair<int, int>& pair) {
  double best = -1.0;
  for (const auto& [key, value] : p.saddle) {
    const double lower = std::min(p.peak.at(key.first), p.peak.at(key.second));
    const double ratio = lower > 0.0 ? value / lower : 1.0;
    if (ratio > best) {
      best = ratio;
      pair = key;
    }
  }
  return best >= fraction;
}

// Two partitions whose peak frequencies are closer than the separation (the closest pair).
bool mergeSameFrequency(const DirectionalGrid& grid, const Partitions& p, double separation, std::pair<int, int>& pair) {
  const int nf = grid.frequencyCount();
  double best = separation;
  for (auto a = p.peak_node.begin(); a != p.peak_node.end(); ++a)
    for (auto b = std::next(a); b != p.peak_node.end(); ++b) {
      const double gap = std::abs(grid.frequencies[a->second % nf] - grid.frequencies[b->second % nf]);
      if (gap < best) {
        best = gap;
        pair = {a->first, b->first};
      }
    }
  return best < separation;
}

// The smallest partition below the energy fraction and its neighbour of the highest saddle.
bool mergeSmallest(const Partitions& p, double total, double fraction, std::pair<int, int>& pair) {
  int smallest = -1;
  for (const auto& [which, m0] : p.m0)
    if (m0 < fraction * total && (smallest < 0 || m0 < p.m0.at(smallest))) smallest = which;
  if (smallest < 0) return false;
  double best = -1.0;
  for (const auto& [key, value] : p.saddle)
    if ((key.first == smallest || key.second == smallest) && value > best) {
      best = value;
      pair = key;
    }
  return best >= 0.0;
}

void merge(std::vector<int>& label, const Partitions& p, std::pair<int, int> pair) {
  const bool first_higher = p.peak.at(pair.first) >= p.peak.at(pair.second);
  const int keep = first_higher ? pair.first : pair.second, gone = first_higher ? pair.second : pair.first;
  std::replace(label.begin(), label.end(), gone, keep);
}

}  // namespace

std::vector<SpectrumPartition> partitionSpectrum(const DirectionalGrid& grid, const Eigen::VectorXd& spectrum,
                                                 const PartitionOptions& options) {
  if (spectrum.size() != grid.size()) throw std::invalid_argument("partitionSpectrum: spectrum size != grid size");
  if (!(options.saddle_fraction > 0.0 && options.saddle_fraction <= 1.0))
    throw std::invalid_argument("partitions.saddle_fraction: must lie in (0, 1]");
  if (!(options.min_energy_fraction >= 0.0 && options.min_energy_fraction < 1.0))
    throw std::invalid_argument("partitions.min_energy_fraction: must lie in [0, 1)");
  if (!(options.min_frequency_separation >= 0.0) || !std::isfinite(options.min_frequency_separation))
    throw std::invalid_argument("partitions.min_frequency_separation: must be a finite value >= 0 rad/s");
  const Eigen::VectorXd e = spectrum.cwiseMax(0.0);
  const double total = gridZerothMoment(grid, e);
  if (!(total > 0.0)) return {};
  std::vector<int> label = watershed(grid, e);
  for (;;) {
    const Partitions p = describe(grid, e, label);
    std::pair<int, int> pair;
    if (mergeWithoutValley(p, options.saddle_fraction, pair) ||
        mergeSameFrequency(grid, p, options.min_frequency_separation, pair) ||
        mergeSmallest(p, total, options.min_energy_fraction, pair))
      merge(label, p, pair);
    else
      break;
  }
  std::vector<SpectrumPartition> out;
  for (const auto& [which, m0] : describe(grid, e, label).m0) {
    if (!(m0 > 0.0)) continue;
    SpectrumPartition part;
    part.summary = summariseGridSpectrum(grid, restricted(e, label, which));
    part.energy_fraction = m0 / total;
    for (int k = 0; k < grid.size(); ++k)
      if (label[k] == which) part.nodes.push_back(k);
    out.push_back(std::move(part));
  }
  std::sort(out.begin(), out.end(), [](const SpectrumPartition& a, const SpectrumPartition& b) {
    return a.summary.significant_wave_height > b.summary.significant_wave_height;
  });
  return out;
}

}  // namespace drift_seakeeping::core
