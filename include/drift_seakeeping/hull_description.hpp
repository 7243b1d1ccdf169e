// Hull description: offsets (with the bilge keels), mass properties and water, as read from a
// configuration tree (YAML file or ROS parameters, see config_node.hpp) or built in code.
//
// Input axes (docs/reference/HULL_FORMAT.md): x [m] from the aft perpendicular (AP), forward positive;
// half-breadth y [m] >= 0 of the symmetric hull (one side given); z [m] above the base line, up.
// The hull module (hull.hpp) converts these into the REP 103 body axes of conventions.hpp
// (x forward, y to port, z up from the still waterline).
//
// Every validation error is a ConfigError whose message starts with the path of the offending
// field and names the station, e.g.
//   "hull.sections[3].z: values must not decrease (z[4] = 2.0 < z[3] = 3.0) at station x = 26.25 m".
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "drift_seakeeping/config_node.hpp"
#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping::core {

struct HullMesh;  // hull.hpp

/// Bilge-keel attachment point on one section: x from the AP, y half-breadth, z above base [m].
struct BilgeKeelStation {
  double x = 0.0, y = 0.0, z = 0.0;
};

/// Bilge keels (one on each side, mirror images).
struct BilgeKeels {
  double width = 0.0;                      ///< breadth normal to the hull [m]; 0 with no stations = none
  std::vector<BilgeKeelStation> stations;  ///< attachment line, x increasing; empty = no bilge keels
};

/// One transverse section of the starboard half (the hull is symmetric about its centre plane).
struct HullSection {
  double x = 0.0;         ///< station [m] from the AP, forward positive
  std::vector<double> y;  ///< half-breadths [m], >= 0, from the keel upwards
  std::vector<double> z;  ///< heights above the base line [m], non-decreasing
};

/// Hull geometry: the design waterline is z = draft (even keel).
struct HullGeometry {
  std::string name;                            ///< label used in outputs
  double length_between_perpendiculars = 0.0;  ///< Lpp [m]
  double draft = 0.0;                          ///< T [m] above the base line, even keel
  std::vector<HullSection> sections;           ///< at least two, x strictly increasing
  /// Hull from a triangle mesh (mesh_hull.hpp): the displaced-volume mesh in the hull frame, used
  /// by Hull for strips and hydrostatics; `sections` are then cuts of it. Null for offset hulls.
  std::shared_ptr<const HullMesh> mesh;
  /// Bilge keels (`hull.bilge_keels`): an appendage of the hull, used by Ikeda's roll damping
  /// (the model is a model option: formulation.roll_damping, viscous_roll_damping.hpp).
  BilgeKeels bilge_keels;
};

/// The wetted starboard half of one input section: points (half-breadth [m], height above the
/// base line [m]) from the keel up to the waterline z = draft (a point is interpolated there),
/// with a centre-plane point prepended when the first point lies off the centre plane and a
/// centre-plane run at the keel reduced to its top point. Empty when the section lies wholly
/// above the draft or does not reach it.
std::vector<Eigen::Vector2d> wettedHalfSection(const HullSection& section, double draft);

/// Mass properties of the ship.
struct MassProperties {
  double displacement_mass = 0.0;   ///< m [kg]; rho times the displaced volume when not given
  bool displacement_given = false;  ///< false: m was computed as rho V
  double lcg = 0.0;                 ///< longitudinal centre of gravity [m] from the AP, forward positive
  double kg = 0.0;                  ///< vertical centre of gravity [m] above the base line
  double radius_roll = 0.0;         ///< k_xx [m] about G
  double radius_pitch = 0.0;        ///< k_yy [m] about G
  double radius_yaw = 0.0;          ///< k_zz [m] about G
};

/// A complete, validated hull description (parseHullDescription, completeHullDescription:
/// hull_checks.hpp). Its consistency warnings are not part of it: the model computes them once on
/// its own hull (hullConsistencyWarnings, SeakeepingModel::warnings).
struct HullDescription {
  HullGeometry hull;
  MassProperties mass;
  Water water;
};

/// One deprecation note per key of a hull-file tree that is still read but has moved (today
/// `mass.roll_damping`), each naming the old and the new field; empty for a current file. The
/// CLI prints them as warnings and the node logs them.
std::vector<std::string> deprecatedHullFileKeys(const ConfigNode& root);

/// The deprecated `mass.roll_damping` node of a hull-file tree, checked to be a map of its keys
/// (model, fraction_of_critical, linearization_wave_amplitude, roll_amplitude, bilge_keels), or
/// null when there is none. Throws ConfigError.
const ConfigNode* deprecatedRollDampingNode(const ConfigNode& root);

/// Checks a hull built in code or parsed from a file; the messages use the path "hull"
/// (e.g. "hull.sections[3].z: ..."). Throws ConfigError.
void validateHullGeometry(const HullGeometry& hull);

/// Checks mass properties against physical limits for `hull` (path "mass"). Throws ConfigError.
void validateMassProperties(const MassProperties& mass, const HullGeometry& hull);

/// Checks water properties (path "water"). Throws ConfigError.
void validateWater(const Water& water);

/// The first half of parseHullDescription (hull_checks.hpp): parses `hull`, `mass` and `water`
/// and validates them against each other (validateHullGeometry, validateWater,
/// validateMassProperties) without building the hull: no floating check, and the displacement is left at 0 when not given. The
/// mesh importer (mesh_import.hpp) reads the mass and water of a mesh hull with it, on the mesh's
/// synthetic sections, before completing the description on the mesh. Throws ConfigError.
HullDescription parseHullDescriptionParts(const ConfigNode& root);

}  // namespace drift_seakeeping::core
