// `drift_seakeeping_cli export`: the hull's results in other programs' formats (docs/reference/INTEROP.md).
//   --format wamit  one WAMIT file set (.1 .3 .4 .hst .gdf .pot .info) per (speed, drift) condition
//   --format stl    the closed hull mesh (hull frame, m), ASCII or --binary
//   --format gazebo constant coefficients for VRX (Gazebo classic and gz), gz-sim Hydrodynamics and
//                   uuv_simulator
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>

#include "cli_args.hpp"
#include "commands.hpp"
#include "drift_seakeeping/hull_checks.hpp"
#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/mesh_export.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/ship_condition.hpp"
#include "drift_seakeeping/simulator_constants.hpp"
#include "drift_seakeeping/wamit_export.hpp"

namespace drift_seakeeping {
namespace cli {
using namespace drift_seakeeping::core;
namespace {

// The options every command of this file shares (a function: the method list is the registry's
// at run time).
std::string exportOptionsHelp() {
  return std::string(
    "usage: drift_seakeeping_cli export --hull FILE.yaml --format wamit|stl|gazebo --out DIR [options]\n"
    "  --format F              wamit: .1 .3 .4 .hst .gdf .pot .info per (speed, drift) condition;\n"
    "                          stl: the closed hull mesh <name>.stl (x from the AP, z up from the waterline, m)\n"
    "                          gazebo: constant coefficients for VRX (usv_gazebo_plugins on Gazebo classic,\n"
    "                          vrx::SimpleHydrodynamics on gz), gz-sim Hydrodynamics and uuv_simulator\n"
    "                          (one --speed and --drift-deg; docs/reference/INTEROP.md)\n"
    "  --out DIR               output directory (created)\n"
    "  --name BASE             file base name (default: the hull name; wamit adds _U<speed>_drift<deg>)\n"
    "  --binary                stl: binary instead of ASCII\n"
    "wamit options:\n"
    "  --speed LIST            speeds U along the track [m/s] (default 0); one file set per speed and drift\n"
    "  --drift-deg LIST        drift angles atan2(v, u), > 0 moving towards port (default 0)\n"
    "  --headings LIST         wave headings [deg] from +x to the wave travel direction, CCW (default 180)\n"
    ) + methodOptionHelp() + std::string(
    "  --omega LIST            wave frequencies [rad/s] (default: 59 from 1/30 to all of the highest encounter\n"
    "                          frequency the sections resolve, S-175 0.103-3.085, wide enough for the\n"
    "                          Kramers-Kronig check of the .1 file, docs/reference/INTEROP.md); the .1 file is\n"
    "                          evaluated at these as encounter frequencies; frequencies the sections cannot\n"
    "                          resolve at a speed and heading are left out (stderr, .info)\n"
    "  --periods P             wave (default): .3/.4 keyed by the wave period; encounter: by 2 pi/|omega_e|\n"
    "                          (one heading; .1 then uses the same encounter periods)\n"
    "  --ulen L                WAMIT length scale ULEN [m] (default 1)\n"
    "  --strips N, --panels N, --frequency-step W, --threads N   as for `motions`\n");
}

const std::set<std::string> kKnown = {"hull",   "format", "out",   "name",     "binary", "speed",
                                      "drift-deg", "headings", "method", "omega", "periods", "ulen",
                                      "strips", "panels", "frequency-step", "threads", "help", kAcceptImplausibleHull};

std::string conditionName(const std::string& base, double speed, double drift_deg) {
  char text[64];
  std::snprintf(text, sizeof(text), "_U%.2f_drift%.1f", speed, drift_deg);
  return base + text;
}

// Spaces and slashes are not safe in file names.
std::string fileSafe(std::string name) {
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return name;
}

// the hull file's model block and --strips, --panels, --frequency-step, --threads
SeakeepingOptions optionsFrom(const Arguments& args) { return modelOptionsArgument(args); }

WamitRequest wamitRequestFrom(const Arguments& args, const SeakeepingModel& model) {
  WamitRequest r;
  r.method = methodArgument(args);
  r.headings.clear();
  for (double deg : args.has("headings") ? args.numberList("headings") : std::vector<double>{180.0})
    r.headings.push_back(toRadians(deg));
  r.omegas = args.has("omega") ? args.numberList("omega") : defaultWamitFrequencies(model);
  r.ulen = args.number("ulen", 1.0);
  const std::string periods = args.text("periods", "wave");
  if (periods == "encounter") {
    r.periods = WamitPeriods::kEncounter;
  } else if (periods != "wave") {
    throw UsageError("--periods must be wave or encounter, got '" + periods + "'");
  }
  return r;
}

int exportWamit(const Arguments& args) {
  const std::string out = args.text("out");
  SeakeepingModel model(loadHullArgument(args), optionsFrom(args));
  checkModelHull(args, model);
  WamitRequest request = wamitRequestFrom(args, model);
  const std::vector<double> speeds = args.has("speed") ? args.numberList("speed") : std::vector<double>{0.0};
  const std::vector<double> drifts =
      args.has("drift-deg") ? args.numberList("drift-deg") : std::vector<double>{0.0};
  const std::string base = fileSafe(args.text("name", model.description().hull.name));
  for (double speed : speeds)
    for (double drift_deg : drifts) {
      if (!driftAngleInRange(toRadians(drift_deg))) throw UsageError("--drift-deg must lie between -90 and 90");
      request.speed = speed;
      request.drift_angle = toRadians(drift_deg);
      WamitExport data;
      try {
        data = computeWamitExport(model, request);
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--") + e.what());
      }
      if (!data.skipped_omegas.empty())
        std::cerr << "warning: U = " << speed << " m/s, drift " << drift_deg << " deg: " << data.skipped_omegas.size()
                  << " frequencies skipped (|omega_e| below the reliable limit), listed in the .info file\n";
      if (!data.unresolved_omegas.empty())
        std::cerr << "warning: U = " << speed << " m/s, drift " << drift_deg << " deg: " << data.unresolved_omegas.size()
                  << " frequencies left out (an encounter frequency above the " << model.maxEncounterFrequency()
                  << " rad/s the sections resolve), listed in the .info file\n";
      for (const std::string& path : writeWamitFileSet(out, conditionName(base, speed, drift_deg), data))
        std::cout << path << "\n";
    }
  return 0;
}

int exportStl(const Arguments& args) {
  const std::string out = args.text("out");
  const HullDescription description = loadHullArgument(args);
  const Hull hull(description.hull);
  printWarnings(hullConsistencyWarnings(description, hull, computeHydrostatics(hull, description.mass, description.water)));
  const std::string base = fileSafe(args.text("name", description.hull.name));
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) throw std::runtime_error("--out: cannot create directory " + out + ": " + error.message());
  const std::string path = (std::filesystem::path(out) / (base + ".stl")).string();
  std::ofstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot write " + path);
  if (args.has("binary")) {
    writeStlBinary(file, hull.mesh(), description.hull.name);
  } else {
    writeStlAscii(file, hull.mesh(), base);
  }
  if (!file) throw std::runtime_error("error while writing " + path);
  std::cout << path << "\n";
  return 0;
}

int exportGazebo(const Arguments& args) {
  const std::string out = args.text("out");
  SeakeepingModel model(loadHullArgument(args), optionsFrom(args));
  checkModelHull(args, model);
  const StripMethod method = methodArgument(args);
  const double speed = args.number("speed", 0.0), drift_deg = args.number("drift-deg", 0.0);
  if (!driftAngleInRange(toRadians(drift_deg))) throw UsageError("--drift-deg must lie between -90 and 90");
  SimulatorConstants constants;
  try {
    constants = computeSimulatorConstants(model, method, speed, toRadians(drift_deg));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) throw std::runtime_error("--out: cannot create directory " + out + ": " + error.message());
  const std::string base = conditionName(fileSafe(args.text("name", model.description().hull.name)), speed, drift_deg);
  auto write = [&](const std::string& suffix, void (*writer)(std::ostream&, const SimulatorConstants&)) {
    const std::string path = (std::filesystem::path(out) / (base + suffix)).string();
    std::ofstream file(path);
    if (!file) throw std::runtime_error("cannot write " + path);
    writer(file, constants);
    std::cout << path << "\n";
  };
  write("_usv_gazebo_plugin.sdf", writeVrxPlugin);
  write("_vrx_gz_simple_hydrodynamics.sdf", writeVrxGzPlugin);
  write("_gz_hydrodynamics.sdf", writeGzHydrodynamics);
  write("_uuv_hydro_model.xacro", writeUuvHydroModel);
  write("_constants.csv", writeConstantsTable);
  return 0;
}

int runExport(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kKnown, {"binary", "help", kAcceptImplausibleHull});
  if (args.has("help")) {
    std::cout << exportOptionsHelp() << kAcceptImplausibleHullHelp;
    return 0;
  }
  const std::string format = args.text("format");
  if (format == "wamit") return exportWamit(args);
  if (format == "stl") return exportStl(args);
  if (format == "gazebo") return exportGazebo(args);
  throw UsageError("--format must be wamit, stl or gazebo, got '" + format + "'");
}

const CommandRegistration kExport("export", "WAMIT file sets, simulator constants (gazebo) or an STL of the hull",
                                  runExport);

}  // namespace
}  // namespace cli
}  // namespace drift_seakeeping
