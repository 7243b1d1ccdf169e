// Hull files whose hull is a triangle mesh (library drift_seakeeping_mesh, assimp; docs/reference/HULL_FORMAT.md).
//
//   hull:
//     name: S-175
//     mesh: s175.stl                # STL (binary or ASCII), OBJ or PLY; relative to the hull file
//     units: m                      # m (default), mm, cm, in, ft
//     forward_axis: x               # the mesh axis towards the bow: x (default), -x, y, -y, z, -z
//     up_axis: z                    # the mesh axis pointing up (default z)
//     origin: [0.0, 0.0, 9.5]       # AP, centre plane, waterline in mesh axes [m]; or instead
//     draft: 9.5                    #   the waterline this far above the lowest point (x = 0 aftmost)
//     length_between_perpendiculars: 175.0   # optional, default the waterline length
//   mass: ...                       # as for offsets
// A hull without `mesh` is parsed as offsets (parseHullDescription).
#pragma once

#include <string>

#include "drift_seakeeping/config_node.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/mesh_hull.hpp"

namespace drift_seakeeping::core {

/// Reads a triangle mesh with assimp (triangulated, identical vertices joined). ConfigError
/// naming `path` when the file cannot be read or holds no triangles.
TriangleMesh importTriangleMesh(const std::string& file, const std::string& path);

/// parseHullDescription, with `hull.mesh` accepted: the mesh (relative paths from
/// `base_directory`) is placed, checked, clipped at the waterline and carried by the geometry.
HullDescription parseHullDescriptionWithMesh(const ConfigNode& root, const std::string& base_directory);

/// loadYamlFile + parseHullDescriptionWithMesh (mesh paths relative to the file); errors are
/// prefixed with the file name.
HullDescription loadHullFile(const std::string& path);

}  // namespace drift_seakeeping::core
