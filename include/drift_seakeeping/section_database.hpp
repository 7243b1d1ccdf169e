// Sectional hydrodynamics of a set of strips as functions of the encounter frequency, cached.
//
// Sections depend only on the hull cut (drift angle for ASM) and on |omega_e|. A strip set's
// sections are solved on a fixed lattice of frequencies omega_n = n * step (n >= 1) and the
// complex coefficients z = a - i b/omega and the panel potentials are interpolated between
// lattice nodes with four-point (cubic) Lagrange weights. Nodes are solved on first use, in
// parallel over (strip, node), and kept, so a change of heading or speed, which moves the
// encounter frequencies, only interpolates. Results depend only on the lattice, never on the
// order of requests. The solved nodes are kept up to a size in bytes; beyond it the least recently
// used nodes are evicted (and solved again if needed: results do not change). Below 2 steps (no full stencil) and with step = 0 the sections are solved
// exactly at the requested frequency.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

#include "drift_seakeeping/cancellation.hpp"
#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/section_solver.hpp"
#include "drift_seakeeping/strip_sections.hpp"

namespace drift_seakeeping::core {

/// What is known of one strip at one |omega_e| (per unit length, section axes).
struct SectionFrequencyData {
  Matrix3cd coefficients = Matrix3cd::Zero();  ///< z = a - i b/omega (force x motion: sway, heave, roll)
  PanelPotentials potentials;                  ///< radiation potentials per unit velocity on the panels
  /// First-order lateral-drift (O(tau), per unit tau) parts, only for the drift-correction method
  /// (see drift_correction.hpp); empty otherwise. They carry 1/K factors, so the lattice
  /// interpolates K times them and divides by K at the requested frequency.
  Matrix3cd first_order_coefficients = Matrix3cd::Zero();
  /// The free-surface cross flow's share of first_order_coefficients (-rho int phi1_j n_l ds,
  /// solveCrossFlow), kept apart for the consistent ASM, which adds only this term
  /// (docs/theory/DRIFT_METHODS.md, "The consistent ASM"); interpolated like first_order_coefficients.
  Matrix3cd cross_flow_coefficients = Matrix3cd::Zero();
  PanelPotentials first_order_potentials;
  /// Drift correction only: the functionals of the diffraction potential of any incident wave
  /// that the first-order diffraction needs, per unit normal velocity on each panel
  /// (diffractionFunctionals() in drift_correction.hpp).
  Eigen::MatrixXcd diffraction_functionals;
  /// ASM oblique cuts only (oblique_cuts.hpp): the potentials per unit normal velocity of the
  /// lever modes (z - z_G) n_s and s n_s on the panels (two columns); empty otherwise.
  Eigen::MatrixXcd lever_potentials;
  /// With SectionSolverOptions::surge: the 2D surge potential per unit surge velocity on the
  /// panels (section_surge.hpp); empty otherwise.
  Eigen::VectorXcd surge_potential;
};

/// The radiation part of a node's data from a solution: coefficients, potentials and, when
/// solved, the surge potential (what every node solver starts from).
SectionFrequencyData radiationNodeData(const SectionHydrodynamics& solution);

/// Section data at a signed encounter frequency from those at |omega_e| (PDStrip 11): the
/// zeroth-order problem at -|omega_e| is the complex conjugate; the first-order drift data, per
/// unit of the signed tau = v omega_e / g, are minus the conjugate (the forcing 2i dphi0/dy
/// changes sign under conjugation while tau does).
template <typename T>
T atSignedFrequency(const T& value, double encounter_frequency) {
  return encounter_frequency < 0.0 ? T(value.conjugate()) : value;
}
template <typename T>
T firstOrderAtSignedFrequency(const T& value, double encounter_frequency) {
  return encounter_frequency < 0.0 ? T(-value.conjugate()) : value;
}

/// Solves one strip at one frequency; the default computes the radiation problem only.
using SectionNodeSolver = std::function<SectionFrequencyData(const SectionSolver&, double omega, const Water&)>;

SectionFrequencyData solveRadiationNode(const SectionSolver& solver, double omega, const Water& water);

class SectionDatabase {
 public:
  /// `frequency_step` [rad/s] is the lattice spacing (0: always solve exactly); `threads` the
  /// number of worker threads for solving nodes; `cache_bytes` the size of the kept nodes.
  SectionDatabase(const StripSet& strips, const SectionSolverOptions& options, const Water& water,
                  double frequency_step, int threads, SectionNodeSolver node_solver = solveRadiationNode,
                  std::size_t cache_bytes = kDefaultCacheBytes);

  static constexpr std::size_t kDefaultCacheBytes = 32u << 20;
  /// Highest lattice node number |omega_e| / step may reach (far inside int); at() and
  /// prepare() refuse higher frequencies instead of overflowing the node index.
  static constexpr double kMaxLatticeIndex = 1e8;

  /// Makes sure every lattice node needed for these |omega_e| values is solved. `cancel` is
  /// polled before every (node, strip) solve; a cancelled call stores no partial node.
  void prepare(const std::vector<double>& abs_encounter_frequencies, const CancellationToken* cancel = nullptr);
  /// Data of every strip at |omega_e| > 0 (empty strips: zero coefficients, no potentials).
  std::vector<SectionFrequencyData> at(double abs_encounter_frequency);

  const StripSet& strips() const { return strips_; }
  /// The solver of strip i, or nullptr for a strip without wetted area.
  const SectionSolver* solver(size_t i) const { return solvers_[i].get(); }
  /// The hull's longitudinal normal n_x on the panels of strip i (longitudinal_slope.hpp; empty
  /// for a strip without wetted area), computed for all strips on the first call. Thread-safe.
  const Eigen::VectorXd& longitudinalNormals(size_t i) const;
  /// Solved lattice nodes kept, and their size [bytes] (estimate of the heap data).
  std::size_t cachedNodes() const;
  std::size_t cachedBytes() const;

  /// The solved lattice nodes by index n (omega_n = n step), every strip's data (for the
  /// persistent cache, section_cache.hpp).
  std::map<int, std::vector<SectionFrequencyData>> solvedNodes() const;
  size_t solvedNodeCount() const;
  /// Adds nodes solved earlier (a cache file); nodes already present are kept. Each node must
  /// hold one entry per strip (std::invalid_argument otherwise).
  void addSolvedNodes(std::map<int, std::vector<SectionFrequencyData>> nodes);
  /// Solves lattice node `index` of strip `strip` afresh, without storing it (spot check).
  SectionFrequencyData solveNode(size_t strip, int index) const;

 private:
  bool interpolated(double omega) const { return step_ > 0.0 && omega >= 2.0 * step_; }
  int stencilStart(double omega) const;
  std::vector<SectionFrequencyData> solveAll(double omega) const;
  using NodeData = std::shared_ptr<const std::vector<SectionFrequencyData>>;
  NodeData node(int index);
  struct CachedNode {
    NodeData data;
    std::size_t bytes = 0;
    unsigned long long last_use = 0;
  };
  void evictBeyondBudget(const std::set<int>& keep);

  StripSet strips_;
  Water water_;
  double step_;
  int threads_;
  SectionNodeSolver node_solver_;
  std::vector<std::unique_ptr<SectionSolver>> solvers_;  // set up in the constructor, then only read
  mutable std::once_flag longitudinal_normals_once_;
  mutable std::vector<Eigen::VectorXd> longitudinal_normals_;
  std::size_t cache_bytes_;
  std::map<int, CachedNode> nodes_;
  std::size_t stored_bytes_ = 0;
  unsigned long long use_counter_ = 0;
  mutable std::mutex mutex_;
};

}  // namespace drift_seakeeping::core
