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
#include "drift_seakeeping/motion_spread.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/ship_condition.hpp"

namespace drift_seakeeping {
namespace cli {
using namespace drift_seakeeping::core;
namespace {

std::string optionsHelp() {
  const SeakeepingOptions defaults;
  return "  --hull FILE.yaml        hull description (docs/reference/HULL_FORMAT.md)\n"
         "  --speed LIST            speed(s) through the water along the track [m/s] (default 0)\n"
         "  --heading-deg LIST      wave heading(s): from the ship's +x axis to the direction the waves travel,\n"
         "                          counter-clockwise seen from above (180 head seas, 0 following,\n"
         "                          90 waves travelling towards port) (default 180)\n"
         "  --drift-deg LIST        drift angle(s) atan2(v, u), positive when moving towards port (default 0)\n"
         "                          LIST is a,b,c or start:stop:step (0:350:10, not MATLAB's 0:10:350,\n"
         "                          which is refused); every speed x heading x drift combination is one\n"
         "                          case of the deck, all in one CSV\n"
         "" + methodOptionHelp() +
         "  --omega LIST            wave frequencies [rad/s]: a,b,c or start:stop:step (default 0.2:1.6:0.02)\n"
         "  --wavelength-lpp LIST   wave lengths lambda/Lpp instead of --omega (deep water)\n"
         "  --resolved-only         leave out, per case, the frequencies whose encounter frequency the\n"
         "                          sections cannot resolve (named on stderr) instead of refusing them\n"
         "  --spread                motions: add <mode>_min and <mode>_max amplitude columns, the envelope\n"
         "                          over the model variants of docs/theory/DRIFT_METHODS.md (\"The uncertainty band\")\n"
         "  --strips N              number of strips (default " + std::to_string(defaults.strip_count) + ")\n"
         "  --panels N              panels per section (default " + std::to_string(defaults.section.panels.panels) + ")\n"
         "  --frequency-step W      section lattice spacing [rad/s] (default 0.15 sqrt(g/B));\n"
         "                          0 solves every frequency exactly\n"
         "  --no-rotation           ASM: solve in track axes instead of rotating to ship axes (the naive\n"
         "                          variant of published curves; needs --asm-variant seed)\n"
         "  --lateral-speed-squared ASM: keep (v/omega_e)^2 A33 in A44 and (v/omega_e)^2 B33 in B44\n"
         "                          (default: left out, docs/theory/DRIFT_METHODS.md)\n"
         "  --asm-variant V         ASM: consistent (the oblique cuts' zero-speed residue removed, the\n"
         "                          free-surface cross flow added) or seed (the method as defined) (default: the hull file's model block, else " +
         std::string(asmVariantName(defaults.asm_variant)) + ")\n"
         "  --drift-correction-solution S  drift_correction: coupled (one set of equations with the\n"
         "                          O(tau) terms) or perturbation (xi0 + tau xi1) (default " +
         std::string(driftCorrectionSolutionName(defaults.drift_correction_solution)) + ")\n"
         "  --diffraction D         exact (default) or equivalent_depth (Yasukawa's NSM shortcut)\n"
         "  --wave-damping D        strip (default) or energy_relation: at U = 0, B44, B55, B66 and their\n"
         "                          couplings from Newman's energy relation (docs/theory/STRIP_THEORY.md)\n"
         "  --section-flow F        strip_2d (default) or unified: the heave flow with the 3D interaction of\n"
         "                          the unified slender-body theory (docs/theory/UNIFIED_THEORY.md)\n"
         "  --surge S               none (default, 5 DOF) or slender_body: surge as a sixth mode; motions add\n"
         "                          surge_amp, surge_phase_deg, coefficients the surge rows and columns\n"
         "                          (docs/theory/SURGE.md)\n"
         "  --roll-damping M        viscous roll damping: ikeda, fraction_of_critical or none (default: the\n"
         "                          hull file's model.formulation.roll_damping, else fraction_of_critical)\n"
         "  --threads N             worker threads (default " + std::to_string(defaults.threads) + ")\n"
         "  --cache-dir DIR         section lattice cache directory (default $XDG_CACHE_HOME/drift_seakeeping,\n"
         "                          else ~/.cache/drift_seakeeping; docs/reference/CACHE_FORMAT.md)\n"
         "  --no-cache              neither read nor write section cache files\n" +
         kAcceptImplausibleHullHelp;
}

const std::set<std::string> kKnown = {"hull", "speed", "heading-deg", "drift-deg", "method", "omega", "strips",
                                      "panels", "frequency-step", "no-rotation", "lateral-speed-squared", "diffraction", "wave-damping", "section-flow", "surge",
                                      "roll-damping", "asm-variant", "drift-correction-solution", "threads", "help", "wavelength-lpp", "cache-dir", "no-cache", "resolved-only", "spread", kAcceptImplausibleHull};

// One call: a deck of conditions (every speed x heading x drift angle) at the same frequencies.
struct Request {
  StripMethod method;
  std::vector<ShipCondition> conditions;
  std::vector<double> omegas;
  bool resolved_only = false;  // --resolved-only: drop unresolved frequencies per case
  bool spread = false;         // --spread: the model variants' envelope (motion_spread.hpp)
  std::vector<std::vector<double>> case_omegas;  // the frequencies of each condition (prepare())
};

std::unique_ptr<SeakeepingModel> modelFrom(const Arguments& args) {
  SeakeepingOptions options = modelOptionsArgument(args);  // the hull file's model block and the flags
  if (args.has("cache-dir") && args.has("no-cache")) throw UsageError("--cache-dir and --no-cache exclude each other");
  if (!args.has("no-cache")) options.cache.directory = args.text("cache-dir", defaultSectionCacheDirectory());
  auto model = std::make_unique<SeakeepingModel>(loadHullArgument(args), options);
  checkModelHull(args, *model);
  return model;
}

Request requestFrom(const Arguments& args) {
  Request r;
  r.method = methodArgument(args);
  auto list = [&](const std::string& name, double fallback) {
    return args.has(name) ? args.numberList(name) : std::vector<double>{fallback};
  };
  const std::vector<double> speeds = list("speed", 0.0), headings_deg = list("heading-deg", 180.0),
                            drifts_deg = list("drift-deg", 0.0);
  for (double speed : speeds)
    if (!(speed >= 0.0)) throw UsageError("--speed must be >= 0 m/s, got " + std::to_string(speed));
  for (double drift_deg : drifts_deg)
    if (!driftAngleInRange(toRadians(drift_deg))) throw UsageError("--drift-deg must lie between -90 and 90");
  for (double speed : speeds)
    for (double heading_deg : headings_deg)
      for (double drift_deg : drifts_deg) {
        ShipCondition c;
        c.speed = speed;
        c.wave_heading = toRadians(heading_deg);
        c.drift_angle = toRadians(drift_deg);
        r.conditions.push_back(c);
      }
  if (args.has("omega") && args.has("wavelength-lpp")) throw UsageError("--omega and --wavelength-lpp exclude each other");
  r.omegas = args.has("omega") ? args.numberList("omega") : parseNumberList("0.2:1.6:0.02", "--omega");
  for (double omega : r.omegas)
    if (!(omega > 0.0)) throw UsageError("--omega: frequencies must be > 0 rad/s, got " + std::to_string(omega));
  if (args.has("wavelength-lpp")) r.omegas = args.numberList("wavelength-lpp");  // converted in prepare()
  for (double ratio : r.omegas)
    if (!(ratio > 0.0)) throw UsageError("--wavelength-lpp: wave lengths must be > 0, got " + std::to_string(ratio));
  return r;
}

// The deck columns of a row: speed [m/s], heading and drift angle [deg].
void printCondition(const ShipCondition& c) {
  std::printf("%.6g,%.6g,%.6g", c.speed, toDegrees(c.wave_heading), toDegrees(c.drift_angle));
}

void warnNearZero(const ShipCondition& c, const std::vector<double>& flagged_omegas) {
  if (flagged_omegas.empty()) return;
  std::cerr << "warning: speed " << c.speed << " m/s, heading " << toDegrees(c.wave_heading) << " deg, drift "
            << toDegrees(c.drift_angle) << " deg: |omega_e| is below the reliable limit (speed terms ~ U/omega_e) at omega =";
  for (double w : flagged_omegas) std::cerr << " " << w;
  std::cerr << " rad/s\n";
}

// The frequencies of one case: all of them, or with --resolved-only those the sections resolve
// (the others named on stderr). Called once per case, by prepare().
std::vector<double> frequenciesOf(const Request& request, const SeakeepingModel& model, const ShipCondition& c) {
  if (!request.resolved_only) return request.omegas;
  const std::vector<double> resolved = model.resolvedFrequencies(request.method, c, request.omegas);
  if (resolved.size() < request.omegas.size()) {
    std::cerr << "note: speed " << c.speed << " m/s, heading " << toDegrees(c.wave_heading) << " deg, drift "
              << toDegrees(c.drift_angle) << " deg: " << request.omegas.size() - resolved.size()
              << " frequencies left out, |omega_e| above the " << model.maxEncounterFrequency()
              << " rad/s the sections resolve\n";
  }
  return resolved;
}

void warnRollDamping(const ShipCondition& c, const MotionSet& motions) {
  std::vector<double> flagged;
  for (const FrequencyMotions& m : motions.frequencies)
    if (m.roll_damping_not_converged) flagged.push_back(m.omega);
  if (flagged.empty()) return;
  std::cerr << "warning: speed " << c.speed << " m/s, heading " << toDegrees(c.wave_heading) << " deg, drift "
            << toDegrees(c.drift_angle) << " deg: the Ikeda roll-amplitude iteration did not converge (its last "
            << "estimate is used) at omega =";
  for (double w : flagged) std::cerr << " " << w;
  std::cerr << " rad/s\n";
}

// --spread also computes the variants of the uncertainty band (motion_spread.hpp): each one the
// band takes (within its method's limits, at the frequencies it resolves) must be within the cost
// bound of the doors too.
void checkSpreadCost(const SeakeepingModel& model, const ShipCondition& c, const std::vector<double>& omegas) {
  for (const SpreadVariant& v : spreadVariants()) {
    const std::vector<double> resolved = model.resolvedFrequencies(v.method, c, omegas);
    try {
      model.checkRequest(v.method, c, resolved);
    } catch (const std::invalid_argument&) {
      continue;  // not part of the band (variantMotions)
    }
    model.checkRequestCost(v.method, c, resolved);
  }
}

// The request and model of `motions` / `coefficients`, or nothing after --help.
struct Prepared {
  Request request;
  std::unique_ptr<SeakeepingModel> model;
};

std::optional<Prepared> prepare(int argc, char** argv, const std::string& command, const char* output_help) {
  const Arguments args(argc, argv, 2, kKnown, {"no-rotation", "lateral-speed-squared", "no-cache", "help", "resolved-only", "spread", kAcceptImplausibleHull});
  if (args.has("help")) {
    std::cout << "usage: drift_seakeeping_cli " << command << " --hull FILE.yaml [options]\n"
              << optionsHelp() << output_help;
    return std::nullopt;
  }
  Request request = requestFrom(args);
  request.resolved_only = args.has("resolved-only");
  request.spread = args.has("spread");
  std::unique_ptr<SeakeepingModel> model = modelFrom(args);
  if (args.has("wavelength-lpp")) {  // deep water: omega = sqrt(2 pi g / lambda)
    const double length = model->description().hull.length_between_perpendiculars;
    for (double& omega : request.omegas)
      omega = std::sqrt(2.0 * kPi * model->description().water.gravity / (omega * length));
  }
  try {  // the limits that need the hull: Froude number, drift angle of the method, omega_e
    for (const ShipCondition& c : request.conditions) {
      request.case_omegas.push_back(frequenciesOf(request, *model, c));
      model->checkRequest(request.method, c, request.case_omegas.back());
      model->checkRequestCost(request.method, c, request.case_omegas.back());
      if (request.spread) checkSpreadCost(*model, c, request.case_omegas.back());
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(withResolvedOnlyHint(e.what()));
  }
  return Prepared{std::move(request), std::move(model)};
}

int runMotions(int argc, char** argv) {
  const std::optional<Prepared> prepared =
      prepare(argc, argv, "motions",
              "Output: translations m/m, rotations rad/m at G; phases in degrees relative to the\n"
              "incident wave elevation above G, time factor exp(+i omega_e t), positive = leads.\n"
              "The CSV is preceded by '#' lines: the method, the model options (docs/reference/MODEL_OPTIONS.md)\n"
              "and their hash.\n");
  if (!prepared) return 0;
  const Request& request = prepared->request;
  const auto& model = prepared->model;
  const double length = model->description().hull.length_between_perpendiculars;
  const double g = model->description().water.gravity;
  printResultHeader(request.method, *model);
  // the surge mode's columns come last, so that the 5-DOF columns keep their places
  const bool surge = model->options().surge == SurgeMode::kSlenderBody;
  std::printf(
      "speed,heading_deg,drift_deg,omega,omega_e,wavelength_over_lpp,sway_amp,sway_phase_deg,heave_amp,heave_phase_deg,"
      "roll_amp,roll_phase_deg,pitch_amp,pitch_phase_deg,yaw_amp,yaw_phase_deg,outside_validity,validity_reason%s%s\n",
      request.spread ? ",sway_min,sway_max,heave_min,heave_max,roll_min,roll_max,pitch_min,pitch_max,yaw_min,yaw_max" : "",
      surge ? ",surge_amp,surge_phase_deg" : "");

  for (size_t i = 0; i < request.conditions.size(); ++i) {
    const ShipCondition& condition = request.conditions[i];
    const MotionSet motions = model->motions(request.method, condition, request.case_omegas[i]);
    const MotionSpread spread = request.spread ? motionSpread(*model, motions) : MotionSpread{};
    std::vector<double> flagged;
    for (size_t j = 0; j < motions.frequencies.size(); ++j) {
      const FrequencyMotions& m = motions.frequencies[j];
      const double wavelength = 2.0 * kPi * g / (m.omega * m.omega);
      printCondition(condition);
      std::printf(",%.6g,%.6g,%.6g", m.omega, m.encounter_frequency, wavelength / length);
      for (int mode = 0; mode < 5; ++mode)
        std::printf(",%.8g,%.4f", std::abs(m.amplitude(mode)), std::arg(m.amplitude(mode)) * 180.0 / kPi);
      std::printf(",%d,%s", m.outside_validity ? 1 : 0, m.validity_reason.c_str());
      if (request.spread)
        for (int mode = 0; mode < 5; ++mode) std::printf(",%.8g,%.8g", spread.minimum[j](mode), spread.maximum[j](mode));
      if (surge) std::printf(",%.8g,%.4f", std::abs(m.surge), std::arg(m.surge) * 180.0 / kPi);
      std::printf("\n");
      if (m.near_zero_encounter) flagged.push_back(m.omega);
    }
    warnNearZero(condition, flagged);
    warnRollDamping(condition, motions);
  }
  return 0;
}

int runCoefficients(int argc, char** argv) {
  const std::optional<Prepared> prepared =
      prepare(argc, argv, "coefficients",
              "Output: A_jk [kg, kg m, kg m^2], B_jk [kg/s, ...], F_j per m of wave amplitude [N/m, N m/m],\n"
              "j, k = 2 sway, 3 heave, 4 roll, 5 pitch, 6 yaw; REP 103 body axes about G.\n"
              "The CSV is preceded by '#' lines: the method, the model options (docs/reference/MODEL_OPTIONS.md)\n"
              "and their hash.\n");
  if (!prepared) return 0;
  const Request& request = prepared->request;
  const auto& model = prepared->model;
  std::string header = "speed,heading_deg,drift_deg,omega,omega_e";
  for (const char* name : {"A", "B"})
    for (int j = 2; j <= 6; ++j)
      for (int k = 2; k <= 6; ++k) header += "," + std::string(name) + std::to_string(j) + std::to_string(k);
  for (int j = 2; j <= 6; ++j) header += ",F" + std::to_string(j) + "_re,F" + std::to_string(j) + "_im";
  header += ",outside_validity,validity_reason";
  // with the surge mode, its rows and columns and force last (the 5-DOF columns keep their places)
  const bool surge = model->options().surge == SurgeMode::kSlenderBody;
  if (surge) {
    for (const char* name : {"A", "B"}) {
      for (int k = 1; k <= 6; ++k) header += "," + std::string(name) + "1" + std::to_string(k);
      for (int j = 2; j <= 6; ++j) header += "," + std::string(name) + std::to_string(j) + "1";
    }
    header += ",F1_re,F1_im";
  }
  printResultHeader(request.method, *model);
  std::printf("%s\n", header.c_str());
  for (size_t i = 0; i < request.conditions.size(); ++i) {
    const ShipCondition& condition = request.conditions[i];
    const CoefficientSet set = model->coefficients(request.method, condition, request.case_omegas[i]);
    std::vector<double> flagged;
    for (const HydrodynamicsAtFrequency& f : set.frequencies) {
      printCondition(condition);
      std::printf(",%.6g,%.6g", f.omega, f.encounter_frequency);
      for (const Matrix6d* m : {&f.added_mass, &f.damping})
        for (int j = 1; j < 6; ++j)
          for (int k = 1; k < 6; ++k) std::printf(",%.8g", (*m)(j, k));
      for (int j = 1; j < 6; ++j) std::printf(",%.8g,%.8g", f.exciting_force(j).real(), f.exciting_force(j).imag());
      std::printf(",%d,%s", f.outside_validity ? 1 : 0, f.validity_reason.c_str());
      if (surge) {
        for (const Matrix6d* m : {&f.added_mass, &f.damping}) {
          for (int k = 0; k < 6; ++k) std::printf(",%.8g", (*m)(kSurge, k));
          for (int j = 1; j < 6; ++j) std::printf(",%.8g", (*m)(j, kSurge));
        }
        std::printf(",%.8g,%.8g", f.exciting_force(kSurge).real(), f.exciting_force(kSurge).imag());
      }
      std::printf("\n");
      if (f.near_zero_encounter) flagged.push_back(f.omega);
    }
    warnNearZero(condition, flagged);
  }
  return 0;
}

const CommandRegistration kMotions("motions", "motion RAOs (sway, heave, roll, pitch, yaw) at G", runMotions);
const CommandRegistration kCoefficients("coefficients", "3D added mass, damping and exciting forces about G",
                                        runCoefficients);

}  // namespace
}  // namespace cli
}  // namespace drift_seakeeping
