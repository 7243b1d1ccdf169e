// The node's SeakeepingModel and its results in plain types (see model_bridge.hpp). This file
// includes the core facade and must not include generated messages.
#include "drift_seakeeping/ros/model_bridge.hpp"

#include <stdexcept>

#include "drift_seakeeping/irregular_sea.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"

namespace drift_seakeeping {
namespace ros_interface {
namespace {

ShipCondition conditionOf(const ModelRequest& request) {
  ShipCondition condition;
  condition.speed = request.speed;
  condition.drift_angle = request.drift_angle;
  condition.wave_heading = request.wave_heading;
  return condition;
}

// The core sea state seen from the ship: mean direction mu [rad] relative to body +x.
SeaSpectrum relativeSeaState(const SeaStateSpec& sea, double mean_wave_heading) {
  SeaSpectrum out{sea.significant_wave_height, sea.peak_period, mean_wave_heading};
  out.spectrum = parseSpectrum(sea.spectrum);
  out.gamma = sea.jonswap_gamma;
  out.spreading_exponent = sea.spreading_exponent;
  return out;
}

SeakeepingOptions modelOptions(const ModelSettings& settings) {
  SeakeepingOptions options;
  options.strip_count = settings.strip_count;
  options.threads = settings.threads;
  return options;
}

}  // namespace

void validateMethod(const std::string& method) { parseMethod(method); }

void validateSpeed(double speed) { SeakeepingModel::validateSpeed(speed); }

void validateDriftAngle(double drift_angle) { SeakeepingModel::validateDriftAngle(drift_angle); }

struct ModelBridge::Impl {
  SeakeepingModel model;
  Impl(const HullDescription& description, const ModelSettings& settings) : model(description, modelOptions(settings)) {}
};

ModelBridge::ModelBridge(const HullDescription& description, const ModelSettings& settings)
    : impl_(std::make_unique<Impl>(description, settings)) {}

ModelBridge::~ModelBridge() = default;

SeakeepingModel& ModelBridge::coreModel() { return impl_->model; }

MotionResult ModelBridge::motions(const ModelRequest& request) {
  const MotionSet set = impl_->model.motions(parseMethod(request.method), conditionOf(request), request.wave_frequencies);
  MotionResult out;
  out.method = methodName(set.method);
  for (const FrequencyMotions& f : set.frequencies) {
    out.wave_frequencies.push_back(f.omega);
    out.encounter_frequencies.push_back(f.encounter_frequency);
    out.near_zero_encounter.push_back(f.near_zero_encounter);
    out.raos.push_back(f.amplitude);
  }
  return out;
}

CoefficientResult ModelBridge::coefficients(const ModelRequest& request) {
  const CoefficientSet set =
      impl_->model.coefficients(parseMethod(request.method), conditionOf(request), request.wave_frequencies);
  CoefficientResult out;
  out.method = methodName(set.method);
  out.mass = set.mass;
  out.restoring = set.restoring;
  for (const HydrodynamicsAtFrequency& f : set.frequencies)
    out.frequencies.push_back(
        {f.omega, f.encounter_frequency, f.near_zero_encounter, f.added_mass, f.damping, f.exciting_force});
  return out;
}

Vector5 ModelBridge::significantAmplitudes(const ModelRequest& request, const SeaStateSpec& sea, int frequency_count,
                                           int direction_count) {
  const IrregularSeaResponse response =
      irregularSeaResponse(impl_->model, parseMethod(request.method), conditionOf(request),
                           relativeSeaState(sea, request.wave_heading), frequency_count, direction_count);
  return response.statistics.significant_amplitude;
}

StripSet ModelBridge::strips(const std::string& method, double drift_angle) {
  return impl_->model.strips(parseMethod(method), drift_angle);
}

double ModelBridge::centreOfGravityHeight() const { return impl_->model.centreOfGravityHeight(); }

const Hydrostatics& ModelBridge::hydrostatics() const { return impl_->model.hydrostatics(); }

}  // namespace ros_interface
}  // namespace drift_seakeeping
