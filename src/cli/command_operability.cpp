// `drift_seakeeping_cli operability` (the polar of docs/reference/OPERABILITY.md section 4, CSV, optional PNG
// by scripts/plot_operability.py) and `point-motions` (point statistics and criteria in one sea
// state and condition, sections 2-3).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <string>

#include "cli_args.hpp"
#include "commands.hpp"
#include "drift_seakeeping/operability.hpp"
#include "drift_seakeeping/ship_condition.hpp"
#include "drift_seakeeping/yaml_config.hpp"

#ifndef DS_SCRIPTS_DIR
#define DS_SCRIPTS_DIR "scripts"
#endif

namespace drift_seakeeping {
namespace cli {
using namespace drift_seakeeping::core;
namespace {

// The options every command of this file shares (a function: the method list is the registry's
// at run time).
std::string seaOptionsHelp() {
  return std::string(
    "  --hull FILE.yaml        hull description with points / criteria / operability (docs/reference/HULL_FORMAT.md)\n"
    "  --hs H                  significant wave height [m] (required)\n"
    "  --tp T                  peak period [s] (required)\n"
    "  --spectrum S            jonswap (default) or pierson_moskowitz\n"
    "  --gamma G               JONSWAP peak enhancement (default 3.3)\n"
    "  --spreading S           cos-2s spreading exponent (default 0: long-crested)\n"
    "  --drift-deg BETA        drift angle, positive when moving towards port [deg] (default 0)\n"
    ) + methodOptionHelp() + std::string(
    "  --frequencies N         spectral quadrature frequencies (default 41)\n"
    "  --directions N          quadrature directions when spread (default 9)\n"
    "  --duration S            duration for the most probable maximum [s] (default 10800)\n"
    "  --threads N             worker threads for the section solves (default 2)\n");
}

struct SeaArguments {
  StripMethod method;
  SeaSpectrum sea;
  double drift_angle;
  PointSeaOptions options;
};

SeaArguments seaArguments(const Arguments& args) {
  SeaArguments s;
  s.method = methodArgument(args);
  try {
    s.sea.spectrum = parseSpectrum(args.text("spectrum", "jonswap"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--") + e.what());
  }
  s.sea.significant_wave_height = args.number("hs");
  s.sea.peak_period = args.number("tp");
  s.sea.gamma = args.number("gamma", 3.3);
  s.sea.spreading_exponent = args.number("spreading", 0.0);
  s.sea.mean_direction = kPi;
  if (!(s.sea.significant_wave_height > 0.0)) throw UsageError("--hs must be > 0 m");
  if (!(s.sea.peak_period > 0.0)) throw UsageError("--tp must be > 0 s");
  const double drift_deg = args.number("drift-deg", 0.0);
  if (!driftAngleInRange(toRadians(drift_deg))) throw UsageError("--drift-deg must lie between -90 and 90");
  s.drift_angle = toRadians(drift_deg);
  s.options.frequency_count = args.integer("frequencies", s.options.frequency_count);
  s.options.direction_count = args.integer("directions", s.options.direction_count);
  s.options.duration = args.number("duration", s.options.duration);
  if (s.options.frequency_count < 2) throw UsageError("--frequencies must be at least 2");
  if (s.options.direction_count < 1) throw UsageError("--directions must be at least 1");
  if (!(s.options.duration > 0.0)) throw UsageError("--duration must be > 0 s");
  return s;
}

struct Loaded {
  std::unique_ptr<SeakeepingModel> model;
  SeakeepingSetup setup;
};

Loaded load(const Arguments& args) {
  SeakeepingOptions options = modelOptionsArgument(args);  // the hull file's model block and --threads
  Loaded out;
  const HullDescription description = loadHullArgument(args);
  const std::string path = args.text("hull");
  try {
    out.setup = parseSeakeepingSetup(loadYamlFile(path), description);
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
  out.model = std::make_unique<SeakeepingModel>(description, options);
  checkModelHull(args, *out.model);
  return out;
}

void printPolarCsv(std::FILE* out, const OperabilityPolar& polar) {
  std::fprintf(out, "heading_deg,speed");
  for (const std::string& name : polar.criterion_names) std::fprintf(out, ",%s_ratio", name.c_str());
  const bool uncertain = !polar.uncertain.empty();
  std::fprintf(out, ",worst_ratio,worst_criterion,operable%s\n", uncertain ? ",uncertain" : "");
  for (size_t h = 0; h < polar.headings.size(); ++h)
    for (size_t s = 0; s < polar.speeds.size(); ++s) {
      std::fprintf(out, "%.6g,%.6g", toDegrees(polar.headings[h]), polar.speeds[s]);
      for (size_t c = 0; c < polar.criterion_names.size(); ++c) std::fprintf(out, ",%.6g", polar.ratio(h, s, c));
      const size_t cell = polar.cell(h, s);
      std::fprintf(out, ",%.6g,%s,%d", polar.worst_ratio[cell],
                   polar.criterion_names[polar.worst_criterion[cell]].c_str(), polar.operable[cell] ? 1 : 0);
      if (uncertain) std::fprintf(out, ",%d", polar.uncertain[cell] ? 1 : 0);
      std::fprintf(out, "\n");
    }
}

void printSectors(const OperabilityPolar& polar, double present_speed) {
  const size_t s = nearestSpeedIndex(polar.speeds, present_speed);
  std::cerr << "operable heading sectors (mu, deg) at U = " << polar.speeds[s] << " m/s:";
  const std::vector<HeadingSector> sectors = operableSectors(polar, s);
  if (sectors.empty()) std::cerr << " none";
  for (const HeadingSector& sector : sectors)
    std::cerr << " [" << toDegrees(sector.first) << ", " << toDegrees(sector.last) << "]";
  std::cerr << "\n";
}

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int runOperability(int argc, char** argv) {
  const Arguments args(argc, argv, 2,
                       {"hull", "hs", "tp", "spectrum", "gamma", "spreading", "drift-deg", "method", "frequencies",
                        "directions", "duration", "threads", "headings", "speeds", "speed-count", "heading-deg",
                        "speed", "png", "output", "drift-table-deg", "spread", "help", kAcceptImplausibleHull},
                       {"help", "spread", kAcceptImplausibleHull});
  if (args.has("help")) {
    std::cout << "usage: drift_seakeeping_cli operability --hull FILE.yaml --hs H --tp T [options]\n"
              << seaOptionsHelp() << kAcceptImplausibleHullHelp
              << "  --headings LIST         wave headings mu [deg] (180 head seas): a,b,c or start:stop:step\n"
                 "                          (default 0:350:10)\n"
                 "  --speeds LIST           speeds [m/s] (default --speed-count values from 0 to the\n"
                 "                          hull's operability.service_speed)\n"
                 "  --speed-count N         number of default speeds (default 6)\n"
                 "  --drift-table-deg LIST  drift angle [deg] per grid heading (same count as --headings);\n"
                 "                          default: --drift-deg held over the whole grid\n"
                 "  --heading-deg MU        present wave heading, marked on the plot and used for the\n"
                 "                          sector summary (default 180)\n"
                 "  --speed U               present speed [m/s] (default: the largest grid speed)\n"
                 "  --spread                also evaluate the model variants of the uncertainty band\n"
                 "                          (docs/theory/DRIFT_METHODS.md) and add a column uncertain: 1 where\n"
                 "                          the verdict flips inside the band (about 3 times the cost)\n"
                 "  --output FILE.csv       write the CSV there instead of stdout\n"
                 "  --png FILE.png          also plot the polar (scripts/plot_operability.py, matplotlib)\n"
                 "Output CSV: one row per heading and speed: each criterion's value/limit, the worst ratio,\n"
                 "the criterion that sets it and operable (1 when the worst ratio <= 1). The operable\n"
                 "sectors at the present speed go to stderr. The drift angle is held over the grid.\n";
    return 0;
  }
  const SeaArguments sea = seaArguments(args);
  Loaded loaded = load(args);
  OperabilityRequest request;
  request.method = sea.method;
  request.sea = sea.sea;
  request.drift_angle = sea.drift_angle;
  request.sea_options = sea.options;
  request.mark_uncertain = args.has("spread");
  if (args.has("speeds")) {
    request.grid.speeds = args.numberList("speeds");
  } else {
    if (!(loaded.setup.service_speed > 0.0))
      throw UsageError("--speeds: the hull file gives no operability.service_speed; pass --speeds");
    request.grid.speeds = defaultOperabilityGrid(loaded.setup.service_speed, args.integer("speed-count", 6)).speeds;
  }
  for (double h : args.has("headings") ? args.numberList("headings") : parseNumberList("0:350:10", "--headings"))
    request.grid.headings.push_back(toRadians(h));
  if (args.has("drift-table-deg")) {
    for (double beta : args.numberList("drift-table-deg")) request.drift_per_heading.push_back(toRadians(beta));
    if (request.drift_per_heading.size() != request.grid.headings.size())
      throw UsageError("--drift-table-deg: " + std::to_string(request.drift_per_heading.size()) + " values for " +
                       std::to_string(request.grid.headings.size()) + " headings");
  }
  const OperabilityPolar polar = operabilityPolar(*loaded.model, loaded.setup.points, loaded.setup.criteria, request);
  const std::string csv_path = args.text("output", args.has("png") ? args.text("png") + ".csv" : "");
  if (csv_path.empty()) {
    printPolarCsv(stdout, polar);
  } else {
    std::FILE* file = std::fopen(csv_path.c_str(), "w");
    if (!file) throw UsageError("--output: cannot write '" + csv_path + "'");
    printPolarCsv(file, polar);
    std::fclose(file);
  }
  const double present_speed = args.number("speed", polar.speeds.back());
  printSectors(polar, present_speed);
  if (args.has("png")) {
    const std::string script = std::string(DS_SCRIPTS_DIR) + "/plot_operability.py";
    const std::string command = "/usr/bin/python3 " + quoted(script) + " " + quoted(csv_path) + " " +
                                quoted(args.text("png")) + " --heading-deg " +
                                std::to_string(args.number("heading-deg", 180.0)) + " --speed " +
                                std::to_string(present_speed) + " --title " +
                                quoted(loaded.model->description().hull.name + ", Hs " + args.text("hs") + " m, Tp " +
                                       args.text("tp") + " s, drift " + args.text("drift-deg", "0") + " deg, " +
                                       methodName(sea.method));
    if (std::system(command.c_str()) != 0) {
      std::cerr << "error: the plot step failed: " << command << "\n";
      return 1;
    }
  }
  return 0;
}

int runPointMotions(int argc, char** argv) {
  const Arguments args(argc, argv, 2,
                       {"hull", "hs", "tp", "spectrum", "gamma", "spreading", "drift-deg", "method", "frequencies",
                        "directions", "duration", "threads", "heading-deg", "speed", "help", kAcceptImplausibleHull},
                       {"help", kAcceptImplausibleHull});
  if (args.has("help")) {
    std::cout << "usage: drift_seakeeping_cli point-motions --hull FILE.yaml --hs H --tp T [options]\n" << seaOptionsHelp() << kAcceptImplausibleHullHelp
              << "  --heading-deg MU        mean wave heading mu [deg] (default 180, head seas)\n"
                 "  --speed U               speed along the track [m/s] (default 0)\n"
                 "Output CSV: per point and response (body axes REP 103): RMS, significant single amplitude\n"
                 "2 sqrt(m0), mean zero up-crossing period [s] and most probable maximum in --duration; then\n"
                 "the criteria: value, limit (SI: m/s^2, rad, probability per cycle) and ratio.\n";
    return 0;
  }
  const SeaArguments sea_args = seaArguments(args);
  Loaded loaded = load(args);
  SeaSpectrum sea = sea_args.sea;
  sea.mean_direction = toRadians(args.number("heading-deg", 180.0));
  ShipCondition condition;
  condition.speed = args.number("speed", 0.0);
  condition.drift_angle = sea_args.drift_angle;
  condition.wave_heading = sea.mean_direction;
  const PointSeaResponse response = pointSeaResponse(*loaded.model, sea_args.method, condition, sea,
                                                     loaded.setup.points, sea_args.options);
  std::printf("point,response,unit,rms,significant,zero_crossing_period,most_probable_maximum\n");
  const char* modes[5] = {"sway", "heave", "roll", "pitch", "yaw"};
  for (int m = 0; m < 5; ++m) {
    const ResponseStatisticsOne& s = response.modes[m];
    std::printf("G,%s,%s,%.6g,%.6g,%.6g,%.6g\n", modes[m], m == kMotionSway || m == kMotionHeave ? "m" : "rad", s.rms,
                s.significant, s.zero_crossing_period, s.most_probable_maximum);
  }
  for (size_t p = 0; p < loaded.setup.points.size(); ++p)
    for (int r = 0; r < kPointResponseCount; ++r) {
      const ResponseStatisticsOne& s = response.points[p][r];
      std::printf("%s,%s,%s,%.6g,%.6g,%.6g,%.6g\n", loaded.setup.points[p].name.c_str(), pointResponseName(r).c_str(),
                  pointResponseUnit(r).c_str(), s.rms, s.significant, s.zero_crossing_period, s.most_probable_maximum);
    }
  std::printf("\ncriterion,point,value,limit,ratio\n");
  for (const CriterionResult& c : evaluateCriteria(loaded.setup.criteria, response))
    std::printf("%s,%s,%.6g,%.6g,%.6g\n", c.name.c_str(), c.point.c_str(), c.value, c.limit, c.ratio);
  return 0;
}

const CommandRegistration kOperability("operability", "operability polar: criteria ratios over headings x speeds",
                                       runOperability);
const CommandRegistration kPointMotions("point-motions", "point responses and seakeeping criteria in a sea state",
                                        runPointMotions);

}  // namespace
}  // namespace cli
}  // namespace drift_seakeeping
