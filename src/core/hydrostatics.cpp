// Hydrostatics from the closed hull mesh (see hydrostatics.hpp).
#include "drift_seakeeping/hydrostatics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "drift_seakeeping/strip_sections.hpp"

namespace drift_seakeeping::core {
namespace {

using Eigen::Vector3d;

// Exact area moments of the waterplane polygon (the lid triangles, z = 0), about x = x_ref.
struct WaterplaneMoments {
  double area = 0.0, x = 0.0, y = 0.0, xx = 0.0, yy = 0.0, xy = 0.0;  // Int 1, x, y, x^2, y^2, xy dA
  double max_half_breadth = 0.0;
};

WaterplaneMoments integrateWaterplane(const HullMesh& mesh, double x_ref) {
  WaterplaneMoments w;
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    if (mesh.kinds[i] != HullFaceKind::kLid) continue;
    const auto& t = mesh.triangles[i];
    double x[3], y[3];
    for (int k = 0; k < 3; ++k) {
      x[k] = mesh.vertices[t[k]].x() - x_ref;
      y[k] = mesh.vertices[t[k]].y();
      w.max_half_breadth = std::max(w.max_half_breadth, std::abs(y[k]));
    }
    // signed area (normal +z) and the standard triangle moment formulas
    const double area = 0.5 * ((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]));
    w.area += area;
    w.x += area * (x[0] + x[1] + x[2]) / 3.0;
    w.y += area * (y[0] + y[1] + y[2]) / 3.0;
    w.xx += area * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[0] * x[1] + x[1] * x[2] + x[2] * x[0]) / 6.0;
    w.yy += area * (y[0] * y[0] + y[1] * y[1] + y[2] * y[2] + y[0] * y[1] + y[1] * y[2] + y[2] * y[0]) / 6.0;
    w.xy += area *
            (x[0] * (2 * y[0] + y[1] + y[2]) + x[1] * (y[0] + 2 * y[1] + y[2]) + x[2] * (y[0] + y[1] + 2 * y[2])) /
            12.0;
  }
  return w;
}

double wettedSurface(const HullMesh& mesh) {
  double area = 0.0;
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    if (mesh.kinds[i] == HullFaceKind::kLid) continue;
    const auto& t = mesh.triangles[i];
    area += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
  }
  return area;
}

// Restoring about G (see hydrostatics.hpp); waterplane moments `w` are about x = x_G, y = 0.
Eigen::Matrix<double, 6, 6> restoringAboutG(const WaterplaneMoments& w, const VolumeMoments& v, const Vector3d& g,
                                            const Water& water) {
  const double rho_g = water.density * water.gravity;
  const double z_b = v.centroid.z(), z_g = g.z();
  Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Zero();
  c(kHeave, kHeave) = rho_g * w.area;
  c(kHeave, kRoll) = c(kRoll, kHeave) = rho_g * w.y;
  c(kHeave, kPitch) = c(kPitch, kHeave) = -rho_g * w.x;
  c(kRoll, kRoll) = rho_g * (w.yy + v.volume * (z_b - z_g));
  c(kRoll, kPitch) = c(kPitch, kRoll) = -rho_g * w.xy;
  c(kPitch, kPitch) = rho_g * (w.xx + v.volume * (z_b - z_g));
  c(kRoll, kYaw) = -rho_g * v.volume * (v.centroid.x() - g.x());
  c(kPitch, kYaw) = -rho_g * v.volume * (v.centroid.y() - g.y());
  return c;
}

Eigen::Matrix<double, 6, 6> massMatrixAboutG(const MassProperties& mass) {
  const double m = mass.displacement_mass;
  Eigen::Matrix<double, 6, 1> diagonal;
  diagonal << m, m, m, m * mass.radius_roll * mass.radius_roll, m * mass.radius_pitch * mass.radius_pitch,
      m * mass.radius_yaw * mass.radius_yaw;
  return diagonal.asDiagonal();
}

}  // namespace

Hydrostatics computeHydrostatics(const Hull& hull, const MassProperties& mass, const Water& water) {
  const HullMesh& mesh = hull.mesh();
  const double draft = hull.draft(), lpp = hull.lengthBetweenPerpendiculars();
  const VolumeMoments volume = mesh.volumeMoments();
  const Vector3d g(mass.lcg, 0.0, mass.kg - draft);
  const WaterplaneMoments about_g = integrateWaterplane(mesh, g.x());

  Hydrostatics h;
  h.volume = volume.volume;
  h.displacement_mass = water.density * volume.volume;
  h.lcb = volume.centroid.x();
  h.kb = volume.centroid.z() + draft;
  h.waterplane_area = about_g.area;
  h.lcf = g.x() + about_g.x / about_g.area;
  h.waterplane_inertia_transverse = about_g.yy;
  // parallel-axis shift from G's station to the centre of flotation
  h.waterplane_inertia_longitudinal = about_g.xx - about_g.area * std::pow(h.lcf - g.x(), 2);
  h.bm_transverse = h.waterplane_inertia_transverse / h.volume;
  h.bm_longitudinal = h.waterplane_inertia_longitudinal / h.volume;
  h.km_transverse = h.kb + h.bm_transverse;
  h.gm_transverse = h.km_transverse - mass.kg;
  h.gm_longitudinal = h.kb + h.bm_longitudinal - mass.kg;

  h.max_waterline_breadth = 2.0 * about_g.max_half_breadth;
  h.midship_area = cutHull(hull, 0.0, 0.0, 0.5 * lpp).area;
  const double breadth = h.max_waterline_breadth;
  h.block_coefficient = h.volume / (lpp * breadth * draft);
  h.midship_coefficient = h.midship_area / (breadth * draft);
  h.waterplane_coefficient = h.waterplane_area / (lpp * breadth);
  h.prismatic_coefficient = h.midship_area > 0.0 ? h.volume / (h.midship_area * lpp) : 0.0;
  h.wetted_surface = wettedSurface(mesh);

  h.restoring = restoringAboutG(about_g, volume, g, water);
  h.mass_matrix = massMatrixAboutG(mass);
  return h;
}

}  // namespace drift_seakeeping::core
