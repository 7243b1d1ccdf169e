// Triangle-mesh hulls through assimp (see mesh_import.hpp and mesh_hull.hpp).
#include "drift_seakeeping/mesh_import.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <unordered_map>
#include <vector>

#include "drift_seakeeping/hull_checks.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping::core {
namespace {

// Bit pattern of a position: vertices at exactly the same place become one (assimp's
// JoinIdenticalVertices keeps STL corners apart because their facet normals differ).
struct PositionKey {
  std::array<std::uint32_t, 3> bits;
  bool operator==(const PositionKey& o) const { return bits == o.bits; }
};
struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    return (static_cast<size_t>(k.bits[0]) * 73856093u) ^ (static_cast<size_t>(k.bits[1]) * 19349663u) ^
           (static_cast<size_t>(k.bits[2]) * 83492791u);
  }
};

PositionKey keyOf(const aiVector3D& v) {
  PositionKey key;
  const float xyz[3] = {v.x + 0.0f, v.y + 0.0f, v.z + 0.0f};  // + 0: -0 and +0 are one point
  std::memcpy(key.bits.data(), xyz, sizeof(xyz));
  return key;
}

// All meshes of the scene, in the file's own coordinates (node transforms ignored: STL and PLY
// have none; OBJ groups share one frame), welded by position.
TriangleMesh collectTriangles(const aiScene& scene) {
  TriangleMesh out;
  std::unordered_map<PositionKey, int, PositionHash> welded;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    std::vector<int> index(mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const auto inserted = welded.emplace(keyOf(p), static_cast<int>(out.vertices.size()));
      if (inserted.second) out.vertices.emplace_back(p.x, p.y, p.z);
      index[v] = inserted.first->second;
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines of a mixed file
      out.triangles.push_back({index[face.mIndices[0]], index[face.mIndices[1]], index[face.mIndices[2]]});
    }
  }
  return out;
}

std::string textAt(const ConfigNode& node, const std::string& key, const std::string& path, const std::string& fallback) {
  const ConfigNode* child = node.find(key);
  return child ? child->asString(childPath(path, key)) : fallback;
}

MeshPlacement placementOf(const ConfigNode& hull) {
  MeshPlacement p;
  p.metres_per_unit = metresPerUnit(textAt(hull, "units", "hull", "m"), "hull.units");
  p.forward = meshAxis(textAt(hull, "forward_axis", "hull", "x"), "hull.forward_axis");
  p.up = meshAxis(textAt(hull, "up_axis", "hull", "z"), "hull.up_axis");
  const ConfigNode* origin = hull.find("origin");
  const ConfigNode* draft = hull.find("draft");
  if ((origin != nullptr) == (draft != nullptr))
    throw ConfigError("hull: a mesh hull needs exactly one of origin: [x, y, z] and draft: T");
  if (origin) {
    const std::vector<double> o = origin->asNumberList("hull.origin");
    if (o.size() != 3) throw ConfigError("hull.origin: must be three numbers [x, y, z] in metres, got " +
                                         std::to_string(o.size()));
    p.origin_given = true;
    p.origin = Eigen::Vector3d(o[0], o[1], o[2]);
  } else {
    p.draft = draft->asNumber("hull.draft");
    if (!std::isfinite(p.draft) || p.draft <= 0.0) throw ConfigError("hull.draft: must be a finite number > 0 m");
  }
  return p;
}

// The hull node of the offsets parser for the mesh's synthetic sections.
ConfigNode offsetsNode(const HullGeometry& g) {
  ConfigNode hull = ConfigNode::map();
  hull.set("name", ConfigNode::string(g.name));
  hull.set("length_between_perpendiculars", ConfigNode::number(g.length_between_perpendiculars));
  hull.set("draft", ConfigNode::number(g.draft));
  ConfigNode sections = ConfigNode::list();
  for (const HullSection& s : g.sections) {
    ConfigNode section = ConfigNode::map();
    section.set("x", ConfigNode::number(s.x));
    ConfigNode y = ConfigNode::list(), z = ConfigNode::list();
    for (double v : s.y) y.push_back(ConfigNode::number(v));
    for (double v : s.z) z.push_back(ConfigNode::number(v));
    section.set("y", std::move(y));
    section.set("z", std::move(z));
    sections.push_back(std::move(section));
  }
  hull.set("sections", std::move(sections));
  return hull;
}

}  // namespace

TriangleMesh importTriangleMesh(const std::string& file, const std::string& path) {
  if (!std::filesystem::is_regular_file(file)) throw ConfigError(path + ": no such mesh file " + file);
  Assimp::Importer importer;
  // no aiProcess_FixInfacingNormals or _FindDegenerates: a bad mesh is reported, not repaired;
  // vertices are welded by position below (faster than aiProcess_JoinIdenticalVertices)
  const aiScene* scene = importer.ReadFile(file, aiProcess_Triangulate);
  if (!scene || !scene->HasMeshes())
    throw ConfigError(path + ": cannot read " + file + " (" + importer.GetErrorString() + ")");
  TriangleMesh mesh = collectTriangles(*scene);
  if (mesh.triangles.empty()) throw ConfigError(path + ": " + file + " holds no triangles");
  return mesh;
}

HullDescription parseHullDescriptionWithMesh(const ConfigNode& root, const std::string& base_directory) {
  const ConfigNode* hull = root.isMap() ? root.find("hull") : nullptr;
  if (!hull || !hull->isMap() || !hull->has("mesh")) return parseHullDescription(root);
  hull->requireOnlyKeys(
      {"name", "mesh", "units", "forward_axis", "up_axis", "origin", "draft", "length_between_perpendiculars",
       "bilge_keels"},
      "hull");
  std::filesystem::path file = hull->at("mesh", "hull").asString("hull.mesh");
  if (file.is_relative() && !base_directory.empty()) file = std::filesystem::path(base_directory) / file;
  const TriangleMesh placed = placeMesh(importTriangleMesh(file.string(), "hull.mesh"), placementOf(*hull), "hull");
  checkClosedMesh(placed, "hull.mesh");
  const HullMesh displaced = displacedVolumeMesh(placed, "hull.mesh");
  const ConfigNode* lpp = hull->find("length_between_perpendiculars");
  const HullGeometry geometry =
      meshHullGeometry(displaced, textAt(*hull, "name", "hull", file.stem().string()),
                       lpp ? lpp->asNumber("hull.length_between_perpendiculars") : 0.0);
  // bilge keels, mass and water through the offsets parser (same messages), on the mesh's
  // synthetic sections
  ConfigNode offsets = offsetsNode(geometry);
  if (const ConfigNode* keels = hull->find("bilge_keels")) offsets.set("bilge_keels", *keels);
  ConfigNode substitute = ConfigNode::map();
  for (const std::string& key : root.keys()) substitute.set(key, key == "hull" ? offsets : *root.find(key));
  const HullDescription parsed = parseHullDescriptionParts(substitute);  // no hull built here
  checkMeshDisplacement(displaced.volumeMoments().volume, parsed.mass, parsed.water, "hull.mesh", "hull.units");
  HullGeometry with_keels = geometry;
  with_keels.bilge_keels = parsed.hull.bilge_keels;
  return completeHullDescription(std::move(with_keels), parsed.mass, parsed.water);
}

HullDescription loadHullFile(const std::string& path) {
  const ConfigNode root = loadYamlFile(path);
  try {
    return parseHullDescriptionWithMesh(root, std::filesystem::path(path).parent_path().string());
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

}  // namespace drift_seakeeping::core
