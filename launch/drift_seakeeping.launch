<!-- drift_seakeeping_node with a hull file and the node defaults (docs/reference/ROS_INTERFACE.md).
     roslaunch drift_seakeeping drift_seakeeping.launch hull:=/path/hull.yaml method:=strip
     Parameters are loaded in order: node_config, hull (hull, mass, water,
     points, criteria, operability), then only those of the
     arguments below that are given on the command line (their empty defaults mean "as in
     node_config, else the node's default"), so a user node_config is honoured for everything it
     sets and an explicit argument overrides it.
     respawn is off: the node recovers from a master restart itself (it restores its parameters and
     re-registers, docs/reference/ROS_INTERFACE.md "Failures"). -->
<launch>
  <arg name="hull" default="$(find drift_seakeeping)/config/s175.yaml" doc="hull file (keys hull, mass, water; optional points, criteria, operability)"/>
  <arg name="node_config" default="$(find drift_seakeeping)/config/node.yaml" doc="node parameters"/>
  <arg name="method" default="" doc="a registered method (drift_seakeeping_cli methods; node_config, else asm)"/>
  <arg name="heading_source" default="" doc="topic (std_msgs/Float64 on heading) or tf (node_config, else topic)"/>
  <arg name="world_frame" default="" doc="ENU world frame for heading_source tf (node_config, else map)"/>
  <arg name="base_frame" default="" doc="ship body frame for heading_source tf (node_config, else base_link)"/>
  <arg name="frame_id" default="" doc="frame of outputs and strip markers, origin at G (node_config, else base_frame)"/>
  <arg name="node_name" default="drift_seakeeping_node"/>
  <arg name="output" default="screen"/>

  <node pkg="drift_seakeeping" type="drift_seakeeping_node" name="$(arg node_name)" output="$(arg output)"
        required="false">
    <rosparam command="load" file="$(arg node_config)"/>
    <rosparam command="load" file="$(arg hull)"/>
    <param if="$(eval arg('method') != '')" name="method" value="$(arg method)"/>
    <param if="$(eval arg('heading_source') != '')" name="heading_source" value="$(arg heading_source)"/>
    <param if="$(eval arg('world_frame') != '')" name="world_frame" value="$(arg world_frame)"/>
    <param if="$(eval arg('base_frame') != '')" name="base_frame" value="$(arg base_frame)"/>
    <param if="$(eval arg('frame_id') != '')" name="frame_id" value="$(arg frame_id)"/>
  </node>
</launch>
