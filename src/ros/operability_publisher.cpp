// Operability topics, service and alarm of drift_seakeeping_node (see operability_publisher.hpp).
#include "drift_seakeeping/ros/operability_publisher.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include <drift_seakeeping/PointMotions.h>

#include "drift_seakeeping/operability.hpp"
#include "drift_seakeeping/ros/conversions.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
namespace {

using Msg = ::drift_seakeeping::OperabilityMap;

using ::drift_seakeeping::SeaState;

bool sameSea(const SeaState& a, const SeaState& b) {
  return a.significant_wave_height == b.significant_wave_height && a.peak_period == b.peak_period &&
         a.spectrum == b.spectrum && a.jonswap_gamma == b.jonswap_gamma && a.spreading_exponent == b.spreading_exponent;
}

// The grid of the node: 0-350 deg x 6 speeds up to the service speed (1.5 ~speed without one).
OperabilityGrid nodeGrid(const SeakeepingSetup& setup, const NodeOptions& options) {
  const double top = setup.service_speed > 0.0 ? setup.service_speed : std::max(1.0, 1.5 * options.speed);
  return defaultOperabilityGrid(top);
}

void requireFinite(const std::vector<double>& values, const char* field) {
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw std::runtime_error(std::string("non-finite ") + field + "[" + std::to_string(i) + "] in the result");
}

Msg polarMessage(const OperabilityPolar& p, StripMethod method, double drift_angle, const SeaState& sea,
          const ros::Time& stamp) {
  requireFinite(p.ratios, "ratios");
  Msg msg;
  msg.header.stamp = stamp;
  msg.method = methodName(method);
  msg.drift_angle = drift_angle;
  msg.sea_state = stamped(sea, stamp);
  msg.headings = p.headings;
  msg.speeds = p.speeds;
  msg.criterion_names = p.criterion_names;
  msg.criterion_points = p.criterion_points;
  msg.limits = p.limits;
  msg.ratios = p.ratios;
  msg.worst_ratio = p.worst_ratio;
  msg.worst_criterion.assign(p.worst_criterion.begin(), p.worst_criterion.end());
  msg.operable.assign(p.operable.begin(), p.operable.end());
  msg.uncertain.assign(p.uncertain.begin(), p.uncertain.end());
  msg.present_heading_index = -1;
  msg.present_speed_index = -1;
  msg.present_operable = false;
  return msg;
}

// The polar message seen as the core type again (for the sectors).
OperabilityPolar sectorsInput(const Msg& msg) {
  OperabilityPolar p;
  p.headings = msg.headings;
  p.speeds = msg.speeds;
  p.criterion_names = msg.criterion_names;
  p.operable.assign(msg.operable.begin(), msg.operable.end());
  return p;
}

// `mark_uncertain`: also the polars of the uncertainty band's variants (OperabilityPolar::uncertain).
// Each model call waits first while a prediction holds a claim on `predictions` or a service call
// on `services`.
OperabilityPolar computePolar(SeakeepingModel& model, const SeakeepingSetup& setup, StripMethod method,
                              const SeaState& sea, double drift_angle, OperabilityGrid grid, bool mark_uncertain,
                              PredictionPriority& predictions, PredictionPriority& services,
                              const CancellationToken* cancel) {
  OperabilityRequest request;
  request.before_model_call = [&predictions, &services, cancel] {
    predictions.yieldToPredictions(cancel);
    services.yieldToPredictions(cancel);
  };
  request.method = method;
  request.mark_uncertain = mark_uncertain;
  request.sea = toSeaSpectrum(sea, kPi);
  request.drift_angle = drift_angle;
  request.grid = std::move(grid);
  return operabilityPolar(model, setup.points, setup.criteria, request, cancel);
}

void fillPointMotions(::drift_seakeeping::PointMotions& msg, const SeakeepingSetup& setup, const PointSeaResponse& r,
                      const std::vector<CriterionResult>& criteria) {
  for (size_t p = 0; p < setup.points.size(); ++p) {
    const ResponsePoint& point = setup.points[p];
    const std::vector<ResponseStatisticsOne>& s = r.points[p];
    msg.point_names.push_back(point.name);
    msg.point_x.push_back(point.x);
    msg.point_y.push_back(point.y);
    msg.point_z.push_back(point.z);
    msg.point_assumed.push_back(point.assumed);
    msg.rms_displacement_x.push_back(s[kDisplacementX].rms);
    msg.rms_displacement_y.push_back(s[kDisplacementY].rms);
    msg.rms_displacement_z.push_back(s[kDisplacementZ].rms);
    msg.rms_velocity_x.push_back(s[kVelocityX].rms);
    msg.rms_velocity_y.push_back(s[kVelocityY].rms);
    msg.rms_velocity_z.push_back(s[kVelocityZ].rms);
    msg.rms_acceleration_x.push_back(s[kAccelerationX].rms);
    msg.rms_acceleration_y.push_back(s[kAccelerationY].rms);
    msg.rms_acceleration_z.push_back(s[kAccelerationZ].rms);
    msg.rms_relative_motion.push_back(s[kRelativeMotion].rms);
    msg.rms_relative_velocity.push_back(s[kRelativeVelocity].rms);
    msg.rms_specific_force_y.push_back(s[kSpecificForceY].rms);
    msg.significant_acceleration_z.push_back(s[kAccelerationZ].significant);
    const double tz = s[kAccelerationZ].zero_crossing_period;
    msg.zero_crossing_period_acceleration_z.push_back(std::isfinite(tz) ? tz : 0.0);
    msg.max_acceleration_z.push_back(s[kAccelerationZ].most_probable_maximum);
    msg.significant_relative_motion.push_back(s[kRelativeMotion].significant);
    msg.max_relative_motion.push_back(s[kRelativeMotion].most_probable_maximum);
  }
  msg.rms_roll = r.modes[kMotionRoll].rms;
  msg.rms_pitch = r.modes[kMotionPitch].rms;
  msg.worst_ratio = 0.0;
  for (const CriterionResult& c : criteria) {
    if (!std::isfinite(c.value)) throw std::runtime_error("non-finite value of criterion " + c.name);
    ::drift_seakeeping::CriterionStatus status;
    status.name = c.name;
    status.point = c.point;
    status.value = c.value;
    status.limit = c.limit;
    status.ratio = c.ratio;
    msg.criteria.push_back(status);
    if (c.ratio > msg.worst_ratio || msg.worst_criterion.empty()) msg.worst_ratio = c.ratio, msg.worst_criterion = c.name;
  }
}

}  // namespace

OperabilityPublisher::OperabilityPublisher(ros::NodeHandle& nh, ros::NodeHandle& service_node,
                                           SharedModel& topic_model, SharedModel& polar_model,
                                           const NodeOptions& options)
    : options_(options), model_(topic_model), polar_model_(polar_model) {
  if (!options_.operability) throw std::invalid_argument("OperabilityPublisher: the node has no ~points / ~criteria");
  point_publisher_ = nh.advertise<::drift_seakeeping::PointMotions>("point_motions", 1, true);
  polar_publisher_ = nh.advertise<Msg>("operability", 1, true);
  service_ = service_node.advertiseService("compute_operability", &OperabilityPublisher::onCompute, this);
  thread_ = std::thread(&OperabilityPublisher::polarLoop, this);
}

OperabilityPublisher::~OperabilityPublisher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    cancel_.cancel();
  }
  wake_.notify_all();
  thread_.join();
}

void OperabilityPublisher::cancelComputations() {
  service_cancel_.cancel();
  cancel_.cancel();
}

void OperabilityPublisher::update(const InputState& inputs) {
  const SeakeepingSetup& setup = *options_.operability;
  const double mu = relativeWaveHeading(inputs.heading, inputs.sea_state.mean_direction);
  ShipCondition condition;
  condition.speed = inputs.speed;
  condition.drift_angle = inputs.drift_angle;
  condition.wave_heading = mu;
  // Point motions first: one cell, so a heading change is answered before any polar work.
  const PointSeaResponse response = pointSeaResponse(*model_.get(), options_.method, condition,
                                                     toSeaSpectrum(inputs.sea_state, mu), setup.points);
  const std::vector<CriterionResult> criteria = evaluateCriteria(setup.criteria, response);
  ::drift_seakeeping::PointMotions msg;
  msg.header.stamp = inputs.stamp;
  msg.header.frame_id = options_.frame_id;
  msg.method = methodName(options_.method);
  msg.speed = inputs.speed;
  msg.drift_angle = inputs.drift_angle;
  msg.heading = inputs.heading;
  msg.wave_heading = mu;
  msg.sea_state = stamped(inputs.sea_state, inputs.sea_state_stamp);
  msg.duration = PointSeaOptions().duration;
  fillPointMotions(msg, setup, response, criteria);
  point_publisher_.publish(msg);
  std::lock_guard<std::mutex> lock(mutex_);
  present_ = inputs;
  have_present_ = true;
  present_worst_ratio_ = msg.worst_ratio;
  present_worst_criterion_ = msg.worst_criterion;
  const bool polar_current = have_polar_ && sameSea(polar_inputs_.sea_state, inputs.sea_state) &&
                             polar_inputs_.drift_angle == inputs.drift_angle;
  if (polar_current) {
    publishPolarLocked();  // only the present cell moved
    return;
  }
  const bool already_wanted =
      pending_ && sameSea(requested_.sea_state, inputs.sea_state) && requested_.drift_angle == inputs.drift_angle;
  if (already_wanted) return;
  requested_ = inputs;  // taken at the next start (~polar_period): later changes coalesce here
  pending_ = true;
  wake_.notify_one();
}

void OperabilityPublisher::publishPolarLocked() {
  if (!have_polar_) return;
  const double mu = relativeWaveHeading(present_.heading, polar_.sea_state.mean_direction);
  const size_t h = nearestHeadingIndex(polar_.headings, mu);
  const size_t s = nearestSpeedIndex(polar_.speeds, present_.speed);
  polar_.present_heading_index = static_cast<int>(h);
  polar_.present_speed_index = static_cast<int>(s);
  polar_.present_operable = polar_.operable[h * polar_.speeds.size() + s];
  polar_.sector_first.clear();
  polar_.sector_last.clear();
  for (const HeadingSector& sector : operableSectors(sectorsInput(polar_), s)) {
    polar_.sector_first.push_back(sector.first);
    polar_.sector_last.push_back(sector.last);
  }
  polar_.header.stamp = present_.stamp;
  polar_publisher_.publish(polar_);
}

void OperabilityPublisher::polarLoop() {
  lowerThisThreadsPriority();  // the polar is background work beside the predictions
  while (true) {
    InputState inputs;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || pending_; });
      wake_.wait_until(lock, next_polar_, [this] { return stopping_; });  // at its own rate
      if (stopping_) return;
      inputs = requested_;
      pending_ = false;
      next_polar_ = std::chrono::steady_clock::now() +
                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                        std::chrono::duration<double>(options_.polar_period));
    }
    const auto start = std::chrono::steady_clock::now();
    try {
      const OperabilityPolar polar =
          computePolar(*polar_model_.get(), *options_.operability, options_.method, inputs.sea_state,
                       inputs.drift_angle, nodeGrid(*options_.operability, options_), options_.publish_spread,
                       model_.priority(), polar_model_.priority(), &cancel_);
      Msg msg = polarMessage(polar, options_.method, inputs.drift_angle, inputs.sea_state, inputs.stamp);
      msg.header.frame_id = options_.frame_id;
      msg.sea_state = stamped(inputs.sea_state, inputs.sea_state_stamp);
      std::lock_guard<std::mutex> lock(mutex_);
      polar_ = std::move(msg);
      polar_inputs_ = inputs;
      have_polar_ = true;
      last_error_.clear();
      last_polar_time_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      publishPolarLocked();
    } catch (const ComputationCancelled&) {
      return;  // the node is stopping
    } catch (const std::exception& e) {
      ROS_WARN_THROTTLE(1.0, "operability polar not published: %s", e.what());
      std::lock_guard<std::mutex> lock(mutex_);
      last_error_ = e.what();
    }
  }
}

bool OperabilityPublisher::onCompute(::drift_seakeeping::ComputeOperability::Request& request,
                                     ::drift_seakeeping::ComputeOperability::Response& response) {
  try {
    const SeaState sea = validatedSeaState(request.sea_state);
    const StripMethod method = methodOf(request.method, options_.method);
    OperabilityGrid grid = nodeGrid(*options_.operability, options_);
    if (!request.headings.empty()) grid.headings = request.headings;
    if (!request.speeds.empty()) grid.speeds = request.speeds;
    const OperabilityPolar polar = computePolar(*polar_model_.get(), *options_.operability, method, sea,
                                                request.drift_angle, grid, request.mark_uncertain,
                                                model_.priority(), polar_model_.priority(), &service_cancel_);
    response.polar = polarMessage(polar, method, request.drift_angle, sea, ros::Time::now());
    response.polar.header.frame_id = options_.frame_id;
    response.success = true;
    response.message = "";
  } catch (const std::exception& e) {
    response = ::drift_seakeeping::ComputeOperability::Response();
    response.success = false;
    response.message = e.what();
    ROS_WARN_THROTTLE(1.0, "compute_operability: request rejected: %s", e.what());
  }
  return true;
}

void OperabilityPublisher::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  using Level = diagnostic_updater::DiagnosticStatusWrapper;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!have_polar_) {
    status.summary(last_error_.empty() ? Level::OK : Level::WARN,
                   last_error_.empty() ? "operability polar being computed" : "operability polar failed: " + last_error_);
  } else if (!polar_.present_operable) {
    const size_t cell = polar_.present_heading_index * polar_.speeds.size() + polar_.present_speed_index;
    status.summaryf(Level::WARN, "present heading and speed outside the operable set: %s ratio %.2f (cell mu %.0f deg, U %.2f m/s)",
                    polar_.criterion_names[polar_.worst_criterion[cell]].c_str(), polar_.worst_ratio[cell],
                    polar_.headings[polar_.present_heading_index] * 180.0 / kPi,
                    polar_.speeds[polar_.present_speed_index]);
  } else {
    status.summary(Level::OK, "present heading and speed operable");
  }
  status.add("present worst ratio (exact condition)", present_worst_ratio_);
  status.add("present worst criterion", present_worst_criterion_);
  status.add("polar computation time [s]", last_polar_time_);
  status.add("polar pending", pending_);
  status.add("polar steps that waited for a prediction or a service call",
             model_.priority().yields() + polar_model_.priority().yields());
  status.add("last polar error", last_error_);
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
