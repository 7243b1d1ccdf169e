// A node that cannot be knocked over: the test starts the node binary itself
// (node_robustness.test prepares /robust_node), so that it can signal it.
//  * a service request above ~max_request_frequencies is refused naming the field;
//  * ~reload applies a new method, and refuses an invalid hull keeping the old model;
//  * dynamic_reconfigure changes method and sea state, refuses an unknown spectrum;
//  * a long service computation delays neither a topic prediction nor other inputs (own model),
//    and /diagnostics goes WARN when it runs past ~computation_budget;
//  * SIGINT during that computation cancels it: the process exits with status 0 within 1 s;
//  * so does `rosnode kill` (the shutdown XML-RPC, no signal) during ~compute_operability.
// Every wait is bounded and waits for an event; nothing sleeps for a fixed time.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <string>
#include <thread>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpc.h>
#include <std_msgs/Float64.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <std_srvs/Trigger.h>

#include <drift_seakeeping/ComputeMotions.h>
#include <roscpp/GetLoggers.h>
#include <drift_seakeeping/ComputeOperability.h>
#include <drift_seakeeping/MotionAmplitudes.h>
#include <drift_seakeeping/SeaState.h>

#include "inbox.hpp"

namespace drift_seakeeping_test {
namespace {

using drift_seakeeping::ComputeMotions;
using drift_seakeeping::MotionAmplitudes;
using Clock = std::chrono::steady_clock;

const std::string kNode = "/robust_node";

pid_t startNode() {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string log = std::string(std::getenv("HOME") ? std::getenv("HOME") : "/tmp") + "/robust_node.log";
    if (freopen(log.c_str(), "w", stdout) == nullptr) _exit(127);
    dup2(fileno(stdout), fileno(stderr));
    execl(DS_NODE_BINARY, DS_NODE_BINARY, "__name:=robust_node", static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Waits up to `timeout` [s] for the process to exit; returns its wait status or -1.
int waitForExit(pid_t pid, double timeout, double* waited) {
  const Clock::time_point start = Clock::now();
  int status = 0;
  while (true) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    *waited = std::chrono::duration<double>(Clock::now() - start).count();
    if (done == pid) return status;
    if (*waited > timeout) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // poll interval, not a timing assumption
  }
}

ComputeMotions motionsRequest(size_t frequencies) {
  ComputeMotions srv;
  srv.request.speed = 5.0;
  srv.request.drift_angle = 0.05;
  srv.request.wave_heading = 3.0;
  // distinct frequencies (the core refuses repeated ones) in 0.3-1.5 rad/s
  for (size_t i = 0; i < frequencies; ++i)
    srv.request.wave_frequencies.push_back(frequencies > 1 ? 0.3 + 1.2 * double(i) / double(frequencies - 1) : 0.3);
  return srv;
}

const diagnostic_msgs::DiagnosticStatus* findStatus(const diagnostic_msgs::DiagnosticArray& a, const std::string& name) {
  for (const auto& s : a.status)
    if (s.name == "robust_node: " + name) return &s;
  return nullptr;
}

std::string value(const diagnostic_msgs::DiagnosticStatus& s, const std::string& key) {
  for (const auto& kv : s.values)
    if (kv.key == key) return kv.value;
  return "";
}

class Robustness : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { pid_ = startNode(); }
  static void TearDownTestSuite() {
    if (pid_ > 0 && kill(pid_, 0) == 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  void SetUp() override {
    ASSERT_GT(pid_, 0);
    ASSERT_TRUE(ros::service::waitForService(kNode + "/compute_motions", ros::Duration(60.0)));
  }
  ros::NodeHandle nh_;
  static pid_t pid_;
};

pid_t Robustness::pid_ = -1;

TEST_F(Robustness, RequestAboveTheFrequencyCapIsRefusedNamingTheField) {
  ComputeMotions srv = motionsRequest(100001);
  ASSERT_TRUE(ros::service::call(kNode + "/compute_motions", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("wave_frequencies: at most 100000 frequencies per request "
                                      "(~max_request_frequencies), got 100001"),
            std::string::npos)
      << srv.response.message;
}

TEST_F(Robustness, ReloadAppliesANewMethodAndKeepsTheModelWhenTheHullIsInvalid) {
  Inbox<MotionAmplitudes> predictions(nh_, "/motion_amplitudes");
  ros::param::set(kNode + "/method", std::string("strip"));
  std_srvs::Trigger reload;
  ASSERT_TRUE(ros::service::call(kNode + "/reload", reload));
  EXPECT_TRUE(reload.response.success) << reload.response.message;
  MotionAmplitudes msg;
  EXPECT_TRUE(predictions.waitFor([](const MotionAmplitudes& m) { return m.method == "strip" && m.has_significant; },
                                  30.0, &msg));
  EXPECT_EQ(msg.header.frame_id, "base_link");

  // an invalid hull: refused naming the field, the node keeps serving with the model it had
  double draft = 0.0;
  ASSERT_TRUE(ros::param::get(kNode + "/hull/draft", draft));
  ros::param::set(kNode + "/hull/draft", -1.0);
  ros::param::set(kNode + "/frame_id", std::string("other_frame"));
  std_srvs::Trigger bad;
  ASSERT_TRUE(ros::service::call(kNode + "/reload", bad));
  EXPECT_FALSE(bad.response.success);
  EXPECT_NE(bad.response.message.find("~hull.draft"), std::string::npos) << bad.response.message;
  ComputeMotions srv = motionsRequest(3);
  ASSERT_TRUE(ros::service::call(kNode + "/compute_motions", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(srv.response.method, "strip");  // the settings of the last good reload

  // back to the start-up parameters; frame_id needs a restart and the response says so
  ros::param::set(kNode + "/hull/draft", draft);
  ros::param::set(kNode + "/method", std::string("asm"));
  std_srvs::Trigger good;
  ASSERT_TRUE(ros::service::call(kNode + "/reload", good));
  EXPECT_TRUE(good.response.success) << good.response.message;
  EXPECT_NE(good.response.message.find("only applied at a restart: ~frame_id"), std::string::npos)
      << good.response.message;
  ros::param::set(kNode + "/frame_id", std::string("base_link"));
  EXPECT_TRUE(predictions.waitFor([](const MotionAmplitudes& m) { return m.method == "asm" && m.has_significant; },
                                  30.0, &msg));
  EXPECT_EQ(msg.header.frame_id, "base_link");  // restart-only: unchanged
}

dynamic_reconfigure::Reconfigure reconfigureRequest(const std::string& method, const std::string& spectrum,
                                                    double significant_wave_height) {
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::StrParameter s;
  s.name = "method";
  s.value = method;
  srv.request.config.strs.push_back(s);
  s.name = "sea_state_spectrum";
  s.value = spectrum;
  srv.request.config.strs.push_back(s);
  dynamic_reconfigure::DoubleParameter d;
  d.name = "sea_state_significant_wave_height";
  d.value = significant_wave_height;
  srv.request.config.doubles.push_back(d);
  return srv;
}

std::string strValue(const dynamic_reconfigure::Config& c, const std::string& name) {
  for (const auto& p : c.strs)
    if (p.name == name) return p.value;
  return "";
}

TEST_F(Robustness, DynamicReconfigureChangesMethodAndSeaStateAndRefusesInvalidValues) {
  Inbox<MotionAmplitudes> predictions(nh_, "/motion_amplitudes");
  ASSERT_TRUE(ros::service::waitForService(kNode + "/set_parameters", ros::Duration(30.0)));
  dynamic_reconfigure::Reconfigure srv = reconfigureRequest("strip", "pierson_moskowitz", 5.0);
  ASSERT_TRUE(ros::service::call(kNode + "/set_parameters", srv));
  EXPECT_EQ(strValue(srv.response.config, "method"), "strip");
  MotionAmplitudes msg;
  EXPECT_TRUE(predictions.waitFor(
      [](const MotionAmplitudes& m) {
        return m.method == "strip" && m.has_significant && m.sea_state.significant_wave_height == 5.0 &&
               m.sea_state.spectrum == "pierson_moskowitz";
      },
      30.0, &msg));
  std::string method;
  double hs = 0.0;
  ASSERT_TRUE(ros::param::get(kNode + "/method", method));  // written back for ~reload
  ASSERT_TRUE(ros::param::get(kNode + "/sea_state/significant_wave_height", hs));
  EXPECT_EQ(method, "strip");
  EXPECT_EQ(hs, 5.0);

  // an unknown spectrum is refused as a whole: the response shows the values still in use
  dynamic_reconfigure::Reconfigure bad = reconfigureRequest("asm", "bretschneider", 4.0);
  ASSERT_TRUE(ros::service::call(kNode + "/set_parameters", bad));
  EXPECT_EQ(strValue(bad.response.config, "method"), "strip");
  EXPECT_EQ(strValue(bad.response.config, "sea_state_spectrum"), "pierson_moskowitz");
  ComputeMotions empty_method = motionsRequest(2);
  ASSERT_TRUE(ros::service::call(kNode + "/compute_motions", empty_method));
  EXPECT_EQ(empty_method.response.method, "strip");

  dynamic_reconfigure::Reconfigure back = reconfigureRequest("asm", "jonswap", 3.0);
  ASSERT_TRUE(ros::service::call(kNode + "/set_parameters", back));
  EXPECT_TRUE(predictions.waitFor(
      [](const MotionAmplitudes& m) { return m.method == "asm" && m.sea_state.significant_wave_height == 3.0; }, 30.0));
}

TEST_F(Robustness, OutOfRangeInputsAreRefusedAndPredictionsGoOn) {
  // Hs 31 m, a heading of 1e17 rad and a speed of 1e6 m/s used to be taken (the sea state then
  // failed every later prediction); each is refused by name and the last good value stays
  Inbox<MotionAmplitudes> predictions(nh_, "/motion_amplitudes");
  ros::Publisher sea_state = nh_.advertise<drift_seakeeping::SeaState>("/sea_state", 10);
  ros::Publisher heading = nh_.advertise<std_msgs::Float64>("/heading", 10);
  ros::Publisher speed = nh_.advertise<std_msgs::Float64>("/speed", 10);
  ros::Publisher drift = nh_.advertise<std_msgs::Float64>("/drift_angle", 10);
  for (const ros::Publisher* p : {&sea_state, &heading, &speed, &drift}) ASSERT_TRUE(waitForSubscriber(*p, 30.0));
  drift_seakeeping::SeaState high;
  high.significant_wave_height = 31.0;
  high.peak_period = 10.0;
  high.mean_direction = 3.14159;
  high.spectrum = "jonswap";
  sea_state.publish(high);
  std_msgs::Float64 value;
  value.data = 1e17;
  heading.publish(value);
  value.data = 1e6;
  speed.publish(value);
  value.data = 0.03;  // a valid drift change after them
  drift.publish(value);
  MotionAmplitudes msg;
  ASSERT_TRUE(predictions.waitFor([](const MotionAmplitudes& m) { return m.drift_angle == 0.03 && m.has_significant; },
                                  30.0, &msg));
  EXPECT_EQ(msg.sea_state.significant_wave_height, 3.0);
  EXPECT_EQ(msg.speed, 5.0);    // node.yaml ~speed: no speed message was taken
  EXPECT_EQ(msg.heading, 0.0);  // node.yaml ~initial_heading: no heading message was taken
  // ~reload with the same sea state from the parameters is refused naming the field
  ros::param::set(kNode + "/sea_state/significant_wave_height", 31.0);
  std_srvs::Trigger reload;
  ASSERT_TRUE(ros::service::call(kNode + "/reload", reload));
  EXPECT_FALSE(reload.response.success);
  EXPECT_NE(reload.response.message.find("~sea_state.significant_wave_height: must be a finite number in (0, 30] m"),
            std::string::npos)
      << reload.response.message;
  ros::param::set(kNode + "/sea_state/significant_wave_height", 3.0);
}

TEST_F(Robustness, DynamicReconfigureRefusesNonFiniteValuesAndKeepsTheOldOnes) {
  // a NaN threshold used to be applied and written back as .nan (a restarted node then exits)
  ASSERT_TRUE(ros::service::waitForService(kNode + "/set_parameters", ros::Duration(30.0)));
  double before = 0.0;
  ASSERT_TRUE(ros::param::get(kNode + "/heading_threshold", before));
  for (const char* name : {"heading_threshold", "drift_angle_threshold", "speed_threshold", "max_prediction_age",
                           "early_publication_time"}) {
    dynamic_reconfigure::Reconfigure srv;
    dynamic_reconfigure::DoubleParameter d;
    d.name = name;
    d.value = std::numeric_limits<double>::quiet_NaN();
    srv.request.config.doubles.push_back(d);
    ASSERT_TRUE(ros::service::call(kNode + "/set_parameters", srv));
    bool found = false;
    for (const auto& p : srv.response.config.doubles) {
      if (p.name != name) continue;
      found = true;
      EXPECT_TRUE(std::isfinite(p.value)) << name << " = " << p.value << " in the response";
    }
    EXPECT_TRUE(found) << name;
    double written = 0.0;
    if (ros::param::get(kNode + "/" + name, written)) EXPECT_TRUE(std::isfinite(written)) << name;
  }
  double after = 0.0;
  ASSERT_TRUE(ros::param::get(kNode + "/heading_threshold", after));
  EXPECT_EQ(after, before);
}

// Runs last (gtest keeps the order of definition): it ends the node.
TEST_F(Robustness, LongServiceCallDelaysNoPredictionAndSigintEndsItWithinOneSecond) {
  Inbox<MotionAmplitudes> predictions(nh_, "/motion_amplitudes");
  Inbox<diagnostic_msgs::DiagnosticArray> diagnostics(nh_, "/diagnostics");
  ros::Publisher drift = nh_.advertise<std_msgs::Float64>("/drift_angle", 10);
  ASSERT_TRUE(waitForSubscriber(drift, 30.0));

  std::atomic<bool> service_returned{false};
  ComputeMotions long_call = motionsRequest(100000);
  std::thread client([&] {
    ros::service::call(kNode + "/compute_motions", long_call);  // fails or is cancelled
    service_returned = true;
  });
  // the service computation runs (diagnostics count it) ...
  auto running = [](const diagnostic_msgs::DiagnosticArray& a) {
    const auto* s = findStatus(a, "computations");
    return s && value(*s, "running service computations") == "1";
  };
  ASSERT_TRUE(diagnostics.waitFor(running, 60.0));
  // ... and a drift change is predicted meanwhile, on the prediction model
  std_msgs::Float64 beta;
  beta.data = 0.08;
  drift.publish(beta);
  MotionAmplitudes msg;
  EXPECT_TRUE(predictions.waitFor([](const MotionAmplitudes& m) { return m.drift_angle == 0.08 && m.has_significant; },
                                  30.0, &msg));
  EXPECT_FALSE(service_returned.load()) << "the service call ended too early to show anything";
  // past ~computation_budget (1 s) the computation is reported
  auto over_budget = [](const diagnostic_msgs::DiagnosticArray& a) {
    const auto* s = findStatus(a, "computations");
    return s && s->level == diagnostic_msgs::DiagnosticStatus::WARN &&
           s->message.find("service computation has been running for") != std::string::npos;
  };
  EXPECT_TRUE(diagnostics.waitFor(over_budget, 30.0));
  ASSERT_FALSE(service_returned.load()) << "the computation must still run when SIGINT comes";

  ASSERT_EQ(kill(pid_, SIGINT), 0);
  double waited = 0.0;
  const int status = waitForExit(pid_, 10.0, &waited);  // bounded; the requirement is checked below
  ASSERT_NE(status, -1) << "the node did not exit within 10 s of SIGINT";
  pid_ = -1;
  std::printf("node exited %.3f s after SIGINT\n", waited);
  EXPECT_LE(waited, 1.0) << "the node must exit within 1 s of SIGINT";
  EXPECT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  client.join();  // the connection is gone: the call returns
  EXPECT_TRUE(service_returned.load());
}

// After the test above: a node of its own.
TEST(RobustOperability, GridAboveTheCapIsRefusedAndSigintEndsAComputationWithinOneSecond) {
  const pid_t pid = startNode();
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(ros::service::waitForService(kNode + "/compute_operability", ros::Duration(60.0)));
  drift_seakeeping::ComputeOperability over;
  over.request.sea_state.significant_wave_height = 3.0;
  over.request.sea_state.peak_period = 10.0;
  for (int h = 0; h < 360; ++h) over.request.headings.push_back(h * M_PI / 180.0);  // x 6 default speeds
  ASSERT_TRUE(ros::service::call(kNode + "/compute_operability", over));
  EXPECT_FALSE(over.response.success);
  EXPECT_EQ(over.response.message, "grid: 360 headings x 6 speeds = 2160 cells, at most 216 are allowed");
  // the default grid on a cold model runs for seconds; SIGINT cancels it (it used to run on)
  drift_seakeeping::ComputeOperability call;
  call.request.sea_state = over.request.sea_state;
  std::atomic<bool> returned{false};
  std::thread client([&] {
    ros::service::call(kNode + "/compute_operability", call);
    returned = true;
  });
  ros::WallDuration(0.5).sleep();  // into the computation (asserted just below)
  ASSERT_FALSE(returned.load()) << "the computation ended before SIGINT: " << call.response.message;
  ASSERT_EQ(kill(pid, SIGINT), 0);
  double waited = 0.0;
  const int status = waitForExit(pid, 40.0, &waited);
  ASSERT_NE(status, -1) << "the node did not exit within 40 s of SIGINT";
  std::printf("node exited %.3f s after SIGINT during compute_operability\n", waited);
  EXPECT_LE(waited, 1.0) << "the node must exit within 1 s of SIGINT";
  EXPECT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  client.join();
}

// `rosnode kill`: the node's shutdown XML-RPC, as rosnode calls it (caller id, reason).
bool callShutdownXmlRpc(const std::string& node) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, result, payload, true)) return false;
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) return false;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue request, response;
  request[0] = ros::this_node::getName();
  request[1] = std::string("test_node_robustness: rosnode kill");
  return client.execute("shutdown", request, response);
}

// After the tests above: a node of its own. `rosnode kill` sends no signal; the node still ends a
// polar in progress within 1 s (it used to compute the polar to its end first).
TEST(RobustOperability, RosnodeKillEndsAComputationWithinOneSecond) {
  const pid_t pid = startNode();
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(ros::service::waitForService(kNode + "/compute_operability", ros::Duration(60.0)));
  // the default grid of a short-crested sea (9 directions per cell) with the drift correction on
  // a cold model: tens of seconds
  drift_seakeeping::ComputeOperability call;
  call.request.sea_state.significant_wave_height = 3.0;
  call.request.sea_state.peak_period = 10.0;
  call.request.sea_state.spreading_exponent = 2.0;
  call.request.method = "drift_correction";
  call.request.drift_angle = 0.1;
  std::atomic<bool> returned{false};
  std::thread client([&] {
    ros::service::call(kNode + "/compute_operability", call);
    returned = true;
  });
  ros::WallDuration(1.0).sleep();  // into the computation (asserted just below)
  ASSERT_FALSE(returned.load()) << "the computation ended before rosnode kill: " << call.response.message;
  ASSERT_TRUE(callShutdownXmlRpc(kNode));
  double waited = 0.0;
  const int status = waitForExit(pid, 40.0, &waited);
  if (status == -1) kill(pid, SIGKILL), waitpid(pid, nullptr, 0);
  ASSERT_NE(status, -1) << "the node did not exit within 40 s of rosnode kill";
  std::printf("node exited %.3f s after rosnode kill during compute_operability\n", waited);
  EXPECT_LE(waited, 1.0) << "the node must exit within 1 s of rosnode kill";
  EXPECT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  client.join();
}

// A node of its own: ~get_loggers (rqt_logger_level) and a clean exit afterwards. roscpp's own
// get_loggers (rosconsole 1.14.3 with log4cxx 1.0.0) made the node die with SIGSEGV at shutdown.
TEST(RobustLoggers, GetLoggersListsTheLoggersAndTheNodeStillExitsCleanly) {
  const pid_t pid = startNode();
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(ros::service::waitForService(kNode + "/compute_motions", ros::Duration(60.0)));
  roscpp::GetLoggers loggers;
  ASSERT_TRUE(ros::service::call(kNode + "/get_loggers", loggers));
  bool own = false;
  for (const auto& l : loggers.response.loggers) own = own || (l.name == "ros.drift_seakeeping" && l.level == "info");
  EXPECT_TRUE(own) << loggers.response.loggers.size() << " loggers, none is ros.drift_seakeeping at info";
  ComputeMotions after = motionsRequest(2);  // the node still serves
  ASSERT_TRUE(ros::service::call(kNode + "/compute_motions", after));
  EXPECT_TRUE(after.response.success) << after.response.message;
  ASSERT_EQ(kill(pid, SIGINT), 0);
  double waited = 0.0;
  const int status = waitForExit(pid, 20.0, &waited);
  if (status == -1) kill(pid, SIGKILL), waitpid(pid, nullptr, 0);
  ASSERT_NE(status, -1) << "the node did not exit within 20 s of SIGINT";
  EXPECT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0);
}

}  // namespace
}  // namespace drift_seakeeping_test

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_node_robustness");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
