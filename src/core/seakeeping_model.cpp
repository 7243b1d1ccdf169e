// The seakeeping model: strip sets and section databases, coefficients and motions (see
// seakeeping_model.hpp). What differs between the methods comes from their objects
// (drift_method.hpp, one file per method); this file branches on no method.
#include "drift_seakeeping/seakeeping_model.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <list>
#include <map>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "drift_seakeeping/methods/drift_correction/drift_correction.hpp"
#include "drift_seakeeping/methods/drift_correction/drift_correction_synthesis.hpp"
#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/energy_relation.hpp"
#include "drift_seakeeping/method_limits.hpp"
#include "drift_seakeeping/model_options.hpp"
#include "drift_seakeeping/parallel.hpp"
#include "drift_seakeeping/viscous_roll_damping.hpp"

namespace drift_seakeeping::core {
namespace {

using cd = std::complex<double>;

// Strip theory has no surge: zero its row and column (after an ASM rotation they would hold the
// neglected longitudinal components of the lateral terms).
void dropSurge(Matrix6d& m) {
  m.row(kSurge).setZero();
  m.col(kSurge).setZero();
}

// Coefficients of one frequency in the axes of the strips (track axes for ASM), before rotation.
struct NativeCoefficients {
  ShipCoefficients zeroth;
  ShipCoefficients first_order;  // per unit tau (drift correction)
  double tau = 0.0;
  // tau times the free-surface cross flow on the ordinary strips, in ship axes (a method that
  // adds it, DriftMethod::addsFreeSurfaceCrossFlow); zero otherwise
  ShipCoefficients cross_flow;
  double encounter_frequency = 0.0;  // signed, as solved (|omega_e| floored)
};

// `k` in the axes that `t` maps its axes to: t A t^T, t B t^T and t F (the rotations between
// strip, track and ship axes of DriftMethod::toShipAxes and rotationFor).
ShipCoefficients transformed(const ShipCoefficients& k, const Matrix6d& t) {
  ShipCoefficients out;
  out.added_mass = t * k.added_mass * t.transpose();
  out.damping = t * k.damping * t.transpose();
  out.exciting_force = t.cast<cd>() * k.exciting_force;
  return out;
}

// sum += weight k (the drift lattice's interpolation of its stencil nodes).
void addWeighted(ShipCoefficients& sum, double weight, const ShipCoefficients& k) {
  sum.added_mass += weight * k.added_mass;
  sum.damping += weight * k.damping;
  sum.exciting_force += weight * k.exciting_force;
}

// A method's coefficients and forces of one frequency in ship axes, without the O(tau) terms of
// the drift correction: `rotation` (DriftMethod::toShipAxes) applied to the strip-axis part, the
// method's ship-axis terms (addShipAxisTerms, from the strip-axis coefficients) and the consistent
// ASM's free-surface cross flow (already in ship axes). coefficients() and motionsAt() share it.
ShipCoefficients inShipAxes(const DriftMethod& method, const SeakeepingOptions& options, const ShipCondition& condition,
                            const NativeCoefficients& n, const Matrix6d& rotation) {
  ShipCoefficients out = transformed(n.zeroth, rotation);
  method.addShipAxisTerms(options, condition, n.encounter_frequency, n.zeroth, out.added_mass, out.damping);
  out.added_mass += n.cross_flow.added_mass;
  out.damping += n.cross_flow.damping;
  out.exciting_force += n.cross_flow.exciting_force;
  return out;
}

// The largest |eigenvalue| of a square complex matrix (5x5, or 6x6 with the surge mode).
template <int N>
double spectralRadius(const Eigen::Matrix<cd, N, N>& m) {
  return Eigen::ComplexEigenSolver<Eigen::Matrix<cd, N, N>>(m, false).eigenvalues().cwiseAbs().maxCoeff();
}

// a - b, entry by entry.
ShipCoefficients difference(const ShipCoefficients& a, const ShipCoefficients& b) {
  ShipCoefficients out = a;
  addWeighted(out, -1.0, b);
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// One request as prepared for evaluation (Impl::prepared): the method's section database, or the
// drift lattice's stencil standing in for it, with the request's condition and its use of the
// lattice memo. A value of the call: the model keeps no per-call state.
struct SeakeepingModel::PreparedRequest {
  SectionDatabase* database = nullptr;     // the method's cuts at the request's drift angle (or the first node's)
  std::vector<DriftStencilNode> stencil;   // the lattice nodes and weights; empty: exact cuts
  ShipCondition condition;                 // the request's (U, beta, mu)
  NodeMemo memo = NodeMemo::kRecallAndRemember;  // the call's use of the lattice memo
};

struct SeakeepingModel::Impl {
  SeakeepingModel& model;
  std::mutex mutex;
  // the databases of cuts that do not follow the drift angle, by solver tag
  // (DriftMethod::sectionSolver), and two of them by name:
  std::map<std::string, std::unique_ptr<SectionDatabase>> fixed_cut_databases;
  SectionDatabase* ordinary = nullptr;          // the ordinary strips (strip method), once built
  SectionDatabase* drift_correction = nullptr;  // the ordinary strips with first-order data, once built
  // the databases of cuts that follow the drift angle (DriftMethod::cutsFollowDriftAngle)
  struct DriftAngleSet {
    double drift_angle = 0.0;  // beta [rad]
    std::string solver_tag;
    std::unique_ptr<SectionDatabase> database;
  };
  std::list<DriftAngleSet> drift_angle_sets;  // most recently used first
  std::unique_ptr<ViscousRollDamping> roll_damping;
  double frequency_step = 0.0;
  std::unique_ptr<DriftLattice> lattice;  // options.drift_lattice (drift_lattice.hpp)

  explicit Impl(SeakeepingModel& m) : model(m) {}

  // persistent lattice files of the databases that have one (section_cache.hpp)
  struct CacheState {
    SectionCacheFile file;
    size_t stored_nodes = 0;
  };
  std::map<const SectionDatabase*, CacheState> cache_files;

  std::unique_ptr<SectionDatabase> makeDatabase(const StripSet& strips, SectionNodeSolver solver,
                                                const std::string& solver_tag = radiationNodeSolverTag(),
                                                bool cacheable = true, std::size_t cache_bytes = 0) {
    auto db = std::make_unique<SectionDatabase>(strips, model.options_.section, model.description_.water,
                                                frequency_step, model.options_.threads, std::move(solver),
                                                cache_bytes > 0 ? cache_bytes : model.options_.section_cache_bytes);
    const SectionCacheOptions& cache = model.options_.cache;
    if (!cache.directory.empty() && frequency_step > 0.0 && cacheable) attachCache(*db, solver_tag);
    return db;
  }

  // Loads the database's file if it has one that the current code reproduces (one node of one
  // strip solved again and compared), and remembers the file for storeNewNodes().
  void attachCache(SectionDatabase& db, const std::string& solver_tag) {
    SectionCacheFile file(model.options_.cache,
                          sectionCacheKey(db.strips(), model.options_.section, model.description_.water, frequency_step,
                                          solver_tag));
    std::map<int, std::vector<SectionFrequencyData>> nodes = file.load(db.strips().strips.size());
    if (!nodes.empty() && !reproduces(db, nodes)) {
      file.warn("section cache " + file.path() + " rejected (stale: a re-solved node differs); the sections are solved again");
      nodes.clear();
    }
    db.addSolvedNodes(std::move(nodes));
    cache_files.emplace(&db, CacheState{std::move(file), db.solvedNodeCount()});
  }

  // Spot check of a loaded lattice: the middle node of the middle wetted strip, solved again,
  // must agree to 1e-9 of its largest entry (the same code gives the same bits; a compiler or
  // library change may move the last digits, a physics change moves far more).
  static bool reproduces(const SectionDatabase& db, const std::map<int, std::vector<SectionFrequencyData>>& nodes) {
    auto middle = nodes.begin();
    std::advance(middle, nodes.size() / 2);
    const size_t count = db.strips().strips.size();
    for (size_t k = 0; k < count; ++k) {
      const size_t i = (count / 2 + k) % count;
      if (!db.solver(i)) continue;
      const SectionFrequencyData fresh = db.solveNode(i, middle->first);
      const SectionFrequencyData& stored = middle->second[i];
      bool same = true;
      auto compare = [&same](const auto& a, const auto& b) {
        if (a.rows() != b.rows() || a.cols() != b.cols()) {
          same = false;
          return;
        }
        if (a.size() == 0) return;
        same = same && (a - b).cwiseAbs().maxCoeff() <= 1e-9 * std::max(a.cwiseAbs().maxCoeff(), 1e-300);
      };
      compare(fresh.coefficients, stored.coefficients);
      compare(fresh.potentials, stored.potentials);
      compare(fresh.first_order_coefficients, stored.first_order_coefficients);
      compare(fresh.cross_flow_coefficients, stored.cross_flow_coefficients);
      compare(fresh.first_order_potentials, stored.first_order_potentials);
      compare(fresh.diffraction_functionals, stored.diffraction_functionals);
      compare(fresh.lever_potentials, stored.lever_potentials);
      return same;
    }
    return true;  // no wetted strip: nothing to compare
  }

  // Rewrites the database's file when new nodes were solved since it was loaded or stored.
  void storeNewNodes(const SectionDatabase& db) {
    const auto it = cache_files.find(&db);
    if (it == cache_files.end() || db.solvedNodeCount() == it->second.stored_nodes) return;
    const std::map<int, std::vector<SectionFrequencyData>> nodes = db.solvedNodes();
    it->second.file.store(nodes);
    it->second.stored_nodes = nodes.size();  // also after a failed write: warn once, not per call
  }

  // The section database of the method's cuts at a drift angle: one per solver for cuts that do
  // not follow the drift angle, else one per (solver, drift angle), the most recently used
  // options.cached_drift_angles of them kept.
  SectionDatabase& database(StripMethod method, double drift_angle) {
    const DriftMethod& drift_method = driftMethod(method);
    if (!drift_method.cutsFollowDriftAngle()) return fixedCutDatabase(drift_method);
    const std::string tag = drift_method.sectionSolver(model.options_, drift_method.cutAngle(drift_angle)).tag;
    for (auto it = drift_angle_sets.begin(); it != drift_angle_sets.end(); ++it)
      if (it->drift_angle == drift_angle && it->solver_tag == tag) {
        drift_angle_sets.splice(drift_angle_sets.begin(), drift_angle_sets, it);  // most recently used first
        return *drift_angle_sets.front().database;
      }
    drift_angle_sets.push_front(
        {drift_angle, tag, perDriftAngleDatabase(method, drift_angle, model.options_.cache.drift_angle_sets)});
    while (static_cast<int>(drift_angle_sets.size()) > std::max(1, model.options_.cached_drift_angles)) {
      cache_files.erase(drift_angle_sets.back().database.get());
      drift_angle_sets.pop_back();
    }
    return *drift_angle_sets.front().database;
  }

  // The one database of a method whose cuts do not follow the drift angle (shared by the methods
  // whose section solver has the same tag).
  SectionDatabase& fixedCutDatabase(const DriftMethod& drift_method) {
    SectionSolverChoice choice = drift_method.sectionSolver(model.options_, 0.0);
    std::unique_ptr<SectionDatabase>& slot = fixed_cut_databases[choice.tag];
    if (!slot) {
      slot = makeDatabase(model.strips(drift_method.id(), 0.0), std::move(choice.solver), choice.tag);
      ordinary = fixedCutDatabaseOf(stripMethod());
      drift_correction = fixedCutDatabaseOf(driftCorrectionMethod());
    }
    return *slot;
  }

  // The fixed-cut database of a method if it is built, else nullptr.
  SectionDatabase* fixedCutDatabaseOf(const DriftMethod& drift_method) const {
    const auto it = fixed_cut_databases.find(drift_method.sectionSolver(model.options_, 0.0).tag);
    return it == fixed_cut_databases.end() ? nullptr : it->second.get();
  }

  // The database of the method's cuts at a drift angle, with the method's section solver at that
  // cut angle (also the drift lattice's nodes). `cache_bytes` 0: options.section_cache_bytes.
  std::unique_ptr<SectionDatabase> perDriftAngleDatabase(StripMethod method, double drift_angle, bool cacheable,
                                                         std::size_t cache_bytes = 0) {
    const DriftMethod& drift_method = driftMethod(method);
    SectionSolverChoice choice = drift_method.sectionSolver(model.options_, drift_method.cutAngle(drift_angle));
    return makeDatabase(model.strips(method, drift_angle), std::move(choice.solver), choice.tag, cacheable, cache_bytes);
  }

  // The method's section database with every lattice node these frequencies need solved (and
  // the ordinary strips' nodes where the method removes its zero-speed residue).
  PreparedRequest prepared(StripMethod method, const ShipCondition& condition, const std::vector<double>& omegas,
                           const SeakeepingOptions& options, NodeMemo memo, const CancellationToken* cancel) {
    std::vector<double> section_frequencies;
    for (double omega : omegas) section_frequencies.push_back(sectionFrequency(model.encounterFrequency(method, condition, omega)));
    PreparedRequest request;
    request.condition = condition;
    request.memo = memo;
    request.stencil = preparedStencil(method, condition, omegas, section_frequencies, options, cancel);
    if (!request.stencil.empty()) {
      request.database = request.stencil.front().database;
    } else {
      request.database = &database(method, condition.drift_angle);
      request.database->prepare(section_frequencies, cancel);
      storeNewNodes(*request.database);
    }
    if (removesResidue(method, condition, options) || usesEnergyRelation(condition, options)) {
      SectionDatabase& reference = ordinaryStrips();
      reference.prepare(section_frequencies, cancel);
      storeNewNodes(reference);
    }
    if (addsCrossFlow(method, condition, options)) {
      SectionDatabase& cross_flow = crossFlowStrips();
      cross_flow.prepare(section_frequencies, cancel);
      storeNewNodes(cross_flow);
    }
    return request;
  }

  // --- the free-surface cross flow (DriftMethod::addsFreeSurfaceCrossFlow) -------------------
  // Only where there is a lateral stream: at beta = 0 or U = 0 tau is 0 and nothing is added.
  bool addsCrossFlow(StripMethod method, const ShipCondition& condition, const SeakeepingOptions& options) const {
    return driftMethod(method).addsFreeSurfaceCrossFlow(options) && lateralStreamFrame(condition).lateral_speed != 0.0;
  }

  // The ordinary strips with the drift correction's O(tau) data (its own database, and that of
  // the consistent ASM's cross flow).
  SectionDatabase& crossFlowStrips() { return fixedCutDatabase(driftCorrectionMethod()); }


  // tau times the free-surface share of the O(tau) terms of the ordinary strips (cross-flow
  // coefficients and reciprocal first-order diffraction), in ship axes, at wave frequency omega
  // and signed encounter frequency omega_e (as solved): the lateral-stream frame of the condition,
  // u = U cos(beta) for the speed terms, v = U sin(beta) in tau = v omega_e / g.
  ShipCoefficients crossFlowInShipAxes(const ShipCondition& condition, double omega, double omega_e) const {
    const MethodFrame frame = lateralStreamFrame(condition);
    const StripSynthesisInput input = synthesisInput(omega, omega_e, frame);
    const Water& water = model.description_.water;
    ShipCoefficients per_tau = firstOrderCoefficients(*drift_correction, drift_correction->at(std::abs(omega_e)), input,
                                                      model.options_.drift_terms, water, FirstOrderPart::kFreeSurfaceCrossFlow);
    ShipCoefficients out;
    addWeighted(out, frame.lateral_speed * omega_e / water.gravity, per_tau);
    return out;
  }

  // --- the energy relation (energy_relation.hpp, docs/theory/STRIP_THEORY.md) -------------------------
  // formulation.wave_damping: energy_relation replaces the rotations' wave damping at U = 0 only
  // (Newman's relation is a zero-speed result); at U > 0 every method keeps its strips' damping.
  static bool usesEnergyRelation(const ShipCondition& condition, const SeakeepingOptions& options) {
    return options.wave_damping == WaveDamping::kEnergyRelation && condition.speed == 0.0;
  }

  // The energy relation's 6x6 damping at U = 0 and wave frequency omega, in ship axes, from the
  // ordinary strips' exciting forces at the headings of the periodic trapezoidal rule (at U = 0
  // these are the forces of every method with its default variant: the consistent ASM and the
  // drift correction reduce to the ordinary strips there). The ordinary strips' axes are the
  // ship axes, about G. It does not depend on the heading of the request: memoised per
  // frequency (the ordinary strips and their lattice are fixed for the model's life).
  Matrix6d energyRelation(double omega) const {
    const double w = sectionFrequency(omega);
    {
      std::lock_guard<std::mutex> lock(energy_mutex);
      const auto it = energy_memo.find(w);
      if (it != energy_memo.end()) return it->second;
    }
    const Matrix6d b = energyRelationAt(w);
    std::lock_guard<std::mutex> lock(energy_mutex);
    if (energy_memo.size() >= kEnergyMemoSize) energy_memo.clear();
    energy_memo.emplace(w, b);
    return b;
  }
  static constexpr std::size_t kEnergyMemoSize = 4096;  // frequencies (600 kB)
  mutable std::mutex energy_mutex;
  mutable std::map<double, Matrix6d> energy_memo;

  Matrix6d energyRelationAt(double w) const {
    const std::vector<SectionFrequencyData> sections = ordinary->at(w);
    const Water& water = model.description_.water;
    const int count = energyRelationHeadingCount(deepWaterWavenumber(w, water.gravity),
                                                 model.description_.hull.length_between_perpendiculars);
    StripSynthesisInput input;
    input.omega = w;
    input.encounter_frequency = w;
    input.speed = 0.0;
    input.diffraction = model.options_.diffraction;
    input.longitudinal_froude_krylov = model.options_.longitudinal_froude_krylov;
    input.section_flow = model.options_.section_flow;
    std::vector<Vector6cd> forces(count);
    for (int n = 0; n < count; ++n) {
      input.wave_heading = 2.0 * kPi * n / count;
      forces[n] = integrateStrips(*ordinary, sections, input, water, noCutModeTerms()).exciting_force;
      forces[n](kSurge) = 0.0;  // strip theory has no surge
    }
    return energyRelationDamping(forces, w, water);
  }

  // --- the zero-speed residue (DriftMethod::removesZeroSpeedResidue) -------------------------
  // Cuts at a drift angle not 0 of a method that removes it (at 0 the cuts are the ordinary
  // strips and the residue is zero). For the drift lattice, every stencil node needs the ordinary
  // strips at its own encounter frequencies: preparedStencil() prepares them.
  bool removesResidue(StripMethod method, const ShipCondition& condition, const SeakeepingOptions& options) const {
    const DriftMethod& m = driftMethod(method);
    return m.removesZeroSpeedResidue(options) && m.cutAngle(condition.drift_angle) != 0.0;
  }

  // The ordinary strips' database (the reference of the residue; the strip method's own).
  SectionDatabase& ordinaryStrips() { return fixedCutDatabase(stripMethod()); }


  // The residue in the method's strip axes: its coefficients and forces with the speed set to 0
  // (theta = 0; same omega, omega_e and heading), less those of the ordinary strips at the same
  // omega, omega_e and ship-axis heading, brought into the strip axes by `rotation`^T.
  ShipCoefficients zeroSpeedResidue(const SectionDatabase& db, const std::vector<SectionFrequencyData>& sections,
                                    const StripSynthesisInput& input, double ship_heading, const Matrix6d& rotation,
                                    const CutModeTerms& cut_mode_terms) const {
    StripSynthesisInput still = input;
    still.speed = 0.0;
    StripSynthesisInput reference = still;
    reference.wave_heading = ship_heading;
    const double w = std::abs(input.encounter_frequency);
    const ShipCoefficients strips =
        integrateStrips(*ordinary, ordinary->at(w), reference, model.description_.water, noCutModeTerms());
    return difference(integrateStrips(db, sections, still, model.description_.water, cut_mode_terms),
                      transformed(strips, rotation.transpose()));
  }

  // The same for the radiation coefficients alone at a section frequency w.
  ShipCoefficients zeroSpeedRadiationResidue(SectionDatabase& db, const MethodFrame& frame, double w,
                                             const Matrix6d& rotation, const CutModeTerms& cut_mode_terms) const {
    MethodFrame still = frame;
    still.speed = 0.0;
    const ShipCoefficients strips = stripAxisRadiation(*ordinary, MethodFrame{}, w, noCutModeTerms());
    return difference(stripAxisRadiation(db, still, w, cut_mode_terms), transformed(strips, rotation.transpose()));
  }

  // |omega_e| at which the sections are solved: floored so that K stays positive (omega_e -> 0
  // happens in following seas; those results are flagged near_zero_encounter).
  double sectionFrequency(double encounter_frequency) const {
    const double floor = 1e-3 * std::sqrt(model.description_.water.gravity / model.hydrostatics_.max_waterline_breadth);
    return std::max(std::abs(encounter_frequency), floor);
  }

  NativeCoefficients native(StripMethod method, const PreparedRequest& request, double omega, double encounter_frequency,
                            const SeakeepingOptions& options) const {
    if (!request.stencil.empty()) return latticeNative(method, request, omega, encounter_frequency, options);  // with its cross flow
    const ShipCondition& condition = request.condition;
    NativeCoefficients out = nativeExact(method, condition, *request.database, omega, encounter_frequency, options);
    if (addsCrossFlow(method, condition, options))
      out.cross_flow = crossFlowInShipAxes(condition, omega, out.encounter_frequency);
    return out;
  }

  // The strip synthesis of wave frequency omega at the signed encounter frequency omega_e (as
  // solved) in a method's frame, with the model's diffraction options.
  StripSynthesisInput synthesisInput(double omega, double omega_e, const MethodFrame& frame) const {
    StripSynthesisInput input;
    input.omega = omega;
    input.encounter_frequency = omega_e;
    input.speed = frame.speed;
    input.wave_heading = frame.heading;
    input.diffraction = model.options_.diffraction;
    input.longitudinal_froude_krylov = model.options_.longitudinal_froude_krylov;
    input.section_flow = model.options_.section_flow;
    input.surge = model.options_.surge == SurgeMode::kSlenderBody;
    return input;
  }

  // native() on the method's own database (no lattice).
  NativeCoefficients nativeExact(StripMethod method, const ShipCondition& condition, SectionDatabase& db, double omega,
                                 double encounter_frequency, const SeakeepingOptions& options) const {
    const MethodFrame frame = driftMethod(method).frame(condition);
    const double section_frequency = sectionFrequency(encounter_frequency);
    const double omega_e = encounter_frequency < 0.0 ? -section_frequency : section_frequency;
    const std::vector<SectionFrequencyData> sections = db.at(section_frequency);
    const StripSynthesisInput input = synthesisInput(omega, omega_e, frame);
    const CutModeTerms& cut_mode_terms = driftMethod(method).cutModeTerms();
    NativeCoefficients out;
    out.encounter_frequency = omega_e;
    out.zeroth = integrateStrips(db, sections, input, model.description_.water, cut_mode_terms);
    if (removesResidue(method, condition, options))
      out.zeroth = difference(out.zeroth, zeroSpeedResidue(db, sections, input, condition.wave_heading,
                                                           driftMethod(method).toShipAxes(condition.drift_angle, options),
                                                           cut_mode_terms));
    if (driftMethod(method).hasFirstOrderTerms()) {
      out.first_order = firstOrderCoefficients(db, sections, input, model.options_.drift_terms, model.description_.water);
      out.tau = frame.lateral_speed * omega_e / model.description_.water.gravity;
    }
    return out;
  }

  // Radiation-only coefficients in ship axes at an encounter frequency (for the natural roll
  // frequency of the fraction-of-critical damping model).
  ShipCoefficients radiationInShipAxes(StripMethod method, const PreparedRequest& request, double encounter_frequency,
                                       const Matrix6d& rotation, const SeakeepingOptions& options) const {
    const ShipCondition& condition = request.condition;
    const double w = sectionFrequency(encounter_frequency);
    ShipCoefficients track, out;  // radiation only: no exciting force
    if (!request.stencil.empty()) {  // drift lattice, as latticeNative
      out = latticeRadiation(method, request, w, options);
      track = transformed(out, rotation.transpose());
    } else {
      const DriftMethod& drift_method = driftMethod(method);
      SectionDatabase& db = *request.database;
      track = stripAxisRadiation(db, drift_method.frame(condition), w, drift_method.cutModeTerms());
      if (removesResidue(method, condition, options))
        track = difference(track, zeroSpeedRadiationResidue(db, drift_method.frame(condition), w, rotation,
                                                            drift_method.cutModeTerms()));
      out = transformed(track, rotation);
    }
    driftMethod(method).addShipAxisTerms(options, condition, w, track, out.added_mass, out.damping);
    if (usesEnergyRelation(condition, options)) out.damping = withEnergyRelationRotations(out.damping, energyRelation(w));
    return out;
  }

  // Radiation-only coefficients in strip axes at a section frequency w.
  ShipCoefficients stripAxisRadiation(SectionDatabase& db, const MethodFrame& frame, double w,
                                      const CutModeTerms& cut_mode_terms) const {
    const std::vector<SectionFrequencyData> sections = db.at(w);
    std::vector<Matrix3cd> z;
    for (const auto& s : sections) z.push_back(s.coefficients);
    const double density = model.description_.water.density;
    const bool surge = model.options_.surge == SurgeMode::kSlenderBody;
    return radiationCoefficients(integrateRadiation(db, z, w, frame.speed, surge) +
                                     cut_mode_terms.radiation(db, sections, w, frame.speed, density) +
                                     sectionFlowRadiation(db, sections, w, frame.speed, model.description_.water,
                                                          model.options_.section_flow, surge),
                                 w);
  }

  // --- the drift lattice (drift_lattice.hpp) -------------------------------------------------
  // A method that interpolates on it (DriftMethod::interpolatesOnDriftLattice) at a drift angle
  // the lattice covers uses the stencil's node databases instead of new cuts. Each node k stands
  // for the condition at its drift angle, (U, beta_k, mu): the method's frame, encounter
  // frequency and rotation of that condition.
  static ShipCondition atNode(const ShipCondition& request, const DriftStencilNode& n) {
    ShipCondition c = request;
    c.drift_angle = n.drift_angle;
    return c;
  }

  // The stencil of a request, every node prepared at the request's and at the node's own
  // encounter frequencies; empty (exact cuts) beyond the lattice's range, for a method that
  // does not use it, or while the background fill has not built a node of the stencil.
  // The lattice memoises node results of the model's own formulation: a call with another ASM
  // variant uses exact cuts.
  std::vector<DriftStencilNode> preparedStencil(StripMethod method, const ShipCondition& condition,
                                                const std::vector<double>& omegas,
                                                const std::vector<double>& section_frequencies,
                                                const SeakeepingOptions& options, const CancellationToken* cancel) {
    if (!lattice || &driftMethod(method) != driftLatticeMethod() || !lattice->covers(condition.drift_angle) ||
        options.asm_variant != model.options_.asm_variant)
      return {};
    std::vector<DriftStencilNode> nodes = lattice->weights(condition.drift_angle);
    if (!lattice->attach(nodes, !lattice->filling())) return {};
    std::vector<double> all_frequencies = section_frequencies;
    for (const DriftStencilNode& n : nodes) {
      std::vector<double> node_frequencies = section_frequencies;
      for (double omega : omegas)
        node_frequencies.push_back(sectionFrequency(model.encounterFrequency(method, atNode(condition, n), omega)));
      n.database->prepare(node_frequencies, cancel);
      all_frequencies.insert(all_frequencies.end(), node_frequencies.begin(), node_frequencies.end());
    }
    if (driftMethod(method).removesZeroSpeedResidue(options)) {  // the nodes' residues (nativeExact)
      SectionDatabase& reference = ordinaryStrips();
      reference.prepare(all_frequencies, cancel);
      storeNewNodes(reference);
    }
    if (driftMethod(method).addsFreeSurfaceCrossFlow(options)) {  // the nodes' cross flow (latticeNative)
      SectionDatabase& cross_flow = crossFlowStrips();
      cross_flow.prepare(all_frequencies, cancel);
      storeNewNodes(cross_flow);
    }
    return nodes;
  }

  // The drift lattice's coefficients of one frequency: every stencil node's exact coefficients
  // at the request's U, omega and ship-axis heading mu (relative heading mu - beta_k, the node's
  // own omega_e), rotated to ship axes and weighted, then expressed in the strip axes of the
  // requested beta, so that the caller's rotation, roll damping and equations are those of the
  // exact cuts. The node results depend on (U, mu, omega) only and are memoised: a drift change
  // at an unchanged speed and heading is the weighted sum. Should a node meet the waves with the
  // other sign of omega_e (following seas, omega_e -> 0), every node is evaluated at the
  // request's omega_e instead. The free-surface cross flow of a method that adds it is each node's
  // too (at its beta_k, u_k, tau_k and omega_e), weighted apart and kept in ship axes.
  NativeCoefficients latticeNative(StripMethod method, const PreparedRequest& request, double omega,
                                   double encounter_frequency, const SeakeepingOptions& options) const {
    const DriftMethod& drift_method = driftMethod(method);
    const ShipCondition& c = request.condition;
    const std::vector<DriftStencilNode>& stencil = request.stencil;
    // a node's result in ship axes at its condition (U, beta_k, mu) and encounter frequency
    auto nodeResult = [&](const DriftStencilNode& n, double node_encounter) {
      const ShipCondition at = atNode(c, n);
      const NativeCoefficients exact = nativeExact(method, at, *n.database, omega, node_encounter, options);
      DriftLattice::NodeResult result;
      result.coefficients = transformed(exact.zeroth, drift_method.toShipAxes(n.drift_angle, options));
      if (addsCrossFlow(method, at, options))
        result.added_in_ship_axes = crossFlowInShipAxes(at, omega, exact.encounter_frequency);
      return result;
    };
    std::vector<double> node_encounter;
    bool same_sign = true;
    for (const DriftStencilNode& n : stencil) {
      node_encounter.push_back(model.encounterFrequency(method, atNode(c, n), omega));
      same_sign = same_sign && (node_encounter.back() < 0.0) == (encounter_frequency < 0.0);
    }
    ShipCoefficients ship, added;
    for (size_t k = 0; k < stencil.size(); ++k) {
      const DriftStencilNode& n = stencil[k];
      DriftLattice::NodeResult node;
      if (!same_sign) {
        node = nodeResult(n, encounter_frequency);
      } else if (!lattice->recall(n.index, c.speed, c.wave_heading, omega, node)) {
        node = nodeResult(n, node_encounter[k]);
        if (request.memo == NodeMemo::kRecallAndRemember) lattice->remember(n.index, c.speed, c.wave_heading, omega, node);
      }
      addWeighted(ship, n.weight, node.coefficients);
      addWeighted(added, n.weight, node.added_in_ship_axes);
    }
    const double section_frequency = sectionFrequency(encounter_frequency);
    NativeCoefficients out;
    out.encounter_frequency = encounter_frequency < 0.0 ? -section_frequency : section_frequency;
    out.zeroth = transformed(ship, drift_method.toShipAxes(c.drift_angle, options).transpose());
    out.cross_flow = added;  // interpolated like the rest (smooth in beta, zero at beta = 0)
    return out;
  }

  // The stencil's weighted ship-axis radiation coefficients at a section frequency w.
  ShipCoefficients latticeRadiation(StripMethod method, const PreparedRequest& request, double w,
                                    const SeakeepingOptions& options) const {
    const DriftMethod& drift_method = driftMethod(method);
    ShipCoefficients out;
    for (const DriftStencilNode& n : request.stencil) {
      const ShipCondition at_node = atNode(request.condition, n);
      const Matrix6d rotation = drift_method.toShipAxes(n.drift_angle, options);
      const MethodFrame frame = drift_method.frame(at_node);
      const CutModeTerms& cut_mode_terms = drift_method.cutModeTerms();
      ShipCoefficients track = stripAxisRadiation(*n.database, frame, w, cut_mode_terms);
      if (removesResidue(method, at_node, options))
        track = difference(track, zeroSpeedRadiationResidue(*n.database, frame, w, rotation, cut_mode_terms));
      addWeighted(out, n.weight, transformed(track, rotation));
    }
    return out;
  }
};

// ---------------------------------------------------------------------------------------------
SeakeepingModel::SeakeepingModel(const HullDescription& description, const SeakeepingOptions& options)
    : impl_(std::make_unique<Impl>(*this)), description_(description), options_(options) {
  checkModelOptions(options_.strip_count, options_.section.panels.panels, options_.threads, options_.cached_drift_angles);
  // the reciprocal first-order diffraction uses the cross-flow potentials phi1 (DRIFT_METHODS.md)
  if (options_.drift_terms.first_order_diffraction && !options_.drift_terms.free_surface_cross_flow)
    throw std::invalid_argument("drift_terms.first_order_diffraction needs drift_terms.free_surface_cross_flow");
  if (!options_.asm_rotate_to_ship_axes && options_.asm_variant != AsmVariant::kSeed)
    throw std::invalid_argument("asm_rotate_to_ship_axes: false (the no-rotation variant) needs asm_variant: seed");
  // the roll axis of every section is the axis through G, derived below: never overwrite a value
  // the caller set
  if (options_.section.roll_axis != Eigen::Vector2d::Zero())
    throw std::invalid_argument("section.roll_axis: derived by the model (the axis through G, (0, KG - draft)); "
                                "leave it at (0, 0)");
  options_hash_ = modelOptionsHash(options_);
  hull_ = std::make_unique<Hull>(description_.hull);
  hydrostatics_ = computeHydrostatics(*hull_, description_.mass, description_.water);
  validateFloating(hydrostatics_);
  warnings_ = hullConsistencyWarnings(description_, *hull_, hydrostatics_);
  options_.section.roll_axis = Eigen::Vector2d(0.0, centreOfGravityHeight());
  options_.section.surge = options_.surge == SurgeMode::kSlenderBody;  // every database solves the surge problem
  impl_->frequency_step = options_.frequency_step >= 0.0
                              ? options_.frequency_step
                              : 0.15 * std::sqrt(description_.water.gravity / hydrostatics_.max_waterline_breadth);
  impl_->roll_damping =
      std::make_unique<ViscousRollDamping>(description_, options_.roll_damping, hydrostatics_,
                                           strips(StripMethod::kStrip, 0.0));
  const DriftMethod* lattice_method = driftLatticeMethod();
  if (options_.drift_lattice.enabled && lattice_method)
    impl_->lattice = std::make_unique<DriftLattice>(options_.drift_lattice, [this, lattice_method](double beta) {
      // the method's cut sets at beta, without cache files (built off the model's lock); each node
      // keeps its share of drift_lattice.max_bytes
      const std::size_t nodes = 2 * static_cast<std::size_t>(impl_->lattice->nodesPerSide()) + 1;
      const std::size_t bytes =
          std::max<std::size_t>(1, std::min(options_.section_cache_bytes, options_.drift_lattice.max_bytes / nodes));
      return impl_->perDriftAngleDatabase(lattice_method->id(), beta, false, bytes);
    });
}

const DriftLattice* SeakeepingModel::driftLattice() const { return impl_->lattice.get(); }

void SeakeepingModel::fillDriftLattice(const CancellationToken* cancel) {
  if (!impl_->lattice) return;
  std::vector<double> frequencies;  // the section lattice's nodes over the resolved range
  const double step = impl_->frequency_step;
  if (step > 0.0)
    for (int n = 2; n * step <= maxEncounterFrequency(); ++n) frequencies.push_back(n * step);
  if (driftLatticeMethod()->addsFreeSurfaceCrossFlow(options_)) {
    SectionDatabase* cross_flow = nullptr;
    {
      std::lock_guard<std::mutex> lock(impl_->mutex);  // the database is created on first use
      cross_flow = &impl_->crossFlowStrips();
    }
    cross_flow->prepare(frequencies, cancel);  // SectionDatabase locks its own nodes
  }
  impl_->lattice->fill(frequencies, cancel);
}

SeakeepingModel::~SeakeepingModel() = default;

double SeakeepingModel::centreOfGravityHeight() const { return description_.mass.kg - description_.hull.draft; }

double SeakeepingModel::encounterLimit(double speed) const {
  const double length = description_.hull.length_between_perpendiculars;
  // speed terms ~ U/(omega_e L) dominate below 2U/L (PDStrip section 12); at zero speed a floor
  // of 0.1 sqrt(g/L), where wave lengths exceed ~600 L and the sections approach their
  // logarithmic low-frequency limit
  return std::max(2.0 * speed / length, 0.1 * std::sqrt(description_.water.gravity / length));
}

std::string SeakeepingModel::validityReason(StripMethod method, const ShipCondition& c, double omega_e) const {
  std::string reason = driftMethod(method).validityReason(c, omega_e, hydrostatics_.max_waterline_breadth);
  // the unified flow's zero-speed interaction at speed (unified_section_flow.hpp)
  if (reason.empty() && options_.section_flow == SectionFlow::kUnified &&
      c.speed * std::abs(omega_e) / description_.water.gravity > kUnifiedFlowSpeedLimit)
    reason = kValidityUnifiedFlowSpeed;
  return reason;
}

double SeakeepingModel::encounterFrequency(StripMethod method, const ShipCondition& c, double omega) const {
  const double drift = driftMethod(method).encounterDriftAngle(c.drift_angle);
  return drift_seakeeping::core::encounterFrequency(omega, c.speed, drift, c.wave_heading, description_.water.gravity);
}

void SeakeepingModel::validateSpeed(double speed) { checkSpeedThroughWater(speed); }

void SeakeepingModel::validateDriftAngle(double drift_angle) { checkDriftAngleRange(drift_angle); }

void SeakeepingModel::validateCondition(const ShipCondition& c) { checkShipCondition(c); }

void SeakeepingModel::validateRequest(const ShipCondition& c, const std::vector<double>& omegas,
                                      const RequestLimits& limits) {
  validateCondition(c);
  checkWaveFrequencies(omegas, limits);
}

double SeakeepingModel::maxEncounterFrequency() const {
  return drift_seakeeping::core::maxEncounterFrequency(hydrostatics_.max_waterline_breadth, description_.hull.draft,
                                                 options_.section.panels.panels, description_.water.gravity,
                                                 options_.limits);
}

std::vector<double> SeakeepingModel::resolvedFrequencies(StripMethod method, const ShipCondition& condition,
                                                         const std::vector<double>& omegas) const {
  const double highest = maxEncounterFrequency();
  std::vector<double> out;
  for (double omega : omegas)
    if (std::abs(encounterFrequency(method, condition, omega)) <= highest) out.push_back(omega);
  return out;
}

void SeakeepingModel::checkRequest(StripMethod method, const ShipCondition& c, const std::vector<double>& omegas) const {
  validateRequest(c, omegas, options_.limits);
  checkSpeed(c.speed, description_.hull.length_between_perpendiculars, description_.water.gravity, options_.limits);
  checkDriftAngle(method, c.drift_angle, options_.limits);
  const double highest = maxEncounterFrequency();
  for (size_t i = 0; i < omegas.size(); ++i) {
    const double omega_e = encounterFrequency(method, c, omegas[i]);
    if (!(std::abs(omega_e) <= highest))
      throw std::invalid_argument(
          "wave_frequencies[" + std::to_string(i) + "] = " + std::to_string(omegas[i]) + " rad/s meets the ship at |omega_e| = " +
          std::to_string(std::abs(omega_e)) + " rad/s, above the " + std::to_string(highest) +
          " rad/s the sections resolve (" + std::to_string(options_.limits.min_panels_per_wave_length) +
          " panels per encounter wave length at " + std::to_string(options_.section.panels.panels) +
          " panels; lower the speed or the frequency, or use more panels)");
  }
}

std::size_t SeakeepingModel::exactSolveFrequencies(StripMethod method, const ShipCondition& c,
                                                   const std::vector<double>& omegas) const {
  std::size_t exact = 0;  // SectionDatabase::interpolated(): from two lattice steps up
  for (double omega : omegas) {
    const double w = impl_->sectionFrequency(encounterFrequency(method, c, omega));
    if (!(w >= 2.0 * impl_->frequency_step) || impl_->frequency_step <= 0.0) ++exact;  // one solve each
  }
  return exact;
}

void SeakeepingModel::checkRequestCost(StripMethod method, const ShipCondition& c,
                                       const std::vector<double>& omegas) const {
  const DriftLattice* lattice = impl_->lattice.get();
  const bool on_lattice = lattice && &driftMethod(method) == driftLatticeMethod() && lattice->covers(c.drift_angle);
  const int databases = on_lattice ? static_cast<int>(lattice->weights(c.drift_angle).size()) : 1;
  checkExactSolveCost(method, exactSolveFrequencies(method, c, omegas), 2.0 * impl_->frequency_step,
                      options_.strip_count, options_.section.panels.panels, databases, options_.limits);
}

StripSet SeakeepingModel::strips(StripMethod method, double drift_angle) {
  const double drift = driftMethod(method).cutAngle(drift_angle);
  return buildStrips(*hull_, drift, options_.strip_count, description_.mass.lcg);
}

Matrix6d SeakeepingModel::rotationFor(StripMethod method, double drift_angle) const {
  return driftMethod(method).toShipAxes(drift_angle, options_);
}

CoefficientSet SeakeepingModel::coefficients(StripMethod method, const ShipCondition& condition,
                                             const std::vector<double>& omegas, const CancellationToken* cancel) {
  checkRequest(method, condition, omegas);
  throwIfCancelled(cancel);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const PreparedRequest request = impl_->prepared(method, condition, omegas, options_, NodeMemo::kRecallAndRemember, cancel);
  CoefficientSet out;
  out.method = method;
  out.condition = condition;
  out.model_options = options_hash_;
  out.mass = hydrostatics_.mass_matrix;
  out.restoring = hydrostatics_.restoring;
  out.frequencies.resize(omegas.size());
  const Matrix6d rotation = rotationFor(method, condition.drift_angle);
  parallelFor(static_cast<int>(omegas.size()), options_.threads, [&](int i) {
    throwIfCancelled(cancel);
    HydrodynamicsAtFrequency& f = out.frequencies[i];
    f.omega = omegas[i];
    f.encounter_frequency = encounterFrequency(method, condition, omegas[i]);
    f.near_zero_encounter = std::abs(f.encounter_frequency) < encounterLimit(condition.speed);
    f.validity_reason = validityReason(method, condition, f.encounter_frequency);
    f.outside_validity = !f.validity_reason.empty();
    const NativeCoefficients n = impl_->native(method, request, omegas[i], f.encounter_frequency, options_);
    const ShipCoefficients ship = inShipAxes(driftMethod(method), options_, condition, n, rotation);
    const ShipCoefficients first_order = transformed(n.first_order, rotation);  // zero without O(tau) terms
    f.added_mass = ship.added_mass + n.tau * first_order.added_mass;
    f.damping = ship.damping + n.tau * first_order.damping;
    f.exciting_force = ship.exciting_force + n.tau * first_order.exciting_force;
    if (n.encounter_frequency < 0.0) f.exciting_force = f.exciting_force.conjugate();  // exp(+i|omega_e|t)
    if (impl_->usesEnergyRelation(condition, options_))
      f.damping = withEnergyRelationRotations(f.damping, impl_->energyRelation(omegas[i]));
    if (options_.surge == SurgeMode::kNone) {
      dropSurge(f.added_mass);
      dropSurge(f.damping);
      f.exciting_force(kSurge) = 0.0;
    }
  });
  return out;
}

// The motions at one wave frequency: coefficients of the method in the axes of the results, the
// equations of motion with the viscous roll damping of the hull description; for the drift
// correction its O(tau) terms in those equations (coupled) or its second set (perturbation).
FrequencyMotions SeakeepingModel::motionsAt(StripMethod method, const PreparedRequest& request, double omega,
                                            double linear_roll, const SeakeepingOptions& options) const {
  const ShipCondition& condition = request.condition;
  const DriftMethod& drift_method = driftMethod(method);
  const Matrix6d rotation = rotationFor(method, condition.drift_angle);
  FrequencyMotions m;
  m.omega = omega;
  m.encounter_frequency = encounterFrequency(method, condition, omega);
  m.near_zero_encounter = std::abs(m.encounter_frequency) < encounterLimit(condition.speed);
  m.validity_reason = validityReason(method, condition, m.encounter_frequency);
  m.outside_validity = !m.validity_reason.empty();
  const NativeCoefficients n = impl_->native(method, request, omega, m.encounter_frequency, options);
  const double omega_e = n.encounter_frequency;
  MotionEquations equations;
  equations.mass = hydrostatics_.mass_matrix;
  equations.restoring = hydrostatics_.restoring;
  equations.encounter_frequency = omega_e;
  const ShipCoefficients ship = inShipAxes(drift_method, options, condition, n, rotation);
  equations.added_mass = ship.added_mass;
  equations.damping = ship.damping;
  equations.force = ship.exciting_force;
  equations.surge = options.surge == SurgeMode::kSlenderBody;
  const bool first_order = drift_method.hasFirstOrderTerms();
  const bool coupled = options.drift_correction_solution == DriftCorrectionSolution::kCoupled;
  if (first_order && coupled) {
    // one set: A0 + tau A1, B0 + tau B1, F0 + tau F1 (the drift correction's strips are ship axes)
    equations.added_mass += n.tau * n.first_order.added_mass;
    equations.damping += n.tau * n.first_order.damping;
    equations.force += n.tau * n.first_order.exciting_force;
    m.tau = n.tau;
  }
  if (impl_->usesEnergyRelation(condition, options))
    equations.damping = withEnergyRelationRotations(equations.damping, impl_->energyRelation(omega));
  if (!equations.surge) {
    dropSurge(equations.added_mass);
    dropSurge(equations.damping);
  }
  const RollDampedMotions roll =
      impl_->roll_damping->solveWithEquivalentRollDamping(equations, linear_roll, condition.speed);
  m.amplitude = roll.motions;
  m.roll_viscous_damping = roll.damping;
  m.roll_damping_not_converged = !roll.converged;
  if (equations.surge) m.surge = solveAllMotions(equations, m.roll_viscous_damping)(kSurge);
  if (first_order && !coupled) {
    // set 2 (FORMULATION.md §4.3): the same stiffness, right-hand side F1 - (-w^2 A1 + i w B1) xi0
    Matrix6d a1 = n.first_order.added_mass, b1 = n.first_order.damping;
    double ratio = 0.0;
    if (equations.surge) {  // six modes; the 5-DOF branch below is the one the default takes
      const Matrix6cd radiation1 = fullDynamicStiffness(Matrix6d::Zero(), a1, b1, Matrix6d::Zero(), omega_e);
      Vector6cd zeroth = Vector6cd::Zero();
      zeroth(kSurge) = m.surge;
      zeroth.tail<5>() = m.amplitude;
      const Eigen::PartialPivLU<Matrix6cd> stiffness(fullDynamicStiffness(equations, m.roll_viscous_damping));
      const Vector6cd first = stiffness.solve(Vector6cd(n.first_order.exciting_force - radiation1 * zeroth));
      m.zeroth_order = m.amplitude;
      m.first_order = first.tail<5>();
      m.surge += n.tau * first(kSurge);
      ratio = spectralRadius<6>(std::abs(n.tau) * Matrix6cd(stiffness.solve(radiation1)));
    } else {
      dropSurge(a1);
      dropSurge(b1);
      const Matrix5cd radiation1 = dynamicStiffness(Matrix6d::Zero(), a1, b1, Matrix6d::Zero(), omega_e);
      m.zeroth_order = m.amplitude;
      const Matrix5cd stiffness = dynamicStiffness(equations, m.roll_viscous_damping);
      m.first_order = solveMotions(stiffness, Vector5cd(withoutSurge(n.first_order.exciting_force) - radiation1 * m.zeroth_order));
      ratio = spectralRadius<5>(std::abs(n.tau) * Matrix5cd(stiffness.partialPivLu().solve(radiation1)));
    }
    m.tau = n.tau;
    m.amplitude = m.zeroth_order + m.tau * m.first_order;
    // xi0 + tau xi1 are the first two terms of the Neumann series of (K0 + tau Z1)^-1 F; they
    // represent it only where the series' ratio, the spectral radius of tau K0^-1 Z1, is small
    if (m.validity_reason.empty() && ratio > kPerturbationSolutionLimit) {
      m.validity_reason = kValidityPerturbation;
      m.outside_validity = true;
    }
  }
  if (omega_e < 0.0) {  // express with exp(+i |omega_e| t): the real motion is unchanged
    m.amplitude = m.amplitude.conjugate();
    m.surge = std::conj(m.surge);
    m.zeroth_order = m.zeroth_order.conjugate();
    m.first_order = m.first_order.conjugate();
  }
  return m;
}

MotionSet SeakeepingModel::motions(StripMethod method, const ShipCondition& condition,
                                   const std::vector<double>& omegas, const CancellationToken* cancel,
                                   const FormulationChoice* formulation, NodeMemo lattice_memo) {
  checkRequest(method, condition, omegas);
  throwIfCancelled(cancel);
  const SeakeepingOptions options = formulation ? withFormulation(options_, *formulation) : options_;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const PreparedRequest request = impl_->prepared(method, condition, omegas, options, lattice_memo, cancel);
  // the fraction-of-critical model's constant viscous roll damping, from the method's own
  // coefficients at the natural roll frequency
  const Matrix6d rotation = rotationFor(method, condition.drift_angle);
  const RollDampingRequest roll_request{[&](double omega_e) {
    return impl_->radiationInShipAxes(method, request, omega_e, rotation, options);
  }};
  const double linear_roll = impl_->roll_damping->linearDamping(roll_request);
  MotionSet out;
  out.method = method;
  out.condition = condition;
  out.model_options = formulation ? modelOptionsHash(options) : options_hash_;
  out.surge_mode = options.surge == SurgeMode::kSlenderBody;
  out.frequencies.resize(omegas.size());
  parallelFor(static_cast<int>(omegas.size()), options_.threads,
              [&](int i) {
                throwIfCancelled(cancel);
                out.frequencies[i] = motionsAt(method, request, omegas[i], linear_roll, options);
              });
  impl_->storeNewNodes(*request.database);  // nodes the roll-damping model asked for
  if (impl_->ordinary) impl_->storeNewNodes(*impl_->ordinary);
  return out;
}

}  // namespace drift_seakeeping::core
