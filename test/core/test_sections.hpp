// Section shapes and unit water shared by the section tests (R = 1, rho = g = 1).
#pragma once

#include <cmath>
#include <vector>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/section_geometry.hpp"

namespace drift_seakeeping_test {

inline drift_seakeeping::core::Water unitWater() {
  drift_seakeeping::core::Water water;
  water.density = 1.0;
  water.gravity = 1.0;
  return water;
}

/// Half-immersed circle of radius 1 given by `points` + 1 points, starboard waterline end first.
inline drift_seakeeping::core::SectionContour semicircle(int points) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= points; ++i) {
    const double angle = drift_seakeeping::core::kPi * i / points;
    pts.emplace_back(-std::cos(angle), -std::sin(angle));
  }
  return drift_seakeeping::core::SectionContour::singlePiece(pts);
}

/// Two quarter-ellipses of draft 1: half-beam `starboard` on the -y side, `port` on the +y side
/// (FORMULATION.md §6.3's unsymmetrical sections), `points` points per quarter.
inline drift_seakeeping::core::SectionContour quarterEllipses(double starboard, double port, int points = 100) {
  const double quarter = 0.5 * drift_seakeeping::core::kPi;
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= points; ++i) pts.emplace_back(-starboard * std::cos(quarter * i / points), -std::sin(quarter * i / points));
  for (int i = 1; i <= points; ++i) pts.emplace_back(port * std::sin(quarter * i / points), -std::cos(quarter * i / points));
  return drift_seakeeping::core::SectionContour::singlePiece(pts);
}

}  // namespace drift_seakeeping_test
