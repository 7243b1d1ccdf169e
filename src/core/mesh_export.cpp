// STL writers of the hull mesh (see mesh_export.hpp).
#include "drift_seakeeping/mesh_export.hpp"

#include <Eigen/Geometry>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ostream>

namespace drift_seakeeping::core {
namespace {

Eigen::Vector3d outwardNormal(const HullMesh& mesh, const std::array<int, 3>& t) {
  const Eigen::Vector3d& a = mesh.vertices[t[0]];
  const Eigen::Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

void putFloat(std::ostream& out, double value) {
  const float f = static_cast<float>(value);
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof(bits));
  for (int byte = 0; byte < 4; ++byte) out.put(static_cast<char>((bits >> (8 * byte)) & 0xffu));  // little-endian
}

void putVector(std::ostream& out, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) putFloat(out, v(k));
}

}  // namespace

void writeStlAscii(std::ostream& out, const HullMesh& mesh, const std::string& name) {
  char buffer[160];
  out << "solid " << name << '\n';
  for (const std::array<int, 3>& t : mesh.triangles) {
    const Eigen::Vector3d n = outwardNormal(mesh, t);
    std::snprintf(buffer, sizeof(buffer), "  facet normal %.9e %.9e %.9e\n    outer loop\n", n.x(), n.y(), n.z());
    out << buffer;
    for (int corner : t) {
      const Eigen::Vector3d& p = mesh.vertices[corner];
      std::snprintf(buffer, sizeof(buffer), "      vertex %.9e %.9e %.9e\n", p.x(), p.y(), p.z());
      out << buffer;
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << '\n';
}

void writeStlBinary(std::ostream& out, const HullMesh& mesh, const std::string& name) {
  char header[80] = {};
  // a binary header must not start with "solid" (readers would take the file for ASCII)
  std::snprintf(header, sizeof(header), "binary STL %s from drift_seakeeping, m, hull frame", name.c_str());
  out.write(header, sizeof(header));
  const std::uint32_t count = static_cast<std::uint32_t>(mesh.triangles.size());
  for (int byte = 0; byte < 4; ++byte) out.put(static_cast<char>((count >> (8 * byte)) & 0xffu));
  for (const std::array<int, 3>& t : mesh.triangles) {
    putVector(out, outwardNormal(mesh, t));
    for (int corner : t) putVector(out, mesh.vertices[corner]);
    out.put(0);
    out.put(0);
  }
}

}  // namespace drift_seakeeping::core
