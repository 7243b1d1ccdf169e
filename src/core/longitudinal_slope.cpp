// The hull's longitudinal slope at a strip's panels (longitudinal_slope.hpp).
#include "drift_seakeeping/longitudinal_slope.hpp"

#include <cmath>
#include <optional>

namespace drift_seakeeping::core {
namespace {

// The signed distance t from p along the unit normal n to the nearest crossing of the line
// p + t n with the contour, |t| <= reach; none if there is none.
std::optional<double> normalDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& n, const SectionContour& contour,
                                     double reach) {
  std::optional<double> best;
  for (const ContourPiece& piece : contour.pieces) {
    const size_t m = piece.points.size();
    const size_t segments = piece.closed ? m : (m > 0 ? m - 1 : 0);
    for (size_t k = 0; k < segments; ++k) {
      const Eigen::Vector2d& a = piece.points[k];
      const Eigen::Vector2d edge = piece.points[(k + 1) % m] - a;
      // p + t n = a + u edge
      const double det = -n.x() * edge.y() + n.y() * edge.x();
      if (std::abs(det) < 1e-12 * edge.norm()) continue;  // parallel
      const Eigen::Vector2d r = a - p;
      const double t = (-r.x() * edge.y() + r.y() * edge.x()) / det;
      const double u = (n.x() * r.y() - n.y() * r.x()) / det;
      if (u < -1e-9 || u > 1.0 + 1e-9 || std::abs(t) > reach) continue;
      if (!best || std::abs(t) < std::abs(*best)) best = t;
    }
  }
  return best;
}

}  // namespace

Eigen::VectorXd longitudinalNormals(const SectionPanels& panels, const StripSection& strip) {
  Eigen::VectorXd normals = Eigen::VectorXd::Zero(panels.panelCount());
  const double h = strip.slope_step;
  if (!(h > 0.0)) return normals;
  const double reach = 10.0 * h;
  for (int j = 0; j < panels.panelCount(); ++j) {
    const Eigen::Vector2d& p = panels.midpoints[j];
    const Eigen::Vector2d& n = panels.normals[j];
    const std::optional<double> ahead = normalDistance(p, n, strip.contour_ahead, reach);
    const std::optional<double> behind = normalDistance(p, n, strip.contour_behind, reach);
    double rate = 0.0;  // r_x . n
    if (ahead && behind) {
      rate = (*ahead - *behind) / (2.0 * h);
    } else if (ahead) {
      rate = *ahead / h;
    } else if (behind) {
      rate = -*behind / h;
    }
    normals(j) = -rate;
  }
  return normals;
}

}  // namespace drift_seakeeping::core
