// The worker of drift_seakeeping_node (see prediction_publisher.hpp).
#include "drift_seakeeping/ros/prediction_publisher.hpp"

#include <chrono>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <visualization_msgs/MarkerArray.h>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/irregular_sea.hpp"
#include "drift_seakeeping/ros/conversions.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The ship condition of a prediction: mu from heading and sea.
ShipCondition conditionFor(const InputState& inputs) {
  ShipCondition condition;
  condition.speed = inputs.speed;
  condition.drift_angle = inputs.drift_angle;
  condition.wave_heading = relativeWaveHeading(inputs.heading, inputs.sea_state.mean_direction);
  return condition;
}

// The inputs of a prediction for log messages.
std::string describeInputs(const InputState& inputs) {
  std::ostringstream out;
  out << std::setprecision(6) << "trigger " << inputs.trigger << ": drift_angle " << inputs.drift_angle
      << " rad, heading " << inputs.heading << " rad, speed " << inputs.speed << " m/s, sea_state Hs "
      << inputs.sea_state.significant_wave_height << " m, Tp " << inputs.sea_state.peak_period << " s, mean_direction "
      << inputs.sea_state.mean_direction << " rad, " << inputs.sea_state.spectrum << " gamma "
      << inputs.sea_state.jonswap_gamma << ", spreading_exponent " << inputs.sea_state.spreading_exponent;
  return out.str();
}

}  // namespace

PredictionPublisher::PredictionPublisher(ros::NodeHandle& nh, NodeState& state, SharedModel& model,
                                         const NodeOptions& options)
    : state_(state), model_(model), options_(options) {
  motion_publisher_ = nh.advertise<::drift_seakeeping::MotionAmplitudes>("motion_amplitudes", 1, true);
  strip_publisher_ = nh.advertise<visualization_msgs::MarkerArray>("strip_markers", 1, true);
}

PredictionPublisher::~PredictionPublisher() { stop(); }

void PredictionPublisher::start(OperabilityPublisher* operability) {
  operability_ = operability;
  worker_ = std::thread(&PredictionPublisher::workerLoop, this);
}

void PredictionPublisher::stop() {
  {
    std::lock_guard<std::mutex> lock(state_.mutex);
    state_.stopping = true;
  }
  state_.wake.notify_all();
  if (worker_.joinable()) worker_.join();
}

void PredictionPublisher::workerLoop() {
  while (true) {
    InputState inputs;
    {
      std::unique_lock<std::mutex> lock(state_.mutex);
      state_.wake.wait(lock, [this] { return state_.stopping || state_.tracker.hasPending(); });
      if (state_.stopping) return;
      inputs = state_.tracker.takePending();
      state_.clock.predictionStarted(state_.monotonicNow());
    }
    const PredictionPriority::Claim prediction_first = model_.priority().claim();  // the polar waits meanwhile
    predict(inputs);
  }
}

void PredictionPublisher::predict(const InputState& inputs) {
  const PredictionRecord record = computeAndPublish(inputs);
  recordPrediction(record);
  if (!record.ok) return;
  try {
    if (operability_) operability_->update(inputs);  // point motions now, the polar on its own thread
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(1.0, "point_motions (%s) not published: %s", describeInputs(inputs).c_str(), e.what());
  }
  try {
    publishStripsIfChanged(inputs.drift_angle, inputs.stamp);
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(1.0, "strip markers for drift_angle %g rad not published: %s", inputs.drift_angle, e.what());
  }
}

PredictionRecord PredictionPublisher::computeAndPublish(const InputState& inputs) {
  const Clock::time_point start = Clock::now();
  const auto s = state_.settings();
  const ShipCondition condition = conditionFor(inputs);
  const std::shared_ptr<SeakeepingModel> model = model_.get();  // one model for the whole prediction
  PredictionRecord record;
  record.trigger = inputs.trigger;
  try {
    // frequencies whose encounter waves are shorter than the sections resolve are left out of
    // this prediction (its wave_frequencies say which were computed), not the whole prediction
    const size_t configured = s->wave_frequencies.size();
    const std::vector<double> omegas = model->resolvedFrequencies(s->method, condition, s->wave_frequencies);
    if (omegas.size() < configured)
      ROS_WARN_THROTTLE(10.0, "prediction (%s): %zu of the %zu ~wave_frequencies left out, their encounter "
                        "frequency is above what the sections resolve (docs/validation/RELIABILITY.md)",
                        describeInputs(inputs).c_str(), configured - omegas.size(), configured);
    if (omegas.empty()) throw std::invalid_argument("wave_frequencies: none is resolved at this speed and heading");
    const MotionSet raos = model->motions(s->method, condition, omegas, &state_.cancel);
    record.rao_time = secondsSince(start);
    size_t unconverged = 0;
    for (const FrequencyMotions& f : raos.frequencies) unconverged += f.roll_damping_not_converged ? 1 : 0;
    if (unconverged > 0)
      ROS_WARN_THROTTLE(10.0, "prediction (%s): at %zu frequencies the Ikeda roll-amplitude iteration did not "
                        "converge; its last estimate is used (roll_damping_not_converged)",
                        describeInputs(inputs).c_str(), unconverged);
    if (record.rao_time > s->early_publication_time) {  // cold: new sections were solved
      publishChecked(toMotionAmplitudes(raos, inputs, nullptr, options_.frame_id));
      record.early_raos_published = true;
    }
    // the sea's mean direction relative to the ship is the condition's mu; the sea state is
    // integrated over its own spectrum (~spectral_frequencies, ~spectral_directions)
    const IrregularSeaResponse sea =
        irregularSeaResponse(*model, s->method, condition, toSeaSpectrum(inputs.sea_state, condition.wave_heading),
                             s->spectral_frequencies, s->spectral_directions);
    const Eigen::VectorXd& significant = sea.statistics.significant_amplitude;
    if (s->publish_spread) {
      const MotionSpread spread = motionSpread(*model, raos, &state_.cancel);
      publishChecked(toMotionAmplitudes(raos, inputs, &significant, options_.frame_id, &spread));
    } else {
      publishChecked(toMotionAmplitudes(raos, inputs, &significant, options_.frame_id));
    }
  } catch (const ComputationCancelled&) {
    record.ok = false;
    record.error = "cancelled: the node is shutting down";
  } catch (const std::exception& e) {
    record.ok = false;
    record.error = e.what();
    ROS_WARN_THROTTLE(1.0, "prediction (%s) failed, %s: %s", describeInputs(inputs).c_str(),
                      publishedBeforeFailure(record.early_raos_published), e.what());
  }
  record.solve_time = secondsSince(start);
  return record;
}

void PredictionPublisher::publishChecked(const ::drift_seakeeping::MotionAmplitudes& msg) {
  const std::string bad = firstNonFinite(msg);
  if (!bad.empty()) throw std::runtime_error("non-finite " + bad + " in the prediction");
  motion_publisher_.publish(msg);
}

void PredictionPublisher::publishStripsIfChanged(double drift_angle, const ros::Time& stamp) {
  const auto s = state_.settings();
  std::uint64_t generation = 0;
  {
    std::lock_guard<std::mutex> lock(state_.mutex);
    generation = state_.settings_generation;
  }
  const bool depends_on_drift = driftMethod(s->method).cutsFollowDriftAngle();
  if (generation != strips_generation_) strips_published_ = false;  // reloaded: method or hull may differ
  if (strips_published_ && (!depends_on_drift || drift_angle == strips_drift_angle_)) return;
  const std::shared_ptr<SeakeepingModel> model = model_.get();
  const StripSet strips = model->strips(s->method, drift_angle);
  strip_publisher_.publish(stripMarkers(strips, model->centreOfGravityHeight(), options_.frame_id, stamp));
  strips_published_ = true;
  strips_drift_angle_ = drift_angle;
  strips_generation_ = generation;
}

void PredictionPublisher::recordPrediction(const PredictionRecord& record) {
  std::lock_guard<std::mutex> lock(state_.mutex);
  state_.clock.predictionFinished(record.solve_time);
  ++state_.status.predictions;
  if (!record.ok) ++state_.status.failures;
  state_.status.last = record;
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
