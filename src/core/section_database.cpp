// Frequency lattice of sectional hydrodynamics (see section_database.hpp).
#include "drift_seakeeping/section_database.hpp"

#include <cmath>
#include <set>
#include <string>
#include <type_traits>
#include <stdexcept>

#include "drift_seakeeping/parallel.hpp"

namespace drift_seakeeping {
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
  add(sum.first_order_potentials, node.first_order_potentials, weight * first_order_scale);
  add(sum.diffraction_functionals, node.diffraction_functionals, weight);
  add(sum.lever_potentials, node.lever_potentials, weight);
}

}  // namespace

SectionFrequencyData solveRadiationNode(const SectionSolver& solver, double omega, const Water& water) {
  const SectionHydrodynamics h = solver.solve(omega, water);
  SectionFrequencyData out;
  out.coefficients = h.complexCoefficients();
  out.potentials = h.potentials;
  return out;
}

SectionDatabase::SectionDatabase(const StripSet& strips, const SectionSolverOptions& options, const Water& water,
                                 double frequency_step, int threads, SectionNodeSolver node_solver)
    : strips_(strips), water_(water), step_(frequency_step), threads_(threads), node_solver_(std::move(node_solver)) {
  if (!(step_ >= 0.0) || !std::isfinite(step_)) throw std::invalid_argument("section frequency step must be >= 0");
  solvers_.resize(strips_.strips.size());
  // building a solver (panels, Rankine influence matrices) is itself worth doing in parallel
  parallelFor(static_cast<int>(solvers_.size()), threads_, [&](int i) {
    const StripSection& strip = strips_.strips[i];
    if (!strip.contour.pieces.empty()) solvers_[i] = std::make_unique<const SectionSolver>(strip.contour, options);
  });
}

int SectionDatabase::stencilStart(double omega) const { return static_cast<int>(std::floor(omega / step_)) - 1; }

std::vector<SectionFrequencyData> SectionDatabase::solveAll(double omega) const {
  // serial: at() runs inside the callers' parallel loop over wave frequencies
  std::vector<SectionFrequencyData> out(solvers_.size());
  for (size_t i = 0; i < solvers_.size(); ++i)
    if (solvers_[i]) out[i] = node_solver_(*solvers_[i], omega, water_);
  return out;
}

void SectionDatabase::prepare(const std::vector<double>& abs_encounter_frequencies) {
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
    for (int n : wanted)
      if (!nodes_.count(n)) missing.push_back(n);
  }
  if (missing.empty()) return;
  // one work item per (node, strip): balances well on two cores
  const int strips = static_cast<int>(solvers_.size());
  std::vector<std::vector<SectionFrequencyData>> solved(missing.size(), std::vector<SectionFrequencyData>(strips));
  parallelFor(static_cast<int>(missing.size()) * strips, threads_, [&](int item) {
    const int m = item / strips, i = item % strips;
    if (solvers_[i]) solved[m][i] = node_solver_(*solvers_[i], missing[m] * step_, water_);
  });
  std::lock_guard<std::mutex> lock(mutex_);
  for (size_t m = 0; m < missing.size(); ++m) nodes_.emplace(missing[m], std::move(solved[m]));
}

const std::vector<SectionFrequencyData>& SectionDatabase::node(int index) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = nodes_.find(index);
    if (it != nodes_.end()) return it->second;
  }
  prepare({(index + 1.5) * step_});
  std::lock_guard<std::mutex> lock(mutex_);
  return nodes_.at(index);
}

std::map<int, std::vector<SectionFrequencyData>> SectionDatabase::solvedNodes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return nodes_;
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
  for (auto& [index, data] : nodes) nodes_.emplace(index, std::move(data));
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
    const std::vector<SectionFrequencyData>& data = node(first + k);
    const double node_wavenumber = deepWaterWavenumber((first + k) * step_, water_.gravity);
    for (size_t i = 0; i < out.size(); ++i) accumulate(out[i], data[i], weights[k], node_wavenumber);
  }
  // the first-order parts were interpolated as K times themselves
  const double wavenumber = deepWaterWavenumber(omega, water_.gravity);
  for (auto& data : out) {
    data.first_order_coefficients /= wavenumber;
    if (data.first_order_potentials.size() > 0) data.first_order_potentials /= wavenumber;
  }
  return out;
}

}  // namespace drift_seakeeping
