// The model options schema (see model_options.hpp, docs/reference/MODEL_OPTIONS.md).
#include "drift_seakeeping/model_options.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>

#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/request_limits.hpp"

namespace drift_seakeeping::core {
namespace {

const char* diffractionName(DiffractionModel model) {
  return model == DiffractionModel::kEquivalentDepth ? "equivalent_depth" : "exact";
}

// The boolean `map[key]` into `value` when present.
void readBool(const ConfigNode& map, const std::string& key, const std::string& path, bool& value) {
  if (const ConfigNode* node = map.find(key))
    if (!node->isNull()) value = node->asBool(childPath(path, key));
}

// The integer `map[key]` into `value` when present.
void readInteger(const ConfigNode& map, const std::string& key, const std::string& path, long& value) {
  const ConfigNode* node = map.find(key);
  if (!node || node->isNull()) return;
  const std::string at = childPath(path, key);
  if (node->type() != ConfigNode::Type::kInteger) throw ConfigError(at + ": expected an integer, got " + node->typeName());
  value = static_cast<long>(node->asNumber(at));
}

void requireIntegerIn(long value, long min, long max, const std::string& path) {
  if (value < min || value > max)
    throw ConfigError(path + ": must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                      "], got " + std::to_string(value));
}

// The enumerator named by the string `map[key]` into `value` when present; an unknown name is an
// error that lists the allowed ones.
template <typename Enum>
void readChoice(const ConfigNode& map, const std::string& key, const std::string& path,
                std::initializer_list<Enum> allowed, const char* (*name_of)(Enum), Enum& value) {
  const ConfigNode* node = map.find(key);
  if (!node || node->isNull()) return;
  const std::string at = childPath(path, key), name = node->asString(at);
  std::string names;
  for (Enum e : allowed) {
    if (name == name_of(e)) {
      value = e;
      return;
    }
    names += (names.empty() ? "" : ", ") + std::string(name_of(e));
  }
  throw ConfigError(at + ": unknown value '" + name + "' (allowed: " + names + ")");
}

// A map child of `tree` (or null), checked to be a map.
const ConfigNode* group(const ConfigNode& tree, const std::string& key, const std::string& path) {
  const ConfigNode* node = tree.find(key);
  if (!node || node->isNull()) return nullptr;
  requireMap(*node, childPath(path, key));
  return node;
}

// The roll-damping fields of `node` (formulation.roll_damping, or the deprecated mass.roll_damping,
// whose bilge_keels the hull parser reads) into `options`.
void readRollDamping(const ConfigNode& node, const std::string& path, RollDampingOptions& options) {
  if (const ConfigNode* model = node.find("model")) {
    const std::string at = childPath(path, "model"), name = model->asString(at);
    bool known = false;
    for (RollDampingModel m : {RollDampingModel::kIkeda, RollDampingModel::kFractionOfCritical, RollDampingModel::kNone})
      if (name == rollDampingModelName(m)) {
        options.model = m;
        known = true;
      }
    if (!known) throw ConfigError(at + ": unknown model '" + name + "' (allowed: ikeda, fraction_of_critical, none)");
  }
  options.fraction_of_critical = numberOr(node, "fraction_of_critical", path, options.fraction_of_critical);
  options.linearization_wave_amplitude =
      numberOr(node, "linearization_wave_amplitude", path, options.linearization_wave_amplitude);
  options.roll_amplitude = numberOr(node, "roll_amplitude", path, options.roll_amplitude);
}

void parseFormulation(const ConfigNode& node, const std::string& path, SeakeepingOptions& o) {
  node.requireOnlyKeys({"diffraction", "longitudinal_froude_krylov", "asm_rotate_to_ship_axes",
                        "asm_lateral_speed_squared_added_mass", "asm_lateral_speed_squared_damping", "asm_variant",
                        "asm_free_surface_cross_flow", "drift_correction_solution", "drift_terms", "roll_damping", "wave_damping",
                        "section_flow", "surge",
                        "methods"},
                       path);
  if (const ConfigNode* methods = node.find("methods")) parseMethodOptions(*methods, childPath(path, "methods"), o.method_options);
  if (const ConfigNode* damping = group(node, "roll_damping", path)) {
    const std::string at = childPath(path, "roll_damping");
    damping->requireOnlyKeys({"model", "fraction_of_critical", "linearization_wave_amplitude", "roll_amplitude"}, at);
    readRollDamping(*damping, at, o.roll_damping);
  }
  if (const ConfigNode* d = node.find("diffraction")) {
    const std::string name = d->asString(childPath(path, "diffraction"));
    if (name == "exact") {
      o.diffraction = DiffractionModel::kExactSectional;
    } else if (name == "equivalent_depth") {
      o.diffraction = DiffractionModel::kEquivalentDepth;
    } else {
      throw ConfigError(childPath(path, "diffraction") + ": must be 'exact' or 'equivalent_depth', got '" + name + "'");
    }
  }
  readBool(node, "longitudinal_froude_krylov", path, o.longitudinal_froude_krylov);
  readBool(node, "asm_rotate_to_ship_axes", path, o.asm_rotate_to_ship_axes);
  readBool(node, "asm_lateral_speed_squared_added_mass", path, o.asm_lateral_speed_squared_added_mass);
  readBool(node, "asm_lateral_speed_squared_damping", path, o.asm_lateral_speed_squared_damping);
  readChoice(node, "asm_variant", path, {AsmVariant::kSeed, AsmVariant::kConsistent}, asmVariantName, o.asm_variant);
  readBool(node, "asm_free_surface_cross_flow", path, o.asm_free_surface_cross_flow);
  readChoice(node, "wave_damping", path, {WaveDamping::kStrip, WaveDamping::kEnergyRelation}, waveDampingName,
             o.wave_damping);
  readChoice(node, "section_flow", path, {SectionFlow::kStrip2d, SectionFlow::kUnified}, sectionFlowName,
             o.section_flow);
  readChoice(node, "surge", path, {SurgeMode::kNone, SurgeMode::kSlenderBody}, surgeModeName, o.surge);
  readChoice(node, "drift_correction_solution", path,
             {DriftCorrectionSolution::kCoupled, DriftCorrectionSolution::kPerturbation}, driftCorrectionSolutionName,
             o.drift_correction_solution);
  if (const ConfigNode* terms = group(node, "drift_terms", path)) {
    const std::string at = childPath(path, "drift_terms");
    DriftCorrectionTerms& t = o.drift_terms;
    terms->requireOnlyKeys({"free_surface_cross_flow", "roll_body_condition", "convective_pressure",
                            "lateral_tuck_form", "lateral_tuck_line_terms", "first_order_diffraction",
                            "diffraction_stream_pressure"},
                           at);
    readBool(*terms, "free_surface_cross_flow", at, t.free_surface_cross_flow);
    readBool(*terms, "roll_body_condition", at, t.roll_body_condition);
    readBool(*terms, "convective_pressure", at, t.convective_pressure);
    readBool(*terms, "lateral_tuck_form", at, t.lateral_tuck_form);
    readBool(*terms, "lateral_tuck_line_terms", at, t.lateral_tuck_line_terms);
    readBool(*terms, "first_order_diffraction", at, t.first_order_diffraction);
    readBool(*terms, "diffraction_stream_pressure", at, t.diffraction_stream_pressure);
  }
}

void parseDiscretisation(const ConfigNode& node, const std::string& path, SeakeepingOptions& o) {
  node.requireOnlyKeys({"strips", "panels", "frequency_step", "free_surface_quadrature", "asm_drift_lattice"}, path);
  long strips = o.strip_count, panels = o.section.panels.panels;
  readInteger(node, "strips", path, strips);
  readInteger(node, "panels", path, panels);
  o.strip_count = static_cast<int>(strips);
  o.section.panels.panels = static_cast<int>(panels);
  if (const ConfigNode* step = node.find("frequency_step")) {
    const std::string at = childPath(path, "frequency_step");
    if (step->type() == ConfigNode::Type::kString) {
      if (step->asString(at) != "auto") throw ConfigError(at + ": must be 'auto' or a number >= 0 rad/s");
      o.frequency_step = -1.0;
    } else if (!step->isNull()) {
      o.frequency_step = step->asNumber(at);
      requireNonNegative(o.frequency_step, at, " rad/s ('auto' for the automatic spacing)");
    }
  }
  if (const ConfigNode* q = group(node, "free_surface_quadrature", path)) {
    const std::string at = childPath(path, "free_surface_quadrature");
    q->requireOnlyKeys({"first_step", "growth", "extent"}, at);
    FreeSurfaceQuadratureOptions& f = o.drift_terms.quadrature;
    f.first_step = numberOr(*q, "first_step", at, f.first_step);
    f.growth = numberOr(*q, "growth", at, f.growth);
    f.extent = numberOr(*q, "extent", at, f.extent);
  }
  if (const ConfigNode* l = group(node, "asm_drift_lattice", path)) {
    const std::string at = childPath(path, "asm_drift_lattice");
    l->requireOnlyKeys({"enabled", "step"}, at);
    readBool(*l, "enabled", at, o.drift_lattice.enabled);
    o.drift_lattice.step = numberOr(*l, "step", at, o.drift_lattice.step);
  }
}

void parseResources(const ConfigNode& node, const std::string& path, SeakeepingOptions& o) {
  node.requireOnlyKeys({"threads", "cached_drift_angles", "section_cache_bytes"}, path);
  long threads = o.threads, cached = o.cached_drift_angles, bytes = static_cast<long>(o.section_cache_bytes);
  readInteger(node, "threads", path, threads);
  readInteger(node, "cached_drift_angles", path, cached);
  readInteger(node, "section_cache_bytes", path, bytes);
  requireIntegerIn(threads, 1, kMaxThreads, childPath(path, "threads"));  // before the narrowing casts
  requireIntegerIn(cached, 1, kMaxCachedDriftAngles, childPath(path, "cached_drift_angles"));
  if (bytes < 1) throw ConfigError(childPath(path, "section_cache_bytes") + ": must be an integer >= 1, got " +
                                   std::to_string(bytes));
  o.threads = static_cast<int>(threads);
  o.cached_drift_angles = static_cast<int>(cached);
  o.section_cache_bytes = static_cast<std::size_t>(bytes);
}

// The schema's range of discretisation.asm_drift_lattice.step [rad]: at least 3 steps over the
// lattice's 10 deg range and at most DriftLattice::kMaxNodesPerSide (200) on a side, rounded inwards.
constexpr double kMinDriftLatticeStep = 0.0009;
constexpr double kMaxDriftLatticeStep = 0.058;

std::string flag(bool value) { return value ? "true" : "false"; }

// The shortest decimal form that reads back as the same double ("0.03", not 0.029999999999999999).
std::string number(double value) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof(text), "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

std::string describeResults(const SeakeepingOptions& o) {
  const DriftCorrectionTerms& t = o.drift_terms;
  std::string out;
  auto item = [&out](const std::string& key, const std::string& value) {
    out += (out.empty() ? "" : ", ") + key + "=" + value;
  };
  item("formulation.diffraction", diffractionName(o.diffraction));
  item("formulation.longitudinal_froude_krylov", flag(o.longitudinal_froude_krylov));
  item("formulation.asm_rotate_to_ship_axes", flag(o.asm_rotate_to_ship_axes));
  item("formulation.asm_lateral_speed_squared_added_mass", flag(o.asm_lateral_speed_squared_added_mass));
  item("formulation.asm_lateral_speed_squared_damping", flag(o.asm_lateral_speed_squared_damping));
  item("formulation.asm_variant", asmVariantName(o.asm_variant));
  item("formulation.asm_free_surface_cross_flow", flag(o.asm_free_surface_cross_flow));
  item("formulation.drift_correction_solution", driftCorrectionSolutionName(o.drift_correction_solution));
  item("formulation.wave_damping", waveDampingName(o.wave_damping));
  item("formulation.section_flow", sectionFlowName(o.section_flow));
  item("formulation.surge", surgeModeName(o.surge));
  item("formulation.drift_terms.free_surface_cross_flow", flag(t.free_surface_cross_flow));
  item("formulation.drift_terms.roll_body_condition", flag(t.roll_body_condition));
  item("formulation.drift_terms.convective_pressure", flag(t.convective_pressure));
  item("formulation.drift_terms.lateral_tuck_form", flag(t.lateral_tuck_form));
  item("formulation.drift_terms.lateral_tuck_line_terms", flag(t.lateral_tuck_line_terms));
  item("formulation.drift_terms.first_order_diffraction", flag(t.first_order_diffraction));
  item("formulation.drift_terms.diffraction_stream_pressure", flag(t.diffraction_stream_pressure));
  item("formulation.roll_damping.model", rollDampingModelName(o.roll_damping.model));
  item("formulation.roll_damping.fraction_of_critical", number(o.roll_damping.fraction_of_critical));
  item("formulation.roll_damping.linearization_wave_amplitude", number(o.roll_damping.linearization_wave_amplitude));
  item("formulation.roll_damping.roll_amplitude", number(o.roll_damping.roll_amplitude));
  const std::string added_methods = describeMethodOptions(o.method_options);  // empty without added methods' options
  if (!added_methods.empty()) out += ", " + added_methods;
  item("discretisation.strips", std::to_string(o.strip_count));
  item("discretisation.panels", std::to_string(o.section.panels.panels));
  item("discretisation.frequency_step", o.frequency_step < 0.0 ? "auto" : number(o.frequency_step));
  item("discretisation.free_surface_quadrature.first_step", number(t.quadrature.first_step));
  item("discretisation.free_surface_quadrature.growth", number(t.quadrature.growth));
  item("discretisation.free_surface_quadrature.extent", number(t.quadrature.extent));
  item("discretisation.asm_drift_lattice.enabled", flag(o.drift_lattice.enabled));
  item("discretisation.asm_drift_lattice.step", number(o.drift_lattice.step));
  return out;
}

}  // namespace

void validateModelOptions(const SeakeepingOptions& o, const std::string& path) {
  validateRollDampingOptions(o.roll_damping, childPath(childPath(path, "formulation"), "roll_damping"));
  const std::string discretisation = childPath(path, "discretisation");
  const std::string resources = childPath(path, "resources");
  requireIntegerIn(o.strip_count, kMinStripCount, kMaxStripCount, childPath(discretisation, "strips"));
  requireIntegerIn(o.section.panels.panels, kMinPanels, kMaxPanels, childPath(discretisation, "panels"));
  if (!(o.frequency_step < 0.0))
    requireNonNegative(o.frequency_step, childPath(discretisation, "frequency_step"), " rad/s");
  const std::string quadrature = childPath(discretisation, "free_surface_quadrature");
  requirePositive(o.drift_terms.quadrature.first_step, childPath(quadrature, "first_step"), " section breadths");
  if (!(o.drift_terms.quadrature.growth >= 1.0) || !std::isfinite(o.drift_terms.quadrature.growth))
    throw ConfigError(childPath(quadrature, "growth") + ": must be a finite number >= 1, got " +
                      numberText(o.drift_terms.quadrature.growth));
  requirePositive(o.drift_terms.quadrature.extent, childPath(quadrature, "extent"), " wave lengths");
  // at least 3 steps over the lattice's 10 deg range, at most DriftLattice::kMaxNodesPerSide
  const double step = o.drift_lattice.step;
  if (!(step >= kMinDriftLatticeStep && step <= kMaxDriftLatticeStep))
    throw ConfigError(childPath(childPath(discretisation, "asm_drift_lattice"), "step") + ": must be a number in [" +
                      number(kMinDriftLatticeStep) + ", " + number(kMaxDriftLatticeStep) + "] rad (0.052 to 3.3 deg), got " +
                      numberText(step));
  requireIntegerIn(o.threads, 1, kMaxThreads, childPath(resources, "threads"));
  requireIntegerIn(o.cached_drift_angles, 1, kMaxCachedDriftAngles, childPath(resources, "cached_drift_angles"));
  if (o.section_cache_bytes < 1)
    throw ConfigError(childPath(resources, "section_cache_bytes") + ": must be an integer >= 1, got 0");
  // the "no rotation" variant reproduces published ASM curves; the consistent variant's residue is
  // taken in ship axes (DRIFT_METHODS.md)
  if (!o.asm_rotate_to_ship_axes && o.asm_variant != AsmVariant::kSeed)
    throw ConfigError(childPath(childPath(path, "formulation"), "asm_rotate_to_ship_axes") +
                      ": false (the no-rotation variant) needs asm_variant: seed");
  // the reciprocal first-order diffraction uses the cross-flow potentials phi1 (DRIFT_METHODS.md)
  if (o.drift_terms.first_order_diffraction && !o.drift_terms.free_surface_cross_flow)
    throw ConfigError(childPath(childPath(path, "formulation"), "drift_terms.first_order_diffraction") +
                      ": needs drift_terms.free_surface_cross_flow");
}

SeakeepingOptions parseModelOptions(const ConfigNode& tree, const std::string& path,
                                    const SeakeepingOptions& defaults) {
  SeakeepingOptions o = defaults;
  if (tree.isNull()) {
    validateModelOptions(o, path);
    return o;
  }
  requireMap(tree, path);
  tree.requireOnlyKeys({"formulation", "discretisation", "resources"}, path);
  if (const ConfigNode* node = group(tree, "formulation", path)) parseFormulation(*node, childPath(path, "formulation"), o);
  if (const ConfigNode* node = group(tree, "discretisation", path))
    parseDiscretisation(*node, childPath(path, "discretisation"), o);
  if (const ConfigNode* node = group(tree, "resources", path)) parseResources(*node, childPath(path, "resources"), o);
  validateModelOptions(o, path);
  return o;
}

SeakeepingOptions modelOptionsOfHullFile(const ConfigNode& root, const SeakeepingOptions& defaults) {
  const ConfigNode* model = root.isMap() ? root.find("model") : nullptr;
  SeakeepingOptions o = parseModelOptions(model ? *model : ConfigNode(), "model", defaults);
  const ConfigNode* legacy = deprecatedRollDampingNode(root);  // mass.roll_damping (deprecatedHullFileKeys)
  if (!legacy) return o;
  const ConfigNode* formulation = model && model->isMap() ? model->find("formulation") : nullptr;
  const ConfigNode* current = formulation && formulation->isMap() ? formulation->find("roll_damping") : nullptr;
  if (current && !current->isNull())
    throw ConfigError("model.formulation.roll_damping: also given as mass.roll_damping (deprecated); give it once, "
                      "under model.formulation.roll_damping");
  readRollDamping(*legacy, "mass.roll_damping", o.roll_damping);
  validateRollDampingOptions(o.roll_damping, "mass.roll_damping");
  return o;
}

std::string describeModelOptions(const SeakeepingOptions& o) {
  return describeResults(o) + ", resources.threads=" + std::to_string(o.threads) +
         ", resources.cached_drift_angles=" + std::to_string(o.cached_drift_angles) +
         ", resources.section_cache_bytes=" + std::to_string(o.section_cache_bytes);
}

std::string modelOptionsHash(const SeakeepingOptions& o) {
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : describeResults(o)) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace drift_seakeeping::core
