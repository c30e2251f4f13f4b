// The node octoslam_node: SlamRos in its own process (same implementation as the nodelet).
#include <ros/ros.h>

#include "slam_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "octoslam");
  try {
    octoslam_ros::SlamRos slam(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("octoslam: %s", e.what());
    return 1;
  }
  return 0;
}
