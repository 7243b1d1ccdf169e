// ASM drift-angle lattice (see drift_lattice.hpp).
#include "drift_seakeeping/drift_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace drift_seakeeping::core {

DriftLattice::DriftLattice(const DriftLatticeOptions& options, DatabaseFactory factory)
    : factory_(std::move(factory)), step_(options.step) {
  if (!(options.step > 0.0) || !std::isfinite(options.step))
    throw std::invalid_argument("drift lattice: the step must be > 0 rad, got " + std::to_string(options.step));
  if (!(options.range >= (3.0 - 1e-9) * options.step) || !std::isfinite(options.range))
    throw std::invalid_argument("drift lattice: the range must be at least 3 steps, got " + std::to_string(options.range) +
                                " rad");
  const double per_side = std::ceil(options.range / options.step - 1e-9);
  if (per_side > kMaxNodesPerSide)
    throw std::invalid_argument("drift lattice: more than " + std::to_string(kMaxNodesPerSide) +
                                " drift angles on a side (range / step)");
  nodes_per_side_ = static_cast<int>(per_side);
  nodes_.resize(2 * static_cast<std::size_t>(nodes_per_side_) + 1);
  memo_.resize(nodes_.size());
}

bool DriftLattice::covers(double drift_angle) const {
  return std::isfinite(drift_angle) && std::abs(drift_angle) <= (nodes_per_side_ + 1e-9) * step_;
}

std::vector<DriftStencilNode> DriftLattice::weights(double drift_angle) const {
  // one-sided in |beta|: nodes 0..K with the sign of beta
  const double x = std::min(std::abs(drift_angle) / step_, static_cast<double>(nodes_per_side_));
  const int sign = drift_angle < 0.0 ? -1 : 1;
  const int first = std::clamp(static_cast<int>(std::floor(x)) - 1, 0, nodes_per_side_ - 3);
  std::vector<DriftStencilNode> out;
  for (int k = 0; k < 4; ++k) {
    double w = 1.0;
    for (int j = 0; j < 4; ++j)
      if (j != k) w *= (x - (first + j)) / static_cast<double>(k - j);
    if (w == 0.0) continue;
    DriftStencilNode node;
    node.index = sign * (first + k);
    node.drift_angle = angle(node.index);
    node.weight = w;
    out.push_back(node);
  }
  return out;
}

SectionDatabase* DriftLattice::built(int index) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return nodes_.at(slot(index)).get();
}

SectionDatabase& DriftLattice::node(int index) {
  if (SectionDatabase* db = built(index)) return *db;
  std::unique_ptr<SectionDatabase> fresh = factory_(angle(index));  // outside the lock
  std::lock_guard<std::mutex> lock(mutex_);
  std::unique_ptr<SectionDatabase>& entry = nodes_.at(slot(index));
  if (!entry) entry = std::move(fresh);  // else another thread was first: keep its database
  return *entry;
}

bool DriftLattice::attach(std::vector<DriftStencilNode>& stencil, bool build) {
  for (DriftStencilNode& n : stencil) {
    n.database = build ? &node(n.index) : built(n.index);
    if (!n.database) return false;
  }
  return true;
}

void DriftLattice::fill(const std::vector<double>& section_frequencies, const CancellationToken* cancel) {
  struct Reset {
    std::atomic<bool>& flag;
    ~Reset() { flag = false; }
  } reset{filling_};
  filling_ = true;
  for (int distance = 0; distance <= nodes_per_side_; ++distance)
    for (int index : {distance, -distance}) {
      if (distance == 0 && index < 0) continue;
      throwIfCancelled(cancel);
      if (built(index)) continue;
      std::unique_ptr<SectionDatabase> fresh = factory_(angle(index));
      fresh->prepare(section_frequencies, cancel);
      std::lock_guard<std::mutex> lock(mutex_);
      std::unique_ptr<SectionDatabase>& entry = nodes_.at(slot(index));
      if (!entry) entry = std::move(fresh);
    }
}

std::size_t DriftLattice::builtNodes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<std::size_t>(std::count_if(nodes_.begin(), nodes_.end(), [](const auto& n) { return n != nullptr; }));
}

std::size_t DriftLattice::cachedBytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t bytes = 0;
  for (const auto& n : nodes_)
    if (n) bytes += n->cachedBytes();
  return bytes;
}

bool DriftLattice::recall(int index, double speed, double heading, double omega, NodeResult& out) const {
  std::lock_guard<std::mutex> lock(memo_mutex_);
  const auto& memo = memo_.at(slot(index));
  const auto it = memo.find({speed, heading, omega});
  if (it == memo.end()) return false;
  out = it->second;
  return true;
}

void DriftLattice::remember(int index, double speed, double heading, double omega, const NodeResult& result) {
  std::lock_guard<std::mutex> lock(memo_mutex_);
  auto& memo = memo_.at(slot(index));
  if (memo.size() >= kMaxMemoPerNode) memo.clear();
  memo[{speed, heading, omega}] = result;
}

}  // namespace drift_seakeeping::core
