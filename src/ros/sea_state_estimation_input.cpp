// The on-line sea-state estimate of drift_seakeeping_node (see sea_state_estimation_input.hpp).
#include "drift_seakeeping/ros/sea_state_estimation_input.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "drift_seakeeping/motion_raos.hpp"
#include "drift_seakeeping/operability.hpp"
#include "drift_seakeeping/ros/navigation_messages.hpp"
#include "drift_seakeeping/ros/sea_state_estimate_message.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
using Msg = ::drift_seakeeping::DirectionalSpectrum;
namespace {

// [s] of CPU time of the calling thread.
double threadCpuTime() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// [s] without an imu sample before the diagnostics WARN (at least two periods).
constexpr double kMaxImuSilence = 5.0;

// The named point's offset from G [m] with the present hull (~reload may change it).
Eigen::Vector3d pointOffset(const NodeOptions& settings, const std::string& name) {
  if (settings.operability)
    for (const ResponsePoint& p : settings.operability->points)
      if (p.name == name) return offsetFromCentreOfGravity(p, settings.hull.mass);
  throw std::invalid_argument("~sea_state_estimation/imu_point '" + name + "': no such point in ~points");
}

}  // namespace

SeaStateEstimationInput::SeaStateEstimationInput(ros::NodeHandle& nh, NodeState& state, SharedModel& topic_model,
                                                 SharedModel& estimate_model, const NodeOptions& options)
    : state_(state),
      topic_model_(topic_model),
      estimate_model_(estimate_model),
      options_(options),
      settings_(options.sea_state_estimation),
      window_(settings_.window, settings_.max_gap) {
  if (settings_.imu_point.empty()) tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh);
  publisher_ = nh.advertise<Msg>("sea_state_estimate", 1, true);
  thread_ = std::thread(&SeaStateEstimationInput::loop, this);
  // a 100 Hz IMU fills 1000 messages in 10 s: enough for a busy callback queue
  subscriber_ = nh.subscribe("imu", 1000, &SeaStateEstimationInput::onImu, this, ros::TransportHints().tcpNoDelay());
}

SeaStateEstimationInput::~SeaStateEstimationInput() {
  subscriber_.shutdown();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cancel_.cancel();
  wake_.notify_all();
  thread_.join();
}

ImuSample SeaStateEstimationInput::sampleOf(const sensor_msgs::Imu& msg, const NodeOptions& settings) {
  ImuSample s;
  s.time = notInTheFuture(stampOrReceipt(msg.header.stamp), ros::Time::now(), "imu header.stamp").toSec();
  const Eigen::Vector3d force = vectorOf(msg.linear_acceleration, "imu linear_acceleration");
  const Eigen::Vector3d rate = vectorOf(msg.angular_velocity, "imu angular_velocity");
  RigidTransform pose;  // body (~frame_id, origin G) <- IMU frame
  if (!settings_.imu_point.empty()) {
    pose.translation = pointOffset(settings, settings_.imu_point);
  } else {
    requireFrameId(msg.header.frame_id, "imu header.frame_id");
    try {
      pose = rigidTransformOf(
          tf_buffer_.lookupTransform(options_.frame_id, msg.header.frame_id, ros::Time(0)).transform,
          "imu header.frame_id");
    } catch (const tf2::TransformException& e) {
      throw std::invalid_argument("imu header.frame_id '" + msg.header.frame_id + "': no transform to '" +
                                  options_.frame_id + "': " + e.what());
    }
  }
  // REP 145: the accelerometer senses +g upwards at rest; the estimator's channel is the dynamic part
  const Eigen::Vector3d gravity(0.0, 0.0, settings.hull.water.gravity);
  s.values << pose.rotation * force - gravity, pose.rotation * rate;
  std::lock_guard<std::mutex> lock(mutex_);
  if (msg.header.frame_id != frame_ || !offset_.isApprox(pose.translation, 1e-9)) {
    window_.clear();  // another sensor or mounting: a new window
    frame_ = msg.header.frame_id;
  }
  offset_ = pose.translation;
  return s;
}

void SeaStateEstimationInput::onImu(const sensor_msgs::Imu::ConstPtr& msg) {
  InputState now;
  std::shared_ptr<const NodeOptions> settings;
  {
    std::lock_guard<std::mutex> lock(state_.mutex);
    now = state_.tracker.latest();
    settings = state_.settings_ptr;
  }
  ImuSample sample;
  try {
    sample = sampleOf(*msg, *settings);
  } catch (const std::invalid_argument& e) {
    return reject(e.what());
  }
  sample.heading = now.heading, sample.speed = now.speed, sample.drift_angle = now.drift_angle;
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string refused = window_.add(sample);
  if (!refused.empty()) {
    ++rejected_;
    last_rejection_ = refused;
    ROS_WARN_THROTTLE(1.0, "imu sample dropped: %s", refused.c_str());
    return;
  }
  ++received_;
  last_receipt_ = ros::WallTime::now();
}

void SeaStateEstimationInput::reject(const std::string& reason) {
  ROS_WARN_THROTTLE(1.0, "imu sample dropped: %s", reason.c_str());
  std::lock_guard<std::mutex> lock(mutex_);
  ++rejected_;
  last_rejection_ = reason;
}

void SeaStateEstimationInput::loop() {
  lowerThisThreadsPriority();  // background work beside the predictions
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(settings_.period));
  auto next = std::chrono::steady_clock::now() + period;
  while (true) {
    std::vector<ImuSample> samples;
    Eigen::Vector3d offset;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_until(lock, next, [this] { return stopping_; });
      if (stopping_) return;
      next = std::chrono::steady_clock::now() + period;
      if (!window_.full() || !(window_.lastTime() > last_estimated_time_)) continue;
      samples = window_.samples();
      offset = offset_;  // of the window's sensor
      last_estimated_time_ = window_.lastTime();
    }
    try {
      update(samples, offset);
    } catch (const ComputationCancelled&) {
      return;  // the node is stopping
    }
  }
}

void SeaStateEstimationInput::update(const std::vector<ImuSample>& samples, const Eigen::Vector3d& offset) {
  const double cpu_start = threadCpuTime();
  const WindowCondition condition = windowCondition(samples);
  Msg msg;
  try {
    msg = estimateWindow(samples, condition, offset);
  } catch (const ComputationCancelled&) {
    throw;
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(10.0, "sea-state estimate failed: %s", e.what());
    msg = noEstimateMessage(spectrumMessage(SeaStateEstimate(), condition), "estimation_failed");
  }
  msg.header.stamp = ros::Time(samples.back().time);
  msg.header.frame_id = options_.world_frame;
  msg.window_duration = samples.back().time - samples.front().time;
  msg.cpu_time = threadCpuTime() - cpu_start;
  publisher_.publish(msg);
  if (!msg.no_estimate && options_.sea_state_source == SeaStateSource::kEstimated) useEstimate(msg);
  std::lock_guard<std::mutex> lock(mutex_);
  ++updates_;
  last_ = msg;
  have_message_ = true;
  last_update_ = ros::WallTime::now();
  if (!msg.no_estimate) ++estimates_, last_valid_ = last_update_;
}

Msg SeaStateEstimationInput::estimateWindow(const std::vector<ImuSample>& samples, const WindowCondition& condition,
                                            const Eigen::Vector3d& offset) {
  if (condition.heading_range > settings_.max_heading_change || condition.speed_range > settings_.max_speed_change) {
    SeaStateEstimate none;
    none.flags.push_back("non_stationary");  // heading or speed changed in the window
    return spectrumMessage(none, condition);
  }
  const std::shared_ptr<const NodeOptions> settings = state_.settings();
  const std::shared_ptr<SeakeepingModel> model = estimate_model_.get();  // alive for this update
  const RaoFunction raos = modelRaoFunction(*model, settings->method, condition.speed, condition.drift_angle,
                                            imuChannels(), offset);
  const RaoFunction yielding = [this, &raos](double heading, const std::vector<double>& omegas) {
    topic_model_.priority().yieldToPredictions(&cancel_);  // the CPU is the predictions' first
    estimate_model_.priority().yieldToPredictions(&cancel_);
    if (cancel_.cancelled()) throw ComputationCancelled();
    return raos(heading, omegas);
  };
  SeaStateEstimator estimator(yielding, imuChannels(), condition.speed, condition.drift_angle,
                              model->description().water.gravity, settings_.estimator);
  const double rate = settings_.sample_rate;
  return spectrumMessage(estimator.estimate(resampleUniform(samples, rate), rate), condition);
}

void SeaStateEstimationInput::useEstimate(const Msg& msg) {
  std::lock_guard<std::mutex> lock(state_.mutex);
  try {
    const ::drift_seakeeping::SeaState sea = seaStateOfEstimate(msg, state_.settings_ptr->sea_state);
    state_.status.sea_state = msg.header.stamp;
    state_.tracker.setSeaState(sea, msg.header.stamp);
    state_.notifyIfPending();
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(10.0, "sea-state estimate not used: %s", e.what());
  }
}

void SeaStateEstimationInput::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  using Level = diagnostic_updater::DiagnosticStatusWrapper;
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::WallTime now = ros::WallTime::now();
  const std::string flags = joinFlags(last_.flags);
  const double silence = received_ ? (now - last_receipt_).toSec() : 0.0;  // [s]
  if (received_ == 0)
    status.summary(Level::WARN, "no imu sample received yet");
  else if (silence > std::max(2.0 * settings_.period, kMaxImuSilence))
    status.summaryf(Level::WARN, "no imu sample for %.1f s%s", silence,
                    estimates_ ? ": the last estimate is kept" : "");
  else if (!have_message_)
    status.summaryf(Level::OK, "window filling (%.0f %%)", 100.0 * window_.fill());
  else if (last_.no_estimate)
    status.summary(Level::WARN, "no estimate from the last window: " + flags);
  else
    status.summary(Level::OK, "estimate valid" + (flags.empty() ? std::string() : ": " + flags));
  status.add("sea_state_source", seaStateSourceName(options_.sea_state_source));
  status.add("window fill [%]", 100.0 * window_.fill());
  status.add("samples received", received_);
  status.add("samples dropped", rejected_);
  status.add("last dropped sample", last_rejection_);
  status.add("last sample age [s]", received_ ? secondsText(silence) : "never");
  status.add("window restarts after gaps", window_.gaps());
  status.add("updates", updates_);
  status.add("valid estimates", estimates_);
  status.add("last update age [s]", have_message_ ? secondsText((now - last_update_).toSec()) : "never");
  status.add("last estimate age [s]", estimates_ ? secondsText((now - last_valid_).toSec()) : "never");
  status.add("last flags", flags);
  status.add("last update CPU time [s]", last_.cpu_time);
  status.add("last Hs [m]", last_.hs);
  status.add("last Tp [s]", last_.tp);
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
