// ASM drift-angle lattice (docs/theory/DRIFT_METHODS.md, "The drift-angle lattice"; docs/validation/PERFORMANCE.md).
//
// The section databases of ASM cut sets at drift angles beta_i = i h, |i| <= K (h the step,
// K h the range), so that a drift change costs an interpolation instead of new cuts and new
// section solves. The asm method opts in (DriftMethod::interpolatesOnDriftLattice,
// methods/asm/asm_method.cpp); the model (seakeeping_model.cpp) evaluates each stencil node's strip synthesis
// at the requested wave frequency, encounter frequency and ship-axis wave heading mu (relative
// heading mu - beta_i on node i), rotates it to ship axes and interpolates those coefficients and
// forces with the weights below, before the viscous roll damping and the equations of motion.
// Options: SeakeepingOptions::drift_lattice, the schema's discretisation.asm_drift_lattice
// (docs/reference/MODEL_OPTIONS.md).
//
// The stencil is one-sided in |beta|: four nodes with the sign of beta (node 0 included), never
// spanning beta = 0. The exact ASM has a kink |beta| at zero drift: the track-axis extent of the
// hull (which places the strips) is max over the mesh vertices of x cos(beta) + y sin(beta), and a
// flat transom's two corners +-y trade places at beta = 0, so every strip moves by ~ y_t |beta|
// (DRIFT_METHODS.md). Each side is smooth, so a stencil on one side interpolates it.
//
// Thread safety: every member may be called from several threads. Node databases are built
// outside the lattice's lock and published once; a published database is never replaced or
// removed before the lattice is destroyed (SectionDatabase is itself thread-safe).
#pragma once

#include <atomic>
#include <cstddef>
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "drift_seakeeping/cancellation.hpp"
#include "drift_seakeeping/section_database.hpp"
#include "drift_seakeeping/strip_synthesis.hpp"

namespace drift_seakeeping::core {

struct DriftLatticeOptions {
  /// ASM drift changes interpolate on the lattice (false: exact cuts at every drift angle).
  bool enabled = false;
  /// Step h [rad] between the lattice's drift angles (> 0). 1 deg: a finer step does not help,
  /// the exact cuts are not smooth on that scale (docs/theory/DRIFT_METHODS.md, "The drift-angle lattice").
  double step = 1.0 * 3.14159265358979323846 / 180.0;
  /// Largest |beta| [rad] on the lattice; K = ceil(range / h) nodes on each side of zero. Drift
  /// angles beyond K h use exact cuts.
  double range = 10.0 * 3.14159265358979323846 / 180.0;
  /// Bytes of solved section nodes all the lattice's cut sets keep together: each of the 2K + 1
  /// gets max_bytes / (2K + 1) (at most SeakeepingOptions::section_cache_bytes) and evicts its
  /// least recently used nodes beyond it. The S-175 at 30 strips of 24 panels needs about
  /// 2.3 MB per cut set for every resolved encounter frequency (48 MB for 21 cut sets).
  std::size_t max_bytes = std::size_t{128} << 20;
};

/// One node of an interpolation stencil.
struct DriftStencilNode {
  int index = 0;                        ///< i, beta_i = i h
  double drift_angle = 0.0;             ///< beta_i [rad]
  double weight = 0.0;                  ///< Lagrange weight (the weights sum to 1)
  SectionDatabase* database = nullptr;  ///< the node's sections (owned by the lattice)
};

/// Whether a call stores the node results it computes in the lattice's memo. A caller that meets
/// each (U, mu, omega) once, such as the operability polar (thousands of cells and spectral
/// components per node, more than a node memoises), recalls but does not remember, so that it
/// does not clear the entries of the predictions it runs beside.
enum class NodeMemo { kRecallAndRemember, kRecallOnly };

class DriftLattice {
 public:
  /// Makes the (unprepared) section database of the ASM cuts at a drift angle.
  using DatabaseFactory = std::function<std::unique_ptr<SectionDatabase>(double drift_angle)>;

  /// Throws std::invalid_argument for a step <= 0, a range < 3 steps, or more than
  /// kMaxNodesPerSide nodes on a side.
  DriftLattice(const DriftLatticeOptions& options, DatabaseFactory factory);

  static constexpr int kMaxNodesPerSide = 200;

  int nodesPerSide() const { return nodes_per_side_; }
  double step() const { return step_; }
  double angle(int index) const { return index * step_; }
  /// |beta| <= K h (with a round-off margin).
  bool covers(double drift_angle) const;
  /// The four one-sided Lagrange nodes and weights for beta (covers(beta) must hold); nodes with
  /// a zero weight (beta on a node) are left out. `database` is left null.
  std::vector<DriftStencilNode> weights(double drift_angle) const;

  /// The node's database, or nullptr if it is not built yet.
  SectionDatabase* built(int index) const;
  /// The node's database, built now (unprepared) if missing.
  SectionDatabase& node(int index);
  /// Fills in the databases of a stencil: true if every node is built. With build = true missing
  /// nodes are built now (no background fill), else the call returns false for a missing node.
  bool attach(std::vector<DriftStencilNode>& stencil, bool build);

  /// Builds every missing node, nearest to beta = 0 first, each prepared at these section
  /// frequencies |omega_e| before it is published; cancel is polled between (and inside) node
  /// builds. While it runs filling() is true.
  void fill(const std::vector<double>& section_frequencies, const CancellationToken* cancel = nullptr);
  bool filling() const { return filling_.load(); }

  /// Built nodes and the bytes of their solved section nodes (SectionDatabase::cachedBytes).
  std::size_t builtNodes() const;
  std::size_t cachedBytes() const;

  /// One node's result at one (U, mu, omega), in ship axes: the method's coefficients and forces,
  /// and the ship-axis terms the model adds to them apart (the consistent ASM's free-surface cross
  /// flow, DriftMethod::addsFreeSurfaceCrossFlow; zero for other methods).
  struct NodeResult {
    ShipCoefficients coefficients;
    ShipCoefficients added_in_ship_axes;
  };
  /// Memo of node results of node `index` at (speed U, ship-axis wave heading mu, wave frequency
  /// omega), so that a drift change at an unchanged speed and heading costs only the weighted
  /// sums. At most kMaxMemoPerNode entries per node (about 1.4 kB each); a full node memo is
  /// cleared.
  static constexpr std::size_t kMaxMemoPerNode = 1024;
  bool recall(int index, double speed, double heading, double omega, NodeResult& out) const;
  void remember(int index, double speed, double heading, double omega, const NodeResult& result);

 private:
  std::size_t slot(int index) const { return static_cast<std::size_t>(index + nodes_per_side_); }

  DatabaseFactory factory_;
  double step_ = 0.0;
  int nodes_per_side_ = 0;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<SectionDatabase>> nodes_;  // slot(i), i = -K..K
  std::atomic<bool> filling_{false};
  mutable std::mutex memo_mutex_;
  std::vector<std::map<std::array<double, 3>, NodeResult>> memo_;  // slot(i)
};

}  // namespace drift_seakeeping::core
