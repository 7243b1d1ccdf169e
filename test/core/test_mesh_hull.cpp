// Hulls from triangle meshes, core part (mesh_hull.hpp): analytic box and Wigley meshes built
// here, and each bad mesh the checks must name. The assimp reader and the S-175 STL round trip
// are in test/mesh/test_mesh_import.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/mesh_hull.hpp"
#include "drift_seakeeping/strip_sections.hpp"
#include "test_helpers.hpp"

using namespace drift_seakeeping::core;
using Eigen::Vector3d;

namespace {

// Closed box [0, L] x [-B/2, B/2] x [z0, z0 + D], outward normals (12 triangles).
TriangleMesh box(double length, double breadth, double depth, double z0, double x0 = 0.0, double y0 = 0.0) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(x0 + ((i & 1) ? length : 0.0), y0 + ((i & 2) ? 0.5 * breadth : -0.5 * breadth),
                            z0 + ((i & 4) ? depth : 0.0));
  // faces as quads (counter-clockwise seen from outside), split into two triangles each
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

// Wigley hull y = +-B/2 (1 - (2x/L)^2)(1 - (z/T)^2) below the waterline, vertical above it up to
// z = freeboard, closed by a flat deck; nx x nz quads per side, stem and keel where the sides meet.
TriangleMesh wigley(double length, double breadth, double draft, double freeboard, int nx, int nz) {
  TriangleMesh m;
  auto half_breadth = [&](double x, double z) {
    const double fx = 1.0 - std::pow(2.0 * x / length, 2);
    return 0.5 * breadth * fx * (z < 0.0 ? 1.0 - std::pow(z / draft, 2) : 1.0);
  };
  const int rows = nz + 2;  // nz below, waterline, deck
  auto height = [&](int k) { return k <= nz ? -draft + draft * k / nz : freeboard; };
  // index(i, k, side): side 0 starboard (y < 0), 1 port; keel (k = 0) and stem (i = 0, nx) shared
  std::vector<int> index((nx + 1) * rows * 2, -1);
  auto vertex = [&](int i, int k, int side) {
    const double x = -0.5 * length + length * i / nx, z = height(k);
    const double y = half_breadth(x, z);
    const bool on_centre = (k == 0) || i == 0 || i == nx;
    const int s = on_centre ? 0 : side;
    int& slot = index[(i * rows + k) * 2 + s];
    if (slot < 0) {
      slot = static_cast<int>(m.vertices.size());
      m.vertices.emplace_back(x, on_centre ? 0.0 : (side == 1 ? y : -y), z);
    }
    return slot;
  };
  auto add = [&](int a, int b, int c) {  // a triangle on the centre plane would be a zero-thickness fin
    const bool on_centre = m.vertices[a].y() == 0.0 && m.vertices[b].y() == 0.0 && m.vertices[c].y() == 0.0;
    if (a != b && b != c && c != a && !on_centre) m.triangles.push_back({a, c, b});  // outward
  };
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k + 1 < rows; ++k) {
      add(vertex(i, k, 1), vertex(i + 1, k, 1), vertex(i + 1, k + 1, 1));
      add(vertex(i, k, 1), vertex(i + 1, k + 1, 1), vertex(i, k + 1, 1));
      add(vertex(i, k, 0), vertex(i + 1, k + 1, 0), vertex(i + 1, k, 0));
      add(vertex(i, k, 0), vertex(i, k + 1, 0), vertex(i + 1, k + 1, 0));
    }
  for (int i = 0; i < nx; ++i) {  // deck, running against the sides' top edges
    const int k = rows - 1;
    add(vertex(i, k, 0), vertex(i + 1, k, 1), vertex(i + 1, k, 0));
    add(vertex(i, k, 0), vertex(i, k, 1), vertex(i + 1, k, 1));
  }
  return m;
}

HullMesh displaced(const TriangleMesh& placed) {
  checkClosedMesh(placed, "hull.mesh");
  return displacedVolumeMesh(placed, "hull.mesh");
}

std::string meshError(const std::function<void()>& fn) { return drift_seakeeping_test::errorOf<ConfigError>(fn); }

}  // namespace

// Box L x B x T under water: V = L B T, A_w = L B, KB = T/2, BM_T = B^2/(12 T) exactly (the mesh
// is exact; 1e-9 is round-off). The strips of the mesh hull cut the same rectangle.
TEST(MeshHull, BoxHydrostaticsAreExact) {
  const double L = 20.0, B = 6.0, D = 5.0, T = 2.0;
  const HullMesh mesh = displaced(box(L, B, D, -T));
  const HullGeometry geometry = meshHullGeometry(mesh, "box", 0.0);
  EXPECT_DOUBLE_EQ(geometry.draft, T);
  EXPECT_NEAR(geometry.length_between_perpendiculars, L, 1e-12);
  const Hull hull(geometry);
  MassProperties mass;
  mass.displacement_mass = 1025.0 * L * B * T;
  mass.lcg = 0.5 * L;
  mass.kg = T;
  mass.radius_roll = 0.35 * B;
  mass.radius_pitch = mass.radius_yaw = 0.25 * L;
  const Hydrostatics h = computeHydrostatics(hull, mass, Water{});
  EXPECT_NEAR(h.volume, L * B * T, 1e-9 * L * B * T);
  EXPECT_NEAR(h.waterplane_area, L * B, 1e-9 * L * B);
  EXPECT_NEAR(h.kb, 0.5 * T, 1e-9);
  EXPECT_NEAR(h.lcb, 0.5 * L, 1e-9);
  EXPECT_NEAR(h.bm_transverse, B * B / (12.0 * T), 1e-9);
  EXPECT_NEAR(h.bm_longitudinal, L * L / (12.0 * T), 1e-7);
  const StripSection mid = cutHull(hull, 0.0, 0.0, 0.5 * L);
  EXPECT_NEAR(mid.area, B * T, 1e-9);
  EXPECT_NEAR(mid.waterline_breadth, B, 1e-9);
}

// Wigley hull: the exact displaced volume is (4/9) L B T (Int (1 - xi^2) over [-1, 1] twice: 4/3 x 4/3
// of a quarter). The chordal mesh error is second order in the spacing: within 1e-3 on the fine
// grid and falling about 4x from the coarse to the fine grid.
TEST(MeshHull, WigleyVolumeConvergesToTheExactValue) {
  const double L = 100.0, B = 10.0, T = 6.25, exact = 4.0 / 9.0 * L * B * T;
  double errors[2];
  for (int level = 0; level < 2; ++level) {
    const int n = level == 0 ? 40 : 80;
    MeshPlacement p;
    p.origin_given = true;
    p.origin = Vector3d(-0.5 * L, 0.0, 0.0);
    const HullMesh mesh = displaced(placeMesh(wigley(L, B, T, 3.0, n, n / 4), p, "hull"));
    errors[level] = std::abs(mesh.volumeMoments().volume - exact) / exact;
  }
  EXPECT_LT(errors[1], 1e-3);
  EXPECT_GT(errors[0] / errors[1], 3.0);
  EXPECT_LT(errors[0] / errors[1], 5.0);
}

// Placement: a box drawn in millimetres with y forward and z up, draft given: back in metres,
// x from the aft end, waterline at the draft.
TEST(MeshHull, PlacementScalesAndTurnsTheAxes) {
  TriangleMesh mm = box(20000.0, 6000.0, 5000.0, 0.0);  // x along the length in the drawing
  MeshPlacement p;
  p.metres_per_unit = metresPerUnit("mm", "hull.units");
  p.forward = meshAxis("x", "hull.forward_axis");
  p.up = meshAxis("z", "hull.up_axis");
  p.draft = 2.0;
  const HullMesh mesh = displaced(placeMesh(mm, p, "hull"));
  EXPECT_NEAR(mesh.volumeMoments().volume, 20.0 * 6.0 * 2.0, 1e-9);
  // the same box lying with its length along -y of the drawing
  TriangleMesh turned = mm;
  for (Vector3d& v : turned.vertices) v = Vector3d(v.y(), -v.x(), v.z());  // rotate -90 deg about z
  p.forward = meshAxis("-y", "hull.forward_axis");
  EXPECT_NEAR(displaced(placeMesh(turned, p, "hull")).volumeMoments().volume, 240.0, 1e-9);
  EXPECT_NE(meshError([&] { metresPerUnit("furlong", "hull.units"); }).find("hull.units"), std::string::npos);
  p.up = meshAxis("y", "hull.up_axis");
  EXPECT_NE(meshError([&] { placeMesh(turned, p, "hull"); }).find("perpendicular"), std::string::npos);
}

TEST(MeshHull, OpenMeshNamesItsOpenEdges) {
  TriangleMesh m = box(10.0, 4.0, 3.0, -1.0);
  m.triangles.pop_back();
  const std::string e = meshError([&] { checkClosedMesh(m, "hull.mesh"); });
  EXPECT_NE(e.find("hull.mesh: 3 open edges"), std::string::npos) << e;
}

TEST(MeshHull, FlippedTriangleIsNamed) {
  TriangleMesh m = box(10.0, 4.0, 3.0, -1.0);
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  const std::string e = meshError([&] { checkClosedMesh(m, "hull.mesh"); });
  EXPECT_NE(e.find("3 edges join triangles of opposite orientation (flipped normals)"), std::string::npos) << e;
}

TEST(MeshHull, InsideOutMeshIsNamed) {
  TriangleMesh m = box(10.0, 4.0, 3.0, -1.0);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  const std::string e = meshError([&] { checkClosedMesh(m, "hull.mesh"); });
  EXPECT_NE(e.find("normals point into the hull"), std::string::npos) << e;
}

TEST(MeshHull, MeshAboveOrBelowTheWaterlineIsNamed) {
  const std::string above = meshError([&] { displacedVolumeMesh(box(10.0, 4.0, 3.0, 0.5), "hull.mesh"); });
  EXPECT_NE(above.find("entirely above the waterline"), std::string::npos) << above;
  const std::string below = meshError([&] { displacedVolumeMesh(box(10.0, 4.0, 3.0, -4.0), "hull.mesh"); });
  EXPECT_NE(below.find("entirely below the waterline"), std::string::npos) << below;
}

// Two closed boxes that overlap: each is closed, but the waterline crosses itself.
TEST(MeshHull, SelfIntersectingWaterlineIsNamed) {
  TriangleMesh m = box(10.0, 4.0, 3.0, -1.0);
  const TriangleMesh second = box(10.0, 4.0, 3.0, -1.0, 5.0, 1.0);
  const int offset = static_cast<int>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), second.vertices.begin(), second.vertices.end());
  for (auto t : second.triangles) m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  checkClosedMesh(m, "hull.mesh");  // closed and oriented: only the waterline shows the problem
  const std::string e = meshError([&] { displacedVolumeMesh(m, "hull.mesh"); });
  EXPECT_NE(e.find("waterline intersects itself"), std::string::npos) << e;
}

// A ship drawn in millimetres but read as metres: rho V is 1e9 times the given mass.
TEST(MeshHull, WrongUnitsAreSuspectedFromTheDisplacement) {
  MassProperties mass;
  mass.displacement_mass = 1025.0 * 20.0 * 6.0 * 2.0;
  mass.displacement_given = true;
  const double volume_read_as_metres = 20.0 * 6.0 * 2.0 * 1e9;
  std::string e = meshError([&] { checkMeshDisplacement(volume_read_as_metres, mass, Water{}, "hull.mesh", "hull.units"); });
  EXPECT_NE(e.find("wrong units suspected (hull.units)"), std::string::npos) << e;
  mass.displacement_given = false;
  e = meshError([&] { checkMeshDisplacement(volume_read_as_metres, mass, Water{}, "hull.mesh", "hull.units"); });
  EXPECT_NE(e.find("outside 1e-4 .. 1e7 m^3"), std::string::npos) << e;
  EXPECT_EQ(meshError([&] { checkMeshDisplacement(240.0, mass, Water{}, "hull.mesh", "hull.units"); }), "");
}
