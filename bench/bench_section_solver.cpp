// Benchmarks of the 2D section solver: time per section per frequency at the default panel
// count, its scaling with the panel count, and where the time goes (Green-function evaluations
// versus the linear solve).
#include <cmath>
#include <complex>
#include <cstdio>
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

void benchSectionSolver() {
  const SectionContour section = midshipSection();
  const Water water;
  const std::vector<double> omegas = {0.3, 0.6, 0.9, 1.2, 1.5, 2.0};
  std::printf("S-175-like midship section, %zu frequencies 0.3-2.0 rad/s, median of 20 runs\n", omegas.size());
  std::printf("%8s %10s %18s\n", "panels", "lid pts", "us per frequency");
  for (int panels : {20, 30, 40, 48, 60, 80}) {
    SectionSolverOptions options;
    options.panels.panels = panels;
    const SectionSolver solver(section, options);
    const double seconds = medianSeconds([&] {
      for (double omega : omegas) solver.solve(omega, water);
    }, 20);
    std::printf("%8d %10zu %18.1f%s\n", panels, solver.panels().lid_points.size(), 1e6 * seconds / omegas.size(),
                panels == PanelOptions().panels ? "   (default)" : "");
  }
  // Where the time goes at the default panel count: one f(Z) per field point and panel vertex
  // (the Green-function work) against the dense complex least-squares solve.
  const SectionSolver solver(section);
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
  std::printf("default panels: %d f(Z) evaluations %.1f us (incl. ln Z, exp), least squares %.1f us, whole solve %.1f us\n",
              pairs, 1e6 * green_seconds, 1e6 * solve_seconds, 1e6 * total);
}

const BenchmarkRegistration kRegistration("section_solver", benchSectionSolver);

}  // namespace
}  // namespace bench
}  // namespace drift_seakeeping
