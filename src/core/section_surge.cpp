// The 2D surge problem's sectional coefficients (formulas in section_surge.hpp).
#include "drift_seakeeping/section_surge.hpp"

#include <stdexcept>

namespace drift_seakeeping::core {

const char* surgeModeName(SurgeMode mode) { return mode == SurgeMode::kSlenderBody ? "slender_body" : "none"; }

SectionSurgeCoefficients sectionSurgeCoefficients(const SectionSolver& solver, const PanelPotentials& potentials,
                                                  const Eigen::VectorXcd& surge_potential,
                                                  const Eigen::VectorXd& longitudinal_normals, double density) {
  const SectionPanels& panels = solver.panels();
  const int n = panels.panelCount();
  if (surge_potential.size() != n || longitudinal_normals.size() != n || potentials.rows() != n)
    throw std::invalid_argument("section surge: one potential and one longitudinal normal per panel are needed");
  SectionSurgeCoefficients out;
  out.force_from_surge = solver.pressureForceCoefficients(surge_potential, density).col(0);
  for (int j = 0; j < n; ++j) {
    const double weight = -density * longitudinal_normals(j) * panels.lengths[j];
    out.surge_force += weight * potentials.row(j).transpose();
    out.surge_surge += weight * surge_potential(j);
  }
  return out;
}

}  // namespace drift_seakeeping::core
