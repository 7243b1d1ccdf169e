// Helpers shared by the core tests (test/core) and the ROS tests (test/ros).
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "drift_seakeeping/hull_description.hpp"

namespace drift_seakeeping_test {

/// The message of the `Error` thrown by fn, or "" when fn throws nothing (other exceptions pass).
template <class Error = std::invalid_argument>
std::string errorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

/// The S-175 hull-file tree `current` (config/s175.yaml: hull.bilge_keels and
/// model.formulation.roll_damping: ikeda) rewritten in the deprecated layout before 22 Dec 2026:
/// no model block, the Ikeda model and the keels under mass.roll_damping.
inline drift_seakeeping::core::ConfigNode inDeprecatedRollDampingLayout(const drift_seakeeping::core::ConfigNode& current) {
  using drift_seakeeping::core::ConfigNode;
  ConfigNode legacy = current, hull = *current.find("hull"), mass = *current.find("mass");
  ConfigNode damping = ConfigNode::map();
  damping.set("model", ConfigNode::string("ikeda"));
  damping.set("linearization_wave_amplitude", ConfigNode::number(1.0));
  damping.set("bilge_keels", *hull.find("bilge_keels"));
  hull.set("bilge_keels", ConfigNode());
  mass.set("roll_damping", damping);
  legacy.set("hull", hull);
  legacy.set("mass", mass);
  legacy.set("model", ConfigNode());
  return legacy;
}

/// Expects two hull descriptions (e.g. from two front ends or two spellings) to be equal: name,
/// Lpp, draft, every section, mass, KG, roll radius, bilge-keel stations and water density.
inline void expectSameHull(const drift_seakeeping::core::HullDescription& a, const drift_seakeeping::core::HullDescription& b) {
  EXPECT_EQ(a.hull.name, b.hull.name);
  EXPECT_EQ(a.hull.length_between_perpendiculars, b.hull.length_between_perpendiculars);
  EXPECT_EQ(a.hull.draft, b.hull.draft);
  ASSERT_EQ(a.hull.sections.size(), b.hull.sections.size());
  for (size_t i = 0; i < a.hull.sections.size(); ++i) {
    EXPECT_EQ(a.hull.sections[i].x, b.hull.sections[i].x) << "section " << i;
    EXPECT_EQ(a.hull.sections[i].y, b.hull.sections[i].y) << "section " << i;
    EXPECT_EQ(a.hull.sections[i].z, b.hull.sections[i].z) << "section " << i;
  }
  EXPECT_EQ(a.mass.displacement_mass, b.mass.displacement_mass);
  EXPECT_EQ(a.mass.kg, b.mass.kg);
  EXPECT_EQ(a.mass.radius_roll, b.mass.radius_roll);
  EXPECT_EQ(a.hull.bilge_keels.width, b.hull.bilge_keels.width);
  ASSERT_EQ(a.hull.bilge_keels.stations.size(), b.hull.bilge_keels.stations.size());
  for (size_t i = 0; i < a.hull.bilge_keels.stations.size(); ++i) {
    EXPECT_EQ(a.hull.bilge_keels.stations[i].x, b.hull.bilge_keels.stations[i].x) << "bilge keel station " << i;
    EXPECT_EQ(a.hull.bilge_keels.stations[i].y, b.hull.bilge_keels.stations[i].y) << "bilge keel station " << i;
    EXPECT_EQ(a.hull.bilge_keels.stations[i].z, b.hull.bilge_keels.stations[i].z) << "bilge keel station " << i;
  }
  EXPECT_EQ(a.water.density, b.water.density);
}

}  // namespace drift_seakeeping_test
