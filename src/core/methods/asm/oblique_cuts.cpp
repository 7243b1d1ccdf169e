// Along-track normal terms of ASM's oblique cuts (see oblique_cuts.hpp).
#include "drift_seakeeping/methods/asm/oblique_cuts.hpp"

#include <cmath>

namespace drift_seakeeping::core {

using cd = std::complex<double>;

// the lever modes: (z - z_G) n_s in the pitch normal (+q), s n_s in the yaw normal (-q)
constexpr int kLeverDof[kLeverModes] = {kPitch, kYaw};
constexpr double kLeverSign[kLeverModes] = {1.0, -1.0};

Eigen::Matrix<double, Eigen::Dynamic, kLeverModes> leverNormals(const SectionSolver& solver) {
  const SectionPanels& p = solver.panels();
  Eigen::Matrix<double, Eigen::Dynamic, kLeverModes> m(p.panelCount(), kLeverModes);
  for (int j = 0; j < p.panelCount(); ++j) {
    const Eigen::Vector2d mid = 0.5 * (p.vertices[p.start[j]] + p.vertices[p.end[j]]);
    m(j, 0) = (mid.y() - solver.rollAxis().y()) * p.normals[j].x();
    m(j, 1) = mid.x() * p.normals[j].x();
  }
  return m;
}

SectionFrequencyData solveObliqueCutNode(const SectionSolver& solver, double omega, const Water& water) {
  const SectionSolver::Factorisation f = solver.factorise(deepWaterWavenumber(omega, water.gravity));
  const SectionHydrodynamics h = solver.solve(f, omega, water);
  SectionFrequencyData out = radiationNodeData(h);
  out.lever_potentials = solver.solveRows(f, f.source * leverNormals(solver).cast<cd>());
  return out;
}

Matrix6cd leverRadiation(const SectionDatabase& database, const std::vector<SectionFrequencyData>& sections,
                         double encounter_frequency, double speed, double density) {
  Matrix6cd z_track = Matrix6cd::Zero();
  const double slope = alongTrackSlope(database);
  if (slope == 0.0) return z_track;
  const cd theta = cd(0.0, -speed / encounter_frequency);
  const auto& strips = database.strips().strips;
  for (size_t i = 0; i < strips.size(); ++i) {
    const SectionSolver* solver = database.solver(i);
    if (!solver || sections[i].lever_potentials.size() == 0) continue;
    const SectionPanels& p = solver->panels();
    const Eigen::Map<const Eigen::VectorXd> lengths(p.lengths.data(), p.panelCount());
    // z_lm = -rho int phi_m n_l ds between the lever modes (c) and the section modes (k)
    const Eigen::MatrixXcd m_ds = (-density * (leverNormals(*solver).array().colwise() * lengths.array())).matrix().cast<cd>();
    const Eigen::MatrixXcd n_ds =
        (-density * (solver->generalisedNormals().array().colwise() * lengths.array())).matrix().cast<cd>();
    const Eigen::MatrixXcd phi_m = atSignedFrequency(Eigen::MatrixXcd(sections[i].lever_potentials), encounter_frequency);
    const Eigen::MatrixXcd phi = atSignedFrequency(Eigen::MatrixXcd(sections[i].potentials), encounter_frequency);
    const Eigen::MatrixXcd z_ck = m_ds.transpose() * phi, z_kc = n_ds.transpose() * phi_m, z_cc = m_ds.transpose() * phi_m;
    const double x = strips[i].position, w = strips[i].spacing;
    const Eigen::Matrix<cd, 6, 3> force = forceLevers(x, theta, slope);
    const Eigen::Matrix<cd, 3, 6> motion = motionLevers(x, theta, slope);
    for (int c = 0; c < kLeverModes; ++c) {
      const double g = w * kLeverSign[c] * slope;
      z_track.row(kLeverDof[c]) += g * z_ck.row(c) * motion;
      z_track.col(kLeverDof[c]) += g * force * z_kc.col(c);
      for (int d = 0; d < kLeverModes; ++d)
        z_track(kLeverDof[c], kLeverDof[d]) += g * kLeverSign[d] * slope * z_cc(c, d);
    }
  }
  return z_track;
}

Vector6cd leverDiffraction(const Eigen::VectorXcd& per_mode, double along_track_slope) {
  Vector6cd out = Vector6cd::Zero();
  for (int c = 0; c < per_mode.size(); ++c) out(kLeverDof[c]) += kLeverSign[c] * along_track_slope * per_mode(c);
  return out;
}

namespace {

class ObliqueCutModeTerms : public CutModeTerms {
 public:
  Matrix6cd radiation(const SectionDatabase& database, const std::vector<SectionFrequencyData>& sections,
                      double encounter_frequency, double speed, double density) const override {
    return leverRadiation(database, sections, encounter_frequency, speed, density);
  }
  Vector6cd diffraction(const SectionExcitation& excitation, double along_track_slope) const override {
    return leverDiffraction(excitation.lever_diffraction, along_track_slope);
  }
};

}  // namespace

const CutModeTerms& obliqueCutModeTerms() {
  static const ObliqueCutModeTerms terms;
  return terms;
}

}  // namespace drift_seakeeping::core
