// First-order lateral-drift terms of Adnan & Yasukawa's strip method for a drifting ship
// (FORMULATION.md §4, reconstructed there: [R]). Axes and signs of conventions.hpp (y to port, z up);
// the lateral velocity v = U sin(beta) is positive towards port and the lateral speed parameter
//     tau = v omega_e / g
// (the original formulation note writes tau = V0 omega_e0 / g; the O(1) problem here is solved at the exact
// omega_e, so tau uses the same frequency: the two differ at O(tau^2)).
//
// In a section the relative stream -v along y stays in the free-surface condition,
//     (i omega_e - v d/dy)^2 phi + g phi_z = 0  =>  phi_z - K phi - 2 i tau phi_y + O(tau^2) = 0,
// and with phi = phi0 + tau phi1 the first-order potentials solve, with d(phi1)/dn = 0 on the
// body, the inhomogeneous problem phi1_z - K phi1 = 2i d(phi0)/dy on z = 0. Green's identity gives
//     pi phi1(P) + int_C phi1 dG/dn ds = -2i int_FS G(P; eta, 0) d(phi0)/d(eta) d(eta),
// the free-surface integral running over the water outside the waterline; it converges only in
// the Abel sense, so it is integrated numerically out to several wave lengths and the rest is
// added in closed form from the far fields phi0 -> i H^+- exp(Kz -+ iKy) and G -> 2 pi i exp(-Z).
//
// Per unit tau, the sectional complex coefficients gain (each contribution behind a switch):
//   free-surface cross flow   z1_lj = -rho int_C phi1_j n_l ds (and phi1 enters the STF
//                             diffraction force as the O(tau) part of the force potentials);
//   roll body condition       m4 = -v n_z, so phi4 -> phi4 + (i tau / K) phi3: z1_l4 += (i/K) z_l3;
//   convective pressure       p gains +rho v d(Phi)/dy; by default in its lateral-Tuck form
//                             (int n_l dphi/dy ds -> -delta_l4 int n_3 phi ds, docs/theory/DRIFT_METHODS.md):
//                             z1_4j += -(i/K) z_3j, the transpose partner of the roll body condition;
//                             directly z1_lj += -(i rho / K) int_C n_l d(phi_j)/dy ds,
//                             d/dy = t_y d/ds + n_y d/dn on the contour (violates Timman-Newman).
// First-order diffraction: see firstOrderDiffraction(). Not modelled: O(tau^2) terms.
// This file is the 2D part (one section); drift_correction_synthesis.hpp integrates it along the
// strips.
#pragma once

#include "drift_seakeeping/methods/drift_correction/drift_correction_terms.hpp"
#include "drift_seakeeping/section_database.hpp"
#include "drift_seakeeping/strip_synthesis.hpp"

namespace drift_seakeeping::core {

/// The first-order (O(tau), per unit tau) free-surface cross-flow solution of one section.
struct CrossFlowSolution {
  PanelPotentials potentials;                  ///< phi1_j on the panels (radiation modes j)
  Matrix3cd coefficients = Matrix3cd::Zero();  ///< -rho int phi1_j n_l ds
  /// The same coefficients from the reciprocal free-surface form 2 i rho int_FS phi0_l dphi0_j/deta
  /// (Green's identity between phi1_j and phi0_l; needs phi0 on the free surface only): an
  /// independent check of the body solution (zero unless solveCrossFlow was asked for it).
  Matrix3cd reciprocal_coefficients = Matrix3cd::Zero();
};

/// The zeroth-order radiation potentials phi0_j and their slopes d(phi0_j)/dy at the point
/// (eta, 0) of the free surface outside the body, from Green's representation of `zeroth`.
struct FreeSurfaceValues {
  Vector3cd potential = Vector3cd::Zero();
  Vector3cd slope = Vector3cd::Zero();
};
FreeSurfaceValues freeSurfaceValues(const SectionSolver& solver, const SectionHydrodynamics& zeroth, double eta);

/// First-order (per unit tau) potentials of arbitrary zeroth-order panel solutions (columns of
/// `potentials` with normal velocities `normal_velocities`): the BEM with the free-surface forcing
/// -2i int_FS G dphi0/deta deta and d(phi1)/dn = 0 on the body. Radiation problems use it below;
/// it also gives the first-order diffraction potential for checks. `free_surface_product`, if given,
/// receives int_FS phi0_l dphi0_j/deta deta (with the Abel tails).
Eigen::MatrixXcd crossFlowPotentials(const SectionSolver& solver, const SectionSolver::Factorisation& factorisation,
                                     const Eigen::MatrixXcd& potentials, const Eigen::MatrixXcd& normal_velocities,
                                     Eigen::MatrixXcd* free_surface_product = nullptr,
                                     const FreeSurfaceQuadratureOptions& quadrature = {});

/// Solves the cross-flow problem at frequency omega for a section whose zeroth-order radiation
/// solution (same solver, same frequency) is `zeroth`. `reciprocal_check` also computes
/// `reciprocal_coefficients` (left zero otherwise): it needs phi0 on the free surface, i.e. f + ln Z
/// at every vertex for every quadrature point, about a fifth of the cost; the lattice nodes
/// (solveFirstOrderNode) skip it, the tests use it.
CrossFlowSolution solveCrossFlow(const SectionSolver& solver, const SectionSolver::Factorisation& factorisation,
                                 const SectionHydrodynamics& zeroth, const Water& water,
                                 const FreeSurfaceQuadratureOptions& quadrature = {}, bool reciprocal_check = true);

/// Convective-pressure coefficients per unit tau: -(i rho/K) int_C n_l d(phi_j)/dy ds.
/// (Direct integration; DriftCorrectionTerms::lateral_tuck_form replaces it by
/// lateralTuckCoefficients.)
Matrix3cd convectivePressureCoefficients(const SectionSolver& solver, const SectionHydrodynamics& zeroth,
                                         const Water& water);

/// The convective pressure per unit tau in its lateral-Tuck form (docs/theory/DRIFT_METHODS.md): the
/// roll row -(i/K) z_3j of the zeroth-order complex coefficients z (z_lj = -rho int phi_j n_l ds;
/// the transpose partner of the roll body condition's column (i/K) z_l3), and with `line_terms`
/// (DriftCorrectionTerms::lateral_tuck_line_terms) the waterline line terms
/// -(i rho/K) [n_l t_y phi_j] (zero on wall-sided sections).
Matrix3cd lateralTuckCoefficients(const SectionSolver& solver, const SectionHydrodynamics& zeroth, const Water& water,
                                  bool line_terms);

/// Section database node with the zeroth-order data and the O(tau) terms selected by `terms`.
SectionFrequencyData solveFirstOrderNode(const SectionSolver& solver, double omega, const Water& water,
                                         const DriftCorrectionTerms& terms);

/// First-order diffraction force of one section per unit tau and per metre of wave amplitude
/// (without exp(-i k x cos mu)). With a lateral stream the Haskind/STF exchange of diffraction
/// and radiation potentials needs the radiation potentials of the REVERSED stream, psi = phi0 -
/// tau phi1, and leaves a waterline term (Green's identity with the free-surface condition
/// phi_z - K phi - 2 i tau phi_y = 0 turns the free-surface integral into a total derivative):
///   int_C phi_D n_l ds = -int_C psi_l dphi_I/dn ds - 2 i tau [phi_D psi_l]_{y_s}^{y_p} ,
/// so per unit tau the force i omega_e rho int phi_D n_l gains
///   reciprocal = i omega_e rho ( int phi1_l dphi_I/dn ds - 2 i [phi_D0 phi0_l](y_s) + 2 i [..](y_p) ),
/// and the stream pressure +rho v dphi_D/dy adds
///   stream_pressure = -(rho g / omega_e) int n_l d(phi_D0)/dy ds  (v = tau g / omega_e),
/// with phi_D0 = M (-dphi_I/dn) from the section's Neumann-to-Dirichlet operator M. phi_D0 enters
/// only through linear functionals (its waterline values and the contour-slope part of the
/// stream pressure), so the node keeps F M (diffractionFunctionals) instead of M. Checked
/// against a direct solution of the first-order diffraction problem (test_drift_correction).
/// The linear functionals F of the zeroth-order diffraction potential that the first-order
/// diffraction uses, applied to the Neumann-to-Dirichlet operator (panel potentials = M normal
/// velocities): rows 0-2 are int_C n_l t_y d(phi)/ds ds (l = sway, heave, roll; the tangential
/// part of the stream pressure), the remaining rows the potential extrapolated to each waterline
/// end of the contour (in the order of their end panels). F depends
/// on the panels only, so F M interpolates on the frequency lattice like M itself, at a few
/// rows instead of N.
Eigen::MatrixXcd diffractionFunctionals(const SectionSolver& solver, const SectionSolver::Factorisation& factorisation);

struct FirstOrderDiffraction {
  Vector3cd reciprocal = Vector3cd::Zero();       ///< carries the speed lever (x + theta)
  Vector3cd stream_pressure = Vector3cd::Zero();  ///< lever x only
  /// the stream pressure in its lateral-Tuck form, per unit tau: on roll +(rho g/omega_e) int n_3
  /// phi_D0 ds = -(rho g/omega_e) int phi0_3 dphi_I/dn ds (zero-speed reciprocity); lever x only
  Vector3cd stream_pressure_tuck = Vector3cd::Zero();
  /// its waterline line terms -(rho g/omega_e) [n_l t_y phi_D0] (DriftCorrectionTerms::lateral_tuck_line_terms)
  Vector3cd stream_pressure_tuck_line = Vector3cd::Zero();
};
FirstOrderDiffraction firstOrderDiffraction(const SectionSolver& solver, const SectionFrequencyData& data, double k,
                                            double wave_heading, double omega, double encounter_frequency,
                                            const Water& water);

// The 3D integration of these sectional terms along the strips: drift_correction_synthesis.hpp.

}  // namespace drift_seakeeping::core
