<library path="lib/liboctoslam_nodelet">
  <class name="octoslam_ros/OctoSlamNodelet" type="octoslam_ros::OctoSlamNodelet"
         base_class_type="nodelet::Nodelet">
    <description>OctoSLAM: 2D-laser 6-DoF SLAM on a 3D occupancy octree (scan, imu, altitude in;
      pose, tf, map out).</description>
  </class>
</library>
