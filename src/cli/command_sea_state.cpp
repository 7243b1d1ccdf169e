// `drift_seakeeping_cli simulate-motions` (motions of the ship in a short-crested sea, CSV) and
// `estimate-sea` (the directional sea state estimated from a motion record and the ship's RAOs;
// docs/theory/SEA_STATE_ESTIMATION.md).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <string>

#include "cli_args.hpp"
#include "commands.hpp"
#include "drift_seakeeping/point_motions.hpp"
#include "drift_seakeeping/sea_state_estimator.hpp"
#include "drift_seakeeping/sea_state_simulation.hpp"
#include "drift_seakeeping/ship_condition.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping {
namespace cli {
using namespace drift_seakeeping::core;
namespace {

// The options every command of this file shares (a function: the method list is the registry's
// at run time).
std::string shipOptionsHelp() {
  return std::string(
    "  --hull FILE.yaml        hull description (docs/reference/HULL_FORMAT.md)\n"
    "  --speed U               speed through the water along the track [m/s] (default 0)\n"
    "  --drift-deg BETA        drift angle atan2(v, u), positive when moving towards port [deg] (default 0)\n"
    ) + methodOptionHelp() + std::string(
    "  --threads N             worker threads (default 2)\n"
    "  --cache-dir DIR         section lattice cache directory; --no-cache: none (docs/reference/CACHE_FORMAT.md)\n");
}

// One partition of a sea file: hs, tp [, heading_deg, gamma, spreading, spectrum].
SeaSpectrum partitionFrom(const ConfigNode& node, const std::string& path) {
  node.requireOnlyKeys({"hs", "tp", "heading_deg", "gamma", "spreading", "spectrum"}, path);
  SeaSpectrum s{node.at("hs", path).asNumber(path + ".hs"), node.at("tp", path).asNumber(path + ".tp"), kPi};
  if (const ConfigNode* h = node.find("heading_deg")) s.mean_direction = toRadians(h->asNumber(path + ".heading_deg"));
  if (const ConfigNode* g = node.find("gamma")) s.gamma = g->asNumber(path + ".gamma");
  if (const ConfigNode* sp = node.find("spreading")) s.spreading_exponent = sp->asNumber(path + ".spreading");
  if (const ConfigNode* t = node.find("spectrum")) s.spectrum = parseSpectrum(t->asString(path + ".spectrum"));
  spectralQuadrature(s, 1, 1);  // validates every field (std::invalid_argument naming it)
  return s;
}

// A sea file: one partition at the top level, or `partitions:` a list of them.
std::vector<SeaSpectrum> loadSea(const std::string& file) {
  const ConfigNode root = loadYamlFile(file);
  if (!root.isMap()) throw UsageError("--sea " + file + ": expected a map");
  std::vector<SeaSpectrum> out;
  try {
    if (const ConfigNode* list = root.find("partitions")) {
      root.requireOnlyKeys({"partitions"}, "sea");
      if (!list->isList() || list->size() == 0) throw UsageError("--sea: partitions must be a non-empty list");
      for (std::size_t i = 0; i < list->size(); ++i)
        out.push_back(partitionFrom((*list)[i], "sea.partitions[" + std::to_string(i) + "]"));
    } else {
      out.push_back(partitionFrom(root, "sea"));
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--sea ") + file + ": " + e.what());
  }
  return out;
}

struct Ship {
  std::unique_ptr<SeakeepingModel> model;
  StripMethod method = StripMethod::kAlternativeStrip;
  double speed = 0.0, drift = 0.0;
};

Ship shipFrom(const Arguments& args) {
  Ship s;
  s.method = methodArgument(args);
  s.speed = args.number("speed", 0.0);
  if (!(s.speed >= 0.0)) throw UsageError("--speed must be >= 0 m/s");
  const double drift_deg = args.number("drift-deg", 0.0);
  if (!driftAngleInRange(toRadians(drift_deg))) throw UsageError("--drift-deg must lie between -90 and 90");
  s.drift = toRadians(drift_deg);
  SeakeepingOptions options = modelOptionsArgument(args);
  if (args.has("cache-dir") && args.has("no-cache")) throw UsageError("--cache-dir and --no-cache exclude each other");
  if (!args.has("no-cache")) options.cache.directory = args.text("cache-dir", defaultSectionCacheDirectory());
  s.model = std::make_unique<SeakeepingModel>(loadHullArgument(args), options);
  checkModelHull(args, *s.model);
  return s;
}

// The record's channels and the sensor's offset from G [m]: the motions at G, with --point NAME
// the heave and sway of the hull file's point NAME (rotations unchanged), or with --imu NAME what
// an IMU there senses (docs/reference/HULL_FORMAT.md, points).
struct Sensor {
  std::vector<MotionChannel> channels = motionChannelsAtG();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

Sensor sensorFrom(const Arguments& args, const SeakeepingModel& model) {
  Sensor s;
  if (args.has("imu") && args.has("point")) throw UsageError("--imu and --point: give one of them");
  const std::string flag = args.has("imu") ? "imu" : args.has("point") ? "point" : "";
  if (flag.empty()) return s;
  const ConfigNode root = loadYamlFile(args.text("hull"));
  const ConfigNode* list = root.find("points");
  if (!list) throw UsageError("--" + flag + " " + args.text(flag) + ": the hull file has no points");
  const std::vector<ResponsePoint> points = parseResponsePoints(*list, "points");
  const ResponsePoint& point = points[findPoint(points, args.text(flag), "--" + flag)];
  if (flag == "imu") s.channels = imuChannels();
  s.offset = offsetFromCentreOfGravity(point, model.description().mass);
  return s;
}

int runSimulate(int argc, char** argv) {
  const std::set<std::string> known = {"hull", "speed", "drift-deg", "method", "threads", "cache-dir", "no-cache",
                                       "sea", "duration", "rate", "seed", "noise-snr", "frequencies", "directions",
                                       "output", "imu", "point", "help", kAcceptImplausibleHull};
  const Arguments args(argc, argv, 2, known, {"no-cache", "help", kAcceptImplausibleHull});
  if (args.has("help")) {
    std::cout << "usage: drift_seakeeping_cli simulate-motions --hull FILE.yaml --sea SEA.yaml [options]\n"
              << shipOptionsHelp() << kAcceptImplausibleHullHelp
              << "  --sea SEA.yaml          the sea: hs, tp, heading_deg (mu, towards), gamma, spreading (cos-2s s,\n"
                 "                          0 long-crested), spectrum; or partitions: a list of such maps\n"
                 "  --duration S            record length [s] (default 1200)\n"
                 "  --rate HZ               sampling rate [Hz] (default 10)\n"
                 "  --seed N                random seed (default 1)\n"
                 "  --noise-snr R           add white noise, R = signal / noise standard deviation per column\n"
                 "  --frequencies N         frequency bins (random frequency in each, default 300)\n"
                 "  --directions N          direction bins of a spread partition (default 36)\n"
                 "  --output FILE.csv       write there instead of stdout\n"
                 "  --imu NAME              write what an IMU at the hull file's point NAME senses instead:\n"
                 "                          time,ax,ay,az,wx,wy,wz, the dynamic specific force [m/s^2] and the\n"
                 "                          angular rate [rad/s] in body axes\n"
                 "  --point NAME            heave and sway of the hull file's point NAME instead of G (rotations\n"
                 "                          unchanged)\n"
                 "Writes time,heave,roll,pitch,sway,yaw [s, m, rad] at G in body axes (docs/reference/CONVENTIONS.md).\n";
    return 0;
  }
  if (!args.has("sea")) throw UsageError("--sea is required");
  const std::vector<SeaSpectrum> sea = loadSea(args.text("sea"));
  const double duration = args.number("duration", 1200.0), rate = args.number("rate", 10.0);
  if (!(duration > 0.0)) throw UsageError("--duration must be > 0 s");
  if (!(rate > 0.0)) throw UsageError("--rate must be > 0 Hz");
  const int seed = args.integer("seed", 1);
  SeaSimulationOptions options;
  options.frequency_count = args.integer("frequencies", options.frequency_count);
  options.direction_count = args.integer("directions", options.direction_count);
  options.seed = static_cast<std::uint64_t>(seed);
  if (options.frequency_count < 1 || options.direction_count < 1)
    throw UsageError("--frequencies and --directions must be >= 1");
  Ship ship = shipFrom(args);
  const Sensor sensor = sensorFrom(args, *ship.model);
  const RaoFunction raos = modelRaoFunction(*ship.model, ship.method, ship.speed, ship.drift, sensor.channels,
                                            sensor.offset);
  const int samples = static_cast<int>(std::floor(duration * rate)) + 1;
  Eigen::MatrixXd x = simulateMotions(waveComponents(sea, options), raos, sensor.channels.size(), ship.speed,
                                      ship.drift, ship.model->description().water.gravity, rate, samples);
  if (args.has("noise-snr")) addMeasurementNoise(x, args.number("noise-snr", 0.0), options.seed + 7919);
  std::ofstream file;
  if (args.has("output")) {
    file.open(args.text("output"));
    if (!file) throw UsageError("--output: cannot write " + args.text("output"));
  }
  std::ostream& out = args.has("output") ? file : std::cout;
  out << "time";
  for (MotionChannel c : sensor.channels) out << "," << motionChannelNames()[c];
  out << "\n";
  char cell[32];
  for (int n = 0; n < samples; ++n) {
    std::snprintf(cell, sizeof cell, "%.4f", n / rate);
    out << cell;
    for (Eigen::Index c = 0; c < x.cols(); ++c) {
      std::snprintf(cell, sizeof cell, ",%.9g", x(n, c));
      out << cell;
    }
    out << "\n";
  }
  return 0;
}

// A motion CSV: a header with time and at least heave, roll, pitch (sway, yaw used when present),
// or with an IMU the six columns ax, ay, az, wx, wy, wz.
struct MotionRecord {
  std::vector<MotionChannel> channels;
  Eigen::MatrixXd values;
  double rate = 0.0;
};

MotionRecord loadMotions(const std::string& file, bool imu) {
  std::ifstream in(file);
  if (!in) throw UsageError("--motions: cannot read " + file);
  std::string line;
  if (!std::getline(in, line)) throw UsageError("--motions " + file + ": empty");
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) header.push_back(cell);
  }
  int time_column = -1;
  std::vector<int> columns;
  MotionRecord r;
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == "time") time_column = static_cast<int>(i);
  for (MotionChannel c : imu ? imuChannels() : motionChannelsAtG())
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == motionChannelNames()[c]) {
        r.channels.push_back(c);
        columns.push_back(static_cast<int>(i));
      }
  const bool complete = imu ? r.channels.size() == imuChannels().size()
                            : r.channels.size() >= 3 && r.channels[0] == kChannelHeave &&
                                  r.channels[1] == kChannelRoll && r.channels[2] == kChannelPitch;
  if (time_column < 0 || !complete)
    throw UsageError("--motions " + file + (imu ? ": with --imu, need the columns time,ax,ay,az,wx,wy,wz"
                                                : ": need the columns time,heave,roll,pitch (sway, yaw optional)"));
  std::vector<double> times;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(parseNumber(cell, "--motions " + file));
    if (cells.size() != header.size())
      throw UsageError("--motions " + file + ": row " + std::to_string(rows.size() + 2) + " has the wrong number of cells");
    times.push_back(cells[time_column]);
    std::vector<double> v;
    for (int c : columns) v.push_back(cells[c]);
    rows.push_back(v);
  }
  if (times.size() < 2) throw UsageError("--motions " + file + ": fewer than two samples");
  const double dt = (times.back() - times.front()) / (times.size() - 1);
  if (!(dt > 0.0)) throw UsageError("--motions " + file + ": time must increase");
  for (std::size_t i = 1; i < times.size(); ++i)
    if (std::abs(times[i] - times[i - 1] - dt) > 0.01 * dt)
      throw UsageError("--motions " + file + ": the samples must be uniformly spaced (row " + std::to_string(i + 2) + ")");
  r.rate = 1.0 / dt;
  r.values.resize(rows.size(), columns.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t c = 0; c < columns.size(); ++c) r.values(i, c) = rows[i][c];
  return r;
}

int runEstimate(int argc, char** argv) {
  const std::set<std::string> known = {"hull", "speed", "drift-deg", "method", "threads", "cache-dir", "no-cache",
                                       "motions", "spectrum", "imu", "point", "parametric", "help", kAcceptImplausibleHull};
  const Arguments args(argc, argv, 2, known, {"no-cache", "help", "parametric", kAcceptImplausibleHull});
  if (args.has("help")) {
    std::cout << "usage: drift_seakeeping_cli estimate-sea --hull FILE.yaml --motions FILE.csv [options]\n"
              << shipOptionsHelp() << kAcceptImplausibleHullHelp
              << "  --motions FILE.csv      time,heave,roll,pitch[,sway][,yaw] [s, m, rad] at G, uniformly sampled\n"
                 "  --imu NAME              the record is an IMU's at the hull file's point NAME:\n"
                 "                          time,ax,ay,az,wx,wy,wz [s, m/s^2, rad/s] (as simulate-motions --imu writes)\n"
                 "  --point NAME            the record's heave and sway are those of the hull file's point NAME\n"
                 "                          (as simulate-motions --point writes)\n"
                 "  --spectrum OUT.csv      also write the estimated directional spectrum (omega_rad_s,heading_deg,\n"
                 "                          density_m2s_rad2)\n"
                 "  --parametric            also fit one or two JONSWAP (gamma 3.3) cos-2s partitions to the same\n"
                 "                          cross-spectra: one row per fitted partition, flags parametric_1, ...\n"
                 "Prints hs_m,tp_s,mean_wave_heading_deg,spread_deg,abic,flags: mean_wave_heading_deg is the relative\n"
                 "heading mu the waves travel towards (docs/reference/CONVENTIONS.md); without an estimate the numbers are\n"
                 "empty and flags say why (docs/theory/SEA_STATE_ESTIMATION.md). When the estimate holds more than one\n"
                 "wave system, one row per system follows (largest Hs first, abic empty, flags partition_1, ...).\n";
    return 0;
  }
  if (!args.has("motions")) throw UsageError("--motions is required");
  const MotionRecord record = loadMotions(args.text("motions"), args.has("imu"));
  Ship ship = shipFrom(args);
  const Sensor sensor = sensorFrom(args, *ship.model);
  SeaStateEstimatorOptions estimator_options;
  estimator_options.parametric_fit = args.has("parametric");
  SeaStateEstimator estimator(
      modelRaoFunction(*ship.model, ship.method, ship.speed, ship.drift, record.channels, sensor.offset),
      record.channels, ship.speed, ship.drift, ship.model->description().water.gravity, estimator_options);
  const SeaStateEstimate e = estimator.estimate(record.values, record.rate);
  std::printf("hs_m,tp_s,mean_wave_heading_deg,spread_deg,abic,flags\n");
  if (e.valid)
    std::printf("%.4g,%.4g,%.4g,%.4g,%.6g,%s\n", e.significant_wave_height, e.peak_period, toDegrees(e.mean_direction),
                toDegrees(e.directional_spread), e.abic, joinFlags(e.flags).c_str());
  else
    std::printf(",,,,,%s\n", joinFlags(e.flags).c_str());
  if (e.partitions.size() > 1)  // one row per wave system, its flag the partition's rank
    for (size_t k = 0; k < e.partitions.size(); ++k) {
      const GridSpectrumSummary& p = e.partitions[k].summary;
      std::printf("%.4g,%.4g,%.4g,%.4g,,partition_%zu\n", p.significant_wave_height, p.peak_period,
                  toDegrees(p.mean_direction), toDegrees(p.directional_spread), k + 1);
    }
  if (e.parametric.valid)  // one row per fitted partition
    for (size_t k = 0; k < e.parametric.partitions.size(); ++k) {
      const SeaSpectrum& p = e.parametric.partitions[k];
      std::string flags = "parametric_" + std::to_string(k + 1);
      for (const std::string& f : e.parametric.flags) flags += ";" + f;
      std::printf("%.4g,%.4g,%.4g,%.4g,,%s\n", p.significant_wave_height, p.peak_period,
                  toDegrees(wrapAngle(p.mean_direction)), toDegrees(spreadOfSpreadingExponent(p.spreading_exponent)),
                  flags.c_str());
    }
  if (args.has("spectrum")) {
    std::ofstream out(args.text("spectrum"));
    if (!out) throw UsageError("--spectrum: cannot write " + args.text("spectrum"));
    out << "omega_rad_s,heading_deg,density_m2s_rad2\n";
    for (int d = 0; d < e.grid.direction_count; ++d)
      for (int i = 0; i < e.grid.frequencyCount(); ++i)
        out << e.grid.frequencies[i] << "," << toDegrees(e.grid.direction(d)) << ","
            << (e.spectrum.size() ? e.spectrum(e.grid.index(i, d)) : 0.0) << "\n";
  }
  return 0;
}

const CommandRegistration kSimulate("simulate-motions", "motions of the ship in a short-crested irregular sea (CSV)",
                                    runSimulate);
const CommandRegistration kEstimate("estimate-sea", "the directional sea state from a motion record (ship as a wave buoy)",
                                    runEstimate);

}  // namespace
}  // namespace cli
}  // namespace drift_seakeeping
