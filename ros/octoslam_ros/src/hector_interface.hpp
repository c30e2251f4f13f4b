// HectorInterface: the topics and services of hector_mapping, so that octoslam can replace it
// without remapping: `slam_out_pose` (geometry_msgs/PoseStamped) and `poseupdate`
// (geometry_msgs/PoseWithCovarianceStamped) per registered scan; `syscommand`
// (std_msgs/String, "reset" clears map and pose); `initialpose`
// (geometry_msgs/PoseWithCovarianceStamped in map_frame: the next scan is matched from it, the
// map stays); the services `dynamic_map` (nav_msgs/GetMap: the occupancy-grid slice at the
// current height, as the `map` topic), `reset_map` (std_srvs/Trigger) and `pause_mapping`
// (std_srvs/SetBool: true drops the scans until false). The `map` and
// `map_metadata` topics are MapPublisher's. Names are private parameters (README.md), defaults
// as hector_mapping's.
//
// All callbacks run on the node handle's callback queue, like the scan callback, so the hooks
// may use the Slam directly.
//
// Entry points: HectorInterfaceConfig::load, HectorInterface (constructor), publishPose.
#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/GetMap.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <functional>
#include <string>

#include "map_publisher.hpp"

namespace octoslam_ros {

struct HectorInterfaceConfig {
  std::string slam_out_pose_topic = "slam_out_pose", pose_update_topic = "poseupdate";
  std::string sys_msg_topic = "syscommand", initial_pose_topic = "initialpose";
  bool advertise_map_service = true;  ///< `dynamic_map`
  std::string map_frame = "map";
  double slice_thickness = 0.3;  ///< m, as MapPublisher's grid

  /// The names from the private parameters; the rest as given.
  static HectorInterfaceConfig load(const ros::NodeHandle& pnh, const std::string& map_frame,
                                    double slice_thickness);
};

/// What the interface asks of the SLAM.
struct HectorHooks {
  std::function<void()> reset;                                 ///< clear map and pose
  std::function<bool(double x, double y, double yaw)> set_pose;  ///< m, m, rad; false: refused
  std::function<void(bool)> pause;                             ///< drop the scans (or not)
  MapPublisher::ReaderSource reader;                           ///< the live map (or null)
};

class HectorInterface {
 public:
  HectorInterface(ros::NodeHandle nh, const HectorInterfaceConfig& config, HectorHooks hooks);

  /// Publishes `slam_out_pose` and `poseupdate` for one registered scan.
  void publishPose(const geometry_msgs::PoseWithCovarianceStamped& pose);

 private:
  void onSysCommand(const std_msgs::String::ConstPtr& msg);
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  bool onDynamicMap(nav_msgs::GetMap::Request&, nav_msgs::GetMap::Response& res);
  bool onResetMap(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);

  HectorInterfaceConfig config_;
  HectorHooks hooks_;
  double altitude_ = 0.0;  ///< m, the base height of the last pose (the slice follows it)
  ros::Publisher slam_out_pose_pub_, pose_update_pub_;
  ros::Subscriber sys_sub_, initial_pose_sub_;
  ros::ServiceServer dynamic_map_srv_, reset_map_srv_, pause_srv_;
};

}  // namespace octoslam_ros
