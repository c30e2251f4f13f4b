<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>octoslam_ros</name>
  <version>0.1.0</version>
  <description>
    ROS 1 node and nodelet for OctoSLAM: 2D-laser 6-DoF SLAM on a 3D occupancy octree
    (byte-for-byte OctoMap 1.9.7). Inputs: sensor_msgs/LaserScan, sensor_msgs/Imu,
    sensor_msgs/Range, optional nav_msgs/Odometry. Outputs: the pose with covariance, tf, the
    map as a point cloud, an occupancy-grid slice and octomap_msgs/Octomap; services save_map,
    reset and octomap_server's GetOctomap; hector_mapping's topics and services.
  </description>
  <maintainer email="octoslam@example.org">octoslam developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <!-- octomap_msgs: an installed package, else ros/octomap_msgs of octoslam (types only). -->
  <depend>octomap_msgs</depend>
  <depend>eigen</depend>
  <exec_depend>rviz</exec_depend>
  <!-- octoslam itself (find_package(octoslam), the CMake package of the Rust crate with the
       C++ facade) has no rosdep key: build and install it first (see README.md). -->

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
