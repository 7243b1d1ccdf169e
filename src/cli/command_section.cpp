// `drift_seakeeping_cli section`: 2D added mass, damping and beam-sea exciting forces of one
// section (per unit length, SI, section axes y port / z up, indices 2 sway, 3 heave, 4 roll).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "contour_csv.hpp"
#include "drift_seakeeping/section_solver.hpp"
#include "drift_seakeeping/request_limits.hpp"

namespace drift_seakeeping {
namespace cli {
using namespace drift_seakeeping::core;

namespace {

std::string sectionUsage() {
  const PanelOptions defaults;
  return "usage: drift_seakeeping_cli section --contour FILE.csv --omega LIST|START:STOP:STEP\n"
         "         [--rho 1025] [--g 9.81] [--panels " + std::to_string(defaults.panels) + "] [--lid-points " +
         std::to_string(defaults.lid_points_per_piece) + "] [--roll-axis Y,Z]\n"
         "--panels N: base panel count; panels are added on small bilge radii, along straight\n"
         "sides and near the waterline for the shortest wave of --omega (adaptive refinement,\n"
         "docs/theory/SECTION_SOLVER.md), so the solver uses N or more, the same for every frequency.\n"
         "FILE.csv: header 'y,z', points in m, y to port, z up, z <= 0 in the water, from one\n"
         "waterline point to the other. Output: CSV per frequency, per unit length, roll about the\n"
         "roll axis; fp* = exciting force for waves travelling towards +y, fm* towards -y, per m of\n"
         "wave amplitude, phase relative to the wave crest at y = 0, time factor exp(+i omega t).\n";
}

void printRow(const SectionHydrodynamics& h) {
  std::printf("%.10g", h.omega);
  for (const Eigen::Matrix3d* m : {&h.added_mass, &h.damping})
    for (int l = 0; l < 3; ++l)
      for (int j = 0; j < 3; ++j) std::printf(",%.10g", (*m)(l, j));
  for (const Vector3cd* f : {&h.exciting_force_towards_plus_y, &h.exciting_force_towards_minus_y})
    for (int l = 0; l < 3; ++l) std::printf(",%.10g,%.10g", (*f)(l).real(), (*f)(l).imag());
  std::printf("\n");
}


// Interior lid points per surface-piercing piece: 5 by default; beyond 100 the least-squares
// system only grows (the irregular frequencies are removed with a few).
constexpr int kMaxLidPoints = 100;

int runSectionCommand(int argc, char** argv) {
  const Arguments args(argc, argv, 2, {"contour", "omega", "rho", "g", "panels", "lid-points", "roll-axis", "help"},
                       {"help"});
  if (args.has("help")) {
    std::cout << sectionUsage();
    return 0;
  }
  Water water;
  water.density = args.number("rho", water.density);
  water.gravity = args.number("g", water.gravity);
  if (water.density <= 0.0) throw UsageError("--rho must be > 0");
  if (water.gravity <= 0.0) throw UsageError("--g must be > 0");
  SectionSolverOptions options;
  options.panels.panels = args.integer("panels", options.panels.panels);
  // the model's panel range (request_limits.hpp); the refinement adds at most about 3 times as many
  if (options.panels.panels < kMinPanels || options.panels.panels > kMaxPanels)
    throw UsageError("--panels must be an integer in [" + std::to_string(kMinPanels) + ", " +
                     std::to_string(kMaxPanels) + "], got " + std::to_string(options.panels.panels));
  options.panels.lid_points_per_piece = args.integer("lid-points", options.panels.lid_points_per_piece);
  if (options.panels.lid_points_per_piece < 0 || options.panels.lid_points_per_piece > kMaxLidPoints)
    throw UsageError("--lid-points must be an integer in [0, " + std::to_string(kMaxLidPoints) + "], got " +
                     std::to_string(options.panels.lid_points_per_piece));
  if (args.has("roll-axis")) {
    const std::vector<double> axis = parseNumberList(args.text("roll-axis"), "--roll-axis");
    if (axis.size() != 2) throw UsageError("--roll-axis must be Y,Z");
    options.roll_axis = Eigen::Vector2d(axis[0], axis[1]);
  }
  const std::vector<double> omegas = args.numberList("omega");
  // panels fine enough for the shortest wave of the request (PanelOptions::shortest_wave_number)
  for (double omega : omegas) {
    if (omega <= 0.0) throw UsageError("--omega: frequencies must be > 0 rad/s, got " + std::to_string(omega));
    const double wavenumber = deepWaterWavenumber(omega, water.gravity);
    if (!std::isfinite(wavenumber)) {
      char value[32];
      std::snprintf(value, sizeof(value), "%.6g", omega);
      throw UsageError(std::string("--omega: ") + value + " rad/s is too large (omega^2/g overflows)");
    }
    options.panels.shortest_wave_number = std::max(options.panels.shortest_wave_number, wavenumber);
  }
  const SectionSolver solver(readContourCsv(args.text("contour")), options);
  std::printf(
      "omega,a22,a23,a24,a32,a33,a34,a42,a43,a44,b22,b23,b24,b32,b33,b34,b42,b43,b44,"
      "fp2_re,fp2_im,fp3_re,fp3_im,fp4_re,fp4_im,fm2_re,fm2_im,fm3_re,fm3_im,fm4_re,fm4_im\n");
  for (double omega : omegas) printRow(solver.solve(omega, water));
  return 0;
}

const CommandRegistration kRegistration(
    "section", "2D added mass, damping and beam-sea exciting forces of one section contour", runSectionCommand);
}  // namespace

}  // namespace cli
}  // namespace drift_seakeeping
