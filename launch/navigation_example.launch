<!-- drift_seakeeping_node wired to a robot_localization-style navigation stack
     (docs/reference/ROS_INTERFACE.md, "Wiring into a navigation stack"):
     * heading, speed and drift angle from nav_msgs/Odometry on odometry_topic (robot_localization's
       ekf_localization_node publishes /odometry/filtered: header.frame_id odom or map, child_frame_id
       base_link, twist in base_link);
     * optionally a water current (geometry_msgs/Vector3Stamped, ENU, towards) on current_topic.
     roslaunch drift_seakeeping navigation_example.launch odometry_topic:=/odometry/filtered world_frame:=odom
     world_frame must be ENU-aligned (REP 105): the sea-state directions are ENU. An odom frame whose
     yaw comes from an absolute heading (compass / GNSS heading) qualifies, otherwise use map.
     The node only consumes tf (odometry frames other than world_frame / base_frame). -->
<launch>
  <arg name="odometry_topic" default="/odometry/filtered" doc="nav_msgs/Odometry of the ship"/>
  <arg name="world_frame" default="odom" doc="ENU world frame the heading is measured in"/>
  <arg name="base_frame" default="base_link" doc="REP 103 ship body frame (origin at G, or set frame_id)"/>
  <arg name="use_current" default="false" doc="subtract the water current on current_topic"/>
  <arg name="current_topic" default="/current" doc="geometry_msgs/Vector3Stamped water velocity, ENU"/>
  <arg name="low_speed_guard" default="0.5" doc="[m/s] below this the drift angle is held"/>
  <arg name="velocity_time_constant" default="0.0" doc="[s] low-pass of U and beta; 0 = off"/>
  <arg name="max_input_age" default="1.0" doc="[s] older odometry -> /diagnostics WARN"/>
  <arg name="hull" default="$(find drift_seakeeping)/config/s175.yaml"/>
  <arg name="method" default="asm"/>
  <arg name="ns" default="/" doc="namespace of the node and its topics"/>
  <arg name="output" default="screen"/>

  <group ns="$(arg ns)">
    <remap from="odometry" to="$(arg odometry_topic)"/>
    <remap from="current" to="$(arg current_topic)"/>
    <include file="$(find drift_seakeeping)/launch/drift_seakeeping.launch">
      <arg name="hull" value="$(arg hull)"/>
      <arg name="method" value="$(arg method)"/>
      <arg name="world_frame" value="$(arg world_frame)"/>
      <arg name="base_frame" value="$(arg base_frame)"/>
      <arg name="output" value="$(arg output)"/>
    </include>
    <param name="drift_seakeeping_node/navigation_input" value="odometry"/>
    <param name="drift_seakeeping_node/use_current" value="$(arg use_current)"/>
    <param name="drift_seakeeping_node/low_speed_guard" value="$(arg low_speed_guard)"/>
    <param name="drift_seakeeping_node/velocity_time_constant" value="$(arg velocity_time_constant)"/>
    <param name="drift_seakeeping_node/max_input_age" value="$(arg max_input_age)"/>
  </group>
</launch>
