// Expected results straight from the core (see core_reference.hpp).
#include "core_reference.hpp"

#include <cmath>

#include "drift_seakeeping/irregular_sea.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping_test {
namespace ds = drift_seakeeping::core;

namespace {

ds::ShipCondition conditionOf(const ReferenceCondition& c) {
  ds::ShipCondition s;
  s.speed = c.speed;
  s.drift_angle = c.drift_angle;
  s.wave_heading = c.wave_heading;
  return s;
}

std::array<double, 36> rowMajor(const ds::Matrix6d& m) {
  std::array<double, 36> out;
  for (int j = 0; j < 6; ++j)
    for (int k = 0; k < 6; ++k) out[6 * j + k] = m(j, k);
  return out;
}

ds::SeakeepingOptions options(int strip_count, int threads) {
  ds::SeakeepingOptions o;
  o.strip_count = strip_count;
  o.threads = threads;
  return o;
}

}  // namespace

struct CoreReference::Impl {
  ds::SeakeepingModel model;
  Impl(const std::string& file, int strip_count, int threads)
      : model(ds::loadHullDescription(file), options(strip_count, threads)) {}
};

CoreReference::CoreReference(const std::string& hull_file, int strip_count, int threads)
    : impl_(std::make_unique<Impl>(hull_file, strip_count, threads)) {}

CoreReference::~CoreReference() = default;

ReferenceMotions CoreReference::motions(const ReferenceCondition& c) {
  const ds::MotionSet set = impl_->model.motions(ds::parseMethod(c.method), conditionOf(c), c.omegas);
  ReferenceMotions out;
  for (const auto& f : set.frequencies) {
    out.encounter_frequencies.push_back(f.encounter_frequency);
    std::array<std::complex<double>, 5> rao;
    for (int mode = 0; mode < 5; ++mode) rao[mode] = f.amplitude(mode);
    out.raos.push_back(rao);
  }
  return out;
}

ReferenceCoefficients CoreReference::coefficients(const ReferenceCondition& c) {
  const ds::CoefficientSet set = impl_->model.coefficients(ds::parseMethod(c.method), conditionOf(c), c.omegas);
  ReferenceCoefficients out;
  out.mass = rowMajor(set.mass);
  out.restoring = rowMajor(set.restoring);
  for (const auto& f : set.frequencies) {
    ReferenceCoefficients::Frequency r;
    r.encounter_frequency = f.encounter_frequency;
    r.added_mass = rowMajor(f.added_mass);
    r.damping = rowMajor(f.damping);
    for (int j = 0; j < 6; ++j) r.exciting_force[j] = f.exciting_force(j);
    out.frequencies.push_back(r);
  }
  return out;
}

std::array<double, 5> CoreReference::significant(const ReferenceCondition& c, const ReferenceSea& sea,
                                                  int frequency_count, int direction_count) {
  ds::SeaSpectrum s{sea.significant_wave_height, sea.peak_period, sea.mean_wave_heading};
  s.gamma = sea.gamma;
  s.spreading_exponent = sea.spreading_exponent;
  const ds::IrregularSeaResponse r =
      ds::irregularSeaResponse(impl_->model, ds::parseMethod(c.method), conditionOf(c), s, frequency_count,
                               direction_count);
  std::array<double, 5> out;
  for (int mode = 0; mode < 5; ++mode) out[mode] = r.statistics.significant_amplitude(mode);
  return out;
}

std::vector<std::vector<ReferencePoint>> CoreReference::stripOutlines(const std::string& method, double drift_angle) {
  const ds::StripSet strips = impl_->model.strips(ds::parseMethod(method), drift_angle);
  const double zg = impl_->model.centreOfGravityHeight();
  const double cb = std::cos(strips.drift_angle), sb = std::sin(strips.drift_angle);
  std::vector<std::vector<ReferencePoint>> out;
  for (const auto& strip : strips.strips)
    for (const auto& piece : strip.contour.pieces) {
      std::vector<ReferencePoint> points;
      for (const auto& p : piece.points)
        points.push_back({strip.position * cb - p.x() * sb, strip.position * sb + p.x() * cb, p.y() - zg});
      out.push_back(points);
    }
  return out;
}

}  // namespace drift_seakeeping_test
