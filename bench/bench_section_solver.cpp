// Benchmarks of the 2D section solver: time per section per frequency at the default panel
// count, its scaling with the panel count, and where the time goes (Green-function evaluations
// versus the linear solve).
#include <cmath>
#include <complex>
#include <cstdio>
#include <tuple>
#include <vector>

#include <Eigen/Cholesky>

#include "benchmark.hpp"
#include "drift_seakeeping/exponential_integral.hpp"
#include "drift_seakeeping/section_solver.hpp"

namespace drift_seakeeping {
namespace bench {
using namespace drift_seakeeping::core;
namespace {

// A ship-like section: S-175 midship proportions (B = 25.4 m, T = 9.5 m, bilge radius 2.5 m).
SectionContour midshipSection() {
  const double half_breadth = 12.7, draft = 9.5, bilge = 2.5;
  std::vector<Eigen::Vector2d> pts;
  pts.emplace_back(-half_breadth, 0.0);
  for (int i = 0; i <= 16; ++i) {  // starboard bilge
    const double a = kPi + 0.5 * kPi * i / 16.0;
    pts.emplace_back(-half_breadth + bilge + bilge * std::cos(a), -draft + bilge + bilge * std::sin(a));
  }
  for (int i = 0; i <= 16; ++i) {  // port bilge
    const double a = 1.5 * kPi + 0.5 * kPi * i / 16.0;
    pts.emplace_back(half_breadth - bilge + bilge * std::cos(a), -draft + bilge + bilge * std::sin(a));
  }
  pts.emplace_back(half_breadth, 0.0);
  return SectionContour::singlePiece(pts);
}

// Heeled rectangle B = 20 m, 10 m deep upright, 1 m bilge radii, heeled 10 deg (the small-bilge
// section of test_section_straight_segments): sides and bottom by their end points, bilges every
// 2.5 cm.
SectionContour heeledSmallBilgeSection() {
  const double half = 10.0, depth = 10.0, radius = 1.0, heel = 10.0 * kPi / 180.0;
  const double c = std::cos(heel), s = std::sin(heel);
  std::vector<Eigen::Vector2d> pts;
  auto add = [&](const Eigen::Vector2d& p) { pts.emplace_back(p.x() * c - p.y() * s, p.x() * s + p.y() * c); };
  add({-half, half * s / c});
  for (int k = 0; k < 63; ++k) {
    const double a = kPi + 0.5 * kPi * k / 63;
    add(Eigen::Vector2d(-half + radius, -depth + radius) + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  for (int k = 0; k < 63; ++k) {
    const double a = 1.5 * kPi + 0.5 * kPi * k / 63;
    add(Eigen::Vector2d(half - radius, -depth + radius) + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  add({half, -depth + radius});
  add({half, -half * s / c});
  pts.front().y() = 0.0;
  pts.back().y() = 0.0;
  return SectionContour::singlePiece(pts);
}

SectionContour semicircleSection() {  // R = 1, 400 points
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= 400; ++i) pts.emplace_back(-std::cos(kPi * i / 400), -std::sin(kPi * i / 400));
  return SectionContour::singlePiece(pts);
}

// The base distribution alone (no adaptive refinement): exactly `panels` panels.
SectionSolverOptions plainPanels(int panels) {
  SectionSolverOptions options;
  options.panels.panels = panels;
  options.panels.max_turn_per_panel_deg = 0.0;
  options.panels.straight_density = 1.0;
  return options;
}

void benchSectionSolver() {
  const SectionContour section = midshipSection();
  const Water water;
  const std::vector<double> omegas = {0.3, 0.6, 0.9, 1.2, 1.5, 2.0};
  std::printf("S-175-like midship section, %zu frequencies 0.3-2.0 rad/s, median of 20 runs\n", omegas.size());
  std::printf("%8s %10s %18s\n", "panels", "lid pts", "us per frequency");
  for (int panels : {20, 30, 40, 48, 60, 80, 96}) {
    const SectionSolverOptions options = plainPanels(panels);
    const SectionSolver solver(section, options);
    const double seconds = medianSeconds([&] {
      for (double omega : omegas) solver.solve(omega, water);
    }, 20);
    std::printf("%8d %10zu %18.1f%s\n", panels, solver.panels().lid_points.size(), 1e6 * seconds / omegas.size(),
                panels == PanelOptions().panels ? "   (default base count)" : "");
  }
  // The default discretisation (base count plus the adaptive refinement of user-drawn sections)
  // against the plain base count, in the same run (the machine is shared: ratios, not times).
  std::printf("default discretisation vs plain %d panels, same run:\n", PanelOptions().panels);
  std::printf("%-34s %8s %12s %12s %8s\n", "section", "panels", "us default", "us plain", "ratio");
  // the semicircle (R = 1 m) at omega^2 R/g = 0.1-3.5, the others at the frequencies above
  const std::vector<double> semicircle_omegas = {1.0, 2.0, 3.0, 4.0, 5.0, 5.86};
  const std::vector<std::tuple<const char*, SectionContour, const std::vector<double>*>> sections = {
      {"semicircle R = 1 m (400 points)", semicircleSection(), &semicircle_omegas},
      {"S-175-like midship (2.5 m bilge)", midshipSection(), &omegas},
      {"heeled rectangle, 1 m bilges", heeledSmallBilgeSection(), &omegas}};
  for (const auto& [name, contour, frequencies] : sections) {
    const SectionSolver adaptive(contour), plain(contour, plainPanels(PanelOptions().panels));
    const double t_adaptive = medianSeconds([&] {
      for (double omega : *frequencies) adaptive.solve(omega, water);
    }, 20);
    const double t_plain = medianSeconds([&] {
      for (double omega : *frequencies) plain.solve(omega, water);
    }, 20);
    std::printf("%-34s %8d %12.1f %12.1f %8.2f\n", name, adaptive.panels().panelCount(),
                1e6 * t_adaptive / frequencies->size(), 1e6 * t_plain / frequencies->size(), t_adaptive / t_plain);
  }
  // Where the time goes at the plain base count: one f(Z) per field point and panel vertex
  // (the Green-function work) against the dense complex least-squares solve.
  const SectionSolver solver(section, plainPanels(PanelOptions().panels));
  const int rows = solver.panels().panelCount() + static_cast<int>(solver.panels().lid_points.size());
  const int pairs = rows * static_cast<int>(solver.panels().vertices.size());
  std::vector<std::complex<double>> zs;
  for (int i = 0; i < pairs; ++i) zs.emplace_back(0.02 + 0.05 * (i % 37), 0.03 * (i % 53));
  const double green_seconds = medianSeconds([&] {
    double sink = 0.0;
    for (const auto& z : zs) sink += waveFunctionTerms(z).f.real();
    if (sink == 1.2345) std::printf(" ");
  }, 50);
  const int n = solver.panels().panelCount();
  Eigen::MatrixXcd dipole = Eigen::MatrixXcd::Random(rows, n), rhs = Eigen::MatrixXcd::Random(rows, 3);
  const double solve_seconds = medianSeconds([&] {
    const Eigen::MatrixXcd normal = dipole.adjoint() * dipole;
    const Eigen::MatrixXcd x = normal.llt().solve(dipole.adjoint() * rhs);
    if (x(0, 0).real() == 1.2345) std::printf(" ");
  }, 50);
  const double total = medianSeconds([&] { solver.solve(0.9, water); }, 50);
  std::printf("%d plain panels: %d f(Z) evaluations %.1f us (incl. ln Z, exp), least squares %.1f us, whole solve %.1f us\n",
              n, pairs, 1e6 * green_seconds, 1e6 * solve_seconds, 1e6 * total);
}

const BenchmarkRegistration kRegistration("section_solver", benchSectionSolver);

}  // namespace
}  // namespace bench
}  // namespace drift_seakeeping
