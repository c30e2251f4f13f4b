<!-- octoslam as a standalone node:
     roslaunch octoslam_ros octoslam_node.launch [config_file:=my.toml] [scan:=/scan] -->
<launch>
  <arg name="config_file" default="" doc="octoslam TOML (the file `octoslam run --config` reads); empty = defaults"/>
  <arg name="scan" default="scan"/>
  <arg name="imu" default="imu"/>
  <arg name="altitude" default="altitude"/>
  <arg name="odom" default="" doc="nav_msgs/Odometry topic for the motion prior; empty = IMU yaw rate"/>
  <arg name="params" default="$(find octoslam_ros)/config/octoslam.yaml"/>
  <node pkg="octoslam_ros" type="octoslam_node" name="octoslam" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="config_file" value="$(arg config_file)"/>
    <param name="scan_topic" value="$(arg scan)"/>
    <param name="imu_topic" value="$(arg imu)"/>
    <param name="altitude_topic" value="$(arg altitude)"/>
    <param name="odom_topic" value="$(arg odom)"/>
  </node>
</launch>
