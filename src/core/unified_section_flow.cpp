// The unified theory's 3D-corrected section flow (formulas in unified_section_flow.hpp).
#include "drift_seakeeping/unified_section_flow.hpp"

#include <cmath>
#include <deque>
#include <mutex>
#include <stdexcept>

#include "drift_seakeeping/line_source_interaction.hpp"
#include "drift_seakeeping/section_solver.hpp"
#include "drift_seakeeping/section_surge.hpp"

namespace drift_seakeeping::core {
namespace {

using cd = std::complex<double>;

// The symmetric Kochin function of a strip's heave potential at |omega_e|: its 2D source strength.
cd heaveSourceStrength(const SectionSolver& solver, const SectionFrequencyData& data, double wavenumber) {
  Eigen::VectorXcd plus, minus;
  kochinOf(solver.panels(), wavenumber, data.potentials.col(kSectionHeave),
           solver.generalisedNormals().col(kSectionHeave).cast<cd>(), plus, minus);
  return 0.5 * (plus(0) + minus(0));
}

// The symmetric Kochin function of a strip's surge potential (section_surge.hpp) at |omega_e|.
cd surgeSourceStrength(const SectionSolver& solver, const SectionFrequencyData& data,
                       const Eigen::VectorXd& longitudinal_normals, double wavenumber) {
  Eigen::VectorXcd plus, minus;
  kochinOf(solver.panels(), wavenumber, data.surge_potential, longitudinal_normals.cast<cd>(), plus, minus);
  return 0.5 * (plus(0) + minus(0));
}

// 1 / (sigma 2 i conj(Q)), sigma = sign(omega_e) (the sign of Im G2 at the signed frequency); 0
// for a strip that radiates nothing.
cd homogeneousScale(cd source_strength, double encounter_frequency) {
  if (std::abs(source_strength) == 0.0) return 0.0;
  const double sigma = encounter_frequency < 0.0 ? -1.0 : 1.0;
  return 1.0 / (sigma * cd(0.0, 2.0) * std::conj(source_strength));
}

}  // namespace

const char* sectionFlowName(SectionFlow flow) { return flow == SectionFlow::kUnified ? "unified" : "strip_2d"; }

cd homogeneousIntegral(cd heave_integral, cd conjugate_integral, cd source_strength, double encounter_frequency) {
  return (heave_integral - conjugate_integral) * homogeneousScale(source_strength, encounter_frequency);
}

UnifiedSectionFlow::UnifiedSectionFlow(const SectionDatabase& database, const std::vector<SectionFrequencyData>& sections,
                                       double omega_e, const Water& water)
    : encounter_frequency_(omega_e) {
  if (!std::isfinite(omega_e) || omega_e == 0.0)
    throw std::invalid_argument("unified section flow: the encounter frequency must be finite and non-zero");
  const auto& strips = database.strips().strips;
  const int n = static_cast<int>(strips.size());
  const double wavenumber = deepWaterWavenumber(std::abs(omega_e), water.gravity);
  const bool conjugate = omega_e < 0.0;
  std::vector<double> centres(n), widths(n);
  source_strength_ = Eigen::VectorXcd::Zero(n);
  homogeneous_force_ = Eigen::Matrix<cd, 3, Eigen::Dynamic>::Zero(3, n);
  surge_source_strength_ = Eigen::VectorXcd::Zero(n);
  homogeneous_surge_force_ = Eigen::VectorXcd::Zero(n);
  Eigen::VectorXcd homogeneous_source = Eigen::VectorXcd::Zero(n);  // Q_psi
  for (int i = 0; i < n; ++i) {
    centres[i] = strips[i].position;
    widths[i] = strips[i].spacing;
    const SectionSolver* solver = database.solver(i);
    if (!solver) continue;
    const cd source = heaveSourceStrength(*solver, sections[i], wavenumber);
    const cd q = conjugate ? std::conj(source) : source;
    const cd scale = homogeneousScale(q, omega_e);
    source_strength_(i) = q;
    homogeneous_source(i) = (q - std::conj(q)) * scale;
    const Matrix3cd z = atSignedFrequency(sections[i].coefficients, omega_e);
    for (int l = 0; l < 3; ++l)
      homogeneous_force_(l, i) = (z(l, kSectionHeave) - std::conj(z(l, kSectionHeave))) * scale;
    if (sections[i].surge_potential.size() == 0) continue;
    const Eigen::VectorXd& longitudinal_normals = database.longitudinalNormals(i);
    const cd surge_source = surgeSourceStrength(*solver, sections[i], longitudinal_normals, wavenumber);
    surge_source_strength_(i) = conjugate ? std::conj(surge_source) : surge_source;
    // z_13 = -rho int phi_3 n_x ds, the surge force of the heave potential at |omega_e|
    cd z13 = sectionSurgeCoefficients(*solver, sections[i].potentials, sections[i].surge_potential,
                                      longitudinal_normals, water.density)
                 .surge_force(kSectionHeave);
    if (conjugate) z13 = std::conj(z13);
    homogeneous_surge_force_(i) = (z13 - std::conj(z13)) * scale;
  }
  interaction_ = lineSourceInteractionMatrix(centres, widths, wavenumber);
  if (conjugate) interaction_ = interaction_.conjugate().eval();
  matching_.compute(Eigen::MatrixXcd::Identity(n, n) - interaction_ * homogeneous_source.asDiagonal());
}

Eigen::VectorXcd UnifiedSectionFlow::homogeneousAmplitude(const Eigen::VectorXcd& heave_velocity) const {
  return matching_.solve(interaction_ * heave_velocity.cwiseProduct(source_strength_));
}

Eigen::VectorXcd UnifiedSectionFlow::surgeAmplitude() const {
  return matching_.solve(interaction_ * surge_source_strength_);
}

namespace {

// The data a flow is built from, as one vector compared exactly.
std::vector<double> flowKey(const SectionDatabase& database, const std::vector<SectionFrequencyData>& sections,
                            double omega_e, const Water& water) {
  const auto& strips = database.strips().strips;
  std::vector<double> key = {omega_e, water.gravity, water.density, static_cast<double>(strips.size())};
  for (size_t i = 0; i < strips.size(); ++i) {
    key.push_back(strips[i].position);
    key.push_back(strips[i].spacing);
    key.push_back(database.solver(i) ? 1.0 : 0.0);
    key.push_back(static_cast<double>(sections[i].surge_potential.size()));  // the surge flow's, if any
    for (int j = 0; j < sections[i].surge_potential.size(); ++j) {
      key.push_back(sections[i].surge_potential(j).real());
      key.push_back(sections[i].surge_potential(j).imag());
    }
    for (int l = 0; l < 3; ++l) {
      key.push_back(sections[i].coefficients(l, kSectionHeave).real());
      key.push_back(sections[i].coefficients(l, kSectionHeave).imag());
    }
    if (sections[i].potentials.rows() == 0) continue;
    key.push_back(static_cast<double>(sections[i].potentials.rows()));
    for (int j = 0; j < sections[i].potentials.rows(); ++j) {
      key.push_back(sections[i].potentials(j, kSectionHeave).real());
      key.push_back(sections[i].potentials(j, kSectionHeave).imag());
    }
  }
  return key;
}

class FlowMemo {
 public:
  std::shared_ptr<const UnifiedSectionFlow> find(const std::vector<double>& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& entry : entries_)
      if (entry.key == key) return entry.flow;
    return nullptr;
  }
  void store(std::vector<double> key, std::shared_ptr<const UnifiedSectionFlow> flow, size_t strips) {
    const size_t bytes = key.size() * sizeof(double) + 2 * strips * strips * sizeof(cd) + 64 * strips;
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.push_back({std::move(key), std::move(flow), bytes});
    bytes_ += bytes;
    while (bytes_ > kMaxBytes && entries_.size() > 1) {
      bytes_ -= entries_.front().bytes;
      entries_.pop_front();
    }
  }

 private:
  static constexpr size_t kMaxBytes = 16u << 20;
  struct Entry {
    std::vector<double> key;
    std::shared_ptr<const UnifiedSectionFlow> flow;
    size_t bytes;
  };
  std::mutex mutex_;
  std::deque<Entry> entries_;
  size_t bytes_ = 0;
};

}  // namespace

std::shared_ptr<const UnifiedSectionFlow> unifiedSectionFlow(const SectionDatabase& database,
                                                             const std::vector<SectionFrequencyData>& sections,
                                                             double omega_e, const Water& water) {
  static FlowMemo memo;
  std::vector<double> key = flowKey(database, sections, omega_e, water);
  if (auto flow = memo.find(key)) return flow;
  auto flow = std::make_shared<const UnifiedSectionFlow>(database, sections, omega_e, water);
  memo.store(std::move(key), flow, database.strips().strips.size());
  return flow;
}

}  // namespace drift_seakeeping::core
