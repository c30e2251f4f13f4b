# octomap_msgs: the message and service types of ROS's octomap_msgs package (Octomap,
# OctomapWithPose, GetOctomap, BoundingBoxQuery), field for field, so that their MD5 sums and
# wire format are the upstream ones. Debian ships no octomap_msgs; this package stands in for
# it in a catkin workspace (leave it out where an installed octomap_msgs exists). It carries no
# conversion code: octoslam_ros fills the messages itself.
cmake_minimum_required(VERSION 3.10)
project(octomap_msgs)

find_package(catkin REQUIRED COMPONENTS std_msgs geometry_msgs message_generation)
add_message_files(FILES Octomap.msg OctomapWithPose.msg)
add_service_files(FILES GetOctomap.srv BoundingBoxQuery.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)
catkin_package(CATKIN_DEPENDS std_msgs geometry_msgs message_runtime)
