// STL export of the package's own hull surface (docs/reference/INTEROP.md).
//
// The mesh is the closed surface of the displaced volume (hull.hpp): wetted sides, end faces and
// the waterplane lid at z = 0, in the hull frame of conventions.hpp (x from the AP forward, y to
// port, z up from the still waterline) [m]. Triangles are counter-clockwise seen from outside;
// each facet normal is the outward unit normal of its triangle.
#pragma once

#include <iosfwd>
#include <string>

#include "drift_seakeeping/hull.hpp"

namespace drift_seakeeping::core {

/// ASCII STL ("solid <name>" ... "endsolid <name>"), coordinates with 9 significant digits.
void writeStlAscii(std::ostream& out, const HullMesh& mesh, const std::string& name);

/// Binary STL: 80-byte header, uint32 facet count, per facet 12 little-endian float32 (normal,
/// three vertices) and a zero uint16 attribute. Float32 rounds coordinates to ~6e-8 relative.
void writeStlBinary(std::ostream& out, const HullMesh& mesh, const std::string& name);

}  // namespace drift_seakeeping::core
