<!-- octoslam on a UAV in place of hector_mapping: a 2D laser, an IMU (sensor_msgs/Imu with
     orientation) and a downward range sensor (sensor_msgs/Range), with the drivers' topic
     names remapped onto octoslam's inputs. The laser mount comes from tf (base_frame ← the
     scan's frame); roll and pitch from the IMU, so base_frame is the vehicle frame itself (no
     base_stabilized frame is needed).
       roslaunch octoslam_ros uav.launch scan:=/scan imu:=/mavros/imu/data altitude:=/range
         [base_frame:=base_link] [nodelet:=false] [rviz:=true] [config_file:=my.toml] -->
<launch>
  <arg name="scan" default="/scan"/>
  <arg name="imu" default="/imu/data"/>
  <arg name="altitude" default="/altitude"/>
  <arg name="base_frame" default="base_link"/>
  <arg name="map_frame" default="map"/>
  <arg name="config_file" default=""/>
  <arg name="nodelet" default="false" doc="true: load into a nodelet manager (octoslam_manager)"/>
  <arg name="rviz" default="false"/>
  <arg name="params" default="$(find octoslam_ros)/config/octoslam.yaml"/>

  <group unless="$(arg nodelet)">
    <node pkg="octoslam_ros" type="octoslam_node" name="octoslam" output="screen">
      <remap from="scan" to="$(arg scan)"/>
      <remap from="imu" to="$(arg imu)"/>
      <remap from="altitude" to="$(arg altitude)"/>
      <rosparam command="load" file="$(arg params)"/>
      <param name="config_file" value="$(arg config_file)"/>
      <param name="base_frame" value="$(arg base_frame)"/>
      <param name="map_frame" value="$(arg map_frame)"/>
    </node>
  </group>
  <group if="$(arg nodelet)">
    <node pkg="nodelet" type="nodelet" name="octoslam_manager" args="manager" output="screen"/>
    <node pkg="nodelet" type="nodelet" name="octoslam"
          args="load octoslam_ros/OctoSlamNodelet octoslam_manager" output="screen">
      <remap from="scan" to="$(arg scan)"/>
      <remap from="imu" to="$(arg imu)"/>
      <remap from="altitude" to="$(arg altitude)"/>
      <rosparam command="load" file="$(arg params)"/>
      <param name="config_file" value="$(arg config_file)"/>
      <param name="base_frame" value="$(arg base_frame)"/>
      <param name="map_frame" value="$(arg map_frame)"/>
    </node>
  </group>
  <include if="$(arg rviz)" file="$(find octoslam_ros)/launch/view.launch"/>
</launch>
