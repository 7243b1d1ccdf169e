// Start-up validation: the node binary, started under the rostest master with a private
// namespace prepared by node_bad_parameters.test, must exit non-zero with one ROS_FATAL that
// names the bad parameter.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include <ros/ros.h>

namespace {

struct NodeRun {
  int status = -1;  // exit status, -1 if not exited normally
  std::string output;
};

// Runs the node as `name` (so its private namespace is /name) with a 30 s timeout.
NodeRun runNode(const std::string& name) {
  const std::string command = std::string("timeout 30 ") + DS_NODE_BINARY + " __name:=" + name + " 2>&1";
  NodeRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 512> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pclose(pipe);
  if (WIFEXITED(status)) run.status = WEXITSTATUS(status);
  return run;
}

struct Case {
  const char* name;       // namespace prepared in the .test file
  const char* parameter;  // what the fatal message must name
};

TEST(BadParameters, NodeExitsNamingTheParameter) {
  const Case cases[] = {
      {"bad_step", "~wave_frequencies.step: must be > 0"},
      {"bad_method", "~method: unknown method 'asn'"},
      {"bad_draft", "~hull.draft:"},
      {"no_hull", "~hull: missing"},
      {"bad_heading_source", "~heading_source: must be 'topic' or 'tf'"},
      {"bad_sea_state", "~sea_state.significant_wave_height: must be a finite number in (0, 30] m"},
      {"bad_threshold", "~drift_angle_threshold: must be >= 0"},
      {"bad_count", "~spectral_frequencies: expected an integer"},
  };
  for (const Case& c : cases) {
    const NodeRun run = runNode(c.name);
    EXPECT_EQ(run.status, 1) << c.name << ":\n" << run.output;
    EXPECT_NE(run.output.find("FATAL"), std::string::npos) << c.name << ":\n" << run.output;
    EXPECT_NE(run.output.find(c.parameter), std::string::npos) << c.name << ":\n" << run.output;
    EXPECT_NE(run.output.find("/" + std::string(c.name)), std::string::npos) << "namespace not named:\n" << run.output;
  }
}

TEST(BadParameters, GoodNamespaceKeepsRunning) {
  // control case: the same binary with valid parameters stays up (killed by the timeout)
  const std::string command = std::string("timeout 5 ") + DS_NODE_BINARY + " __name:=good > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 124) << "did not keep running";  // timeout's status
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_node_bad_parameters");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
