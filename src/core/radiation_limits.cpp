// Frequency limits of the radiation coefficients and the Kramers-Kronig check (radiation_limits.hpp).
#include "drift_seakeeping/radiation_limits.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/methods/asm/oblique_cuts.hpp"
#include "drift_seakeeping/section_database.hpp"
#include "drift_seakeeping/strip_synthesis.hpp"

namespace drift_seakeeping::core {

using cd = std::complex<double>;

Matrix6d infiniteFrequencyAddedMass(SeakeepingModel& model, StripMethod method, double drift_angle) {
  checkDriftAngleRange(drift_angle);
  const Water& water = model.description().water;
  // a database without a lattice only for its solvers (panels and Rankine matrices): nothing
  // is solved at a finite frequency
  const SectionDatabase database(model.strips(method, drift_angle), model.options().section, water, 0.0,
                                 model.options().threads);
  std::vector<SectionFrequencyData> sections(database.strips().strips.size());
  std::vector<Matrix3cd> sectional(sections.size(), Matrix3cd::Zero());
  const bool oblique = alongTrackSlope(database) != 0.0;
  // the surge mode's limit: the 2D surge problem with phi = 0 on the free surface (no waves, so no
  // 3D interaction of the unified flow either)
  const bool surge = model.options().surge == SurgeMode::kSlenderBody;
  std::vector<SectionSurgeCoefficients> surge_coefficients(sections.size());
  for (size_t i = 0; i < sections.size(); ++i) {
    const SectionSolver* solver = database.solver(i);
    if (!solver) continue;
    const SectionHydrodynamics h = solver->solveInfiniteFrequency(water);
    sectional[i] = h.added_mass.cast<cd>();
    sections[i].coefficients = sectional[i];
    sections[i].potentials = h.potentials;
    if (oblique) sections[i].lever_potentials = solver->solveInfiniteFrequencyRows(leverNormals(*solver)).cast<cd>();
    if (surge) {
      const Eigen::VectorXd& nx = solver->longitudinalNormals();
      const Eigen::VectorXcd surge_potential = solver->solveInfiniteFrequencyRows(Eigen::MatrixXd(nx)).col(0).cast<cd>();
      surge_coefficients[i] = sectionSurgeCoefficients(*solver, h.potentials, surge_potential, nx, water.density);
    }
  }
  // speed 0 makes theta = U/(i omega_e) = 0 at any omega_e > 0: the omega_e -> infinity levers
  const double any_frequency = 1.0;
  Matrix6cd z = integrateRadiation(database, sectional, any_frequency, 0.0, surge) +
                leverRadiation(database, sections, any_frequency, 0.0, water.density);
  if (surge) z += surgeRadiation(database, surge_coefficients, any_frequency, 0.0);
  const Matrix6d rotation = model.rotationFor(method, drift_angle);
  return rotation * z.real() * rotation.transpose();
}

Matrix6d kramersKronigAddedMass(const std::vector<double>& omegas, const std::vector<Matrix6d>& damping,
                                double omega) {
  if (omegas.empty() || omegas.size() != damping.size())
    throw std::invalid_argument("Kramers-Kronig: one damping matrix per frequency is needed");
  if (!(omega > 0.0) || !std::isfinite(omega)) throw std::invalid_argument("Kramers-Kronig: omega must be > 0");
  // B(mu) = alpha + beta mu on each interval; B(0) = 0 and B = 0 beyond the last frequency.
  //   int (alpha + beta mu)/(mu^2 - omega^2) dmu
  //     = [(alpha + beta omega) ln|mu - omega| - (alpha - beta omega) ln(mu + omega)] / (2 omega)
  // The ln|mu_k - omega| of a grid point mu_k = omega has the coefficient B(mu_k) from both of
  // its intervals with opposite signs (the principal value), so it is left out.
  std::vector<double> mu{0.0};
  std::vector<Matrix6d> b{Matrix6d::Zero()};
  for (size_t n = 0; n < omegas.size(); ++n) {
    if (!(omegas[n] > mu.back())) throw std::invalid_argument("Kramers-Kronig: frequencies must increase from > 0");
    mu.push_back(omegas[n]);
    b.push_back(damping[n]);
  }
  Matrix6d sum = Matrix6d::Zero();
  auto logAbs = [&](double x) { return std::abs(x - omega) < 1e-12 * omega ? 0.0 : std::log(std::abs(x - omega)); };
  for (size_t n = 0; n + 1 < mu.size(); ++n) {
    const double h = mu[n + 1] - mu[n];
    const Matrix6d slope = (b[n + 1] - b[n]) / h;
    const Matrix6d alpha = b[n] - slope * mu[n];
    const Matrix6d at_plus = alpha + slope * omega, at_minus = alpha - slope * omega;
    sum += at_plus * (logAbs(mu[n + 1]) - logAbs(mu[n])) -
           at_minus * (std::log(mu[n + 1] + omega) - std::log(mu[n] + omega));
  }
  // the step down to zero after the last frequency: int_{mu_N}^inf of nothing, but the last
  // interval's ln|mu_N - omega| is not cancelled by a successor (singular only at omega = mu_N)
  return (2.0 / kPi) * sum / (2.0 * omega);
}

KramersKronigResidual kramersKronigResidual(const std::vector<double>& omegas, const std::vector<Matrix6d>& added_mass,
                                            const std::vector<Matrix6d>& damping, const Matrix6d& infinite_frequency) {
  if (omegas.size() < 3 || added_mass.size() != omegas.size())
    throw std::invalid_argument("Kramers-Kronig residual: at least 3 frequencies with added mass and damping");
  KramersKronigResidual worst;
  std::vector<Matrix6d> transform;
  // every grid frequency but the last, where B's end makes the transform log-singular
  for (size_t n = 0; n + 1 < omegas.size(); ++n) transform.push_back(kramersKronigAddedMass(omegas, damping, omegas[n]));
  for (int j = kSway; j <= kYaw; ++j) {
    double lo = infinite_frequency(j, j), hi = lo;
    for (const Matrix6d& a : added_mass) {
      lo = std::min(lo, a(j, j));
      hi = std::max(hi, a(j, j));
    }
    const double range = hi - lo;
    if (!(range > 0.0)) continue;
    for (size_t n = 0; n < transform.size(); ++n) {
      const double r = std::abs(added_mass[n](j, j) - infinite_frequency(j, j) - transform[n](j, j)) / range;
      if (r > worst.relative) worst = {r, j, omegas[n]};
    }
  }
  return worst;
}

}  // namespace drift_seakeeping::core
