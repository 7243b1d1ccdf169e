// 2D boundary-element solver for one section in deep water (FORMULATION.md §2.3-2.6).
//
// Problem: radiation in sway (2), heave (3) and roll (4, about a given axis point), fully coupled
// for unsymmetrical sections, at wave number K = omega^2/g. Method: Green's second identity with
// the free-surface Green function (green_function.hpp); constant-strength straight panels,
// collocation at panel mid-points; interior "lid" points on the waterline between the two
// waterline ends (extended boundary condition) remove the irregular frequencies; the
// overdetermined complex system D phi = S q is solved in the least-squares sense (normal
// equations with the conjugate transpose, Cholesky; cond(D) stays below ~70, so squaring it is
// harmless: the difference from column-pivoted QR is 1e-13). Results per unit length of
// section, SI units, section axes of conventions.hpp.
//
//   z_lj = a_lj - i b_lj/omega = -rho int_C phi_j n_l ds           (force l, motion j)
//   H_j^{+-} = int_C (n_j - phi_j d/dn) exp(Kz +- iKy) ds         (Kochin functions)
//   phi_j -> i H_j^+ exp(Kz - iKy) for y -> +inf, i H_j^- exp(Kz + iKy) for y -> -inf
//   b_lj  = (rho omega / 2) Re(H_l^+ conj(H_j^+) + H_l^- conj(H_j^-))  (radiated energy)
//   beam-sea exciting force per metre of wave amplitude (Haskind):
//     waves travelling towards +y: f_l = -rho g H_l^-;  towards -y: f_l = -rho g H_l^+.
// The radiation potentials phi_j (per unit velocity, d phi_j/dn = n_j) stay available for the
// oblique-wave exciting forces of the strip synthesis.
#pragma once

#include <complex>
#include <memory>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/section_geometry.hpp"
#include "drift_seakeeping/types.hpp"  // SectionMode, Matrix3cd, Vector3cd

namespace drift_seakeeping::core {

using PanelPotentials = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 3>;

struct SectionSolverOptions {
  PanelOptions panels;
  /// Roll axis point (y, z) [m] in section axes; moments and the roll mode refer to it.
  Eigen::Vector2d roll_axis = Eigen::Vector2d::Zero();
  /// Also solve the 2D surge problem (section_surge.hpp): a SectionDatabase then gives each
  /// strip's solver the hull's longitudinal normal n_x from its neighbour cuts.
  bool surge = false;
};

/// Radiation solution of one section at one frequency (per unit length).
struct SectionHydrodynamics {
  double omega = 0.0;       ///< [rad/s] (the encounter frequency for a moving ship)
  double wavenumber = 0.0;  ///< K = omega^2/g [1/m]
  /// a_lj: [kg/m] (sway/heave rows and columns), [kg] (one roll index), [kg m] (roll-roll).
  Eigen::Matrix3d added_mass = Eigen::Matrix3d::Zero();
  /// b_lj from the pressure integral, units of a_lj per second.
  Eigen::Matrix3d damping = Eigen::Matrix3d::Zero();
  /// b_lj from the radiated energy (Kochin functions); equals `damping` up to discretisation error.
  Eigen::Matrix3d damping_from_kochin = Eigen::Matrix3d::Zero();
  /// Radiation potentials per unit velocity on each panel mid-point [m] (roll: [m^2]).
  PanelPotentials potentials;
  Vector3cd kochin_plus = Vector3cd::Zero();   ///< H_j^+ (wave radiated towards +y) [m or m^2]
  Vector3cd kochin_minus = Vector3cd::Zero();  ///< H_j^- (towards -y)
  /// Beam-sea exciting force per metre of wave amplitude [N/m per m; roll N m/m per m], Haskind.
  Vector3cd exciting_force_towards_plus_y = Vector3cd::Zero();
  Vector3cd exciting_force_towards_minus_y = Vector3cd::Zero();
  /// The 2D surge potential per unit surge velocity on the panels [m], d phi_1/dn = n_x (the
  /// hull's longitudinal normal, section_surge.hpp), when the solver was given n_x; else empty.
  Eigen::VectorXcd surge_potential;
  /// Complex coefficient matrix z = a - i b / omega.
  Matrix3cd complexCoefficients() const;
};

/// Direct solution of the beam-sea diffraction problem (used to validate the Haskind forces).
struct SectionDiffraction {
  Vector3cd exciting_force = Vector3cd::Zero();  ///< Froude-Krylov + diffraction, per m of wave amplitude
  Eigen::VectorXcd potential;                    ///< diffraction potential on the panels [m^2/s per m]
};

/// Solver for one section; precomputes the frequency-independent (Rankine) influence matrices.
class SectionSolver {
 public:
  /// Validates the contour (GeometryError on bad geometry) and panels it.
  explicit SectionSolver(const SectionContour& contour, const SectionSolverOptions& options = {});

  /// Radiation problem at frequency omega [rad/s] > 0; throws std::invalid_argument otherwise.
  SectionHydrodynamics solve(double omega, const Water& water) const;
  /// Infinite-frequency limit (phi = 0 on the free surface): added mass only, no damping.
  SectionHydrodynamics solveInfiniteFrequency(const Water& water) const;
  /// Infinite-frequency potentials on the panels (phi = 0 on z = 0) for given normal velocities
  /// dphi/dn at the panel mid-points, one column per problem (e.g. ASM's lever modes).
  Eigen::MatrixXd solveInfiniteFrequencyRows(const Eigen::MatrixXd& normal_velocities) const;
  /// Direct beam-sea diffraction solve for waves travelling towards +y (direction = +1) or -y (-1).
  SectionDiffraction solveDiffraction(double omega, const Water& water, int direction) const;

  /// The integral-equation matrices at wave number K, factorised for repeated right-hand sides.
  struct Factorisation {
    double wavenumber = 0.0;
    Eigen::MatrixXcd dipole;   ///< D (rows: collocation points, then lid points; columns: panels)
    Eigen::MatrixXcd source;   ///< S, so that D phi = S dphi/dn
    Eigen::LLT<Eigen::MatrixXcd> normal_equations;  ///< of D^H D
  };
  Factorisation factorise(double wavenumber) const;
  /// Least-squares solution phi of D phi = rhs for right-hand sides given per field point
  /// (collocation points, then lid points), e.g. the forcing of the first-order drift problem.
  Eigen::MatrixXcd solveRows(const Factorisation& factorisation, const Eigen::MatrixXcd& rhs) const;
  /// Field points of the integral equation: the panel mid-points, then the lid points.
  Eigen::Vector2d fieldPoint(int row) const;
  int fieldPointCount() const { return static_cast<int>(rankine_value_.rows()); }
  /// Radiation solution from an existing factorisation (same K).
  SectionHydrodynamics solve(const Factorisation& factorisation, double omega, const Water& water) const;

  /// Gives the solver the hull's longitudinal normal n_x on its panels (longitudinal_slope.hpp):
  /// solve() then also solves the 2D surge problem d phi_1/dn = n_x (section_surge.hpp) with the
  /// same factorisation. std::invalid_argument unless there is one finite value per panel.
  void setLongitudinalNormals(const Eigen::VectorXd& longitudinal_normals);
  /// n_x on the panels, empty unless setLongitudinalNormals() was called.
  const Eigen::VectorXd& longitudinalNormals() const { return longitudinal_normals_; }

  const SectionPanels& panels() const { return *panels_; }
  const Eigen::Vector2d& rollAxis() const { return roll_axis_; }
  /// Generalised normals n_j (sway, heave, roll) at the panel mid-points.
  const Eigen::Matrix<double, Eigen::Dynamic, 3>& generalisedNormals() const { return normals_; }
  /// Pressure force coefficients z_lm = -rho int_C phi_m n_l ds of panel potentials (one column
  /// per problem m; rows l = sway, heave, roll) [rho times m^2 per unit potential].
  Eigen::Matrix<std::complex<double>, 3, Eigen::Dynamic> pressureForceCoefficients(const Eigen::MatrixXcd& potentials,
                                                                                 double density) const;

 private:
  Eigen::MatrixXcd influenceMatrices(double wavenumber, Eigen::MatrixXcd& source) const;
  void kochinFunctions(SectionHydrodynamics& out, double density, double gravity) const;

  std::shared_ptr<const SectionPanels> panels_;
  Eigen::Vector2d roll_axis_;
  Eigen::Matrix<double, Eigen::Dynamic, 3> normals_;
  Eigen::VectorXd longitudinal_normals_;  // n_x per panel, or empty (no surge problem)
  Eigen::MatrixXd rankine_value_;       // int (ln r - ln r1) ds, rows: collocation then lid points
  Eigen::MatrixXd rankine_derivative_;  // int d/dn (ln r - ln r1) ds
  Eigen::MatrixXcd pair_scaled_z_;      // W = Z/K = -(z_P + z_V) + i|y_P - y_V|, field points x vertices
  Eigen::MatrixXcd pair_log_scaled_z_;  // ln W
};

/// Kochin functions H^+- = int_C (q - phi d/dn) exp(Kz +- iKy) ds of panel solutions with
/// potentials `phi` and normal velocities `q` (one column per problem): the far-field amplitudes
/// towards +y and -y.
void kochinOf(const SectionPanels& panels, double wavenumber, const Eigen::MatrixXcd& potentials,
              const Eigen::MatrixXcd& normal_velocities, Eigen::VectorXcd& plus, Eigen::VectorXcd& minus);

/// Integral of exp(alpha) along a straight panel where alpha varies linearly from alpha_a to
/// alpha_b: length * exp(alpha_a) (exp(d) - 1)/d, d = alpha_b - alpha_a (series for small d).
std::complex<double> panelExponentialIntegral(double length, std::complex<double> alpha_a,
                                              std::complex<double> alpha_b);
/// The same with exp(alpha_a) and exp(alpha_b) already known (shared between neighbouring panels).
std::complex<double> panelExponentialIntegral(double length, std::complex<double> alpha_a, std::complex<double> alpha_b,
                                              std::complex<double> exp_a, std::complex<double> exp_b);

}  // namespace drift_seakeeping::core
