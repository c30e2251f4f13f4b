<!-- rviz with octoslam's view (map slice, occupied voxels by height, pose with covariance, tf;
     the "2D Pose Estimate" tool publishes /initialpose):
     roslaunch octoslam_ros view.launch [config:=my.rviz] -->
<launch>
  <arg name="config" default="$(find octoslam_ros)/rviz/octoslam.rviz"/>
  <node pkg="rviz" type="rviz" name="octoslam_rviz" args="-d $(arg config)" output="screen"/>
</launch>
