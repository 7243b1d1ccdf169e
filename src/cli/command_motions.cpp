// `drift_seakeeping_cli motions` and `coefficients`: RAOs and 3D coefficients of a hull by one of
// the three methods (REP 103 body axes about G, SI, phases relative to the wave crest above G).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "cli_args.hpp"
#include "commands.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"

namespace drift_seakeeping {
namespace cli {
namespace {

std::string optionsHelp() {
  const SeakeepingOptions defaults;
  return "  --hull FILE.yaml        hull description (docs/HULL_FORMAT.md)\n"
         "  --speed U               speed through the water along the track [m/s] (default 0)\n"
         "  --heading-deg MU        wave heading: from the ship's +x axis to the direction the waves travel,\n"
         "                          counter-clockwise seen from above (180 head seas, 0 following,\n"
         "                          90 waves travelling towards port) (default 180)\n"
         "  --drift-deg BETA        drift angle atan2(v, u), positive when moving towards port (default 0)\n"
         "  --method M              asm (default), strip or drift_correction\n"
         "  --omega LIST            wave frequencies [rad/s]: a,b,c or start:stop:step (default 0.2:1.6:0.02)\n"
         "  --strips N              number of strips (default " + std::to_string(defaults.strip_count) + ")\n"
         "  --panels N              panels per section (default " + std::to_string(defaults.section.panels.panels) + ")\n"
         "  --frequency-step W      section lattice spacing [rad/s] (default 0.15 sqrt(g/B));\n"
         "                          0 solves every frequency exactly\n"
         "  --no-rotation           ASM: solve in track axes instead of rotating to ship axes\n"
         "  --diffraction D         exact (default) or equivalent_depth (Yasukawa's NSM shortcut)\n"
         "  --threads N             worker threads (default " + std::to_string(defaults.threads) + ")\n";
}

const std::set<std::string> kKnown = {"hull", "speed", "heading-deg", "drift-deg", "method", "omega", "strips",
                                      "panels", "frequency-step", "no-rotation", "diffraction", "threads", "help"};

struct Request {
  StripMethod method;
  ShipCondition condition;
  std::vector<double> omegas;
};

double toRadians(double degrees) { return degrees * kPi / 180.0; }

std::unique_ptr<SeakeepingModel> modelFrom(const Arguments& args) {
  SeakeepingOptions options;
  options.strip_count = args.integer("strips", options.strip_count);
  options.section.panels.panels = args.integer("panels", options.section.panels.panels);
  options.frequency_step = args.number("frequency-step", options.frequency_step);
  options.asm_rotate_to_ship_axes = !args.has("no-rotation");
  options.threads = args.integer("threads", options.threads);
  const std::string diffraction = args.text("diffraction", "exact");
  if (diffraction == "equivalent_depth") {
    options.diffraction = DiffractionModel::kEquivalentDepth;
  } else if (diffraction != "exact") {
    throw UsageError("--diffraction must be exact or equivalent_depth");
  }
  if (options.strip_count < 4) throw UsageError("--strips must be at least 4");
  if (options.section.panels.panels < 8) throw UsageError("--panels must be at least 8");
  if (options.threads < 1) throw UsageError("--threads must be at least 1");
  try {  // the core's limits (request_limits.hpp), named as the model options
    checkModelOptions(options.strip_count, options.section.panels.panels, options.threads, options.cached_drift_angles);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--strips/--panels/--threads: ") + e.what());
  }
  return std::make_unique<SeakeepingModel>(loadHullArgument(args), options);
}

Request requestFrom(const Arguments& args) {
  Request r;
  try {
    r.method = parseMethod(args.text("method", "asm"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--") + e.what());
  }
  r.condition.speed = args.number("speed", 0.0);
  r.condition.wave_heading = toRadians(args.number("heading-deg", 180.0));
  const double drift_deg = args.number("drift-deg", 0.0);
  if (std::abs(drift_deg) >= 90.0) throw UsageError("--drift-deg must lie between -90 and 90");
  r.condition.drift_angle = toRadians(drift_deg);
  r.omegas = args.has("omega") ? args.numberList("omega") : parseNumberList("0.2:1.6:0.02", "--omega");
  for (double omega : r.omegas)
    if (!(omega > 0.0)) throw UsageError("--omega: frequencies must be > 0 rad/s, got " + std::to_string(omega));
  try {
    SeakeepingModel::validateRequest(r.condition, r.omegas);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return r;
}

void warnNearZero(const std::vector<double>& flagged_omegas) {
  if (flagged_omegas.empty()) return;
  std::cerr << "warning: |omega_e| is below the reliable limit (speed terms ~ U/omega_e) at omega =";
  for (double w : flagged_omegas) std::cerr << " " << w;
  std::cerr << " rad/s\n";
}

// The request and model of `motions` / `coefficients`, or nothing after --help.
struct Prepared {
  Request request;
  std::unique_ptr<SeakeepingModel> model;
};

std::optional<Prepared> prepare(int argc, char** argv, const std::string& command, const char* output_help) {
  const Arguments args(argc, argv, 2, kKnown, {"no-rotation", "help"});
  if (args.has("help")) {
    std::cout << "usage: drift_seakeeping_cli " << command << " --hull FILE.yaml [options]\n"
              << optionsHelp() << output_help;
    return std::nullopt;
  }
  Request request = requestFrom(args);
  Prepared prepared{std::move(request), modelFrom(args)};
  try {  // the limits that need the hull: Froude number, drift angle of the method, omega_e
    prepared.model->checkRequest(prepared.request.method, prepared.request.condition, prepared.request.omegas);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return prepared;
}

int runMotions(int argc, char** argv) {
  const std::optional<Prepared> prepared =
      prepare(argc, argv, "motions",
              "Output: translations m/m, rotations rad/m at G; phases in degrees relative to the\n"
              "incident wave elevation above G, time factor exp(+i omega_e t), positive = leads.\n");
  if (!prepared) return 0;
  const Request& request = prepared->request;
  const auto& model = prepared->model;
  const MotionSet motions = model->motions(request.method, request.condition, request.omegas);
  const double length = model->description().hull.length_between_perpendiculars;
  const double g = model->description().water.gravity;
  std::printf(
      "omega,omega_e,wavelength_over_lpp,sway_amp,sway_phase_deg,heave_amp,heave_phase_deg,roll_amp,roll_phase_deg,"
      "pitch_amp,pitch_phase_deg,yaw_amp,yaw_phase_deg\n");
  std::vector<double> flagged;
  for (const FrequencyMotions& m : motions.frequencies) {
    const double wavelength = 2.0 * kPi * g / (m.omega * m.omega);
    std::printf("%.6g,%.6g,%.6g", m.omega, m.encounter_frequency, wavelength / length);
    for (int mode = 0; mode < 5; ++mode)
      std::printf(",%.8g,%.4f", std::abs(m.amplitude(mode)), std::arg(m.amplitude(mode)) * 180.0 / kPi);
    std::printf("\n");
    if (m.near_zero_encounter) flagged.push_back(m.omega);
  }
  warnNearZero(flagged);
  return 0;
}

int runCoefficients(int argc, char** argv) {
  const std::optional<Prepared> prepared =
      prepare(argc, argv, "coefficients",
              "Output: A_jk [kg, kg m, kg m^2], B_jk [kg/s, ...], F_j per m of wave amplitude [N/m, N m/m],\n"
              "j, k = 2 sway, 3 heave, 4 roll, 5 pitch, 6 yaw; REP 103 body axes about G.\n");
  if (!prepared) return 0;
  const Request& request = prepared->request;
  const auto& model = prepared->model;
  const CoefficientSet set = model->coefficients(request.method, request.condition, request.omegas);
  std::string header = "omega,omega_e";
  for (const char* name : {"A", "B"})
    for (int j = 2; j <= 6; ++j)
      for (int k = 2; k <= 6; ++k) header += "," + std::string(name) + std::to_string(j) + std::to_string(k);
  for (int j = 2; j <= 6; ++j) header += ",F" + std::to_string(j) + "_re,F" + std::to_string(j) + "_im";
  std::printf("%s\n", header.c_str());
  std::vector<double> flagged;
  for (const HydrodynamicsAtFrequency& f : set.frequencies) {
    std::printf("%.6g,%.6g", f.omega, f.encounter_frequency);
    for (const Matrix6d* m : {&f.added_mass, &f.damping})
      for (int j = 1; j < 6; ++j)
        for (int k = 1; k < 6; ++k) std::printf(",%.8g", (*m)(j, k));
    for (int j = 1; j < 6; ++j) std::printf(",%.8g,%.8g", f.exciting_force(j).real(), f.exciting_force(j).imag());
    std::printf("\n");
    if (f.near_zero_encounter) flagged.push_back(f.omega);
  }
  warnNearZero(flagged);
  return 0;
}

const CommandRegistration kMotions("motions", "motion RAOs (sway, heave, roll, pitch, yaw) at G", runMotions);
const CommandRegistration kCoefficients("coefficients", "3D added mass, damping and exciting forces about G",
                                        runCoefficients);

}  // namespace
}  // namespace cli
}  // namespace drift_seakeeping
