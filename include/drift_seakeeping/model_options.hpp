// The options of a SeakeepingModel as one schema (docs/reference/MODEL_OPTIONS.md): the `model:` block of a
// hull file, the node's ~model parameters and the CLI flags all become a ConfigNode tree that
// parseModelOptions validates once, beside the hull parser (hull_description.hpp).
//
//   model:
//     formulation:     diffraction, longitudinal_froude_krylov, asm_rotate_to_ship_axes,
//                      asm_lateral_speed_squared_added_mass, asm_lateral_speed_squared_damping,
//                      asm_variant, asm_free_surface_cross_flow, drift_correction_solution,
//                      wave_damping,
//                      drift_terms: {free_surface_cross_flow, ...},
//                      roll_damping: {model, fraction_of_critical, linearization_wave_amplitude,
//                      roll_amplitude}
//     discretisation:  strips, panels, frequency_step, free_surface_quadrature: {first_step,
//                      growth, extent}, asm_drift_lattice: {enabled, step}
//     resources:       threads, cached_drift_angles, section_cache_bytes
//
// Every error is a ConfigError whose message starts with the field's path, e.g.
//   "model.discretisation.strips: must be an integer in [4, 400], got 2".
// Nothing is clamped: a value out of range is an error.
#pragma once

#include <string>

#include "drift_seakeeping/config_node.hpp"
#include "drift_seakeeping/seakeeping_options.hpp"

namespace drift_seakeeping::core {

/// Reads a `model:` tree (a map; null means no options) on top of `defaults` and validates the
/// result. `path` prefixes the field names in errors ("model", "~model", ...). Unknown keys are
/// errors. The section cache directory is not part of the tree (a property of the machine, not
/// of the model: the CLI's --cache-dir, the node's ~section_cache_dir). Throws ConfigError.
SeakeepingOptions parseModelOptions(const ConfigNode& tree, const std::string& path = "model",
                                    const SeakeepingOptions& defaults = SeakeepingOptions());

/// The `model:` block of a hull-file tree (the root that parseHullDescription reads), parsed with
/// parseModelOptions (path "model"); `defaults` when the file has none. The model fields of a
/// deprecated `mass.roll_damping` (deprecatedHullFileKeys) are read into roll_damping, with errors
/// under that path; given as well as model.formulation.roll_damping it is an error naming both.
/// The node calls it on its private parameters (~model, ~mass).
SeakeepingOptions modelOptionsOfHullFile(const ConfigNode& root,
                                         const SeakeepingOptions& defaults = SeakeepingOptions());

/// Checks options built in code against the schema's limits (the ranges parseModelOptions
/// enforces), naming the fields under `path`. Throws ConfigError.
void validateModelOptions(const SeakeepingOptions& options, const std::string& path = "model");

/// The options of the schema as "group.key=value" items separated by ", " in the schema's order,
/// e.g. "formulation.diffraction=exact, ..., resources.threads=2" (frequency_step "auto" when
/// automatic). Results record it (CLI header lines, messages).
std::string describeModelOptions(const SeakeepingOptions& options);

/// 16 hexadecimal digits (FNV-1a 64 of describeModelOptions without the resources group, which
/// do not change results): equal for options that give the same numbers.
std::string modelOptionsHash(const SeakeepingOptions& options);

}  // namespace drift_seakeeping::core
