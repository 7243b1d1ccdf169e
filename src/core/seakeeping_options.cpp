// The model's options and formulation choices (see seakeeping_options.hpp).
#include "drift_seakeeping/seakeeping_options.hpp"

namespace drift_seakeeping::core {

const char* asmVariantName(AsmVariant variant) { return variant == AsmVariant::kSeed ? "seed" : "consistent"; }

const char* driftCorrectionSolutionName(DriftCorrectionSolution solution) {
  return solution == DriftCorrectionSolution::kCoupled ? "coupled" : "perturbation";
}

SeakeepingOptions withFormulation(const SeakeepingOptions& options, const FormulationChoice& choice) {
  SeakeepingOptions out = options;
  out.asm_variant = choice.asm_variant;
  out.asm_lateral_speed_squared_added_mass = choice.asm_lateral_speed_squared;
  out.asm_lateral_speed_squared_damping = choice.asm_lateral_speed_squared;
  out.drift_correction_solution = choice.drift_correction_solution;
  return out;
}

SectionSolverOptions SeakeepingOptions::defaultStripSectionOptions() {
  SectionSolverOptions options;
  options.panels.panels = 24;
  // Strips are plane cuts of the hull surface: follow a C1 cubic through the cut's points, and
  // keep only hard corners (chines, a keel's V, a box's bilge). The S-175's mesh cuts turned by
  // up to 23-31 deg at one point of a smooth bilge or end section, so the 25 deg default for
  // user-drawn sections would switch corners on and off with the drift angle
  // (docs/theory/SECTION_SOLVER.md, "Hull cuts").
  options.panels.follow_polyline = true;
  options.panels.corner_angle_deg = kHullCutCornerAngleDeg;
  return options;
}

}  // namespace drift_seakeeping::core
