// Benchmark of the hull model and the strip sections on the S-175 (config/s175.yaml): the time to
// build the hull surface and mesh once, and to cut the ordinary (beta = 0) and ASM (beta = 5 deg)
// strip sets, which happens for every new drift angle (target: a small fraction of the section
// solves that follow, under 5 ms for 30 strips).
#include <cstdio>
#include <string>

#include "benchmark.hpp"
#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/section_solver.hpp"
#include "drift_seakeeping/strip_sections.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping {
namespace bench {
using namespace drift_seakeeping::core;
namespace {

size_t contourPoints(const StripSet& set) {
  size_t count = 0;
  for (const auto& strip : set.strips)
    for (const auto& piece : strip.contour.pieces) count += piece.points.size();
  return count;
}

void benchHullSections() {
  const HullDescription description = loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  const Hull hull(description.hull);
  std::printf("S-175: %zu mesh stations x %zu girth points, %zu vertices, %zu triangles\n", hull.meshStations().size(),
              hull.girthFractions().size(), hull.mesh().vertices.size(), hull.mesh().triangles.size());
  const double build = medianSeconds([&] { Hull rebuilt(description.hull); }, 21);
  const double hydrostatics =
      medianSeconds([&] { computeHydrostatics(hull, description.mass, description.water); }, 21);
  std::printf("hull surface and mesh: %.2f ms, hydrostatics: %.2f ms (median of 21)\n", 1e3 * build,
              1e3 * hydrostatics);
  const double lcg = description.mass.lcg;
  std::printf("%12s %8s %14s %16s\n", "drift [deg]", "strips", "ms per set", "contour points");
  for (double drift_deg : {0.0, 5.0, 10.0})
    for (int strips : {kDefaultStripCount, 60}) {
      const double beta = drift_deg * kPi / 180.0;
      const double seconds = medianSeconds([&] { buildStrips(hull, beta, strips, lcg); }, 51);
      std::printf("%12.1f %8d %14.3f %16zu\n", drift_deg, strips, 1e3 * seconds,
                  contourPoints(buildStrips(hull, beta, strips, lcg)));
    }
  // for scale: what follows for every new drift angle, the section solver set-up (validation and
  // panelling of each contour) and one frequency per strip
  const StripSet asm_strips = buildStrips(hull, 5.0 * kPi / 180.0, kDefaultStripCount, lcg);
  const double setup = medianSeconds(
      [&] {
        for (const auto& strip : asm_strips.strips)
          if (!strip.empty()) SectionSolver solver(strip.contour);
      },
      5);
  const double solve = medianSeconds(
      [&] {
        for (const auto& strip : asm_strips.strips)
          if (!strip.empty()) SectionSolver(strip.contour).solve(0.6, description.water);
      },
      5);
  std::printf("%d ASM strips at 5 deg: section solver set-up %.2f ms, set-up and one frequency %.2f ms\n",
              kDefaultStripCount, 1e3 * setup, 1e3 * solve);
}

const BenchmarkRegistration kRegistration("hull_sections", benchHullSections);

}  // namespace
}  // namespace bench
}  // namespace drift_seakeeping
