// 2D section boundary-element solver (see section_solver.hpp for the formulation).
#include "drift_seakeeping/section_solver.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "drift_seakeeping/green_function.hpp"

namespace drift_seakeeping::core {
namespace {

using cd = std::complex<double>;
using Eigen::Vector2d;

// smallest accepted 1 / cond(D^H D) of the least-squares normal equations (cond(D) <= ~3e6)
constexpr double kMinNormalEquationsRcond = 1e-13;

void checkFrequency(double omega) {
  if (!std::isfinite(omega) || omega <= 0.0)
    throw std::invalid_argument("wave frequency must be a finite number > 0 rad/s, got " + std::to_string(omega));
}

// Field points of the integral equation: panel mid-points (collocation), then lid points.
Vector2d fieldPointOf(const SectionPanels& panels, int row) {
  const int n = panels.panelCount();
  return row < n ? panels.midpoints[row] : panels.lid_points[row - n];
}

}  // namespace

Matrix3cd SectionHydrodynamics::complexCoefficients() const {
  return added_mass.cast<cd>() - cd(0.0, 1.0 / omega) * damping.cast<cd>();
}

std::complex<double> panelExponentialIntegral(double length, cd alpha_a, cd alpha_b) {
  return panelExponentialIntegral(length, alpha_a, alpha_b, std::exp(alpha_a), std::exp(alpha_b));
}

std::complex<double> panelExponentialIntegral(double length, cd alpha_a, cd alpha_b, cd exp_a, cd exp_b) {
  const cd delta = alpha_b - alpha_a;
  if (std::norm(delta) < 1e-4)  // |delta| < 1e-2: series of (e^d - 1)/d, error < 1e-10
    return length * exp_a * (1.0 + delta * (0.5 + delta * (1.0 / 6.0 + delta / 24.0)));
  return length * (exp_b - exp_a) / delta;
}

SectionSolver::SectionSolver(const SectionContour& contour, const SectionSolverOptions& options)
    : roll_axis_(options.roll_axis) {
  if (!std::isfinite(roll_axis_.x()) || !std::isfinite(roll_axis_.y()))
    throw GeometryError("roll axis must be a finite point (y, z)");
  panels_ = std::make_shared<const SectionPanels>(makePanels(validatedContour(contour), options.panels));
  const SectionPanels& p = *panels_;
  const int n = p.panelCount();
  const int rows = n + static_cast<int>(p.lid_points.size());
  normals_.resize(n, 3);
  for (int j = 0; j < n; ++j) {
    const Vector2d& m = p.midpoints[j];
    const Vector2d& nv = p.normals[j];
    normals_(j, kSectionSway) = nv.x();
    normals_(j, kSectionHeave) = nv.y();
    // rotation about +x through the roll axis moves (y, z) by theta * (-(z - z_r), y - y_r)
    normals_(j, kSectionRoll) = (m.x() - roll_axis_.x()) * nv.y() - (m.y() - roll_axis_.y()) * nv.x();
  }
  rankine_value_.resize(rows, n);
  rankine_derivative_.resize(rows, n);
  const int vertices = static_cast<int>(p.vertices.size());
  pair_scaled_z_.resize(rows, vertices);
  pair_log_scaled_z_.resize(rows, vertices);
  for (int r = 0; r < rows; ++r) {
    const Vector2d point = fieldPointOf(p, r);
    for (int j = 0; j < n; ++j) {
      const PanelIntegral integral =
          infiniteFrequencyPanelIntegral(point, p.vertices[p.start[j]], p.vertices[p.end[j]], r == j);
      rankine_value_(r, j) = integral.value.real();
      rankine_derivative_(r, j) = integral.normal_derivative.real();
    }
    // W = Y + i|X| between field point and vertex: Z = K W for every frequency
    for (int v = 0; v < vertices; ++v) {
      const cd w(-(point.y() + p.vertices[v].y()), std::abs(point.x() - p.vertices[v].x()));
      pair_scaled_z_(r, v) = w;
      pair_log_scaled_z_(r, v) = std::norm(w) > 0.0 ? std::log(w) : cd(0.0);
    }
  }
}

// Assembles the dipole matrix D (returned; pi on the collocation diagonal) and the source matrix
// S (in `source`) at wave number K, rows = field points, columns = panels. The wave part needs
// f(Z) at every (field point, vertex) pair, Z = K W with the cached W = Y + i|X|; ln Z = ln K +
// ln W comes from the cache and exp(-Z) from per-point factors, so the only per-pair work is the
// series or Taylor evaluation of f.
Eigen::MatrixXcd SectionSolver::influenceMatrices(double wavenumber, Eigen::MatrixXcd& source) const {
  const SectionPanels& p = *panels_;
  const int n = p.panelCount();
  const int rows = static_cast<int>(rankine_value_.rows());
  const int vertices = static_cast<int>(p.vertices.size());
  Eigen::MatrixXcd dipole = rankine_derivative_.cast<cd>();
  source = rankine_value_.cast<cd>();
  // exp(-K depth) and exp(-i K y) of every field point and vertex
  auto decay = [wavenumber](const Vector2d& q) { return std::exp(wavenumber * q.y()); };
  auto phase = [wavenumber](const Vector2d& q) { return std::polar(1.0, -wavenumber * q.x()); };
  std::vector<double> vertex_decay(vertices);
  std::vector<cd> vertex_phase(vertices);
  for (int v = 0; v < vertices; ++v) {
    vertex_decay[v] = decay(p.vertices[v]);
    vertex_phase[v] = phase(p.vertices[v]);
  }
  const double log_k = std::log(wavenumber);
  std::vector<WaveFunctionTerms> at_vertex(vertices);
  for (int r = 0; r < rows; ++r) {
    const Vector2d point = fieldPointOf(p, r);
    const double point_decay = decay(point);
    const cd point_phase = phase(point);
    for (int v = 0; v < vertices; ++v) {
      // exp(-iK|y_P - y_V|)
      const cd lateral = point.x() >= p.vertices[v].x() ? point_phase * std::conj(vertex_phase[v])
                                                         : std::conj(point_phase) * vertex_phase[v];
      at_vertex[v] = waveFunctionTermsGiven(wavenumber * pair_scaled_z_(r, v), log_k + pair_log_scaled_z_(r, v),
                                            point_decay * vertex_decay[v] * lateral);
    }
    for (int j = 0; j < n; ++j) {
      const PanelIntegral wave = wavePanelIntegral(point, p.vertices[p.start[j]], p.vertices[p.end[j]],
                                                   at_vertex[p.start[j]], at_vertex[p.end[j]], wavenumber);
      source(r, j) += wave.value;
      dipole(r, j) += wave.normal_derivative;
    }
  }
  for (int j = 0; j < n; ++j) dipole(j, j) += kPi;
  return dipole;
}

SectionSolver::Factorisation SectionSolver::factorise(double wavenumber) const {
  // (omega = 1e200 rad/s passes the frequency check but K = omega^2/g overflows)
  if (!std::isfinite(wavenumber) || wavenumber <= 0.0)
    throw std::invalid_argument("wave number K = omega^2/g must be a finite number > 0 1/m, got " +
                                std::to_string(wavenumber));
  Factorisation f;
  f.wavenumber = wavenumber;
  f.dipole = influenceMatrices(wavenumber, f.source);
  // Least squares over the collocation and the interior (lid) equations, by the normal equations
  // with the conjugate transpose (FORMULATION.md §2.3). The lid rows keep D^H D well conditioned at
  // the irregular frequencies; the normal equations are 3x faster than Householder QR here.
  f.normal_equations.compute(f.dipole.adjoint() * f.dipole);
  // The normal equations square the condition number of D, so they lose accuracy long before the
  // Cholesky factorisation fails. LLT::rcond estimates 1 / cond(D^H D) = 1 / cond(D)^2 (1-norm
  // estimate, O(n^2) after the O(n^3) factorisation). Boxes and flared sections measured 6-50,
  // a 1 deg keel fin ~600 (docs/theory/SECTION_SOLVER.md, "Thin features"); below kMinNormalEquationsRcond (cond(D) above ~3e6) the answer would
  // carry errors up to cond(D)^2 * 1e-16 ~ 1e-3 and more, so the section is refused by name
  // instead (found by fuzz_section_geometry: slivers and spikes that passed validatedContour).
  if (f.normal_equations.info() != Eigen::Success || !(f.normal_equations.rcond() > kMinNormalEquationsRcond))
    throw GeometryError(
        "section solver: the boundary-integral system is singular: the section has faces that its panels cannot "
        "tell apart (a sliver, spike or slit much thinner than its panels); thicken or remove that part");
  return f;
}

Eigen::MatrixXcd SectionSolver::solveRows(const Factorisation& f, const Eigen::MatrixXcd& rhs) const {
  return f.normal_equations.solve(f.dipole.adjoint() * rhs);
}

void SectionSolver::setLongitudinalNormals(const Eigen::VectorXd& longitudinal_normals) {
  if (longitudinal_normals.size() != panels_->panelCount() || !longitudinal_normals.allFinite())
    throw std::invalid_argument("section solver: the longitudinal normals need one finite value per panel");
  longitudinal_normals_ = longitudinal_normals;
}

Eigen::Vector2d SectionSolver::fieldPoint(int row) const { return fieldPointOf(*panels_, row); }

Eigen::Matrix<cd, 3, Eigen::Dynamic> SectionSolver::pressureForceCoefficients(const Eigen::MatrixXcd& potentials,
                                                                             double density) const {
  const SectionPanels& p = *panels_;
  Eigen::Matrix<cd, 3, Eigen::Dynamic> z = Eigen::Matrix<cd, 3, Eigen::Dynamic>::Zero(3, potentials.cols());
  for (int j = 0; j < p.panelCount(); ++j)
    for (int l = 0; l < 3; ++l) z.row(l) -= density * normals_(j, l) * p.lengths[j] * potentials.row(j);
  return z;
}

void kochinOf(const SectionPanels& p, double K, const Eigen::MatrixXcd& phi, const Eigen::MatrixXcd& q,
              Eigen::VectorXcd& plus, Eigen::VectorXcd& minus) {
  plus = Eigen::VectorXcd::Zero(phi.cols());
  minus = Eigen::VectorXcd::Zero(phi.cols());
  // exp(Kz +- iKy) at the vertices; the minus side is the conjugate (K z real)
  std::vector<cd> alpha_plus(p.vertices.size()), exp_plus(p.vertices.size());
  for (size_t v = 0; v < p.vertices.size(); ++v) {
    alpha_plus[v] = cd(K * p.vertices[v].y(), K * p.vertices[v].x());
    exp_plus[v] = std::exp(alpha_plus[v]);
  }
  for (int j = 0; j < p.panelCount(); ++j) {
    const int a = p.start[j], b = p.end[j];
    const Vector2d& n = p.normals[j];
    const cd e_plus = panelExponentialIntegral(p.lengths[j], alpha_plus[a], alpha_plus[b], exp_plus[a], exp_plus[b]);
    const cd e_minus = panelExponentialIntegral(p.lengths[j], std::conj(alpha_plus[a]), std::conj(alpha_plus[b]),
                                                std::conj(exp_plus[a]), std::conj(exp_plus[b]));
    // d/dn of the exponent: K (n_z +- i n_y)
    plus += (q.row(j).transpose() - phi.row(j).transpose() * (K * cd(n.y(), n.x()))) * e_plus;
    minus += (q.row(j).transpose() - phi.row(j).transpose() * (K * cd(n.y(), -n.x()))) * e_minus;
  }
}

void SectionSolver::kochinFunctions(SectionHydrodynamics& out, double density, double gravity) const {
  Eigen::VectorXcd plus, minus;
  kochinOf(*panels_, out.wavenumber, out.potentials, normals_.cast<cd>(), plus, minus);
  out.kochin_plus = plus;
  out.kochin_minus = minus;
  for (int l = 0; l < 3; ++l)
    for (int m = 0; m < 3; ++m)
      out.damping_from_kochin(l, m) =
          0.5 * density * out.omega *
          (out.kochin_plus(l) * std::conj(out.kochin_plus(m)) + out.kochin_minus(l) * std::conj(out.kochin_minus(m)))
              .real();
  out.exciting_force_towards_plus_y = -density * gravity * out.kochin_minus;
  out.exciting_force_towards_minus_y = -density * gravity * out.kochin_plus;
}

SectionHydrodynamics SectionSolver::solve(double omega, const Water& water) const {
  checkFrequency(omega);
  return solve(factorise(deepWaterWavenumber(omega, water.gravity)), omega, water);
}

SectionHydrodynamics SectionSolver::solve(const Factorisation& f, double omega, const Water& water) const {
  checkFrequency(omega);
  SectionHydrodynamics out;
  out.omega = omega;
  out.wavenumber = f.wavenumber;
  out.potentials = solveRows(f, f.source * normals_.cast<cd>());
  if (longitudinal_normals_.size() > 0)
    out.surge_potential = solveRows(f, f.source * longitudinal_normals_.cast<cd>());
  const Matrix3cd z = pressureForceCoefficients(out.potentials, water.density);
  out.added_mass = z.real();
  out.damping = -out.omega * z.imag();
  kochinFunctions(out, water.density, water.gravity);
  return out;
}

Eigen::MatrixXd SectionSolver::solveInfiniteFrequencyRows(const Eigen::MatrixXd& normal_velocities) const {
  const int n = panels_->panelCount();
  if (normal_velocities.rows() != n)
    throw std::invalid_argument("infinite-frequency solve: one normal velocity per panel is needed");
  // phi = 0 on the free surface: no waves, no irregular frequencies, no lid rows needed
  Eigen::MatrixXd dipole = rankine_derivative_.topRows(n);
  for (int j = 0; j < n; ++j) dipole(j, j) += kPi;
  const Eigen::MatrixXd rhs = rankine_value_.topRows(n) * normal_velocities;
  return Eigen::HouseholderQR<Eigen::MatrixXd>(dipole).solve(rhs);
}

SectionHydrodynamics SectionSolver::solveInfiniteFrequency(const Water& water) const {
  SectionHydrodynamics out;
  out.omega = std::numeric_limits<double>::infinity();
  out.wavenumber = std::numeric_limits<double>::infinity();
  out.potentials = solveInfiniteFrequencyRows(normals_).cast<cd>();
  out.added_mass = pressureForceCoefficients(out.potentials, water.density).real();
  return out;
}

SectionDiffraction SectionSolver::solveDiffraction(double omega, const Water& water, int direction) const {
  checkFrequency(omega);
  if (direction != 1 && direction != -1) throw std::invalid_argument("diffraction direction must be +1 or -1");
  const SectionPanels& p = *panels_;
  const int n = p.panelCount();
  const double K = deepWaterWavenumber(omega, water.gravity);
  // incident potential per metre of wave amplitude: (i g/omega) exp(Kz - i d K y), panel averages
  Eigen::VectorXcd incident(n), incident_normal(n);
  for (int j = 0; j < n; ++j) {
    const Vector2d& a = p.vertices[p.start[j]];
    const Vector2d& b = p.vertices[p.end[j]];
    const cd mean = panelExponentialIntegral(p.lengths[j], cd(K * a.y(), -direction * K * a.x()),
                                             cd(K * b.y(), -direction * K * b.x())) /
                    p.lengths[j];
    const cd amplitude = cd(0.0, water.gravity / omega);
    incident(j) = amplitude * mean;
    incident_normal(j) = amplitude * K * cd(p.normals[j].y(), -direction * p.normals[j].x()) * mean;
  }
  SectionDiffraction out;
  const Factorisation f = factorise(K);
  out.potential = solveRows(f, f.source * (-incident_normal));
  // f_l = -int p n_l ds with p = -i omega rho (phi_I + phi_D)
  for (int j = 0; j < n; ++j)
    for (int l = 0; l < 3; ++l)
      out.exciting_force(l) +=
          cd(0.0, omega * water.density) * (incident(j) + out.potential(j)) * normals_(j, l) * p.lengths[j];
  return out;
}

}  // namespace drift_seakeeping::core
