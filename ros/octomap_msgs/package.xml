<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>octomap_msgs</name>
  <version>0.3.5</version>
  <description>
    The message and service types of octomap_msgs (Octomap, OctomapWithPose, GetOctomap,
    BoundingBoxQuery) with the upstream fields and MD5 sums, for systems without an
    octomap_msgs package. Types only: no conversion headers.
  </description>
  <maintainer email="octoslam@example.org">octoslam developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
</package>
