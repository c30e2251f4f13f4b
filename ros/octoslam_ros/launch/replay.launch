<!-- Replays a bag written by `octoslam sim` (topics /scan /imu /altitude /ground_truth
     /tf_static) through octoslam on simulated time:
     roslaunch octoslam_ros replay.launch bag:=$PWD/flight.bag [rate:=1] [nodelet:=true] -->
<launch>
  <arg name="bag"/>
  <arg name="rate" default="1.0"/>
  <arg name="nodelet" default="true" doc="true: manager + nodelet, false: octoslam_node"/>
  <arg name="config_file" default=""/>
  <param name="use_sim_time" value="true"/>
  <include if="$(arg nodelet)" file="$(find octoslam_ros)/launch/octoslam_nodelet.launch">
    <arg name="config_file" value="$(arg config_file)"/>
  </include>
  <include unless="$(arg nodelet)" file="$(find octoslam_ros)/launch/octoslam_node.launch">
    <arg name="config_file" value="$(arg config_file)"/>
  </include>
  <!-- -d 2: give the subscribers time to connect before the first message. -->
  <node pkg="rosbag" type="play" name="player" required="true" output="screen"
        args="--clock -d 2 -r $(arg rate) $(arg bag)"/>
</launch>
