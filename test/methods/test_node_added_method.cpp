// rostest of a method added in one folder (test/methods/oblique_strips/) through the node's
// services: drift_seakeeping_node_added_method is the package's node linked with it. References
// independent of the added method's code path:
//  * ~methods lists it after the built-in methods;
//  * at drift 0 its ~compute_motions and ~compute_coefficients answers equal the strip method's
//    exactly (its cuts at beta = 0 are the ordinary strips and its rotation is the identity: the
//    same arithmetic, so equality is the tolerance);
//  * at drift +-beta with headings +-mu the amplitudes agree (the hull's port/starboard symmetry;
//    the mirrored cuts are panelled on mirrored contours, so to round-off: 1e-9 of the peak);
//  * an unknown method is refused naming the field and listing the added one;
//  * the method's own model option, given in ~model (node_added_method.test: rotate_to_ship_axes
//    false), reaches the services' model: their model_options hash is that of the hull file's
//    options with it, and the RAOs at a drift angle equal the core's with it (this binary links
//    the method too; the same code on the same inputs: 1e-9 of each mode's peak).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <ros/ros.h>

#include <drift_seakeeping/ComputeCoefficients.h>
#include <drift_seakeeping/ComputeMotions.h>

#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/model_options.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "ros/inbox.hpp"
#include "ros/node_reference.hpp"

namespace drift_seakeeping_test {
namespace {

using drift_seakeeping::ComputeCoefficients;
using drift_seakeeping::ComputeMotions;

const std::string kNode = "/drift_seakeeping_node";
const std::string kHull = std::string(DS_CONFIG_DIR) + "/s175.yaml";
namespace core = drift_seakeeping::core;

// The hull file's model options with the node's strips and threads and the added method's option
// as node_added_method.test gives it.
core::SeakeepingOptions nodeOptionsWithTheMethodsOption() {
  core::SeakeepingOptions options = nodeModelOptions(kNode, kHull);
  options.method_options["oblique_strips"]["rotate_to_ship_axes"] = "false";
  return options;
}

std::vector<double> frequencies() {
  std::vector<double> omegas;
  for (double w = 0.3; w < 1.25; w += 0.1) omegas.push_back(w);
  return omegas;
}

ComputeMotions motions(const std::string& method, double drift_angle, double wave_heading) {
  ComputeMotions srv;
  srv.request.speed = 5.0;
  srv.request.drift_angle = drift_angle;
  srv.request.wave_heading = wave_heading;
  srv.request.wave_frequencies = frequencies();
  srv.request.method = method;
  EXPECT_TRUE(ros::service::waitForService(kNode + "/compute_motions", ros::Duration(60.0)));
  EXPECT_TRUE(ros::service::call(kNode + "/compute_motions", srv));
  return srv;
}

double peak(const std::vector<double>& values) { return *std::max_element(values.begin(), values.end()); }

TEST(AddedMethod, TheNodeListsIt) {
  ASSERT_TRUE(ros::service::waitForService(kNode + "/compute_motions", ros::Duration(60.0)));
  std::vector<std::string> methods;
  ASSERT_TRUE(ros::param::get(kNode + "/methods", methods));
  EXPECT_EQ(methods, (std::vector<std::string>{"strip", "asm", "drift_correction", "oblique_strips"}));
}

TEST(AddedMethod, AtZeroDriftItIsTheStripMethod) {
  const ComputeMotions strip = motions("strip", 0.0, 2.6), added = motions("oblique_strips", 0.0, 2.6);
  ASSERT_TRUE(strip.response.success) << strip.response.message;
  ASSERT_TRUE(added.response.success) << added.response.message;
  EXPECT_EQ(added.response.method, "oblique_strips");
  EXPECT_EQ(added.response.encounter_frequencies, strip.response.encounter_frequencies);
  EXPECT_EQ(added.response.heave_amplitude, strip.response.heave_amplitude);
  EXPECT_EQ(added.response.pitch_amplitude, strip.response.pitch_amplitude);
  EXPECT_EQ(added.response.roll_amplitude, strip.response.roll_amplitude);
  EXPECT_EQ(added.response.sway_phase, strip.response.sway_phase);
  EXPECT_EQ(added.response.yaw_amplitude, strip.response.yaw_amplitude);

  ComputeCoefficients a, b;
  for (ComputeCoefficients* srv : {&a, &b}) {
    srv->request.speed = 5.0;
    srv->request.wave_heading = 2.6;
    srv->request.wave_frequencies = frequencies();
  }
  a.request.method = "strip";
  b.request.method = "oblique_strips";
  ASSERT_TRUE(ros::service::call(kNode + "/compute_coefficients", a));
  ASSERT_TRUE(ros::service::call(kNode + "/compute_coefficients", b));
  ASSERT_TRUE(a.response.success && b.response.success) << a.response.message << b.response.message;
  ASSERT_EQ(a.response.coefficients.size(), b.response.coefficients.size());
  for (size_t i = 0; i < a.response.coefficients.size(); ++i) {
    EXPECT_EQ(a.response.coefficients[i].added_mass, b.response.coefficients[i].added_mass);
    EXPECT_EQ(a.response.coefficients[i].damping, b.response.coefficients[i].damping);
  }
}

TEST(AddedMethod, MirroredDriftAndHeadingGiveTheSameAmplitudes) {
  const double beta = 0.08, mu = 2.6;  // [rad]
  const ComputeMotions port = motions("oblique_strips", beta, mu), starboard = motions("oblique_strips", -beta, -mu);
  ASSERT_TRUE(port.response.success && starboard.response.success) << port.response.message;
  const ComputeMotions strip = motions("strip", beta, mu);
  double change = 0.0;  // the cuts follow the drift angle: not the strip method's heave
  for (size_t i = 0; i < frequencies().size(); ++i) {
    change = std::max(change, std::abs(port.response.heave_amplitude[i] - strip.response.heave_amplitude[i]));
    for (const auto member : {&ComputeMotions::Response::sway_amplitude, &ComputeMotions::Response::heave_amplitude,
                              &ComputeMotions::Response::roll_amplitude, &ComputeMotions::Response::pitch_amplitude,
                              &ComputeMotions::Response::yaw_amplitude}) {
      const std::vector<double>& a = port.response.*member;
      const std::vector<double>& b = starboard.response.*member;
      EXPECT_NEAR(a[i], b[i], 1e-9 * peak(a)) << "frequency " << i;
    }
  }
  EXPECT_GT(change, 1e-4 * peak(strip.response.heave_amplitude));
}

TEST(AddedMethod, ItsOwnModelOptionReachesTheServicesModel) {
  const double beta = 0.08, mu = 2.6;  // [rad]
  const ComputeMotions srv = motions("oblique_strips", beta, mu);
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  const core::SeakeepingOptions options = nodeOptionsWithTheMethodsOption();
  EXPECT_EQ(srv.response.model_options, core::modelOptionsHash(options));
  EXPECT_NE(srv.response.model_options, core::modelOptionsHash(core::loadModelOptions(kHull)));
  core::SeakeepingModel model(core::loadHullDescription(kHull), options);
  const core::MotionSet reference =
      model.motions(core::parseMethod("oblique_strips"), core::ShipCondition{5.0, beta, mu}, frequencies());
  const std::vector<double>* amplitudes[5] = {&srv.response.sway_amplitude, &srv.response.heave_amplitude,
                                              &srv.response.roll_amplitude, &srv.response.pitch_amplitude,
                                              &srv.response.yaw_amplitude};
  for (int mode = 0; mode < 5; ++mode) {
    const double scale = peak(*amplitudes[mode]);
    for (size_t i = 0; i < reference.frequencies.size(); ++i)
      EXPECT_NEAR((*amplitudes[mode])[i], std::abs(reference.frequencies[i].amplitude(mode)), 1e-9 * scale)
          << "mode " << mode << " frequency " << i;
  }
}

TEST(AddedMethod, AnUnknownMethodIsRefusedWithTheRegisteredList) {
  const ComputeMotions srv = motions("no_such_method", 0.0, 2.6);
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("method"), std::string::npos) << srv.response.message;
  EXPECT_NE(srv.response.message.find("oblique_strips"), std::string::npos) << srv.response.message;
}

}  // namespace
}  // namespace drift_seakeeping_test

int main(int argc, char** argv) { return drift_seakeeping_test::runNodeTests(argc, argv, "test_node_added_method"); }
