// The switches and quadrature of the drift correction's O(tau) section solves (drift_correction.hpp,
// FORMULATION.md §4): plain values, also part of the section cache's key of the cross-flow strips
// (section_cache.hpp, firstOrderNodeSolverTag) and of the model options (drift_terms).
#pragma once

namespace drift_seakeeping::core {

/// Quadrature of the free-surface forcing integral outside the body: 6-point Gauss segments
/// graded from `first_step` breadths at the waterline by `growth` up to half a wave length (which
/// resolves exp(-2iK eta) to ~1e-7), out to `extent` wave lengths (at least as many breadths);
/// beyond, only the far fields are integrated, in closed form. What that leaves out, the body's
/// local near field, decays like eta^-2, so the truncation error falls like extent^-2: with the
/// defaults it is 5e-4 of the largest first-order coefficient at K B/2 = 0.3, 3e-3 at 2 and about
/// 1.5e-2 for K B/2 >= 4 (test_drift_correction); S-175 RAOs move by less than 1.6e-4 of their
/// peaks against a quadrature of 8 wave lengths graded from 0.002 breadths by 1.3. The size is
/// bounded by construction whatever K or the options: at most 256 segments of the largest size
/// and no segment shorter than 1/8192 of a run (drift_correction.cpp, docs/validation/RELIABILITY.md).
struct FreeSurfaceQuadratureOptions {
  double first_step = 0.03;  ///< first segment [section breadths]
  double growth = 2.0;       ///< ratio of neighbouring segments [-]
  double extent = 4.0;       ///< numerically integrated length per side [wave lengths, >= breadths]
};

/// Switches of the O(tau) contributions (FORMULATION.md §4.1-4.3).
struct DriftCorrectionTerms {
  bool free_surface_cross_flow = true;  ///< phi1 from the inhomogeneous free-surface condition
  bool roll_body_condition = true;      ///< m4 = -v n_z: roll potential gains (i tau/K) phi3
  bool convective_pressure = true;      ///< -rho v int n_l d(phi)/dy ds on the section
  /// The convective and stream pressures in their lateral-Tuck form (docs/theory/DRIFT_METHODS.md,
  /// "The lateral Tuck theorem"): -rho v int n_l dphi/dy ds -> -rho int m_l phi ds with the uniform
  /// lateral stream's m4 = -v n_z, i.e. only the roll row, -(i/K) z_3j (radiation) and
  /// (v/(i omega_e)) f_D3 (diffraction). The direct integration (false) also keeps the pressure of
  /// the stream through the hull (bilge and side-wall terms) without the body condition that would
  /// balance it, and violates Timman-Newman.
  bool lateral_tuck_form = true;
  /// With lateral_tuck_form: also the theorem's waterline line terms -rho v [n_l t_y phi] (zero on
  /// wall-sided sections). Off by default: with the uniform stream they are part of its flux
  /// through a flared waterline, which the model's free surface does not balance, and they break
  /// Timman-Newman (DRIFT_METHODS.md).
  bool lateral_tuck_line_terms = false;
  bool first_order_diffraction = true;  ///< O(tau) diffraction by reversed-stream reciprocity
  bool diffraction_stream_pressure = true;  ///< -rho v int n_l d(phi_D)/dy ds of the diffraction potential
  FreeSurfaceQuadratureOptions quadrature;  ///< of the cross-flow forcing
};

}  // namespace drift_seakeeping::core
