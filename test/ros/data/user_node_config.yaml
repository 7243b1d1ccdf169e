# A user node_config (test/ros/node_launch_config.test): the launch file must keep these values
# unless the matching argument is given on the command line.
heading_source: tf
world_frame: odom
base_frame: hull_link
frame_id: g_frame
method: strip
