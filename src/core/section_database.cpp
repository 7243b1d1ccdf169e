// Frequency lattice of sectional hydrodynamics (see section_database.hpp).
#include "drift_seakeeping/section_database.hpp"

#include <cmath>
#include <set>
#include <string>
#include <type_traits>
#include <stdexcept>

#include "drift_seakeeping/longitudinal_slope.hpp"
#include "drift_seakeeping/parallel.hpp"

namespace drift_seakeeping::core {
namespace {

// Four-point Lagrange weights for nodes at -1, 0, 1, 2 and 0 <= t < 1.
std::array<double, 4> cubicWeights(double t) {
  return {-t * (t - 1.0) * (t - 2.0) / 6.0, (t + 1.0) * (t - 1.0) * (t - 2.0) / 2.0,
          -(t + 1.0) * t * (t - 2.0) / 2.0, (t + 1.0) * t * (t - 1.0) / 6.0};
}

// Adds weight * node to sum; the first-order parts enter multiplied by `first_order_scale`.
void accumulate(SectionFrequencyData& sum, const SectionFrequencyData& node, double weight, double first_order_scale) {
  // real weights: a complex scalar times a complex matrix costs Eigen ten times more
  auto add = [](auto& total, const auto& part, double w) {
    if (part.size() == 0) return;
    if (total.size() == 0) total = std::decay_t<decltype(total)>::Zero(part.rows(), part.cols());
    total += w * part;
  };
  sum.coefficients += weight * node.coefficients;
  add(sum.potentials, node.potentials, weight);
  sum.first_order_coefficients += weight * first_order_scale * node.first_order_coefficients;
  sum.cross_flow_coefficients += weight * first_order_scale * node.cross_flow_coefficients;
  add(sum.first_order_potentials, node.first_order_potentials, weight * first_order_scale);
  add(sum.diffraction_functionals, node.diffraction_functionals, weight);
  add(sum.lever_potentials, node.lever_potentials, weight);
  add(sum.surge_potential, node.surge_potential, weight);
}

}  // namespace

SectionFrequencyData radiationNodeData(const SectionHydrodynamics& solution) {
  SectionFrequencyData out;
  out.coefficients = solution.complexCoefficients();
  out.potentials = solution.potentials;
  out.surge_potential = solution.surge_potential;
  return out;
}

SectionFrequencyData solveRadiationNode(const SectionSolver& solver, double omega, const Water& water) {
  return radiationNodeData(solver.solve(omega, water));
}

SectionDatabase::SectionDatabase(const StripSet& strips, const SectionSolverOptions& options, const Water& water,
                                 double frequency_step, int threads, SectionNodeSolver node_solver,
                                 std::size_t cache_bytes)
    : strips_(strips),
      water_(water),
      step_(frequency_step),
      threads_(threads),
      node_solver_(std::move(node_solver)),
      cache_bytes_(cache_bytes) {
  if (!(step_ >= 0.0) || !std::isfinite(step_)) throw std::invalid_argument("section frequency step must be >= 0");
  solvers_.resize(strips_.strips.size());
  // building a solver (panels, Rankine influence matrices) is itself worth doing in parallel
  parallelFor(static_cast<int>(solvers_.size()), threads_, [&](int i) {
    const StripSection& strip = strips_.strips[i];
    if (!strip.contour.pieces.empty()) solvers_[i] = std::make_unique<SectionSolver>(strip.contour, options);
  });
  if (options.surge)  // the surge problem's Neumann data, before any node is solved
    for (size_t i = 0; i < solvers_.size(); ++i)
      if (solvers_[i]) solvers_[i]->setLongitudinalNormals(longitudinalNormals(i));
}

const Eigen::VectorXd& SectionDatabase::longitudinalNormals(size_t i) const {
  std::call_once(longitudinal_normals_once_, [this] {  // geometry only, on first use
    longitudinal_normals_.resize(solvers_.size());
    for (size_t k = 0; k < solvers_.size(); ++k)
      if (solvers_[k]) longitudinal_normals_[k] = core::longitudinalNormals(solvers_[k]->panels(), strips_.strips[k]);
  });
  return longitudinal_normals_[i];
}

int SectionDatabase::stencilStart(double omega) const {
  const double index = std::floor(omega / step_);
  if (!(index <= kMaxLatticeIndex))  // also NaN; the int conversion below would be undefined
    throw std::invalid_argument("section frequency " + std::to_string(omega) + " rad/s is beyond the lattice (" +
                                std::to_string(kMaxLatticeIndex) + " steps of " + std::to_string(step_) + " rad/s)");
  return static_cast<int>(index) - 1;
}

namespace {
// Heap bytes of one node (all strips): the matrices dominate.
std::size_t nodeBytes(const std::vector<SectionFrequencyData>& node) {
  std::size_t bytes = sizeof(SectionFrequencyData) * node.size();
  for (const auto& d : node)
    bytes += sizeof(std::complex<double>) *
             (d.potentials.size() + d.first_order_potentials.size() + d.diffraction_functionals.size() +
              d.lever_potentials.size() + d.surge_potential.size());
  return bytes;
}
}  // namespace

std::size_t SectionDatabase::cachedNodes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return nodes_.size();
}

std::size_t SectionDatabase::cachedBytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stored_bytes_;
}

// Drops least recently used nodes (not in `keep`) until the kept ones fit the budget. Callers of
// at() hold shared pointers, so an evicted node stays valid for them. Call with mutex_ held.
void SectionDatabase::evictBeyondBudget(const std::set<int>& keep) {
  while (stored_bytes_ > cache_bytes_) {
    auto oldest = nodes_.end();
    for (auto it = nodes_.begin(); it != nodes_.end(); ++it)
      if (!keep.count(it->first) && (oldest == nodes_.end() || it->second.last_use < oldest->second.last_use))
        oldest = it;
    if (oldest == nodes_.end()) return;  // the request's own nodes exceed the budget: keep them
    stored_bytes_ -= oldest->second.bytes;
    nodes_.erase(oldest);
  }
}

std::vector<SectionFrequencyData> SectionDatabase::solveAll(double omega) const {
  // serial: at() runs inside the callers' parallel loop over wave frequencies
  std::vector<SectionFrequencyData> out(solvers_.size());
  for (size_t i = 0; i < solvers_.size(); ++i)
    if (solvers_[i]) out[i] = node_solver_(*solvers_[i], omega, water_);
  return out;
}

void SectionDatabase::prepare(const std::vector<double>& abs_encounter_frequencies, const CancellationToken* cancel) {
  throwIfCancelled(cancel);
  if (step_ <= 0.0) return;
  std::set<int> wanted;
  for (double omega : abs_encounter_frequencies) {
    if (!interpolated(omega)) continue;
    const int first = stencilStart(omega);
    for (int n = first; n < first + 4; ++n) wanted.insert(n);
  }
  std::vector<int> missing;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int n : wanted) {
      const auto it = nodes_.find(n);
      if (it == nodes_.end()) {
        missing.push_back(n);
      } else {
        it->second.last_use = ++use_counter_;
      }
    }
  }
  if (missing.empty()) return;
  // one work item per (node, strip): balances well on two cores
  const int strips = static_cast<int>(solvers_.size());
  std::vector<std::vector<SectionFrequencyData>> solved(missing.size(), std::vector<SectionFrequencyData>(strips));
  parallelFor(static_cast<int>(missing.size()) * strips, threads_, [&](int item) {
    throwIfCancelled(cancel);
    const int m = item / strips, i = item % strips;
    if (solvers_[i]) solved[m][i] = node_solver_(*solvers_[i], missing[m] * step_, water_);
  });
  std::lock_guard<std::mutex> lock(mutex_);
  for (size_t m = 0; m < missing.size(); ++m) {
    CachedNode entry;
    entry.bytes = nodeBytes(solved[m]);
    entry.data = std::make_shared<const std::vector<SectionFrequencyData>>(std::move(solved[m]));
    entry.last_use = ++use_counter_;
    if (nodes_.emplace(missing[m], std::move(entry)).second) stored_bytes_ += nodes_.at(missing[m]).bytes;
  }
  evictBeyondBudget(wanted);
}

SectionDatabase::NodeData SectionDatabase::node(int index) {
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = nodes_.find(index);
      if (it != nodes_.end()) {
        it->second.last_use = ++use_counter_;
        return it->second.data;
      }
    }
    prepare({(index + 1.5) * step_});  // keeps the node it solves (it is in `wanted`)
  }
}

std::map<int, std::vector<SectionFrequencyData>> SectionDatabase::solvedNodes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<int, std::vector<SectionFrequencyData>> out;
  for (const auto& [index, entry] : nodes_) out.emplace(index, *entry.data);
  return out;
}

size_t SectionDatabase::solvedNodeCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return nodes_.size();
}

void SectionDatabase::addSolvedNodes(std::map<int, std::vector<SectionFrequencyData>> nodes) {
  for (const auto& [index, data] : nodes)
    if (data.size() != solvers_.size() || index < 0)
      throw std::invalid_argument("section lattice node " + std::to_string(index) + " does not fit this strip set");
  std::lock_guard<std::mutex> lock(mutex_);
  std::set<int> added;
  for (auto& [index, data] : nodes) {
    CachedNode entry;
    entry.bytes = nodeBytes(data);
    entry.data = std::make_shared<const std::vector<SectionFrequencyData>>(std::move(data));
    entry.last_use = ++use_counter_;
    if (nodes_.emplace(index, std::move(entry)).second) {
      stored_bytes_ += nodes_.at(index).bytes;
      added.insert(index);
    }
  }
  evictBeyondBudget(added);  // a file larger than the budget keeps what it brought
}

SectionFrequencyData SectionDatabase::solveNode(size_t strip, int index) const {
  if (strip >= solvers_.size() || !solvers_[strip]) return {};
  return node_solver_(*solvers_[strip], index * step_, water_);
}

std::vector<SectionFrequencyData> SectionDatabase::at(double omega) {
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw std::invalid_argument("section frequency must be a finite number > 0");
  if (!interpolated(omega)) return solveAll(omega);
  const int first = stencilStart(omega);
  const std::array<double, 4> weights = cubicWeights(omega / step_ - (first + 1));
  std::vector<SectionFrequencyData> out(solvers_.size());
  for (int k = 0; k < 4; ++k) {
    const NodeData data = node(first + k);
    const double node_wavenumber = deepWaterWavenumber((first + k) * step_, water_.gravity);
    for (size_t i = 0; i < out.size(); ++i) accumulate(out[i], (*data)[i], weights[k], node_wavenumber);
  }
  // the first-order parts were interpolated as K times themselves
  const double wavenumber = deepWaterWavenumber(omega, water_.gravity);
  for (auto& data : out) {
    data.first_order_coefficients /= wavenumber;
    data.cross_flow_coefficients /= wavenumber;
    if (data.first_order_potentials.size() > 0) data.first_order_potentials /= wavenumber;
  }
  return out;
}

}  // namespace drift_seakeeping::core
