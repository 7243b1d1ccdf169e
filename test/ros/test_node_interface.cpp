// rostest of drift_seakeeping_node started by launch/drift_seakeeping.launch (S-175, asm,
// heading from the topic): services equal the core, topic inputs produce latched predictions,
// bad requests and inputs are refused, floods are coalesced, strips and diagnostics are published.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <visualization_msgs/MarkerArray.h>

#include <drift_seakeeping/ComputeCoefficients.h>
#include <drift_seakeeping/ComputeMotions.h>
#include <drift_seakeeping/MotionAmplitudes.h>
#include <drift_seakeeping/SeaState.h>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/irregular_sea.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "inbox.hpp"

namespace drift_seakeeping_test {
namespace {

using drift_seakeeping::ComputeCoefficients;
using drift_seakeeping::ComputeMotions;
using drift_seakeeping::MotionAmplitudes;
namespace core = drift_seakeeping::core;
using drift_seakeeping::core::kPi;
using drift_seakeeping::core::wrapAngle;
using cd = std::complex<double>;

const std::string kNode = "/drift_seakeeping_node";
const double kNan = std::numeric_limits<double>::quiet_NaN();

template <class T>
T nodeParam(const std::string& name, T fallback) {
  T value = fallback;
  ros::param::get(kNode + "/" + name, value);
  return value;
}

// The node's frequency grid as it is on the parameter server ({min, max, step} in node.yaml).
std::vector<double> nodeFrequencies() {
  std::vector<double> out;
  const double min = nodeParam("wave_frequencies/min", 0.0), max = nodeParam("wave_frequencies/max", 0.0),
               step = nodeParam("wave_frequencies/step", 1.0);
  for (int i = 0; i <= static_cast<int>(std::floor((max - min) / step + 1e-9)); ++i) out.push_back(min + i * step);
  return out;
}

// The expected results: the core's own model of the node's hull and settings, independent of
// the node's conversions.
core::SeakeepingModel& reference() {
  static core::SeakeepingModel model = [] {
    core::SeakeepingOptions options = core::loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml");
    options.strip_count = nodeParam("strip_count", 30);
    options.threads = nodeParam("threads", 2);
    return core::SeakeepingModel(core::loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml"), options);
  }();
  return model;
}

// The node's topic model interpolates ASM drift changes on its drift lattice (on by default,
// nodeModelOptions) once the background fill has built the stencil's cut sets, and takes exact
// cuts before that (docs/theory/DRIFT_METHODS.md, "The drift-angle lattice"): a topic prediction is
// either reference()'s or this filled lattice model's, to round-off.
core::SeakeepingModel& latticeReference() {
  static std::unique_ptr<core::SeakeepingModel> model = [] {
    core::SeakeepingOptions options = core::loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml");
    options.strip_count = nodeParam("strip_count", 30);
    options.threads = nodeParam("threads", 2);
    options.drift_lattice.enabled = true;
    auto m = std::make_unique<core::SeakeepingModel>(core::loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml"),
                                                     options);
    m->fillDriftLattice();
    return m;
  }();
  return *model;
}

struct ReferenceCondition {
  std::string method;
  double speed, drift_angle, wave_heading;  // [m/s], [rad], mu [rad]
  std::vector<double> omegas;               // [rad/s]
};

core::ShipCondition conditionOf(const ReferenceCondition& c) {
  core::ShipCondition s;
  s.speed = c.speed;
  s.drift_angle = c.drift_angle;
  s.wave_heading = c.wave_heading;
  return s;
}

std::array<double, 36> rowMajor(const core::Matrix6d& m) {
  std::array<double, 36> out;
  for (int j = 0; j < 6; ++j)
    for (int k = 0; k < 6; ++k) out[6 * j + k] = m(j, k);
  return out;
}

// |a - b| <= 1e-9 (|b| + 1e-6 scale): relative, with a floor for entries that are ~0.
void expectClose(double a, double b, double scale, const std::string& what) {
  EXPECT_LE(std::abs(a - b), 1e-9 * (std::abs(b) + 1e-6 * scale)) << what << ": " << a << " vs " << b;
}

template <class Array>
double maxAbs(const Array& values) {
  double m = 0.0;
  for (const auto& v : values) m = std::max(m, std::abs(v));
  return m;
}

template <class Msg>
std::vector<cd> modeRaos(const Msg& msg, int mode) {
  const std::vector<double>* amplitude[5] = {&msg.sway_amplitude, &msg.heave_amplitude, &msg.roll_amplitude,
                                             &msg.pitch_amplitude, &msg.yaw_amplitude};
  const std::vector<double>* phase[5] = {&msg.sway_phase, &msg.heave_phase, &msg.roll_phase, &msg.pitch_phase,
                                         &msg.yaw_phase};
  std::vector<cd> out;
  for (size_t i = 0; i < amplitude[mode]->size(); ++i) out.push_back(std::polar((*amplitude[mode])[i], (*phase[mode])[i]));
  return out;
}

// The largest |RAO| of one mode of a reference result: the floor of the tolerance below.
double modeScale(const core::MotionSet& ref, int mode) {
  double scale = 0.0;
  for (const auto& r : ref.frequencies) scale = std::max(scale, std::abs(r.amplitude(mode)));
  return scale;
}

// Equal to round-off: |got - want| <= 1e-9 (|want| + 1e-6 scale), relative with a floor for ~0.
bool withinRoundOff(cd got, cd want, double scale) {
  return std::abs(got - want) <= 1e-9 * (std::abs(want) + 1e-6 * scale);
}

template <class Msg>
bool raosEqual(const Msg& msg, const ReferenceCondition& c, core::SeakeepingModel& model) {
  const core::MotionSet ref = model.motions(core::parseMethod(c.method), conditionOf(c), c.omegas);
  if (msg.encounter_frequencies.size() != ref.frequencies.size()) return false;
  for (int mode = 0; mode < 5; ++mode) {
    const std::vector<cd> raos = modeRaos(msg, mode);
    for (size_t i = 0; i < raos.size(); ++i)
      if (!withinRoundOff(raos[i], ref.frequencies[i].amplitude(mode), modeScale(ref, mode))) return false;
  }
  return true;
}

template <class Msg>
void expectRaosEqual(const Msg& msg, const ReferenceCondition& c, core::SeakeepingModel& model = reference()) {
  const core::MotionSet ref = model.motions(core::parseMethod(c.method), conditionOf(c), c.omegas);
  ASSERT_EQ(msg.encounter_frequencies.size(), ref.frequencies.size());
  for (size_t i = 0; i < ref.frequencies.size(); ++i)
    expectClose(msg.encounter_frequencies[i], ref.frequencies[i].encounter_frequency, 1.0, "omega_e");
  for (int mode = 0; mode < 5; ++mode) {
    const std::vector<cd> raos = modeRaos(msg, mode);
    for (size_t i = 0; i < raos.size(); ++i)
      EXPECT_TRUE(withinRoundOff(raos[i], ref.frequencies[i].amplitude(mode), modeScale(ref, mode)))
          << c.method << " mode " << mode << " frequency " << i << ": " << raos[i] << " vs "
          << ref.frequencies[i].amplitude(mode);
  }
}

std::vector<double> serviceFrequencies() {
  std::vector<double> w;
  for (int i = 0; i < 40; ++i) w.push_back(0.25 + 0.03 * i);
  return w;
}

class NodeInterface : public ::testing::Test {
 protected:
  void SetUp() override {
    drift_ = nh_.advertise<std_msgs::Float64>("drift_angle", 1000);
    heading_ = nh_.advertise<std_msgs::Float64>("heading", 10);
    speed_ = nh_.advertise<std_msgs::Float64>("speed", 10);
    sea_state_ = nh_.advertise<drift_seakeeping::SeaState>("sea_state", 10);
    for (const ros::Publisher* p : {&drift_, &heading_, &speed_, &sea_state_}) ASSERT_TRUE(waitForSubscriber(*p, 10.0));
    motions_ = nh_.serviceClient<ComputeMotions>(kNode + "/compute_motions");
    coefficients_ = nh_.serviceClient<ComputeCoefficients>(kNode + "/compute_coefficients");
  }

  static void send(ros::Publisher& p, double value) {
    std_msgs::Float64 msg;
    msg.data = value;
    p.publish(msg);
  }

  // The latest complete prediction (has_significant) for drift angle beta.
  bool completeFor(Inbox<MotionAmplitudes>& inbox, double beta, MotionAmplitudes* out, double timeout = 5.0,
                   size_t from = 0) {
    return inbox.waitFor([beta](const MotionAmplitudes& m) { return m.has_significant && m.drift_angle == beta; },
                         timeout, out, from);
  }

  ros::NodeHandle nh_;
  ros::Publisher drift_, heading_, speed_, sea_state_;
  ros::ServiceClient motions_, coefficients_;
};

TEST_F(NodeInterface, LatchedPredictionAtStartUp) {
  Inbox<MotionAmplitudes> inbox(nh_, "motion_amplitudes");
  MotionAmplitudes msg;
  ASSERT_TRUE(completeFor(inbox, 0.0, &msg, 20.0));
  EXPECT_EQ(msg.method, "asm");
  EXPECT_EQ(msg.header.frame_id, "base_link");
  EXPECT_EQ(msg.speed, 5.0);
  EXPECT_EQ(msg.heading, 0.0);
  EXPECT_NEAR(msg.wave_heading, kPi, 1e-12);  // mean_direction pi (towards west), bow east: head seas
  EXPECT_EQ(msg.wave_frequencies.size(), nodeFrequencies().size());
  EXPECT_GT(msg.significant_heave, 0.1);
  EXPECT_GT(msg.significant_pitch, 0.001);
  EXPECT_TRUE(msg.roll_amplitude_min.empty() && msg.roll_amplitude_max.empty());  // ~publish_spread is off
}

TEST_F(NodeInterface, ServiceCoefficientsEqualTheCore) {
  for (const char* method : {"asm", "strip", "drift_correction"}) {
    ComputeCoefficients srv;
    srv.request.speed = 5.0;
    srv.request.drift_angle = 0.12;
    srv.request.wave_heading = 2.6;
    srv.request.wave_frequencies = serviceFrequencies();
    srv.request.method = method;
    ASSERT_TRUE(coefficients_.call(srv));
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    EXPECT_EQ(srv.response.method, method);
    const ReferenceCondition c{method, 5.0, 0.12, 2.6, serviceFrequencies()};
    const core::CoefficientSet ref = reference().coefficients(core::parseMethod(method), conditionOf(c), c.omegas);
    const std::array<double, 36> restoring = rowMajor(ref.restoring), mass = rowMajor(ref.mass);
    for (int i = 0; i < 36; ++i) {
      expectClose(srv.response.restoring[i], restoring[i], maxAbs(restoring), "restoring");
      expectClose(srv.response.mass[i], mass[i], maxAbs(mass), "mass");
    }
    ASSERT_EQ(srv.response.coefficients.size(), ref.frequencies.size());
    for (size_t f = 0; f < ref.frequencies.size(); ++f) {
      const auto& got = srv.response.coefficients[f];
      const auto& want = ref.frequencies[f];
      const std::array<double, 36> added_mass = rowMajor(want.added_mass), damping = rowMajor(want.damping);
      EXPECT_EQ(got.wave_frequency, serviceFrequencies()[f]);
      expectClose(got.encounter_frequency, want.encounter_frequency, 1.0, "omega_e");
      for (int i = 0; i < 36; ++i) {
        expectClose(got.added_mass[i], added_mass[i], maxAbs(added_mass), std::string(method) + " A");
        expectClose(got.damping[i], damping[i], maxAbs(damping), std::string(method) + " B");
      }
      for (int j = 0; j < 6; ++j) {
        const double scale = want.exciting_force.cwiseAbs().maxCoeff();
        expectClose(got.exciting_force_real[j], want.exciting_force(j).real(), scale, "Re F");
        expectClose(got.exciting_force_imag[j], want.exciting_force(j).imag(), scale, "Im F");
      }
      EXPECT_EQ(got.added_mass[0], 0.0);  // surge row and column are zero
      EXPECT_EQ(got.damping[6 * 2], 0.0);
      EXPECT_EQ(got.exciting_force_real[0], 0.0);
    }
  }
}

TEST_F(NodeInterface, ServiceMotionsEqualTheCore) {
  for (const char* method : {"asm", "strip", "drift_correction"}) {
    ComputeMotions srv;
    srv.request.speed = 4.0;
    srv.request.drift_angle = -0.08;
    srv.request.wave_heading = 2.0;
    srv.request.wave_frequencies = serviceFrequencies();
    srv.request.method = method;
    ASSERT_TRUE(motions_.call(srv));
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    EXPECT_EQ(srv.response.wave_frequencies, serviceFrequencies());
    expectRaosEqual(srv.response, {method, 4.0, -0.08, 2.0, serviceFrequencies()});
  }
}

TEST_F(NodeInterface, EmptyMethodMeansTheNodesMethod) {
  ComputeMotions srv;
  srv.request.speed = 5.0;
  srv.request.wave_heading = kPi;
  srv.request.wave_frequencies = {0.5, 0.6};
  ASSERT_TRUE(motions_.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(srv.response.method, "asm");
}

TEST_F(NodeInterface, DriftMessageGivesPredictionWithinOneSecond) {
  Inbox<MotionAmplitudes> inbox(nh_, "motion_amplitudes");
  ASSERT_TRUE(inbox.waitFor([](const MotionAmplitudes&) { return true; }, 5.0));  // latched one
  const double beta = 0.07;
  const ros::Time before = ros::Time::now();
  const ros::WallTime sent = ros::WallTime::now();
  send(drift_, beta);
  MotionAmplitudes first;
  ASSERT_TRUE(inbox.waitFor([beta](const MotionAmplitudes& m) { return m.drift_angle == beta; }, 1.0, &first));
  EXPECT_LT((ros::WallTime::now() - sent).toSec(), 1.0);
  MotionAmplitudes msg;
  ASSERT_TRUE(completeFor(inbox, beta, &msg, 3.0));
  EXPECT_GE(msg.header.stamp, before);
  EXPECT_EQ(msg.header.frame_id, "base_link");
  EXPECT_EQ(msg.method, "asm");
  EXPECT_NEAR(msg.wave_heading, wrapAngle(msg.sea_state.mean_direction - msg.heading), 1e-12);
  const ReferenceCondition c{"asm", msg.speed, beta, msg.wave_heading, nodeFrequencies()};
  // exact cuts, or the drift lattice once its fill has reached this drift angle (latticeReference)
  const bool exact = raosEqual(msg, c, reference());
  std::printf("drift %.2f rad: the topic prediction is %s\n", beta, exact ? "from exact cuts" : "from the drift lattice");
  core::SeakeepingModel& model = exact ? reference() : latticeReference();
  expectRaosEqual(msg, c, model);
  core::SeaSpectrum sea{msg.sea_state.significant_wave_height, msg.sea_state.peak_period, msg.wave_heading};
  sea.gamma = msg.sea_state.jonswap_gamma;
  sea.spreading_exponent = msg.sea_state.spreading_exponent;
  auto significantOf = [&](core::SeakeepingModel& m) {
    return core::irregularSeaResponse(m, core::StripMethod::kAlternativeStrip, conditionOf(c), sea,
                                      nodeParam("spectral_frequencies", 60), nodeParam("spectral_directions", 9))
        .statistics.significant_amplitude;
  };
  const Eigen::VectorXd significant = significantOf(model);
  const double got[5] = {msg.significant_sway, msg.significant_heave, msg.significant_roll, msg.significant_pitch,
                         msg.significant_yaw};
  // The RAOs and the sea-state integration are two calls of the model: the background fill may
  // reach this drift angle between them (or during the integration's directions), so the
  // significant amplitudes may come from the other source, or from both. They then match the
  // other reference to 1e-9, or both to 1e-6 (the lattice's interpolation error this close to its
  // 4-degree node, 0.01 of a step away).
  bool same_source = true;
  for (int mode = 0; mode < 5; ++mode)
    same_source = same_source && std::abs(got[mode] - significant(mode)) <= 1e-9 * (std::abs(significant(mode)) + 1e-6 * significant(1));
  if (same_source) return;
  const Eigen::VectorXd other = significantOf(exact ? latticeReference() : reference());
  bool other_source = true;
  for (int mode = 0; mode < 5; ++mode)
    other_source = other_source && std::abs(got[mode] - other(mode)) <= 1e-9 * (std::abs(other(mode)) + 1e-6 * other(1));
  std::printf("the significant amplitudes come from %s\n", other_source ? "the other source" : "both sources");
  if (other_source) return;
  for (int mode = 0; mode < 5; ++mode) {
    EXPECT_NEAR(got[mode], significant(mode), 1e-6 * significant(1)) << "significant, mode " << mode;
    EXPECT_NEAR(got[mode], other(mode), 1e-6 * other(1)) << "significant, mode " << mode;
  }
}

TEST_F(NodeInterface, HeadingTopicSetsRelativeWaveHeadingWithThreshold) {
  Inbox<MotionAmplitudes> inbox(nh_, "motion_amplitudes");
  ASSERT_TRUE(inbox.waitFor([](const MotionAmplitudes&) { return true; }, 5.0));
  send(heading_, 0.5);
  MotionAmplitudes msg;
  ASSERT_TRUE(inbox.waitFor([](const MotionAmplitudes& m) { return m.heading == 0.5 && m.has_significant; }, 2.0, &msg));
  EXPECT_NEAR(msg.wave_heading, wrapAngle(kPi - 0.5), 1e-12);
  const size_t mark = inbox.count();
  send(heading_, 0.5 + 0.5 * kPi / 180.0);  // below the 1 deg threshold: no new prediction
  EXPECT_FALSE(inbox.waitFor([](const MotionAmplitudes&) { return true; }, 0.5, nullptr, mark));
  send(heading_, 0.0);
  EXPECT_TRUE(inbox.waitFor([](const MotionAmplitudes& m) { return m.heading == 0.0 && m.has_significant; }, 2.0));
}

TEST_F(NodeInterface, SpeedAndSeaStateInputs) {
  Inbox<MotionAmplitudes> inbox(nh_, "motion_amplitudes");
  send(speed_, 3.0);
  MotionAmplitudes slow;
  ASSERT_TRUE(inbox.waitFor([](const MotionAmplitudes& m) { return m.speed == 3.0 && m.has_significant; }, 3.0, &slow));
  drift_seakeeping::SeaState sea = slow.sea_state;
  sea.header.stamp = ros::Time::now();
  sea.significant_wave_height = 2.0 * slow.sea_state.significant_wave_height;
  sea_state_.publish(sea);
  MotionAmplitudes higher;
  ASSERT_TRUE(inbox.waitFor(
      [&](const MotionAmplitudes& m) {
        return m.has_significant && m.sea_state.significant_wave_height == sea.significant_wave_height;
      },
      3.0, &higher));
  EXPECT_EQ(higher.header.stamp, sea.header.stamp);  // stamp of the triggering input
  // linear responses: significant amplitudes scale with Hs
  EXPECT_NEAR(higher.significant_heave, 2.0 * slow.significant_heave, 1e-9 * slow.significant_heave);
  EXPECT_NEAR(higher.significant_pitch, 2.0 * slow.significant_pitch, 1e-9 * slow.significant_pitch);
  // restore the defaults for the other tests
  sea.significant_wave_height = slow.sea_state.significant_wave_height;
  sea_state_.publish(sea);
  send(speed_, 5.0);
  EXPECT_TRUE(inbox.waitFor(
      [&](const MotionAmplitudes& m) {
        return m.speed == 5.0 && m.sea_state.significant_wave_height == sea.significant_wave_height &&
               m.has_significant;
      },
      3.0));
}

TEST_F(NodeInterface, InvalidTopicInputsAreIgnored) {
  Inbox<MotionAmplitudes> inbox(nh_, "motion_amplitudes");
  ASSERT_TRUE(inbox.waitFor([](const MotionAmplitudes&) { return true; }, 5.0));
  // let predictions still due to the inputs of earlier tests arrive first (a restored input may
  // give two publications, one per trigger): quiet for 1 s
  size_t mark = inbox.count();
  for (int waited = 0; waited < 10 && inbox.waitFor([](const MotionAmplitudes&) { return true; }, 1.0, nullptr, mark);
       ++waited)
    mark = inbox.count();
  send(drift_, kNan);
  send(drift_, 2.0);  // |beta| >= pi/2
  send(speed_, -1.0);
  send(heading_, std::numeric_limits<double>::infinity());
  MotionAmplitudes late;
  EXPECT_FALSE(inbox.waitFor([](const MotionAmplitudes&) { return true; }, 0.7, &late, mark))
      << "published: speed " << late.speed << " drift " << late.drift_angle << " heading " << late.heading
      << " Hs " << late.sea_state.significant_wave_height << " significant " << int(late.has_significant) << " stamp "
      << late.header.stamp;
}

struct BadRequest {
  double speed, drift_angle, wave_heading;
  std::vector<double> omegas;
  std::string method, field;
};

// ComputeMotions and ComputeCoefficients share their request fields.
template <typename Request>
void fillRequest(Request& request, const BadRequest& c) {
  request.speed = c.speed;
  request.drift_angle = c.drift_angle;
  request.wave_heading = c.wave_heading;
  request.wave_frequencies = c.omegas;
  request.method = c.method;
}

TEST_F(NodeInterface, BadRequestsGetSuccessFalseNamingTheField) {
  const BadRequest cases[] = {
      {kNan, 0.0, kPi, {0.5}, "", "speed"},
      {-1.0, 0.0, kPi, {0.5}, "", "speed"},
      {5.0, 1.6, kPi, {0.5}, "", "drift_angle"},
      {5.0, kNan, kPi, {0.5}, "", "drift_angle"},
      {5.0, 0.0, std::numeric_limits<double>::infinity(), {0.5}, "", "wave_heading"},
      {5.0, 0.0, kPi, {}, "", "wave_frequencies must not be empty"},
      {5.0, 0.0, kPi, {0.5, -0.4}, "", "wave_frequencies[1]"},
      {5.0, 0.0, kPi, {kNan}, "", "wave_frequencies[0]"},
      {5.0, 0.0, kPi, {0.5}, "asn", "method: unknown method 'asn'"},
  };
  for (const BadRequest& c : cases) {
    ComputeMotions m;
    fillRequest(m.request, c);
    ASSERT_TRUE(motions_.call(m)) << c.field;
    EXPECT_FALSE(m.response.success) << c.field;
    EXPECT_NE(m.response.message.find(c.field), std::string::npos) << m.response.message;
    EXPECT_TRUE(m.response.heave_amplitude.empty());
    ComputeCoefficients k;
    fillRequest(k.request, c);
    ASSERT_TRUE(coefficients_.call(k)) << c.field;
    EXPECT_FALSE(k.response.success) << c.field;
    EXPECT_NE(k.response.message.find(c.field), std::string::npos) << k.response.message;
  }
  ComputeMotions ok;  // the node keeps serving
  ok.request.speed = 5.0;
  ok.request.wave_heading = kPi;
  ok.request.wave_frequencies = {0.5, 0.7};
  ASSERT_TRUE(motions_.call(ok));
  EXPECT_TRUE(ok.response.success) << ok.response.message;
}

TEST_F(NodeInterface, FloodOfDriftMessagesIsCoalescedToTheLast) {
  Inbox<MotionAmplitudes> inbox(nh_, "motion_amplitudes");
  ASSERT_TRUE(inbox.waitFor([](const MotionAmplitudes&) { return true; }, 5.0));
  const size_t mark = inbox.count();
  double last = 0.0;
  for (int i = 0; i < 1000; ++i) {
    last = (i % 2 ? 0.02 : -0.02) + 1e-5 * i;  // every message moves beta by > the 0.2 deg threshold
    send(drift_, last);
  }
  MotionAmplitudes msg;
  ASSERT_TRUE(completeFor(inbox, last, &msg, 10.0, mark));
  const auto messages = inbox.all();
  EXPECT_LT(messages.size() - mark, 200u) << "not coalesced";
  // nothing older arrives afterwards, and the node still answers
  EXPECT_FALSE(inbox.waitFor([last](const MotionAmplitudes& m) { return m.drift_angle != last; }, 0.5, nullptr,
                             inbox.count()));
  ComputeMotions srv;
  srv.request.speed = 5.0;
  srv.request.wave_heading = kPi;
  srv.request.wave_frequencies = {0.5};
  const ros::WallTime start = ros::WallTime::now();
  ASSERT_TRUE(motions_.call(srv));
  EXPECT_TRUE(srv.response.success);
  EXPECT_LT((ros::WallTime::now() - start).toSec(), 2.0);
}

TEST_F(NodeInterface, StripMarkersShowTheAsmCutsAboutG) {
  Inbox<visualization_msgs::MarkerArray> inbox(nh_, "strip_markers");
  const double beta = 0.09;
  send(drift_, beta);
  // the contour pieces of every strip in body axes about G: x = xi' cos b - s sin b,
  // y = xi' sin b + s cos b, z = z_waterline - (KG - draft)
  const core::StripSet strips = reference().strips(core::StripMethod::kAlternativeStrip, beta);
  const double zg = reference().centreOfGravityHeight();
  const double cb = std::cos(strips.drift_angle), sb = std::sin(strips.drift_angle);
  std::vector<std::vector<Eigen::Vector3d>> outlines;
  for (const auto& strip : strips.strips)
    for (const auto& piece : strip.contour.pieces) {
      std::vector<Eigen::Vector3d> points;
      for (const auto& p : piece.points)
        points.emplace_back(strip.position * cb - p.x() * sb, strip.position * sb + p.x() * cb, p.y() - zg);
      outlines.push_back(points);
    }
  ASSERT_FALSE(outlines.empty());
  auto matches = [&](const visualization_msgs::MarkerArray& a) {
    if (a.markers.size() != outlines.size() + 1) return false;  // DELETEALL first
    for (size_t i = 0; i < outlines.size(); ++i) {
      const auto& points = a.markers[i + 1].points;
      if (points.size() != outlines[i].size() + 1) return false;  // closed along the waterline
      for (size_t k = 0; k < outlines[i].size(); ++k)
        if (std::abs(points[k].x - outlines[i][k].x()) > 1e-9 || std::abs(points[k].y - outlines[i][k].y()) > 1e-9 ||
            std::abs(points[k].z - outlines[i][k].z()) > 1e-9)
          return false;
    }
    return true;
  };
  visualization_msgs::MarkerArray markers;
  ASSERT_TRUE(inbox.waitFor(matches, 5.0, &markers));
  EXPECT_EQ(markers.markers[1].header.frame_id, "base_link");
  EXPECT_EQ(markers.markers[1].type, visualization_msgs::Marker::LINE_STRIP);
}

TEST_F(NodeInterface, DiagnosticsReportModelAndPredictions) {
  Inbox<diagnostic_msgs::DiagnosticArray> inbox(nh_, "/diagnostics");
  auto has = [](const diagnostic_msgs::DiagnosticArray& a, const std::string& name) {
    for (const auto& s : a.status)
      if (s.name == "drift_seakeeping_node: " + name && s.level == diagnostic_msgs::DiagnosticStatus::OK &&
          s.hardware_id == "none")
        return true;
    return false;
  };
  diagnostic_msgs::DiagnosticArray array;
  ASSERT_TRUE(inbox.waitFor([&](const auto& a) { return has(a, "model") && has(a, "predictions"); }, 5.0, &array));
  bool solve_time = false;
  for (const auto& s : array.status)
    for (const auto& kv : s.values) solve_time |= kv.key == "last solve time [ms]" && std::stod(kv.value) > 0.0;
  EXPECT_TRUE(solve_time);
}

}  // namespace
}  // namespace drift_seakeeping_test

int main(int argc, char** argv) { return drift_seakeeping_test::runNodeTests(argc, argv, "test_node_interface"); }
