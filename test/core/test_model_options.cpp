// The model options schema (model_options.hpp, docs/reference/MODEL_OPTIONS.md): one parser, errors that
// name the field, nothing clamped, the same tree from a hull file's model block.
#include <gtest/gtest.h>

#include <string>

#include "drift_seakeeping/model_options.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_helpers.hpp"
#include "test_models.hpp"

namespace drift_seakeeping::core {
namespace {

using drift_seakeeping_test::errorOf;

SeakeepingOptions parse(const std::string& yaml) { return parseModelOptions(parseYamlString(yaml)); }

// The message of the ConfigError of parsing `yaml`, checked to start with `field`.
void expectErrorAt(const std::string& yaml, const std::string& field) {
  const std::string message = errorOf<ConfigError>([&] { parse(yaml); });
  EXPECT_EQ(message.rfind(field + ":", 0), 0u) << yaml << " -> '" << message << "'";
}

TEST(ModelOptions, NoTreeGivesTheCoreDefaults) {
  const SeakeepingOptions defaults;
  EXPECT_EQ(describeModelOptions(parseModelOptions(ConfigNode())), describeModelOptions(defaults));
  EXPECT_EQ(describeModelOptions(parse("{}")), describeModelOptions(defaults));
  EXPECT_EQ(describeModelOptions(parse("{formulation: {}, discretisation: {}, resources: {}}")),
            describeModelOptions(defaults));
}

TEST(ModelOptions, ReadsEveryGroup) {
  const SeakeepingOptions o = parse(
      "formulation: {diffraction: equivalent_depth, longitudinal_froude_krylov: false,"
      " asm_rotate_to_ship_axes: false, asm_lateral_speed_squared_added_mass: true,"
      " asm_lateral_speed_squared_damping: true, asm_variant: seed, drift_correction_solution: perturbation,"
      " drift_terms: {lateral_tuck_form: false}}\n"
      "discretisation: {strips: 40, panels: 32, frequency_step: 0,"
      " free_surface_quadrature: {first_step: 0.02, growth: 1.5, extent: 6},"
      " asm_drift_lattice: {enabled: true, step: 0.035}}\n"
      "resources: {threads: 3, cached_drift_angles: 8, section_cache_bytes: 1000000}\n");
  EXPECT_EQ(o.diffraction, DiffractionModel::kEquivalentDepth);
  EXPECT_FALSE(o.longitudinal_froude_krylov);
  EXPECT_FALSE(o.asm_rotate_to_ship_axes);
  EXPECT_TRUE(o.asm_lateral_speed_squared_added_mass);
  EXPECT_TRUE(o.asm_lateral_speed_squared_damping);
  EXPECT_EQ(o.asm_variant, AsmVariant::kSeed);
  EXPECT_EQ(o.drift_correction_solution, DriftCorrectionSolution::kPerturbation);
  EXPECT_EQ(parse("formulation: {asm_variant: consistent}").asm_variant, AsmVariant::kConsistent);
  EXPECT_EQ(parse("formulation: {drift_correction_solution: coupled}").drift_correction_solution,
            DriftCorrectionSolution::kCoupled);
  EXPECT_FALSE(o.drift_terms.lateral_tuck_form);
  EXPECT_TRUE(o.drift_terms.free_surface_cross_flow);  // not given: the default
  EXPECT_EQ(o.strip_count, 40);
  EXPECT_EQ(o.section.panels.panels, 32);
  EXPECT_EQ(o.frequency_step, 0.0);
  EXPECT_EQ(o.drift_terms.quadrature.first_step, 0.02);
  EXPECT_EQ(o.drift_terms.quadrature.growth, 1.5);
  EXPECT_EQ(o.drift_terms.quadrature.extent, 6.0);
  EXPECT_TRUE(o.drift_lattice.enabled);
  EXPECT_EQ(o.drift_lattice.step, 0.035);
  EXPECT_EQ(o.threads, 3);
  EXPECT_EQ(o.cached_drift_angles, 8);
  EXPECT_EQ(o.section_cache_bytes, 1000000u);
  EXPECT_LT(parse("discretisation: {frequency_step: auto}").frequency_step, 0.0);
}

TEST(ModelOptions, ErrorsNameTheFieldAndNothingIsClamped) {
  expectErrorAt("discretisation: {strips: 2}", "model.discretisation.strips");
  expectErrorAt("discretisation: {strips: 401}", "model.discretisation.strips");
  expectErrorAt("discretisation: {strips: 30.5}", "model.discretisation.strips");
  expectErrorAt("discretisation: {panels: 7}", "model.discretisation.panels");
  expectErrorAt("discretisation: {frequency_step: -0.1}", "model.discretisation.frequency_step");
  expectErrorAt("discretisation: {frequency_step: fast}", "model.discretisation.frequency_step");
  expectErrorAt("discretisation: {free_surface_quadrature: {growth: 0.5}}",
                "model.discretisation.free_surface_quadrature.growth");
  expectErrorAt("discretisation: {asm_drift_lattice: {step: 0.5}}", "model.discretisation.asm_drift_lattice.step");
  expectErrorAt("discretisation: {asm_drift_lattice: {step: 0.0001}}", "model.discretisation.asm_drift_lattice.step");
  expectErrorAt("discretisation: {asm_drift_lattice: {enabled: 3}}", "model.discretisation.asm_drift_lattice.enabled");
  expectErrorAt("discretisation: {asm_drift_lattice: {range: 0.1}}", "model.discretisation.asm_drift_lattice.range");
  expectErrorAt("resources: {threads: 0}", "model.resources.threads");
  expectErrorAt("resources: {threads: 65}", "model.resources.threads");  // refused, not clamped to 64
  expectErrorAt("resources: {cached_drift_angles: 0}", "model.resources.cached_drift_angles");
  expectErrorAt("formulation: {diffraction: panel}", "model.formulation.diffraction");
  expectErrorAt("formulation: {asm_variant: dissertation}", "model.formulation.asm_variant");
  expectErrorAt("formulation: {asm_rotate_to_ship_axes: false}", "model.formulation.asm_rotate_to_ship_axes");
  expectErrorAt("formulation: {drift_correction_solution: exact}", "model.formulation.drift_correction_solution");
  expectErrorAt("formulation: {longitudinal_froude_krylov: 3}", "model.formulation.longitudinal_froude_krylov");
  expectErrorAt("formulation: {drift_terms: {free_surface_cross_flow: false}}",
                "model.formulation.drift_terms.first_order_diffraction");
  expectErrorAt("formulation: {rotate: false}", "model.formulation.rotate");  // unknown key
  expectErrorAt("threads: 2", "model.threads");                         // not in a group
  const std::string message =
      errorOf<ConfigError>([] { parseModelOptions(parseYamlString("resources: {threads: 0}"), "~model"); });
  EXPECT_EQ(message.rfind("~model.resources.threads:", 0), 0u) << message;
}

TEST(ModelOptions, HullFileModelBlock) {
  const ConfigNode root = loadYamlFile(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  // the S-175's block sets only its roll damping (Ikeda, the bilge keels are in hull.bilge_keels)
  SeakeepingOptions ikeda;
  ikeda.roll_damping.model = RollDampingModel::kIkeda;
  EXPECT_EQ(describeModelOptions(modelOptionsOfHullFile(root)), describeModelOptions(ikeda));
  ConfigNode with_model = root;
  with_model.set("model", parseYamlString("discretisation: {strips: 20}"));
  EXPECT_EQ(modelOptionsOfHullFile(with_model).strip_count, 20);
  EXPECT_EQ(modelOptionsOfHullFile(with_model).roll_damping.model, RollDampingModel::kFractionOfCritical);
  // the hull parser leaves the block to parseModelOptions
  drift_seakeeping_test::expectSameHull(parseHullDescription(with_model), parseHullDescription(root));
}

TEST(ModelOptions, SectionFlow) {
  EXPECT_EQ(SeakeepingOptions().section_flow, SectionFlow::kStrip2d);
  EXPECT_EQ(parse("formulation: {section_flow: unified}").section_flow, SectionFlow::kUnified);
  EXPECT_EQ(parse("formulation: {section_flow: strip_2d}").section_flow, SectionFlow::kStrip2d);
  expectErrorAt("formulation: {section_flow: 3d}", "model.formulation.section_flow");
  const std::string described = describeModelOptions(parse("formulation: {section_flow: unified}"));
  EXPECT_NE(described.find("formulation.section_flow=unified"), std::string::npos) << described;
  EXPECT_NE(modelOptionsHash(parse("formulation: {section_flow: unified}")), modelOptionsHash(SeakeepingOptions()));
}

TEST(ModelOptions, Surge) {
  EXPECT_EQ(SeakeepingOptions().surge, SurgeMode::kNone);
  EXPECT_EQ(parse("formulation: {surge: slender_body}").surge, SurgeMode::kSlenderBody);
  EXPECT_EQ(parse("formulation: {surge: none}").surge, SurgeMode::kNone);
  expectErrorAt("formulation: {surge: yes}", "model.formulation.surge");
  const std::string described = describeModelOptions(parse("formulation: {surge: slender_body}"));
  EXPECT_NE(described.find("formulation.surge=slender_body"), std::string::npos) << described;
  EXPECT_NE(modelOptionsHash(parse("formulation: {surge: slender_body}")), modelOptionsHash(SeakeepingOptions()));
}

TEST(ModelOptions, WaveDamping) {
  EXPECT_EQ(SeakeepingOptions().wave_damping, WaveDamping::kStrip);
  EXPECT_EQ(parse("formulation: {wave_damping: energy_relation}").wave_damping, WaveDamping::kEnergyRelation);
  EXPECT_EQ(parse("formulation: {wave_damping: strip}").wave_damping, WaveDamping::kStrip);
  expectErrorAt("formulation: {wave_damping: newman}", "model.formulation.wave_damping");
  const std::string described = describeModelOptions(parse("formulation: {wave_damping: energy_relation}"));
  EXPECT_NE(described.find("formulation.wave_damping=energy_relation"), std::string::npos) << described;
  EXPECT_NE(modelOptionsHash(parse("formulation: {wave_damping: energy_relation}")), modelOptionsHash(SeakeepingOptions()));
}

TEST(ModelOptions, RollDampingGroup) {
  const SeakeepingOptions o = parse(
      "formulation: {roll_damping: {model: ikeda, linearization_wave_amplitude: 0.5, roll_amplitude: 0.1}}");
  EXPECT_EQ(o.roll_damping.model, RollDampingModel::kIkeda);
  EXPECT_EQ(o.roll_damping.linearization_wave_amplitude, 0.5);
  EXPECT_EQ(o.roll_damping.roll_amplitude, 0.1);
  EXPECT_EQ(o.roll_damping.fraction_of_critical, 0.05);  // not given: the default
  EXPECT_EQ(parse("formulation: {roll_damping: {model: none}}").roll_damping.model, RollDampingModel::kNone);
  EXPECT_EQ(SeakeepingOptions().roll_damping.model, RollDampingModel::kFractionOfCritical);
  expectErrorAt("formulation: {roll_damping: {model: ikedaa}}", "model.formulation.roll_damping.model");
  expectErrorAt("formulation: {roll_damping: {fraction_of_critical: 1.0}}",
                "model.formulation.roll_damping.fraction_of_critical");
  expectErrorAt("formulation: {roll_damping: {linearization_wave_amplitude: 0}}",
                "model.formulation.roll_damping.linearization_wave_amplitude");
  expectErrorAt("formulation: {roll_damping: {roll_amplitude: 2.0}}", "model.formulation.roll_damping.roll_amplitude");
  expectErrorAt("formulation: {roll_damping: {bilge_keels: {width: 1}}}", "model.formulation.roll_damping.bilge_keels");
  // options built in code are checked by the model too
  SeakeepingOptions bad = drift_seakeeping_test::s175Options();
  bad.roll_damping.fraction_of_critical = -0.1;
  const std::string message = errorOf([&] { SeakeepingModel m(drift_seakeeping_test::s175Description(), bad); });
  EXPECT_EQ(message.rfind("roll_damping.fraction_of_critical:", 0), 0u) << message;
}

// The layout before 22 Dec 2026, mass.roll_damping with its bilge keels, is still read: the
// model fields become formulation.roll_damping, the keels hull.bilge_keels, with a deprecation
// note; given in both places it is an error naming both.
TEST(ModelOptions, DeprecatedMassRollDampingIsStillRead) {
  const ConfigNode current = loadYamlFile(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  const ConfigNode legacy = drift_seakeeping_test::inDeprecatedRollDampingLayout(current);
  EXPECT_EQ(describeModelOptions(modelOptionsOfHullFile(legacy)), describeModelOptions(modelOptionsOfHullFile(current)));
  drift_seakeeping_test::expectSameHull(parseHullDescription(legacy), parseHullDescription(current));
  ASSERT_EQ(deprecatedHullFileKeys(legacy).size(), 1u);
  EXPECT_EQ(deprecatedHullFileKeys(legacy)[0].rfind("mass.roll_damping: deprecated", 0), 0u);
  EXPECT_TRUE(deprecatedHullFileKeys(current).empty());
  // the same numbers
  ShipCondition beam;
  beam.speed = 5.0;
  beam.wave_heading = 0.5 * kPi;
  const MotionSet a = SeakeepingModel(parseHullDescription(legacy), modelOptionsOfHullFile(legacy))
                          .motions(StripMethod::kStrip, beam, {0.4, 0.45});
  const MotionSet b = drift_seakeeping_test::s175().motions(StripMethod::kStrip, beam, {0.4, 0.45});
  for (size_t i = 0; i < a.frequencies.size(); ++i)
    EXPECT_EQ(a.frequencies[i].amplitude, b.frequencies[i].amplitude) << a.frequencies[i].omega;
  // both places: an error naming both
  ConfigNode both_models = legacy;
  both_models.set("model", parseYamlString("formulation: {roll_damping: {model: none}}"));
  const std::string models = errorOf<ConfigError>([&] { modelOptionsOfHullFile(both_models); });
  EXPECT_EQ(models.rfind("model.formulation.roll_damping: also given as mass.roll_damping", 0), 0u) << models;
  ConfigNode both_keels = legacy;
  ConfigNode keeled_hull = *legacy.find("hull");
  keeled_hull.set("bilge_keels", *current.find("hull")->find("bilge_keels"));
  both_keels.set("hull", keeled_hull);
  const std::string keels = errorOf<ConfigError>([&] { parseHullDescription(both_keels); });
  EXPECT_EQ(keels.rfind("hull.bilge_keels: also given as mass.roll_damping.bilge_keels", 0), 0u) << keels;
}

TEST(ModelOptions, HashChangesWithTheNumbersNotWithTheResources) {
  SeakeepingOptions a, b;
  b.threads = 7;
  b.section_cache_bytes = 1u << 20;
  EXPECT_EQ(modelOptionsHash(a), modelOptionsHash(b));
  EXPECT_EQ(modelOptionsHash(a).size(), 16u);
  b.strip_count = 31;
  EXPECT_NE(modelOptionsHash(a), modelOptionsHash(b));
  SeakeepingOptions c;
  c.diffraction = DiffractionModel::kEquivalentDepth;
  EXPECT_NE(modelOptionsHash(a), modelOptionsHash(c));
  SeakeepingOptions lattice;  // interpolated drift angles: other numbers
  lattice.drift_lattice.enabled = true;
  EXPECT_NE(modelOptionsHash(a), modelOptionsHash(lattice));
  SeakeepingOptions ikeda;  // the roll-damping model is part of the formulation
  ikeda.roll_damping.model = RollDampingModel::kIkeda;
  EXPECT_NE(modelOptionsHash(a), modelOptionsHash(ikeda));
  SeakeepingOptions seed, perturbation;  // the drift methods' variants give other numbers
  seed.asm_variant = AsmVariant::kSeed;
  perturbation.drift_correction_solution = DriftCorrectionSolution::kPerturbation;
  EXPECT_NE(modelOptionsHash(a), modelOptionsHash(seed));
  EXPECT_NE(modelOptionsHash(a), modelOptionsHash(perturbation));
}

TEST(ModelOptions, ResultsRecordTheOptionsAndTheModelRefusesARollAxis) {
  SeakeepingModel& model = drift_seakeeping_test::s175();
  ShipCondition condition;
  condition.speed = 5.0;
  const MotionSet motions = model.motions(StripMethod::kStrip, condition, {0.5});
  EXPECT_EQ(motions.method, StripMethod::kStrip);
  EXPECT_EQ(motions.model_options, modelOptionsHash(model.options()));
  EXPECT_EQ(model.coefficients(StripMethod::kStrip, condition, {0.5}).model_options, model.optionsHash());
  SeakeepingOptions options;
  options.section.roll_axis = Eigen::Vector2d(0.0, 1.0);  // derived by the model: never silently overwritten
  const std::string message =
      errorOf([&] { SeakeepingModel refused(drift_seakeeping_test::s175Description(), options); });
  EXPECT_EQ(message.rfind("section.roll_axis:", 0), 0u) << message;
}

}  // namespace
}  // namespace drift_seakeeping::core
