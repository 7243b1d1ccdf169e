// Responses at points (see point_motions.hpp).
#include "drift_seakeeping/point_motions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "drift_seakeeping/irregular_sea.hpp"

namespace drift_seakeeping::core {

namespace {

using Complex = std::complex<double>;

double finiteNumberAt(const ConfigNode& map, const std::string& key, const std::string& path) {
  const double value = numberAt(map, key, path);
  if (!std::isfinite(value)) throw ConfigError(childPath(path, key) + ": must be finite, got " + numberText(value));
  return value;
}

ResponsePoint parsePoint(const ConfigNode& node, const std::string& path) {
  requireMap(node, path);
  node.requireOnlyKeys({"name", "x", "y", "z", "assumed"}, path);
  ResponsePoint p;
  p.name = node.at("name", path).asString(childPath(path, "name"));
  if (p.name.empty()) throw ConfigError(childPath(path, "name") + ": must not be empty");
  p.x = finiteNumberAt(node, "x", path);
  p.y = finiteNumberAt(node, "y", path);
  p.z = finiteNumberAt(node, "z", path);
  const ConfigNode* assumed = node.find("assumed");
  p.assumed = assumed && !assumed->isNull() && assumed->asBool(childPath(path, "assumed"));
  return p;
}

}  // namespace

std::vector<ResponsePoint> parseResponsePoints(const ConfigNode& list, const std::string& path) {
  requireList(list, path);
  std::vector<ResponsePoint> points;
  std::set<std::string> names;
  for (size_t i = 0; i < list.size(); ++i) {
    ResponsePoint p = parsePoint(list[i], indexPath(path, i));
    if (!names.insert(p.name).second)
      throw ConfigError(childPath(indexPath(path, i), "name") + ": duplicate point name '" + p.name + "'");
    points.push_back(std::move(p));
  }
  return points;
}

size_t findPoint(const std::vector<ResponsePoint>& points, const std::string& name, const std::string& path) {
  std::string known;
  for (size_t i = 0; i < points.size(); ++i) {
    if (points[i].name == name) return i;
    known += (i ? ", " : "") + points[i].name;
  }
  throw ConfigError(path + ": unknown point '" + name + "' (known: " + (known.empty() ? "none" : known) + ")");
}

Eigen::Vector3d offsetFromCentreOfGravity(const ResponsePoint& point, const MassProperties& mass) {
  return {point.x - mass.lcg, point.y, point.z - mass.kg};
}

double localDraft(const HullGeometry& hull, double x) {
  const std::vector<HullSection>& s = hull.sections;
  if (s.empty() || x < s.front().x || x > s.back().x) return 0.0;
  auto keel = [](const HullSection& section) { return *std::min_element(section.z.begin(), section.z.end()); };
  size_t i = 1;
  while (i + 1 < s.size() && s[i].x < x) ++i;
  const double t = (x - s[i - 1].x) / (s[i].x - s[i - 1].x);
  const double keel_height = (1.0 - t) * keel(s[i - 1]) + t * keel(s[i]);
  return std::max(0.0, hull.draft - keel_height);
}

PointRao pointRao(const FrequencyMotions& m, const Eigen::Vector3d& r, double wave_heading, double gravity) {
  const Vector5cd& a = m.amplitude;  // sway, heave, roll, pitch, yaw
  const Vector3cd xi(0.0, a(kMotionSway), a(kMotionHeave));
  const Vector3cd eta(a(kMotionRoll), a(kMotionPitch), a(kMotionYaw));
  PointRao out;
  // s = xi + eta x r (conventions.hpp), written out: Eigen's cross() conjugates complex operands.
  const Vector3cd eta_cross_r(eta(1) * r.z() - eta(2) * r.y(), eta(2) * r.x() - eta(0) * r.z(),
                              eta(0) * r.y() - eta(1) * r.x());
  out.displacement = xi + eta_cross_r;
  const double we = std::abs(m.encounter_frequency);      // RAOs use exp(+i |omega_e| t)
  out.velocity = Complex(0.0, we) * out.displacement;
  out.acceleration = -we * we * out.displacement;
  // Incident elevation at (r_x, r_y) relative to the crest above G (conventions.hpp, Waves); for
  // omega_e < 0 the motions are conjugated to exp(+i |omega_e| t), so the wave term is too.
  const double k = deepWaterWavenumber(m.omega, gravity);
  const double phase = -k * (r.x() * std::cos(wave_heading) + r.y() * std::sin(wave_heading));
  const Complex wave = m.encounter_frequency < 0.0 ? std::polar(1.0, -phase) : std::polar(1.0, phase);
  out.relative_motion = wave - out.displacement.z();
  out.relative_velocity = Complex(0.0, we) * out.relative_motion;
  // Gravity in body axes after a small rotation eta: (g eta5, -g eta4, -g); f = a - g_body.
  out.specific_force_x = out.acceleration.x() - gravity * eta(1);
  out.specific_force_y = out.acceleration.y() + gravity * eta(0);
  return out;
}

std::string pointResponseName(int response) {
  static const char* names[kPointResponseCount] = {
      "displacement_x", "displacement_y", "displacement_z", "velocity_x",      "velocity_y",       "velocity_z",
      "acceleration_x", "acceleration_y", "acceleration_z", "relative_motion", "relative_velocity",
      "specific_force_x", "specific_force_y"};
  return names[response];
}

std::string pointResponseUnit(int response) {
  if (response <= kDisplacementZ || response == kRelativeMotion) return "m";
  if (response <= kVelocityZ || response == kRelativeVelocity) return "m/s";
  return "m/s^2";
}

ResponseStatisticsOne statisticsFromMoments(double m0, double m2, double duration) {
  ResponseStatisticsOne s;
  s.m0 = m0;
  s.m2 = m2;
  s.rms = std::sqrt(m0);
  s.significant = 2.0 * s.rms;
  s.zero_crossing_period = m2 > 0.0 ? 2.0 * kPi * std::sqrt(m0 / m2) : std::numeric_limits<double>::quiet_NaN();
  const double cycles = m2 > 0.0 ? duration / s.zero_crossing_period : 0.0;
  s.most_probable_maximum = cycles > 1.0 ? std::sqrt(2.0 * m0 * std::log(cycles)) : 0.0;  // [Ochi 1973]
  return s;
}

namespace {

// |H|^2 weights accumulated per response: m0 and m2 in encounter frequency (docs/theory/SPECTRA.md 3).
struct Moments {
  Eigen::ArrayXd m0, m2;
  explicit Moments(long n) : m0(Eigen::ArrayXd::Zero(n)), m2(Eigen::ArrayXd::Zero(n)) {}
  void add(long index, Complex h, double weight, double encounter) {
    const double power = std::norm(h) * weight;
    m0(index) += power;
    m2(index) += power * encounter * encounter;
  }
};

void addFrequency(Moments& moments, const FrequencyMotions& m, const std::vector<Eigen::Vector3d>& offsets,
                  double heading, double gravity, double weight) {
  const double we = m.encounter_frequency;
  for (long mode = 0; mode < 5; ++mode) moments.add(mode, m.amplitude(mode), weight, we);
  for (size_t p = 0; p < offsets.size(); ++p) {
    const PointRao rao = pointRao(m, offsets[p], heading, gravity);
    const long base = 5 + static_cast<long>(p) * kPointResponseCount;
    for (int j = 0; j < 3; ++j) {
      moments.add(base + kDisplacementX + j, rao.displacement(j), weight, we);
      moments.add(base + kVelocityX + j, rao.velocity(j), weight, we);
      moments.add(base + kAccelerationX + j, rao.acceleration(j), weight, we);
    }
    moments.add(base + kRelativeMotion, rao.relative_motion, weight, we);
    moments.add(base + kRelativeVelocity, rao.relative_velocity, weight, we);
    moments.add(base + kSpecificForceX, rao.specific_force_x, weight, we);
    moments.add(base + kSpecificForceY, rao.specific_force_y, weight, we);
  }
}

}  // namespace

PointSeaResponse pointSeaResponse(SeakeepingModel& model, StripMethod method, const ShipCondition& condition,
                                  const SeaSpectrum& sea, const std::vector<ResponsePoint>& points,
                                  const PointSeaOptions& options, const CancellationToken* cancel,
                                  const FormulationChoice* formulation) {
  if (options.frequency_count < 2) throw std::invalid_argument("frequency_count: must be at least 2");
  if (!(options.duration > 0.0) || !std::isfinite(options.duration))
    throw std::invalid_argument("duration: must be > 0 s");
  checkShipCondition(ShipCondition{condition.speed, condition.drift_angle, sea.mean_direction});
  const double cutoff = options.maximum_frequency < 0.0 ? shortWaveCutoff(model) : options.maximum_frequency;
  const SpectralQuadrature q = spectralQuadrature(sea, options.frequency_count, options.direction_count);
  std::vector<Eigen::Vector3d> offsets;
  for (const ResponsePoint& p : points) offsets.push_back(offsetFromCentreOfGravity(p, model.description().mass));
  const double g = model.description().water.gravity;
  Moments moments(5 + static_cast<long>(points.size()) * kPointResponseCount);
  std::vector<double> computed;  // components shorter than the cut-off produce no motion
  std::vector<long> index;
  for (size_t i = 0; i < q.frequencies.size(); ++i)
    if (cutoff == 0.0 || q.frequencies[i] <= cutoff) {
      computed.push_back(q.frequencies[i]);
      index.push_back(static_cast<long>(i));
    }
  const double highest_encounter = model.maxEncounterFrequency();
  for (size_t d = 0; d < q.directions.size() && !computed.empty(); ++d) {
    ShipCondition c = condition;
    c.wave_heading = q.directions[d];
    // components met at an encounter frequency the sections do not resolve (request_limits.hpp)
    // are short waves that count as producing no motion, as in irregularSeaResponse
    std::vector<double> resolved;
    std::vector<long> resolved_index;
    for (size_t i = 0; i < computed.size(); ++i)
      if (std::abs(model.encounterFrequency(method, c, computed[i])) <= highest_encounter) {
        resolved.push_back(computed[i]);
        resolved_index.push_back(index[i]);
      }
    if (resolved.empty()) continue;
    if (options.before_model_call) options.before_model_call();
    const MotionSet motions = model.motions(method, c, resolved, cancel, formulation, options.lattice_memo);
    for (size_t i = 0; i < resolved.size(); ++i)
      addFrequency(moments, motions.frequencies[i], offsets, c.wave_heading, g,
                   q.weights(static_cast<long>(d), resolved_index[i]));
  }
  PointSeaResponse out;
  for (long mode = 0; mode < 5; ++mode)
    out.modes.push_back(statisticsFromMoments(moments.m0(mode), moments.m2(mode), options.duration));
  out.points.resize(points.size());
  for (size_t p = 0; p < points.size(); ++p)
    for (int r = 0; r < kPointResponseCount; ++r) {
      const long i = 5 + static_cast<long>(p) * kPointResponseCount + r;
      out.points[p].push_back(statisticsFromMoments(moments.m0(i), moments.m2(i), options.duration));
    }
  return out;
}

}  // namespace drift_seakeeping::core
