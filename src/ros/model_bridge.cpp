// The node's SeakeepingModel and its results in plain types (see model_bridge.hpp). This file
// includes the core facade and must not include generated messages.
#include "drift_seakeeping/ros/model_bridge.hpp"

#include <stdexcept>

#include "drift_seakeeping/irregular_sea.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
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
  options.cache.directory = settings.section_cache_directory;
  options.cache.asm_sets = false;  // one file per drift angle: not for a continuously changing estimate
  // the node caps frequencies per request itself (~max_request_frequencies, runtime-changeable up
  // to 100000, parameters.cpp); the core's own cap must not be the lower one
  options.limits.max_frequencies = 100000;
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
    : impl_(std::make_shared<Impl>(description, settings)) {}

ModelBridge::~ModelBridge() = default;

std::shared_ptr<ModelBridge::Impl> ModelBridge::current() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return impl_;
}

void ModelBridge::replace(const HullDescription& description, const ModelSettings& settings) {
  auto next = std::make_shared<Impl>(description, settings);  // throws before anything changes
  std::lock_guard<std::mutex> lock(mutex_);
  impl_ = std::move(next);
}

std::vector<double> ModelBridge::resolvedFrequencies(const ModelRequest& request) const {
  return current()->model.resolvedFrequencies(parseMethod(request.method), conditionOf(request),
                                              request.wave_frequencies);
}

std::shared_ptr<SeakeepingModel> ModelBridge::coreModel() {
  const std::shared_ptr<Impl> impl = current();
  return std::shared_ptr<SeakeepingModel>(impl, &impl->model);
}

MotionResult ModelBridge::motions(const ModelRequest& request, const CancellationToken* cancel) {
  const MotionSet set =
      current()->model.motions(parseMethod(request.method), conditionOf(request), request.wave_frequencies, cancel);
  MotionResult out;
  out.method = methodName(set.method);
  for (const FrequencyMotions& f : set.frequencies) {
    out.wave_frequencies.push_back(f.omega);
    out.encounter_frequencies.push_back(f.encounter_frequency);
    out.near_zero_encounter.push_back(f.near_zero_encounter);
    out.outside_validity.push_back(f.outside_validity);
    out.raos.push_back(f.amplitude);
  }
  return out;
}

CoefficientResult ModelBridge::coefficients(const ModelRequest& request, const CancellationToken* cancel) {
  const CoefficientSet set = current()->model.coefficients(parseMethod(request.method), conditionOf(request),
                                                           request.wave_frequencies, cancel);
  CoefficientResult out;
  out.method = methodName(set.method);
  out.mass = set.mass;
  out.restoring = set.restoring;
  for (const HydrodynamicsAtFrequency& f : set.frequencies)
    out.frequencies.push_back({f.omega, f.encounter_frequency, f.near_zero_encounter, f.added_mass, f.damping,
                               f.exciting_force, f.outside_validity, f.validity_reason});
  return out;
}

Vector5 ModelBridge::significantAmplitudes(const ModelRequest& request, const SeaStateSpec& sea, int frequency_count,
                                           int direction_count) {
  const IrregularSeaResponse response =
      irregularSeaResponse(current()->model, parseMethod(request.method), conditionOf(request),
                           relativeSeaState(sea, request.wave_heading), frequency_count, direction_count);
  return response.statistics.significant_amplitude;
}

StripSet ModelBridge::strips(const std::string& method, double drift_angle) {
  return current()->model.strips(parseMethod(method), drift_angle);
}

double ModelBridge::centreOfGravityHeight() const { return current()->model.centreOfGravityHeight(); }

Hydrostatics ModelBridge::hydrostatics() const { return current()->model.hydrostatics(); }

}  // namespace ros_interface
}  // namespace drift_seakeeping
