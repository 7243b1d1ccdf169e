// Benchmark of mesh hulls (mesh_import.hpp, mesh_hull.hpp): a closed Wigley hull of about 100 000
// triangles (with freeboard and deck, as a CAD export would be) written as binary STL, then read
// with assimp, welded, placed, checked, clipped at the waterline, turned into a hull and cut into
// 30 ASM strips at 5 deg. Target: under 200 ms from file to strips.
#include <Eigen/Geometry>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "benchmark.hpp"
#include "drift_seakeeping/mesh_export.hpp"
#include "drift_seakeeping/mesh_import.hpp"
#include "drift_seakeeping/strip_sections.hpp"

namespace drift_seakeeping {
namespace bench {
using namespace drift_seakeeping::core;
namespace {

// Wigley hull y = +-B/2 (1 - (2x/L)^2)(1 - (z/T)^2) below the waterline, vertical sides up to the
// deck; nx x nz quads per side below, one row above, outward triangles.
HullMesh wigleyMesh(double length, double breadth, double draft, double freeboard, int nx, int nz) {
  HullMesh m;
  const int rows = nz + 2;
  std::vector<int> index((nx + 1) * rows * 2, -1);
  auto vertex = [&](int i, int k, int side) {
    const double x = length * i / nx, z = k <= nz ? -draft + draft * k / nz : freeboard;
    const double fx = 1.0 - std::pow(2.0 * x / length - 1.0, 2);
    const double y = 0.5 * breadth * fx * (z < 0.0 ? 1.0 - std::pow(z / draft, 2) : 1.0);
    const bool centre = k == 0 || i == 0 || i == nx;
    int& slot = index[(i * rows + k) * 2 + (centre ? 0 : side)];
    if (slot < 0) {
      slot = static_cast<int>(m.vertices.size());
      m.vertices.emplace_back(x, centre ? 0.0 : (side ? y : -y), z);
    }
    return slot;
  };
  auto add = [&](int a, int b, int c) {
    const bool fin = m.vertices[a].y() == 0.0 && m.vertices[b].y() == 0.0 && m.vertices[c].y() == 0.0;
    if (a == b || b == c || c == a || fin) return;
    m.triangles.push_back({a, c, b});
    m.kinds.push_back(HullFaceKind::kSide);
  };
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k + 1 < rows; ++k) {
      add(vertex(i, k, 1), vertex(i + 1, k, 1), vertex(i + 1, k + 1, 1));
      add(vertex(i, k, 1), vertex(i + 1, k + 1, 1), vertex(i, k + 1, 1));
      add(vertex(i, k, 0), vertex(i + 1, k + 1, 0), vertex(i + 1, k, 0));
      add(vertex(i, k, 0), vertex(i, k + 1, 0), vertex(i + 1, k + 1, 0));
    }
  for (int i = 0; i < nx; ++i) {
    add(vertex(i, rows - 1, 0), vertex(i + 1, rows - 1, 1), vertex(i + 1, rows - 1, 0));
    add(vertex(i, rows - 1, 0), vertex(i, rows - 1, 1), vertex(i + 1, rows - 1, 1));
  }
  return m;
}

void benchMeshHull() {
  const HullMesh mesh = wigleyMesh(100.0, 10.0, 6.25, 4.0, 1000, 24);
  const std::string file = (std::filesystem::temp_directory_path() / "drift_seakeeping_bench_wigley.stl").string();
  {
    std::ofstream out(file, std::ios::binary);
    writeStlBinary(out, mesh, "wigley");
  }
  ConfigNode hull = ConfigNode::map();
  hull.set("name", ConfigNode::string("Wigley 100k"));
  hull.set("mesh", ConfigNode::string(file));
  hull.set("draft", ConfigNode::number(6.25));
  ConfigNode mass = ConfigNode::map();
  mass.set("kg", ConfigNode::number(6.25));
  mass.set("lcg", ConfigNode::number(50.0));
  ConfigNode radii = ConfigNode::map();
  radii.set("roll", ConfigNode::number(3.5));
  radii.set("pitch", ConfigNode::number(25.0));
  radii.set("yaw", ConfigNode::number(25.0));
  mass.set("radii_of_gyration", radii);
  ConfigNode root = ConfigNode::map();
  root.set("hull", hull);
  root.set("mass", mass);
  std::printf("Wigley mesh: %zu triangles, %zu vertices (binary STL)\n", mesh.triangles.size(), mesh.vertices.size());
  TriangleMesh raw;
  const double read = medianSeconds([&] { raw = importTriangleMesh(file, "hull.mesh"); }, 5);
  MeshPlacement placement;
  placement.draft = 6.25;
  TriangleMesh placed;
  HullMesh displaced;
  const double prepare = medianSeconds(
      [&] {
        placed = placeMesh(raw, placement, "hull");
        checkClosedMesh(placed, "hull.mesh");
        displaced = displacedVolumeMesh(placed, "hull.mesh");
      },
      5);
  HullDescription description;
  const double whole_file = medianSeconds([&] { description = parseHullDescriptionWithMesh(root, ""); }, 5);
  const Hull model_hull(description.hull);
  const double strips =
      medianSeconds([&] { buildStrips(model_hull, 5.0 * kPi / 180.0, 30, description.mass.lcg); }, 11);
  const double total = medianSeconds(
      [&] {
        const HullDescription d = parseHullDescriptionWithMesh(root, "");
        const Hull h(d.hull);
        buildStrips(h, 5.0 * kPi / 180.0, 30, d.mass.lcg);
      },
      5);
  std::printf("assimp read + weld %.1f ms; place, check, clip, lid %.1f ms; hull description (all checks, "
              "hydrostatics) %.1f ms; 30 ASM strips at 5 deg %.1f ms\n",
              1e3 * read, 1e3 * prepare, 1e3 * whole_file, 1e3 * strips);
  // processor time of the same path: on a shared, loaded machine wall-clock time overstates it
  const std::clock_t start = std::clock();
  const int runs = 5;
  for (int r = 0; r < runs; ++r) {
    const HullDescription d = parseHullDescriptionWithMesh(root, "");
    const Hull h(d.hull);
    buildStrips(h, 5.0 * kPi / 180.0, 30, d.mass.lcg);
  }
  const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / runs;
  std::printf("file -> 30 ASM strips: %.1f ms wall (median of 5), %.1f ms processor time (mean of 5); target < 200 ms;"
              " wetted mesh %zu triangles\n",
              1e3 * total, 1e3 * cpu, displaced.triangles.size());
  std::filesystem::remove(file);
}

const BenchmarkRegistration kMeshHull("mesh_hull", benchMeshHull);

}  // namespace
}  // namespace bench
}  // namespace drift_seakeeping
