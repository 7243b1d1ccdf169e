// Hull description: parsing of the YAML/config tree, validation messages, the shipped config files
// and the YAML scalar conversion.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <string>

#include "drift_seakeeping/hull.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/model_options.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_data.hpp"
#include "test_helpers.hpp"

namespace ds = drift_seakeeping::core;

namespace {

const std::string kConfigDir = DS_CONFIG_DIR;

// A small valid description: three stations of a U-shaped hull, 20 m long, 2 m draft.
std::string smallHullYaml(const std::string& sections, const std::string& mass_extra = "",
                          const std::string& hull_extra = "") {
  return "hull:\n"
         "  name: test hull\n"
         "  length_between_perpendiculars: 20.0\n"
         "  draft: 2.0\n" +
         hull_extra + sections +
         "mass:\n"
         "  lcg: 10.0\n"
         "  kg: 2.0\n"
         "  radii_of_gyration: {roll: 1.4, pitch: 5.0, yaw: 5.0}\n" +
         mass_extra;
}

const std::string kThreeSections =
    "  sections:\n"
    "    - {x: 0.0, y: [0.0, 1.0, 2.0], z: [1.0, 2.0, 3.0]}\n"
    "    - {x: 10.0, y: [0.0, 3.0, 3.5, 4.0], z: [0.0, 0.0, 2.0, 3.0]}\n"
    "    - {x: 20.0, y: [0.0, 1.0, 1.5], z: [0.0, 2.0, 3.0]}\n";

ds::HullDescription parse(const std::string& yaml) { return ds::parseHullDescription(ds::parseYamlString(yaml)); }

// The consistency warnings a user sees: the model's, computed once on its hull.
std::vector<std::string> warningsOf(const ds::HullDescription& d) { return ds::SeakeepingModel(d).warnings(); }

using drift_seakeeping_test::errorOf;

// The message of the ConfigError thrown by parsing `yaml` ("" when nothing is thrown).
// The first error of a hull file as the CLI and the node read it: the description, then the
// model options of the same tree (model block and a deprecated mass.roll_damping).
std::string parseError(const std::string& yaml) {
  return errorOf<ds::ConfigError>([&] {
    parse(yaml);
    ds::modelOptionsOfHullFile(ds::parseYamlString(yaml));
  });
}

bool startsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

// `text` with the first occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test setup: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

// The S-175 sections of the shared data file, by station.
std::map<double, std::pair<std::vector<double>, std::vector<double>>> sharedS175Sections() {
  const auto table = drift_seakeeping_test::readCsv(drift_seakeeping_test::dataPath("s175_offsets.csv"));
  std::map<double, std::pair<std::vector<double>, std::vector<double>>> sections;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    auto& section = sections[table.number(r, "x_from_AP_m")];
    section.first.push_back(table.number(r, "y_halfbreadth_m"));
    section.second.push_back(table.number(r, "z_above_base_m"));
  }
  return sections;
}

}  // namespace

// config/s175.yaml must hold exactly the sections of the shared S-175 data file (the generator
// script copies them; an independent reader of the CSV checks every number).
TEST(HullDescription, S175ConfigHoldsTheSharedOffsets) {
  const ds::HullDescription d = ds::loadHullDescription(kConfigDir + "/s175.yaml");
  const auto shared = sharedS175Sections();
  EXPECT_EQ(d.hull.name, "S-175");
  EXPECT_DOUBLE_EQ(d.hull.length_between_perpendiculars, 175.0);
  EXPECT_DOUBLE_EQ(d.hull.draft, 9.5);
  ASSERT_EQ(d.hull.sections.size(), 24u);
  ASSERT_EQ(shared.size(), 24u);
  size_t i = 0;
  for (const auto& entry : shared) {
    const ds::HullSection& section = d.hull.sections[i++];
    EXPECT_DOUBLE_EQ(section.x, entry.first);
    ASSERT_EQ(section.y.size(), entry.second.first.size()) << "station x = " << entry.first;
    for (size_t k = 0; k < section.y.size(); ++k) {
      EXPECT_DOUBLE_EQ(section.y[k], entry.second.first[k]) << "x = " << entry.first << ", point " << k;
      EXPECT_DOUBLE_EQ(section.z[k], entry.second.second[k]) << "x = " << entry.first << ", point " << k;
    }
  }
}

// Mass, roll damping and bilge keels of config/s175.yaml: s175_particulars.md, section A.
TEST(HullDescription, S175ConfigMassAndRollDamping) {
  const ds::HullDescription d = ds::loadHullDescription(kConfigDir + "/s175.yaml");
  const ds::SeakeepingOptions options = ds::loadModelOptions(kConfigDir + "/s175.yaml");
  EXPECT_TRUE(d.mass.displacement_given);
  EXPECT_DOUBLE_EQ(d.mass.displacement_mass, 24609.6e3);
  EXPECT_DOUBLE_EQ(d.mass.lcg, 84.95);
  EXPECT_DOUBLE_EQ(d.mass.kg, 9.55);
  EXPECT_DOUBLE_EQ(d.mass.radius_roll, 8.331);
  EXPECT_DOUBLE_EQ(d.mass.radius_pitch, 42.0);
  EXPECT_DOUBLE_EQ(d.mass.radius_yaw, 42.0);
  EXPECT_EQ(options.roll_damping.model, ds::RollDampingModel::kIkeda);
  EXPECT_DOUBLE_EQ(options.roll_damping.linearization_wave_amplitude, 1.0);
  EXPECT_DOUBLE_EQ(d.hull.bilge_keels.width, 0.35);
  ASSERT_EQ(d.hull.bilge_keels.stations.size(), 7u);
  EXPECT_DOUBLE_EQ(d.hull.bilge_keels.stations.front().x, 61.25);
  EXPECT_DOUBLE_EQ(d.hull.bilge_keels.stations.front().y, 10.14);
  EXPECT_DOUBLE_EQ(d.hull.bilge_keels.stations.back().x, 113.75);
  EXPECT_DOUBLE_EQ(d.hull.bilge_keels.stations.back().z, 1.10);
  EXPECT_TRUE(ds::deprecatedHullFileKeys(ds::loadYamlFile(kConfigDir + "/s175.yaml")).empty());
  EXPECT_DOUBLE_EQ(d.water.density, 1025.0);
  EXPECT_DOUBLE_EQ(d.water.kinematic_viscosity, 1.19e-6);
  // consistent with the hull (mass within 1 % of rho V, LCG within 1 % Lpp of the LCB, bilge keels
  // on the hull surface), so no warnings
  const std::vector<std::string> warnings = warningsOf(d);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
}

TEST(HullDescription, ShippedWigleyAndBoxConfigsParseWithoutWarnings) {
  for (const char* name : {"wigley_i.yaml", "wigley_iii.yaml", "box_barge.yaml"}) {
    const ds::HullDescription d = ds::loadHullDescription(kConfigDir + "/" + name);
    EXPECT_FALSE(d.mass.displacement_given) << name;
    const std::vector<std::string> warnings = warningsOf(d);
    EXPECT_TRUE(warnings.empty()) << name << ": " << warnings.front();
  }
  const ds::HullDescription wigley = ds::loadHullDescription(kConfigDir + "/wigley_i.yaml");
  EXPECT_DOUBLE_EQ(wigley.water.density, 1000.0);
  EXPECT_DOUBLE_EQ(wigley.mass.radius_pitch, 0.75);  // k_yy = 0.25 L (Journee 1992)
  EXPECT_EQ(wigley.hull.sections.size(), 41u);
}

// Without a displacement the mass is rho times the computed volume: exact for the box barge,
// 1025 kg/m3 x 100 m x 20 m x 5 m.
TEST(HullDescription, MissingDisplacementIsRhoTimesVolume) {
  const ds::HullDescription d = ds::loadHullDescription(kConfigDir + "/box_barge.yaml");
  EXPECT_NEAR(d.mass.displacement_mass, 1025.0 * 100.0 * 20.0 * 5.0, 1e-6);
}

TEST(HullDescription, IntegersAndFloatsAreEquivalent) {
  const std::string with_floats =
      "hull: {name: b, length_between_perpendiculars: 100.0, draft: 5.0, sections: "
      "[{x: 0.0, y: [0.0, 10.0, 10.0], z: [0.0, 0.0, 10.0]}, {x: 100.0, y: [0.0, 10.0, 10.0], z: [0.0, 0.0, 10.0]}]}\n"
      "mass: {displacement: 10250000.0, lcg: 50.0, kg: 5.0, radii_of_gyration: {roll: 7.0, pitch: 25.0, yaw: 25.0}}\n"
      "water: {density: 1025.0, gravity: 9.81}\n";
  const std::string with_integers =
      "hull: {name: b, length_between_perpendiculars: 100, draft: 5, sections: "
      "[{x: 0, y: [0, 10, 10], z: [0, 0, 10]}, {x: 100, y: [0, 10, 10], z: [0, 0, 10]}]}\n"
      "mass: {displacement: 10250000, lcg: 50, kg: 5, radii_of_gyration: {roll: 7, pitch: 25, yaw: 25}}\n"
      "water: {density: 1025, gravity: 9.81}\n";
  drift_seakeeping_test::expectSameHull(parse(with_floats), parse(with_integers));
}

// The offsets-table form converts into the same section list; nulls mark points below a
// station's lowest point (here the stern overhang of station 0).
TEST(HullDescription, OffsetsTableEqualsSectionList) {
  const std::string table =
      "  offsets_table:\n"
      "    stations_x: [0, 10, 20]\n"
      "    waterlines_z: [0.0, 1.0, 2.0, 3.0]\n"
      "    half_breadths:\n"
      "      - [~, 0.0, 1.0, 2.0]\n"
      "      - [0.0, 3.0, 3.5, 4.0]\n"
      "      - [0.0, 0.5, 1.0, 1.5]\n";
  const std::string list =
      "  sections:\n"
      "    - {x: 0, y: [0.0, 1.0, 2.0], z: [1.0, 2.0, 3.0]}\n"
      "    - {x: 10, y: [0.0, 3.0, 3.5, 4.0], z: [0.0, 1.0, 2.0, 3.0]}\n"
      "    - {x: 20, y: [0.0, 0.5, 1.0, 1.5], z: [0.0, 1.0, 2.0, 3.0]}\n";
  const ds::HullDescription a = parse(smallHullYaml(table)), b = parse(smallHullYaml(list));
  ASSERT_EQ(a.hull.sections.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.hull.sections[i].x, b.hull.sections[i].x);
    EXPECT_EQ(a.hull.sections[i].y, b.hull.sections[i].y);
    EXPECT_EQ(a.hull.sections[i].z, b.hull.sections[i].z);
  }
  EXPECT_EQ(a.mass.displacement_mass, b.mass.displacement_mass);  // rho V of identical hulls
}

// The bilge keels are part of the hull (hull.bilge_keels); the roll-damping model is a model
// option (model.formulation.roll_damping, test_model_options).
TEST(HullDescription, BilgeKeelsBlock) {
  const ds::HullDescription d = parse(smallHullYaml(
      kThreeSections, "", "  bilge_keels: {width: 0.2, stations: [{x: 8, y: 3.0, z: 0.0}, {x: 12, y: 3.0, z: 0.0}]}\n"));
  EXPECT_DOUBLE_EQ(d.hull.bilge_keels.width, 0.2);
  ASSERT_EQ(d.hull.bilge_keels.stations.size(), 2u);
  EXPECT_DOUBLE_EQ(d.hull.bilge_keels.stations[1].x, 12.0);
  // defaults: no bilge keels; water defaults with the sea-water viscosity
  const ds::HullDescription defaults = parse(smallHullYaml(kThreeSections));
  EXPECT_TRUE(defaults.hull.bilge_keels.stations.empty());
  EXPECT_DOUBLE_EQ(defaults.water.density, 1025.0);
  EXPECT_DOUBLE_EQ(defaults.water.kinematic_viscosity, 1.19e-6);
}

// Every error names the field (path first) and, for section data, the station.
TEST(HullDescription, ErrorsNameTheFieldAndStation) {
  struct Case {
    std::string yaml, expected;  // expected: the start of the message
  };
  const std::string two_sections =
      "  sections:\n"
      "    - {x: 0.0, y: [0.0, 1.0, 2.0], z: [0.0, 1.0, 3.0]}\n"
      "    - {x: 10.0, y: [0.0, 1.0, 2.0], z: [0.0, 1.0, 3.0]}\n";
  const std::string base = smallHullYaml(two_sections);
  auto sectionsYaml = [](const std::string& sections) { return smallHullYaml("  sections:\n" + sections); };
  auto tableYaml = [](const std::string& table) { return smallHullYaml("  offsets_table:\n" + table); };
  const std::string first = "    - {x: 0, y: [0, 1, 2], z: [0, 1, 3]}\n";
  const std::string last = "    - {x: 10, y: [0, 1, 2], z: [0, 1, 3]}\n";
  const std::vector<Case> cases = {
      {sectionsYaml(first + "    - {x: 10.0, y: [0, 1, 2, 3], z: [0, 3.0, 2.0, 4]}\n"),
       "hull.sections[1].z: values must not decrease (z[2] = 2.0 < z[1] = 3.0) at station x = 10.0 m"},
      {sectionsYaml(first + "    - {x: 10, y: [0, -0.5, 2], z: [0, 1, 3]}\n"),
       "hull.sections[1].y[1]: half-breadth must be >= 0 m, got -0.5 (station x = 10.0 m)"},
      {sectionsYaml(first), "hull.sections: at least two sections are needed, got 1"},
      {replaced(base, "draft: 2.0", "draft: 12.0"),
       "hull.draft: 12.0 m is above the highest point of the sections (z = 3.0 m)"},
      {sectionsYaml(first + "    - {x: 10, y: [0, 1, 2], z: [0, 1]}\n"),
       "hull.sections[1]: y has 3 values but z has 2 (station x = 10.0 m)"},
      {sectionsYaml("    - {x: 10, y: [0, 1, 2], z: [0, 1, 3]}\n    - {x: 5, y: [0, 1, 2], z: [0, 1, 3]}\n"),
       "hull.sections[1].x: stations must be in increasing order of x"},
      {sectionsYaml(first + "    - {x: 10, y: [0, 1, 2], z: [0, 1, 1.5]}\n"),
       "hull.sections[1].z: the section ends at z = 1.5 m, below the draft 2.0 m (station x = 10.0 m)"},
      {sectionsYaml(first + "    - {x: 5, y: [0, 2], z: [2.5, 3]}\n" + last),
       "hull.sections[1]: lies wholly above the draft 2.0 m (lowest point z = 2.5 m) between wetted sections (station "
       "x "
       "= 5.0 m)"},
      {sectionsYaml(first + "    - {x: 5, y: [0, 2, 0, 1], z: [0, 0.5, 1, 3]}\n" + last),
       "hull.sections[1].y: the half-breadth returns to 0 at z = 1.0 m above a wider part (station x = 5.0 m)"},
      {sectionsYaml(first + "    - {x: 10, y: [0, 2, 1, 2], z: [0, 0, 0, 3]}\n"),
       "hull.sections[1].y[2]: the horizontal run at z = 0.0 m turns back (y 2.0 -> 1.0 m after the contour ran the "
       "other way), folding the section onto itself (station x = 10.0 m)"},
      // a run that turns back on the face before it: a fin of zero thickness at (8, 1)
      {sectionsYaml(first + "    - {x: 10, y: [0, 8, 3, 12, 12.7], z: [0, 1, 1, 5, 11]}\n"),
       "hull.sections[1].y[2]: the horizontal run at z = 1.0 m turns back (y 8.0 -> 3.0 m after the contour ran the "
       "other way), folding the section onto itself (station x = 10.0 m)"},
      {smallHullYaml(two_sections, "", "  draught: 2.0\n"), "hull.draught: unknown field (allowed: name, "},
      {base + "wind: {speed: 3}\n", "wind: unknown field (allowed: hull, mass, water, points, criteria, operability, model)"},
      {replaced(base, "draft: 2.0", "draft: deep"), "hull.draft: expected a number, got a string"},
      {replaced(base, "  lcg: 10.0\n", ""), "mass.lcg: missing"},
      {smallHullYaml(two_sections, "  displacement: -1\n"), "mass.displacement: must be > 0 kg, got -1.0"},
      {replaced(base, "roll: 1.4", "roll: 0"), "mass.radii_of_gyration.roll: must be > 0 m, got 0.0"},
      {replaced(base, "pitch: 5.0", "pitch: 50"),
       "mass.radii_of_gyration.pitch: 50.0 m is impossible: larger than the hull length (10.0 m)"},
      {replaced(base, "kg: 2.0", "kg: -1"), "mass.kg: must be > 0 m above the base line, got -1.0"},
      {replaced(base, "kg: 2.0", "kg: 10"), "mass.kg: 10.0 m is impossible: more than 3 times the hull depth (3.0 m)"},
      {replaced(base, "lcg: 10.0", "lcg: 12.5"),
       "mass.lcg: 12.5 m is outside the hull (sections from x = 0.0 to 10.0 m from the AP)"},
      {smallHullYaml(two_sections, "", "  bilge_keels: {width: 0.3, stations: [{x: 2, y: 1, z: 0.5}, {x: 6, y: 1, z: 2.5}]}\n"),
       "hull.bilge_keels.stations[1].z: 2.5 m is not below the draft 2.0 m"},
      {smallHullYaml(two_sections, "", "  bilge_keels: {width: 0.3, stations: [{x: 2, y: 1, z: 0.5}]}\n"),
       "hull.bilge_keels.stations: at least two stations are needed, got 1"},
      {smallHullYaml(two_sections) + "model: {formulation: {roll_damping: {model: ikedaa}}}\n",
       "model.formulation.roll_damping.model: unknown model 'ikedaa' (allowed: ikeda, fraction_of_critical, none)"},
      {smallHullYaml(two_sections) + "model: {formulation: {roll_damping: {bilge_keels: {width: 1}}}}\n",
       "model.formulation.roll_damping.bilge_keels: unknown field (allowed: model, fraction_of_critical, "},
      // the deprecated mass.roll_damping: still read, errors under its own names
      {smallHullYaml(two_sections, "  roll_damping: {model: ikedaa}\n"),
       "mass.roll_damping.model: unknown model 'ikedaa' (allowed: ikeda, fraction_of_critical, none)"},
      {smallHullYaml(two_sections, "  roll_damping: {fraction_of_critical: 1.5}\n"),
       "mass.roll_damping.fraction_of_critical: must be in [0, 1), got 1.5"},
      {smallHullYaml(
           two_sections,
           "  roll_damping: {bilge_keels: {width: 0.3, stations: [{x: 2, y: 1, z: 0.5}, {x: 6, y: 1, z: 2.5}]}}\n"),
       "mass.roll_damping.bilge_keels.stations[1].z: 2.5 m is not below the draft 2.0 m"},
      {smallHullYaml(
           two_sections,
           "  roll_damping: {bilge_keels: {width: 0, stations: [{x: 2, y: 1, z: 0.5}, {x: 6, y: 1, z: 0.5}]}}\n"),
       "mass.roll_damping.bilge_keels.width: must be > 0 m when stations are given"},
      {smallHullYaml(two_sections, "",
                     "  offsets_table: {stations_x: [0, 1], waterlines_z: [0, 3], half_breadths: [[0, 1], [0, 1]]}\n"),
       "hull: give either sections or offsets_table, not both"},
      {smallHullYaml(""), "hull.sections: missing (or give hull.offsets_table)"},
      {tableYaml("    stations_x: [0, 10]\n    waterlines_z: [0, 1, 2, 3]\n    half_breadths: [[0, 1, 2, 3], [0, 1, ~, "
                 "3]]\n"),
       "hull.offsets_table.half_breadths[1][2]: null (~) is only allowed below the lowest point of a station (station "
       "x = "
       "10.0 m, waterline z = 2.0 m)"},
      {tableYaml(
           "    stations_x: [0, 10]\n    waterlines_z: [0, 1, 2, 3]\n    half_breadths: [[0, 1, 2, 3], [0, 1, 3]]\n"),
       "hull.offsets_table.half_breadths[1]: has 3 half-breadths but waterlines_z has 4 (station x = 10.0 m)"},
      {tableYaml("    stations_x: [0, 10]\n    waterlines_z: [0, 1, 2, 3]\n    half_breadths: [[0, 1, 2, 3], [0, 1, "
                 "-2, 3]]\n"),
       "hull.offsets_table.half_breadths[1][2]: half-breadth must be >= 0 m, got -2.0 (station x = 10.0 m, waterline z "
       "= "
       "2.0 m)"},
      {tableYaml("    stations_x: [0, 10, 10]\n    waterlines_z: [0, 1, 2, 3]\n"
                 "    half_breadths: [[0, 1, 2, 3], [0, 1, 2, 3], [0, 1, 2, 3]]\n"),
       "hull.offsets_table.stations_x: values must increase (stations_x[2] = 10.0 <= stations_x[1] = 10.0)"},
  };
  for (const Case& c : cases) {
    const std::string message = parseError(c.yaml);
    EXPECT_TRUE(startsWith(message, c.expected)) << "expected: " << c.expected << "\n     got: " << message;
  }
}

// A hull built in code gets the same messages as one read from a file.
TEST(HullDescription, CodeBuiltHullsAreValidatedWithTheSameMessages) {
  ds::HullGeometry hull;
  hull.name = "code";
  hull.length_between_perpendiculars = 20.0;
  hull.draft = 2.0;
  hull.sections = {{0.0, {0.0, 1.0, 2.0}, {0.0, 1.0, 3.0}}, {10.0, {0.0, 1.0, 2.0, 3.0}, {0.0, 3.0, 2.0, 4.0}}};
  EXPECT_EQ(errorOf<ds::ConfigError>([&] { ds::validateHullGeometry(hull); }),
            "hull.sections[1].z: values must not decrease (z[2] = 2.0 < z[1] = 3.0) at station x = 10.0 m");
  EXPECT_THROW(ds::Hull{hull}, ds::ConfigError);  // the Hull constructor validates too
  hull.sections[1] = {10.0, {0.0, 1.0, 2.0}, {0.0, 1.0, 3.0}};
  EXPECT_NO_THROW(ds::validateHullGeometry(hull));
  ds::MassProperties mass;
  mass.lcg = 5.0;
  mass.kg = 1.5;
  mass.radius_roll = 0.7;
  mass.radius_pitch = mass.radius_yaw = 2.5;
  const ds::HullDescription d = ds::completeHullDescription(hull, mass, ds::Water());
  // rho V of a prism of constant section, 10 m long: the wetted half-section (0,0)-(1,1)-(1.5,2)
  // closed along the centre plane has 0.5 + 1.25 = 1.75 m2 per side
  EXPECT_NEAR(d.mass.displacement_mass, 1025.0 * 2.0 * 1.75 * 10.0, 1e-6);
  mass.radius_pitch = -1.0;
  EXPECT_THROW(ds::completeHullDescription(hull, mass, ds::Water()), ds::ConfigError);
}

// Inconsistent mass properties are accepted with warnings naming the field.
TEST(HullDescription, InconsistentMassGivesWarnings) {
  // rho V of kThreeSections is about 1.6e5 kg: 1e5 kg is far off; LCG 4 m from the LCB (> 1 % of
  // Lpp); KG 6 m far above the metacentre (KM about 2.5 m)
  const std::string yaml = smallHullYaml(kThreeSections, "  displacement: 1.0e5\n");
  const ds::HullDescription d = parse(replaced(replaced(yaml, "lcg: 10.0", "lcg: 14.0"), "kg: 2.0", "kg: 6.0"));
  const std::vector<std::string> warnings = warningsOf(d);
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_TRUE(startsWith(warnings[0], "mass.displacement: ")) << warnings[0];
  EXPECT_TRUE(startsWith(warnings[1], "mass.lcg: ")) << warnings[1];
  EXPECT_TRUE(startsWith(warnings[2], "mass.kg: the transverse metacentric height")) << warnings[2];
  EXPECT_DOUBLE_EQ(d.mass.displacement_mass, 1.0e5);  // the given mass is kept
  // a bilge keel attached away from the hull surface
  const ds::HullDescription keel = parse(smallHullYaml(
      kThreeSections, "",
      "  bilge_keels: {width: 0.2, stations: [{x: 9, y: 1.0, z: 1.0}, {x: 10, y: 3.25, z: 1.0}]}\n"));
  std::vector<std::string> keel_warnings;
  for (const std::string& w : warningsOf(keel))
    if (startsWith(w, "hull.bilge_keels")) keel_warnings.push_back(w);
  ASSERT_EQ(keel_warnings.size(), 1u);
  EXPECT_TRUE(startsWith(keel_warnings[0], "hull.bilge_keels.stations[0]: the attachment point"))
      << keel_warnings[0];
}

// The field readers and checks shared with the ROS parameters (config_node.hpp).
TEST(ConfigHelpers, NumbersAreFiniteAndErrorsNameThePath) {
  const ds::ConfigNode map = ds::parseYamlString("a: 2\nnothing: ~\n");
  EXPECT_EQ(ds::numberAt(map, "a", "root"), 2.0);
  EXPECT_EQ(ds::numberOr(map, "nothing", "root", 7.0), 7.0);  // null counts as absent
  EXPECT_EQ(ds::numberOr(map, "b", "", 7.0), 7.0);
  EXPECT_EQ(errorOf<ds::ConfigError>([&] { ds::numberAt(map, "b", "root"); }), "root.b: missing");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(errorOf<ds::ConfigError>([&] { ds::requirePositive(inf, "speed", " m/s"); }),
            "speed: must be > 0 m/s, got inf");
  EXPECT_EQ(errorOf<ds::ConfigError>([&] { ds::requireNonNegative(-1.0, "time", " s"); }),
            "time: must be >= 0 s, got -1.0");
  EXPECT_EQ(errorOf<ds::ConfigError>([&] { ds::requireNonNegative(inf, "time", " s"); }),
            "time: must be >= 0 s, got inf");
  EXPECT_EQ(errorOf<ds::ConfigError>([&] { ds::requireNonNegative(0.0, "time", " s"); }), "");
  EXPECT_EQ(ds::numberText(26.25), "26.25");
  EXPECT_EQ(ds::numberText(1e-5), "1e-05");
}

TEST(YamlConfig, ScalarConversion) {
  const ds::ConfigNode root = ds::parseYamlString(
      "int: 12\nneg: -7\nfloat: 1.5\nexp: 24609.6e3\nyes: true\nno: False\ntext: S-175\nquoted: '12'\nnothing: ~\n"
      "empty:\nlist: [1, 2.5, ~]\nhex: 0x10\n");
  EXPECT_EQ(root.at("int", "").type(), ds::ConfigNode::Type::kInteger);
  EXPECT_EQ(root.at("neg", "").asNumber("neg"), -7.0);
  EXPECT_EQ(root.at("float", "").type(), ds::ConfigNode::Type::kDouble);
  EXPECT_DOUBLE_EQ(root.at("exp", "").asNumber("exp"), 24609.6e3);
  EXPECT_TRUE(root.at("yes", "").asBool("yes"));
  EXPECT_FALSE(root.at("no", "").asBool("no"));
  EXPECT_EQ(root.at("text", "").asString("text"), "S-175");
  EXPECT_EQ(root.at("quoted", "").type(), ds::ConfigNode::Type::kString);  // quoted numbers stay strings
  EXPECT_TRUE(root.at("nothing", "").isNull());
  EXPECT_TRUE(root.at("empty", "").isNull());
  const ds::ConfigNode& list = root.at("list", "");
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].type(), ds::ConfigNode::Type::kInteger);
  EXPECT_TRUE(list[2].isNull());
  EXPECT_EQ(root.at("hex", "").type(), ds::ConfigNode::Type::kString);  // only decimal numbers
  EXPECT_EQ(root.keys().front(), "int");                                // document order kept
}

TEST(YamlConfig, FileErrorsNameTheFile) {
  const std::string missing = "/nonexistent/dir/hull.yaml";
  const std::string missing_error = errorOf<ds::ConfigError>([&] { ds::loadYamlFile(missing); });
  EXPECT_TRUE(startsWith(missing_error, missing + ": cannot open")) << missing_error;
  const std::string bad = testing::TempDir() + "/bad_hull.yaml";
  std::ofstream(bad) << "hull:\n  name: x\n  draft: [1, 2\n";
  const std::string bad_error = errorOf<ds::ConfigError>([&] { ds::loadYamlFile(bad); });
  EXPECT_TRUE(startsWith(bad_error, bad + ":")) << bad_error;
  EXPECT_NE(bad_error.find("YAML syntax error"), std::string::npos) << bad_error;
  const std::string invalid = testing::TempDir() + "/invalid_hull.yaml";
  std::ofstream(invalid) << smallHullYaml("  sections:\n    - {x: 0, y: [0, 1, 2], z: [0, 1, 3]}\n");
  EXPECT_EQ(errorOf<ds::ConfigError>([&] { ds::loadHullDescription(invalid); }),
            invalid + ": hull.sections: at least two sections are needed, got 1");
}
