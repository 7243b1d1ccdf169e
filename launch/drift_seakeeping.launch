<!-- drift_seakeeping_node with a hull file and the node defaults (docs/ROS_INTERFACE.md).
     roslaunch drift_seakeeping drift_seakeeping.launch hull:=/path/hull.yaml method:=strip
     Parameters are loaded in order: node_config (defaults), hull (hull, mass, water, points,
     criteria, operability), then the
     arguments below, so a user file given as node_config replaces only what it sets. -->
<launch>
  <arg name="hull" default="$(find drift_seakeeping)/config/s175.yaml" doc="hull file (keys hull, mass, water; optional points, criteria, operability)"/>
  <arg name="node_config" default="$(find drift_seakeeping)/config/node.yaml" doc="node defaults"/>
  <arg name="method" default="asm" doc="asm, strip or drift_correction"/>
  <arg name="heading_source" default="topic" doc="topic (std_msgs/Float64 on heading) or tf"/>
  <arg name="world_frame" default="map" doc="ENU world frame for heading_source tf"/>
  <arg name="base_frame" default="base_link" doc="ship body frame for heading_source tf"/>
  <arg name="frame_id" default="$(arg base_frame)" doc="frame of outputs and strip markers (origin at G)"/>
  <arg name="node_name" default="drift_seakeeping_node"/>
  <arg name="output" default="screen"/>

  <node pkg="drift_seakeeping" type="drift_seakeeping_node" name="$(arg node_name)" output="$(arg output)"
        required="false">
    <rosparam command="load" file="$(arg node_config)"/>
    <rosparam command="load" file="$(arg hull)"/>
    <param name="method" value="$(arg method)"/>
    <param name="heading_source" value="$(arg heading_source)"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
  </node>
</launch>
