<!-- octoslam as a nodelet in a manager (zero-copy scans from a driver nodelet in the same
     manager): roslaunch octoslam_ros octoslam_nodelet.launch [manager:=my_manager start_manager:=false] -->
<launch>
  <arg name="manager" default="octoslam_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="config_file" default=""/>
  <arg name="scan" default="scan"/>
  <arg name="imu" default="imu"/>
  <arg name="altitude" default="altitude"/>
  <arg name="odom" default=""/>
  <arg name="params" default="$(find octoslam_ros)/config/octoslam.yaml"/>
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)"
        args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="octoslam"
        args="load octoslam_ros/OctoSlamNodelet $(arg manager)" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="config_file" value="$(arg config_file)"/>
    <param name="scan_topic" value="$(arg scan)"/>
    <param name="imu_topic" value="$(arg imu)"/>
    <param name="altitude_topic" value="$(arg altitude)"/>
    <param name="odom_topic" value="$(arg odom)"/>
  </node>
</launch>
