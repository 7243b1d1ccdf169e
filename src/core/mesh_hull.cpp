// Hulls from closed triangle meshes: placement, checks, waterline clipping, synthetic sections
// (see mesh_hull.hpp).
#include "drift_seakeeping/mesh_hull.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <unordered_map>

namespace drift_seakeeping::core {
namespace {

using Eigen::Vector3d;

std::string text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

std::uint64_t edgeKey(int a, int b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint64_t>(std::max(a, b));
}

bool degenerate(const std::array<int, 3>& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }

double signedVolume(const std::vector<Vector3d>& v, const std::vector<std::array<int, 3>>& triangles) {
  double volume = 0.0;
  const Vector3d origin = v.empty() ? Vector3d::Zero() : v.front();
  for (const auto& t : triangles)
    volume += (v[t[0]] - origin).dot((v[t[1]] - origin).cross(v[t[2]] - origin)) / 6.0;
  return volume;
}

// Builds the clipped mesh: original vertices with z <= 0 and one crossing point per mesh edge.
class WaterlineClipper {
 public:
  explicit WaterlineClipper(const TriangleMesh& mesh) : mesh_(mesh), index_(mesh.vertices.size(), -1) {}

  HullMesh clip() {
    for (const auto& t : mesh_.triangles) {
      if (degenerate(t)) continue;
      std::vector<int> polygon;  // the part of the triangle with z <= 0, in order
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        if (z(a) <= 0.0) polygon.push_back(keep(a));
        if ((z(a) < 0.0 && z(b) > 0.0) || (z(a) > 0.0 && z(b) < 0.0)) polygon.push_back(crossing(a, b));
      }
      bool below = false;
      for (int k = 0; k < 3; ++k) below = below || z(t[k]) < 0.0;
      if (!below) continue;  // above or on the waterplane (an old lid): dropped
      for (size_t k = 1; k + 1 < polygon.size(); ++k) addTriangle({polygon[0], polygon[k], polygon[k + 1]});
    }
    return std::move(out_);
  }

 private:
  double z(int v) const { return mesh_.vertices[v].z(); }

  int keep(int v) {
    if (index_[v] < 0) {
      index_[v] = static_cast<int>(out_.vertices.size());
      out_.vertices.push_back(mesh_.vertices[v]);
    }
    return index_[v];
  }

  // Interpolated from the lower end so both triangles of the edge get bitwise the same point.
  int crossing(int a, int b) {
    const std::uint64_t key = edgeKey(a, b);
    const auto found = crossings_.find(key);
    if (found != crossings_.end()) return found->second;
    const int lo = std::min(a, b), hi = std::max(a, b);
    const Vector3d& p = mesh_.vertices[lo];
    const Vector3d& q = mesh_.vertices[hi];
    Vector3d point = p + (q - p) * (-p.z() / (q.z() - p.z()));
    point.z() = 0.0;
    const int index = static_cast<int>(out_.vertices.size());
    out_.vertices.push_back(point);
    crossings_[key] = index;
    return index;
  }

  void addTriangle(const std::array<int, 3>& t) {
    if (degenerate(t)) return;
    out_.triangles.push_back(t);
    out_.kinds.push_back(HullFaceKind::kSide);
  }

  const TriangleMesh& mesh_;
  std::vector<int> index_;
  std::unordered_map<std::uint64_t, int> crossings_;
  HullMesh out_;
};

struct DirectedEdge {
  int from, to;
};

// Directed edges of the clipped surface without a reverse twin: the waterline (open boundary).
// Sorted keys instead of a hash map: ~3 N edges, one sort.
std::vector<DirectedEdge> boundaryEdges(const HullMesh& mesh) {
  auto directed = [](int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); };
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) edges.push_back(directed(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  std::vector<DirectedEdge> out;
  for (std::uint64_t e : edges) {
    const int a = static_cast<int>(e >> 32), b = static_cast<int>(e & 0xffffffffu);
    if (!std::binary_search(edges.begin(), edges.end(), directed(b, a))) out.push_back({a, b});
  }
  return out;
}

bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Proper crossings of waterline segments that share no vertex (sweep over x).
void checkWaterlineSimple(const HullMesh& mesh, const std::vector<DirectedEdge>& edges, const std::string& path) {
  std::vector<size_t> order(edges.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto xmin = [&](size_t i) { return std::min(mesh.vertices[edges[i].from].x(), mesh.vertices[edges[i].to].x()); };
  auto xmax = [&](size_t i) { return std::max(mesh.vertices[edges[i].from].x(), mesh.vertices[edges[i].to].x()); };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return xmin(a) < xmin(b); });
  auto point = [&](int v) { return Eigen::Vector2d(mesh.vertices[v].x(), mesh.vertices[v].y()); };
  for (size_t i = 0; i < order.size(); ++i)
    for (size_t j = i + 1; j < order.size() && xmin(order[j]) <= xmax(order[i]); ++j) {
      const DirectedEdge& e = edges[order[i]];
      const DirectedEdge& f = edges[order[j]];
      if (e.from == f.from || e.from == f.to || e.to == f.from || e.to == f.to) continue;
      if (segmentsCross(point(e.from), point(e.to), point(f.from), point(f.to)))
        throw ConfigError(path + ": the waterline intersects itself near x = " + text(mesh.vertices[e.from].x()) +
                          " m, y = " + text(mesh.vertices[e.from].y()) + " m (self-intersecting mesh)");
    }
}

// Closes each waterline loop with a fan about its mean point, oriented upwards (out of the volume).
void addLid(HullMesh& mesh, const std::vector<DirectedEdge>& edges, const std::string& path) {
  std::unordered_map<int, size_t> starting;
  for (size_t i = 0; i < edges.size(); ++i) {
    if (mesh.vertices[edges[i].from].z() != 0.0 || mesh.vertices[edges[i].to].z() != 0.0)
      throw ConfigError(path + ": the mesh is open below the waterline near x = " +
                        text(mesh.vertices[edges[i].from].x()) + " m");
    if (!starting.emplace(edges[i].from, i).second)
      throw ConfigError(path + ": the waterline touches itself at x = " + text(mesh.vertices[edges[i].from].x()) +
                        " m, y = " + text(mesh.vertices[edges[i].from].y()) + " m");
  }
  std::vector<bool> used(edges.size(), false);
  for (size_t first = 0; first < edges.size(); ++first) {
    if (used[first]) continue;
    std::vector<size_t> loop;
    for (size_t e = first; !used[e];) {
      used[e] = true;
      loop.push_back(e);
      const auto next = starting.find(edges[e].to);
      if (next == starting.end()) throw ConfigError(path + ": a waterline loop does not close");
      e = next->second;
    }
    Vector3d centre = Vector3d::Zero();
    for (size_t e : loop) centre += mesh.vertices[edges[e].from];
    centre /= static_cast<double>(loop.size());
    const int c = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(centre);
    for (size_t e : loop) {  // the lid runs against the surface's boundary edge
      mesh.triangles.push_back({edges[e].to, edges[e].from, c});
      mesh.kinds.push_back(HullFaceKind::kLid);
    }
  }
}

// Starboard half of the plane cut x = station: (half-breadth, height above the lowest point).
HullSection syntheticSection(const HullMesh& mesh, const std::vector<int>& triangles, double station, double draft,
                             double tolerance) {
  std::vector<Eigen::Vector2d> points;
  for (int t : triangles) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const Vector3d& p = mesh.vertices[tri[k]];
      const Vector3d& q = mesh.vertices[tri[(k + 1) % 3]];
      if ((p.x() < station) == (q.x() < station)) continue;
      const Vector3d r = p + (q - p) * ((station - p.x()) / (q.x() - p.x()));
      if (r.y() <= tolerance) points.emplace_back(std::max(0.0, -r.y()), r.z() + draft);
    }
  }
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.y() != b.y() ? a.y() < b.y() : a.x() < b.x();
  });
  HullSection section;
  section.x = station;
  bool off_centre = false;
  for (const Eigen::Vector2d& p : points) {
    if (off_centre && p.x() <= tolerance) continue;  // only the keel may lie on the centre plane
    if (!section.y.empty() && std::abs(p.x() - section.y.back()) <= tolerance &&
        std::abs(p.y() - section.z.back()) <= tolerance)
      continue;
    off_centre = off_centre || p.x() > tolerance;
    section.y.push_back(p.x());
    section.z.push_back(p.y());
  }
  if (!section.z.empty() && section.z.back() < draft) {  // a cut below the waterline (bulb): up to it
    section.y.push_back(section.y.back());
    section.z.push_back(draft);
  }
  if (!section.z.empty()) section.z.back() = draft;
  return section;
}

}  // namespace

double metresPerUnit(const std::string& units, const std::string& path) {
  static const std::map<std::string, double> table = {
      {"m", 1.0}, {"mm", 1e-3}, {"cm", 1e-2}, {"in", 0.0254}, {"ft", 0.3048}};
  const auto found = table.find(units);
  if (found == table.end()) throw ConfigError(path + ": unknown units '" + units + "' (m, mm, cm, in or ft)");
  return found->second;
}

Vector3d meshAxis(const std::string& axis, const std::string& path) {
  static const std::map<std::string, Vector3d> table = {
      {"x", Vector3d::UnitX()},  {"y", Vector3d::UnitY()},  {"z", Vector3d::UnitZ()},
      {"-x", -Vector3d::UnitX()}, {"-y", -Vector3d::UnitY()}, {"-z", -Vector3d::UnitZ()}};
  const auto found = table.find(axis);
  if (found == table.end()) throw ConfigError(path + ": unknown axis '" + axis + "' (x, y, z, -x, -y or -z)");
  return found->second;
}

TriangleMesh placeMesh(const TriangleMesh& mesh, const MeshPlacement& placement, const std::string& path) {
  if (std::abs(placement.forward.dot(placement.up)) > 1e-12)
    throw ConfigError(path + ".forward_axis: must be perpendicular to up_axis");
  if (mesh.vertices.empty() || mesh.triangles.empty()) throw ConfigError(path + ".mesh: the mesh has no triangles");
  const Vector3d port = placement.up.cross(placement.forward);  // y = z x x
  TriangleMesh out;
  out.triangles = mesh.triangles;
  for (const Vector3d& p : mesh.vertices) {
    const Vector3d q = p * placement.metres_per_unit;
    out.vertices.emplace_back(q.dot(placement.forward), q.dot(port), q.dot(placement.up));
  }
  Vector3d shift;
  if (placement.origin_given) {
    const Vector3d& o = placement.origin;
    shift = Vector3d(o.dot(placement.forward), o.dot(port), o.dot(placement.up));
  } else {
    if (!(placement.draft > 0.0)) throw ConfigError(path + ".draft: must be > 0 m when no origin is given");
    Vector3d lo = out.vertices.front(), hi = lo;
    for (const Vector3d& v : out.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    shift = Vector3d(lo.x(), 0.5 * (lo.y() + hi.y()), lo.z() + placement.draft);
  }
  for (Vector3d& v : out.vertices) v -= shift;
  return out;
}

void checkClosedMesh(const TriangleMesh& mesh, const std::string& path) {
  // every edge as (undirected key, direction), sorted: equal keys are the uses of one edge
  std::vector<std::pair<std::uint64_t, int>> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    if (degenerate(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      edges.emplace_back(edgeKey(a, b), a < b ? 0 : 1);
    }
  }
  std::sort(edges.begin(), edges.end());
  size_t open = 0, flipped = 0, shared = 0;
  std::uint64_t open_at = 0, flipped_at = 0, shared_at = 0;  // one example edge of each
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    int forward = 0;
    while (j < edges.size() && edges[j].first == edges[i].first) forward += edges[j++].second == 0 ? 1 : 0;
    const size_t total = j - i;
    if (total == 1 && open++ == 0) open_at = edges[i].first;
    if (total > 2 && shared++ == 0) shared_at = edges[i].first;
    if (total == 2 && forward != 1 && flipped++ == 0) flipped_at = edges[i].first;
    i = j;
  }
  auto at = [&](std::uint64_t key) {
    const Vector3d& p = mesh.vertices[static_cast<int>(key >> 32)];
    return " (e.g. the edge from (" + text(p.x()) + ", " + text(p.y()) + ", " + text(p.z()) + "))";
  };
  if (open > 0)
    throw ConfigError(path + ": " + std::to_string(open) +
                      " open edges (used by only one triangle): the mesh must be closed (watertight)" + at(open_at));
  if (shared > 0)
    throw ConfigError(path + ": " + std::to_string(shared) + " edges are shared by more than two triangles" +
                      at(shared_at));
  if (flipped > 0)
    throw ConfigError(path + ": " + std::to_string(flipped) +
                      " edges join triangles of opposite orientation (flipped normals): orient all normals outwards" +
                      at(flipped_at));
  const double volume = signedVolume(mesh.vertices, mesh.triangles);
  if (!(volume > 0.0))
    throw ConfigError(path + ": the enclosed volume is " + text(volume) +
                      " (<= 0): the normals point into the hull (inside-out mesh)");
}

HullMesh displacedVolumeMesh(const TriangleMesh& placed, const std::string& path) {
  double zmin = placed.vertices.front().z(), zmax = zmin;
  for (const Vector3d& v : placed.vertices) {
    zmin = std::min(zmin, v.z());
    zmax = std::max(zmax, v.z());
  }
  if (zmin >= 0.0)
    throw ConfigError(path + ": the mesh lies entirely above the waterline (lowest point " + text(zmin) +
                      " m above it): check draft/origin");
  if (zmax < 0.0)
    throw ConfigError(path + ": the mesh lies entirely below the waterline (highest point " + text(-zmax) +
                      " m below it): a floating hull must pierce the free surface; check draft/origin");
  HullMesh mesh = WaterlineClipper(placed).clip();
  const std::vector<DirectedEdge> waterline = boundaryEdges(mesh);
  checkWaterlineSimple(mesh, waterline, path);
  addLid(mesh, waterline, path);
  return mesh;
}

void checkMeshDisplacement(double volume, const MassProperties& mass, const Water& water, const std::string& path,
                           const std::string& units_path) {
  const std::string suspect = ": wrong units suspected (" + units_path + ")";
  if (mass.displacement_given && mass.displacement_mass > 0.0) {
    const double ratio = water.density * volume / mass.displacement_mass;
    if (ratio > 3.0 || ratio < 1.0 / 3.0)
      throw ConfigError(path + ": the displaced volume " + text(volume) + " m^3 (rho V = " +
                        text(water.density * volume / 1000.0) + " t) is " + text(ratio) +
                        " times the given displacement mass.displacement " + text(mass.displacement_mass / 1000.0) +
                        " t" + suspect);
  } else if (volume < 1e-4 || volume > 1e7) {
    throw ConfigError(path + ": the displaced volume " + text(volume) +
                      " m^3 is outside 1e-4 .. 1e7 m^3 for a floating hull" + suspect);
  }
}

HullGeometry meshHullGeometry(const HullMesh& displaced, const std::string& name, double lpp, int station_count) {
  Vector3d lo = displaced.vertices.front(), hi = lo;
  double wl_lo = 1e300, wl_hi = -1e300;
  for (const Vector3d& v : displaced.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
    if (v.z() == 0.0) {
      wl_lo = std::min(wl_lo, v.x());
      wl_hi = std::max(wl_hi, v.x());
    }
  }
  HullGeometry geometry;
  geometry.name = name;
  geometry.draft = -lo.z();
  geometry.length_between_perpendiculars = lpp > 0.0 ? lpp : wl_hi - wl_lo;
  const double tolerance = 1e-9 * (hi - lo).maxCoeff();
  const double spacing = (hi.x() - lo.x()) / station_count;
  std::vector<std::vector<int>> buckets(station_count);  // the triangles each station may cut
  for (size_t t = 0; t < displaced.triangles.size(); ++t) {
    if (displaced.kinds[t] == HullFaceKind::kLid) continue;
    double x0 = 1e300, x1 = -1e300;
    for (int v : displaced.triangles[t]) {
      x0 = std::min(x0, displaced.vertices[v].x());
      x1 = std::max(x1, displaced.vertices[v].x());
    }
    const int first = std::max(0, static_cast<int>(std::floor((x0 - lo.x()) / spacing - 0.5)));
    const int last = std::min(station_count - 1, static_cast<int>(std::ceil((x1 - lo.x()) / spacing - 0.5)));
    for (int i = first; i <= last; ++i) buckets[i].push_back(static_cast<int>(t));
  }
  for (int i = 0; i < station_count; ++i) {
    const double x = lo.x() + spacing * (i + 0.5);
    HullSection section = syntheticSection(displaced, buckets[i], x, geometry.draft, tolerance);
    if (section.y.size() >= 2) geometry.sections.push_back(std::move(section));
  }
  if (geometry.sections.size() < 2) throw ConfigError("hull.mesh: fewer than two stations cut the wetted mesh");
  geometry.mesh = std::make_shared<HullMesh>(displaced);
  return geometry;
}

}  // namespace drift_seakeeping::core
