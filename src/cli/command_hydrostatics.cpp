// `drift_seakeeping_cli hydrostatics`: hydrostatic particulars, restoring and mass matrices of a
// hull file as `name,value,unit` CSV rows (SI units, body axes of conventions.hpp, about G).
#include <cstdio>
#include <iostream>
#include <string>

#include "cli_args.hpp"
#include "commands.hpp"
#include "drift_seakeeping/hull_checks.hpp"
#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping {
namespace cli {
using namespace drift_seakeeping::core;

namespace {

const char* kHydrostaticsUsage =
    "usage: drift_seakeeping_cli hydrostatics --hull FILE.yaml\n"
    "FILE.yaml: hull description (docs/reference/HULL_FORMAT.md), e.g. config/s175.yaml.\n"
    "Output: CSV rows name,value,unit; lcb and lcf in m from the AP, kb and kg above the base line;\n"
    "restoring_ij and mass_ij are the 6x6 matrices about G (i, j = 1 surge ... 6 yaw; heave up, pitch\n"
    "bow down); only non-zero entries are printed. Warnings about the mass properties go to stderr.\n";

void row(const std::string& name, double value, const std::string& unit) {
  std::printf("%s,%.10g,%s\n", name.c_str(), value, unit.c_str());
}

// Unit of entry (i, j) of a 6x6 matrix whose translational block has unit `force`, e.g. N/m.
std::string matrixUnit(int i, int j, const std::string& translation, const std::string& mixed,
                       const std::string& rotation) {
  const int rotations = (i >= kRoll) + (j >= kRoll);
  return rotations == 0 ? translation : (rotations == 1 ? mixed : rotation);
}

void printMatrix(const std::string& prefix, const Eigen::Matrix<double, 6, 6>& m, const std::string& translation,
                 const std::string& mixed, const std::string& rotation) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (m(i, j) != 0.0)
        row(prefix + std::to_string(i + 1) + std::to_string(j + 1), m(i, j),
            matrixUnit(i, j, translation, mixed, rotation));
}


int runHydrostaticsCommand(int argc, char** argv) {
  const Arguments args(argc, argv, 2, {"hull", "help"}, {"help"});
  if (args.has("help")) {
    std::cout << kHydrostaticsUsage;
    return 0;
  }
  const HullDescription description = loadHullArgument(args);
  const Hull hull(description.hull);
  const Hydrostatics h = computeHydrostatics(hull, description.mass, description.water);
  printWarnings(hullConsistencyWarnings(description, hull, h));
  std::printf("# hull: %s\nname,value,unit\n", hull.name().c_str());
  row("length_between_perpendiculars", hull.lengthBetweenPerpendiculars(), "m");
  row("draft", hull.draft(), "m");
  row("mass", description.mass.displacement_mass, "kg");
  row("displacement_mass", h.displacement_mass, "kg");
  row("volume", h.volume, "m3");
  row("lcb", h.lcb, "m");
  row("kb", h.kb, "m");
  row("lcg", description.mass.lcg, "m");
  row("kg", description.mass.kg, "m");
  row("waterplane_area", h.waterplane_area, "m2");
  row("lcf", h.lcf, "m");
  row("waterplane_inertia_transverse", h.waterplane_inertia_transverse, "m4");
  row("waterplane_inertia_longitudinal", h.waterplane_inertia_longitudinal, "m4");
  row("bm_transverse", h.bm_transverse, "m");
  row("bm_longitudinal", h.bm_longitudinal, "m");
  row("km_transverse", h.km_transverse, "m");
  row("gm_transverse", h.gm_transverse, "m");
  row("gm_longitudinal", h.gm_longitudinal, "m");
  row("max_waterline_breadth", h.max_waterline_breadth, "m");
  row("midship_area", h.midship_area, "m2");
  row("wetted_surface", h.wetted_surface, "m2");
  row("block_coefficient", h.block_coefficient, "-");
  row("midship_coefficient", h.midship_coefficient, "-");
  row("waterplane_coefficient", h.waterplane_coefficient, "-");
  row("prismatic_coefficient", h.prismatic_coefficient, "-");
  printMatrix("restoring_", h.restoring, "N/m", "N", "N*m/rad");
  printMatrix("mass_", h.mass_matrix, "kg", "kg*m", "kg*m2");
  return 0;
}

const CommandRegistration kRegistration("hydrostatics",
                                        "hydrostatics, restoring and mass matrices of a hull file (CSV)",
                                        runHydrostaticsCommand);
}  // namespace

}  // namespace cli
}  // namespace drift_seakeeping
