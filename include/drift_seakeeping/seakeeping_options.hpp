// The options of a SeakeepingModel (SeakeepingOptions) and the formulation choices a request may
// make: what each stage below the methods is configured with (strips, sections, database, cache,
// synthesis, roll damping, the methods' terms, request limits). As a file, parameter or flag tree
// they are read and validated by model_options.hpp (docs/reference/MODEL_OPTIONS.md).
#pragma once

#include <cstddef>

#include "drift_seakeeping/methods/drift_correction/drift_correction.hpp"
#include "drift_seakeeping/drift_lattice.hpp"
#include "drift_seakeeping/energy_relation.hpp"
#include "drift_seakeeping/section_surge.hpp"
#include "drift_seakeeping/unified_section_flow.hpp"
#include "drift_seakeeping/method_options.hpp"
#include "drift_seakeeping/request_limits.hpp"
#include "drift_seakeeping/section_cache.hpp"
#include "drift_seakeeping/section_excitation.hpp"
#include "drift_seakeeping/section_solver.hpp"
#include "drift_seakeeping/strip_sections.hpp"
#include "drift_seakeeping/viscous_roll_damping.hpp"

namespace drift_seakeeping::core {

/// Corner angle [deg] of the strips' panels (PanelOptions::corner_angle_deg for hull cuts).
constexpr double kHullCutCornerAngleDeg = 60.0;

/// ASM variants (docs/theory/DRIFT_METHODS.md, "The consistent ASM"): `seed` is the method as the
/// dissertation defines it; `consistent` removes the oblique cuts' zero-speed residue from the
/// coefficients and forces together, so that at U = 0 it equals the ordinary strip method, and
/// adds the free-surface cross flow (SeakeepingOptions::asm_free_surface_cross_flow).
enum class AsmVariant { kSeed, kConsistent };
/// How the drift correction's equations are solved (docs/theory/DRIFT_METHODS.md): `coupled` solves
/// [-w^2 (M + A0 + tau A1) + i w (B0 + tau B1 + B_v) + C] xi = F0 + tau F1 in one set; `perturbation`
/// is Adnan and Yasukawa's expansion of the solution, xi = xi0 + tau xi1.
enum class DriftCorrectionSolution { kCoupled, kPerturbation };

/// "seed"/"consistent", "coupled"/"perturbation".
const char* asmVariantName(AsmVariant variant);
const char* driftCorrectionSolutionName(DriftCorrectionSolution solution);

/// The model's options. As a file, parameter or flag tree they are read and validated by
/// parseModelOptions (model_options.hpp, docs/reference/MODEL_OPTIONS.md).
struct SeakeepingOptions {
  int strip_count = kDefaultStripCount;
  /// Section discretisation for the strips: 24 panels per section (S-175 RAOs within 1 % of
  /// the peak of a 60-strip, 40-panel solution, see test_strip_convergence and docs/validation/PERFORMANCE.md).
  /// section.roll_axis is derived by the model (the axis through G, (0, KG - draft) in section
  /// axes) and must be left at (0, 0): the constructor refuses any other value.
  SectionSolverOptions section = defaultStripSectionOptions();
  /// Lattice spacing of the section database [rad/s]: < 0 automatic (0.15 sqrt(g/B)), 0 exact.
  double frequency_step = -1.0;
  /// ASM: rotate the track-axis coefficients and forces to ship axes (T Z T^T, T F) and solve
  /// with ship-axis mass and restoring (FORMULATION.md §3.5, default). false is the "no rotation"
  /// variant for comparison: the track-axis coefficients are used as if the track axes were the
  /// ship axes (docs/theory/DRIFT_METHODS.md explains why rotating is the default).
  bool asm_rotate_to_ship_axes = true;
  /// ASM, rotated: keep the lateral-speed parts of the rotated track-axis pitch speed terms,
  /// sin^2(beta) (U/omega_e)^2 A33' = (v/omega_e)^2 A33' in A44 and (v/omega_e)^2 B33' in B44
  /// (docs/theory/DRIFT_METHODS.md, "The speed-squared terms"). Default false: the same STF
  /// U^2/omega_e^2 term overpredicts the Wigley's B55 1.5-2.5 times (VALIDATION.md), the
  /// drift correction has no such term (O(tau^2)), and at 10 deg, 15 kn they triple A44 and put
  /// B44 at 16 % of critical. The uv/omega_e^2 roll-pitch parts and the pitch's (u/omega_e)^2
  /// parts stay.
  bool asm_lateral_speed_squared_added_mass = false;
  bool asm_lateral_speed_squared_damping = false;
  /// ASM: the oblique cuts as defined (seed) or without their zero-speed residue (consistent).
  AsmVariant asm_variant = AsmVariant::kConsistent;
  /// Consistent ASM: add the free-surface cross flow of the lateral stream v = U sin(beta) on the
  /// ordinary strips, tau times the drift correction's cross-flow coefficients and reciprocal
  /// first-order diffraction (DriftMethod::addsFreeSurfaceCrossFlow, docs/theory/DRIFT_METHODS.md, "The
  /// consistent ASM"): the O(beta) term the oblique cuts' 2D problem does not contain. No effect
  /// on the seed variant (the dissertation's method). It is the drift correction's cross-flow
  /// solution: drift_terms.free_surface_cross_flow false removes it from both methods.
  bool asm_free_surface_cross_flow = true;
  /// drift_correction: coupled equations (default) or the first-order perturbation solution.
  DriftCorrectionSolution drift_correction_solution = DriftCorrectionSolution::kCoupled;
  DiffractionModel diffraction = DiffractionModel::kExactSectional;
  /// Froude-Krylov pitch/yaw moments of the longitudinal pressure components (exact long-wave
  /// limits); false reproduces classical STF (and VERES).
  bool longitudinal_froude_krylov = true;
  /// Wave damping of roll, pitch and yaw (energy_relation.hpp, docs/theory/STRIP_THEORY.md): the strips'
  /// 2D damping (default) or, at U = 0, Newman's energy relation on the ordinary strips' exciting
  /// forces over 0-360 deg (B44, B55, B66 and their couplings); at U > 0 both are the strips'.
  WaveDamping wave_damping = WaveDamping::kStrip;
  /// The sections' flow (unified_section_flow.hpp, docs/theory/UNIFIED_THEORY.md): the 2D strip
  /// potentials (default) or the unified theory's 3D-corrected heave flow, in the radiation
  /// coefficients and the Haskind diffraction forces of every method.
  SectionFlow section_flow = SectionFlow::kStrip2d;
  /// Surge (section_surge.hpp, docs/theory/SURGE.md): 5-DOF strip theory (default) or the
  /// slender-body surge mode, 6 DOF, for every method (the model sets section.surge from it).
  SurgeMode surge = SurgeMode::kNone;
  DriftCorrectionTerms drift_terms;
  /// Viscous roll damping: the model and its parameters (viscous_roll_damping.hpp,
  /// docs/theory/ROLL_DAMPING.md); the bilge keels are part of the hull (HullGeometry::bilge_keels).
  RollDampingOptions roll_damping;
  /// Worker threads for section solves and frequencies, 1..kMaxThreads (request_limits.hpp); a
  /// loop with fewer work items than threads starts one thread per item.
  int threads = 2;
  /// ASM strip sets kept in memory (one per recent drift angle), 1..kMaxCachedDriftAngles.
  int cached_drift_angles = 4;
  /// ASM drift-angle lattice (drift_lattice.hpp, docs/theory/DRIFT_METHODS.md): off by default (exact
  /// cuts at every drift angle); when enabled, drift angles within its range interpolate between
  /// its cut sets, and those beyond use exact cuts. Only a method that opts in
  /// (DriftMethod::interpolatesOnDriftLattice: asm) uses it.
  DriftLatticeOptions drift_lattice;
  /// Persistent section lattice files (section_cache.hpp, docs/reference/CACHE_FORMAT.md); off unless
  /// cache.directory is set.
  SectionCacheOptions cache;
  /// Bytes of solved lattice nodes one section database keeps (the model has one for strip, one
  /// for drift_correction and one per cached ASM drift angle); least recently used nodes beyond
  /// it are evicted and re-solved when needed again. 32 MiB hold about 740 nodes of the S-175 at
  /// 24 panels (45 kB each: 69 rad/s of encounter frequency) or 240 with the drift-correction
  /// data (137 kB each: 22 rad/s).
  std::size_t section_cache_bytes = 32u << 20;
  /// Request limits (Froude number, drift angle, resolved encounter frequency, frequencies per
  /// request): request_limits.hpp, docs/validation/RELIABILITY.md.
  RequestLimits limits;
  /// The options an added method declares in its folder (formulation.methods.<method>.<key>,
  /// method_options.hpp): the values given; methodOption() falls back to the defaults.
  MethodOptionValues method_options;

  static SectionSolverOptions defaultStripSectionOptions();
};

/// The formulation choices a single request may make without other section solves than the
/// model's (the members of SeakeepingOptions of the same names): the variants of the motion
/// spread (motion_spread.hpp) are requests with such a choice.
struct FormulationChoice {
  AsmVariant asm_variant = AsmVariant::kConsistent;
  bool asm_lateral_speed_squared = false;  ///< both speed-squared terms of the ASM
  DriftCorrectionSolution drift_correction_solution = DriftCorrectionSolution::kCoupled;
};
/// `options` with the choice's members replaced.
SeakeepingOptions withFormulation(const SeakeepingOptions& options, const FormulationChoice& choice);

}  // namespace drift_seakeeping::core
