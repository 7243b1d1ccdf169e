// Hulls from closed triangle meshes (docs/reference/HULL_FORMAT.md "Hull from a mesh", docs/reference/INTEROP.md).
//
// The file reading (STL, OBJ, PLY through assimp) lives in the drift_seakeeping_mesh library
// (src/mesh); this core part takes the triangles it produces:
//  1. placeMesh: unit scale and axes -> the hull frame of conventions.hpp (x from the AP forward,
//     y to port, z up from the still waterline);
//  2. checkClosedMesh: closed (every edge in exactly two triangles), consistently oriented
//     (every edge used once in each direction), enclosing a positive volume (normals outward);
//  3. displacedVolumeMesh: the part below z = 0, triangles crossing the waterline clipped (a
//     crossing point per mesh edge, shared by both triangles), the waterplane closed by a lid
//     (a fan per waterline loop: the signed integrals of hydrostatics.cpp are exact for any fan);
//     the waterline must not intersect itself;
//  4. meshHullGeometry: a HullGeometry that carries the mesh (HullGeometry::mesh, used by Hull for
//     strips and hydrostatics) and, for the offset-based checks and bilge-keel warnings, the
//     starboard halves of plane cuts of the mesh at evenly spaced stations.
// Every error is a ConfigError starting with the path of the mesh field (e.g. "hull.mesh: ...").
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "drift_seakeeping/hull.hpp"
#include "drift_seakeeping/hull_description.hpp"

namespace drift_seakeeping::core {

/// Triangles with shared (welded) vertices, in any axes and units.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// How a mesh sits in the hull frame.
struct MeshPlacement {
  double metres_per_unit = 1.0;                          ///< 1 (m), 1e-3 (mm), 0.01 (cm), 0.0254 (in), 0.3048 (ft)
  Eigen::Vector3d forward = Eigen::Vector3d::UnitX();    ///< the mesh axis pointing to the bow (unit)
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();         ///< the mesh axis pointing up (unit)
  /// true: `origin` [m, mesh axes after scaling] is the AP on the centre plane at the waterline;
  /// false: the waterline lies `draft` above the lowest point, x = 0 at the aftmost point and
  /// y = 0 midway between the extreme half-breadths.
  bool origin_given = false;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double draft = 0.0;  ///< [m]
};

/// Metres per unit of "m", "mm", "cm", "in", "ft"; ConfigError naming `path` otherwise.
double metresPerUnit(const std::string& units, const std::string& path);
/// Unit vector of "x", "-x", "y", "-y", "z", "-z"; ConfigError naming `path` otherwise.
Eigen::Vector3d meshAxis(const std::string& axis, const std::string& path);

/// The mesh in the hull frame. ConfigError when forward and up are not perpendicular.
TriangleMesh placeMesh(const TriangleMesh& mesh, const MeshPlacement& placement, const std::string& path);

/// Closed, consistently and outward oriented; names the count of open edges, of edges whose two
/// triangles disagree (flipped normals), of edges in more than two triangles, or a negative volume.
void checkClosedMesh(const TriangleMesh& mesh, const std::string& path);

/// The closed mesh of the displaced volume (z <= 0 with the lid at z = 0) of a placed, checked
/// mesh. ConfigError when the mesh lies entirely above or entirely below the waterline, or the
/// waterline intersects itself.
HullMesh displacedVolumeMesh(const TriangleMesh& placed, const std::string& path);

/// Checks the displaced volume V [m^3] against the given mass [kg] (when given) or a plausible
/// range for a floating hull (1e-4 .. 1e7 m^3); ConfigError suspecting the units (naming
/// `units_path`) when rho V differs from the mass by more than a factor of 3.
void checkMeshDisplacement(double volume, const MassProperties& mass, const Water& water, const std::string& path,
                           const std::string& units_path);

/// Hull geometry of a displaced-volume mesh: draft = depth of its lowest point, Lpp = `lpp`
/// (<= 0: the waterline length), name, `station_count` synthetic sections in the offset axes of
/// hull_description.hpp (heights above the lowest point), and the mesh itself, kept in the hull
/// frame (z = 0 waterline) as Hull::mesh() expects.
HullGeometry meshHullGeometry(const HullMesh& displaced, const std::string& name, double lpp, int station_count = 41);

}  // namespace drift_seakeeping::core
