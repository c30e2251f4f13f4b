// The ROS parameters of the node and the nodelet (documented with their defaults in
// ros/octoslam_ros/README.md): hector_mapping's names where the meaning is the same, octoslam's
// for the rest. The SLAM configuration starts from `config_file` (octoslam's TOML, the file
// `octoslam run --config` reads) or the core's defaults; every parameter that is set overrides it.
//
// Entry points: Params, loadParams.
#pragma once

#include <ros/node_handle.h>

#include <octoslam.hpp>
#include <string>

#include "msg_convert.hpp"

namespace octoslam_ros {

struct Params {
  octoslam::SlamConfig slam;  ///< core configuration (the laser mount is filled from tf2)

  // Topics (relative names, resolved in the node's namespace) and queues.
  std::string scan_topic = "scan", imu_topic = "imu", altitude_topic = "altitude";
  std::string odom_topic;  ///< "" = no odometry (the IMU yaw rate is the motion prior)
  std::string pose_topic = "pose", cloud_topic = "octomap_point_cloud_centers";
  std::string grid_topic = "map";
  int scan_subscriber_queue_size = 5;
  int max_pending_scans = 20;  ///< scans waiting for late IMU/altitude readings or tf
  double pending_timeout = 0.5;  ///< s (wall clock) a scan waits at most

  // Frames (REP 105).
  std::string base_frame = "base_link", map_frame = "map", odom_frame = "odom";
  bool pub_map_odom_transform = true;  ///< tf map → base_frame (map → odom with odometry)
  bool use_tf_scan_transformation = true;  ///< laser mount from tf2 (else from config_file)
  double tf_timeout = 0.0;                 ///< s to wait for the laser transform per scan

  // Timing and matching.
  double map_pub_period = 2.0;  ///< s; ≤ 0 disables map publishing
  double slice_thickness = 0.3; ///< m: the OccupancyGrid covers z ± thickness / 2
  double max_stamp_gap = 1.0;   ///< s: a larger scan-to-scan step is a stamp jump (no prior)
  bool use_imu_yaw_rate = true; ///< the motion prior without odometry (as `octoslam run`)
  octoslam::SyncConfig sync;  ///< stamp matching (octoslam::SensorSync)
  PoseVariances variances;
  /// A prior map (.bt / .ot) loaded into the Slam when it is created ("" = none): with
  /// `mapping: off` the node localizes in it (docs/design.md §19).
  std::string map_file;
};

/// Reads the private parameters. Throws std::runtime_error naming a bad parameter, and
/// octoslam::Error for a bad config_file.
Params loadParams(const ros::NodeHandle& pnh);

}  // namespace octoslam_ros
