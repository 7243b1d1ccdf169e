<?xml version="1.0"?>
<package format="3">
  <name>drift_seakeeping</name>
  <version>0.1.0</version>
  <description>
    Wave-induced motions of a ship drifting sideways: 2D boundary-element sections with the
    deep-water free-surface Green function, strip theory (ordinary strips, the Alternative Strip
    Method on drift-angle cuts, and the first-order lateral-drift correction), roll damping,
    frequency-domain motions, and a ROS node that serves coefficients and publishes predicted
    motion amplitudes.
  </description>
  <maintainer email="drift-seakeeping@example.org">drift_seakeeping developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <!-- the optional nav_msgs/Odometry input (~navigation_input odometry) -->
  <depend>nav_msgs</depend>
  <!-- the IMU input of the on-line sea-state estimate (sensor_msgs/Imu on imu) -->
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <!-- tf2/utils.h includes tf2_geometry_msgs on Debian's tf2 0.7 -->
  <depend>tf2_geometry_msgs</depend>
  <depend>std_srvs</depend>                 <!-- ~reload (std_srvs/Trigger) -->
  <depend>dynamic_reconfigure</depend>      <!-- cfg/Seakeeping.cfg -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>assimp</depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <build_export_depend>message_runtime</build_export_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <!-- clang-14 + libclang-rt-14-dev (libFuzzer, ASan, UBSan) for scripts/run_fuzz.sh -->
  <test_depend>clang</test_depend>
  <exec_depend>rosbash</exec_depend>  <!-- rosrun, as the docs use it -->
  <exec_depend>rosservice</exec_depend>
  <exec_depend>rostopic</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- scripts/latency_benchmark.py and scripts/demo.py start roscore and roslaunch and talk rospy -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <!-- Message classes that the documented commands load in Python (rostopic echo /diagnostics,
       /strip_markers, rosservice call ~reload): Debian ships their Python bindings separately
       (python3-diagnostic-msgs, python3-visualization-msgs, python3-geometry-msgs,
       python3-std-srvs); the node itself publishes /diagnostics. -->
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rosmsg</exec_depend>
  <exec_depend>rosparam</exec_depend>
  <exec_depend>rosnode</exec_depend>
  <test_depend>diagnostic_msgs</test_depend>
  <!-- static_transform_publisher of tf2_ros (Debian: tf2-tools, in scripts/install_dependencies.sh)
       is used by test/ros/node_navigation.test and launch/navigation_example.launch -->
</package>
