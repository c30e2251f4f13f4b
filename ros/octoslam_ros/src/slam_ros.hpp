// SlamRos: the one implementation behind the nodelet `octoslam_ros/OctoSlamNodelet` and the
// node `octoslam_node`. It subscribes to the scan, IMU, altitude (and optionally odometry)
// topics, matches the readings to every scan stamp (octoslam::SensorSync: the core's stamp
// matching, with the rules of `octoslam run`), runs octoslam::Slam, and publishes the pose (with
// the core's covariance), tf map → base_frame (or map → odom), and — from MapPublisher's thread,
// through a MapReader — the map as a point cloud and an occupancy grid slice, and (OctomapPublisher)
// as octomap_msgs/Octomap; hector_mapping's interface (HectorInterface). Services: save_map (octoslam_ros/SaveMap), load_map (octoslam_ros/LoadMap), reset (std_srvs/Trigger),
// octomap_binary / octomap_full (octomap_msgs/GetOctomap).
//
// Threads: every callback runs on the node handle's callback queue, one at a time (the
// nodelet uses its single-threaded handle); only the map thread runs beside it.
//
// Entry points: SlamRos (constructor, destructor).
#pragma once

#include <nav_msgs/Odometry.h>
#include <octoslam_ros/LoadMap.h>
#include <octoslam_ros/SaveMap.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <octoslam.hpp>
#include <string>
#include <vector>

#include "hector_interface.hpp"
#include "map_publisher.hpp"
#include "octomap_publisher.hpp"
#include "sdf_surface.hpp"
#include "params.hpp"

// Counts a skipped scan and warns, throttled per call site (ROS_WARN_THROTTLE), so that each
// kind of fault is reported even when another one fills the log.
#define OCTOSLAM_SKIP(reason, stamp)                                                    \
  do {                                                                                  \
    const std::string octoslam_reason_ = (reason);                                      \
    ROS_WARN_THROTTLE(2.0, "octoslam: scan at %.3f s skipped: %s", static_cast<double>(stamp), \
                      octoslam_reason_.c_str());                                        \
    skip(octoslam_reason_);                                                             \
  } while (0)

namespace octoslam_ros {

/// Counters reported at shutdown (and written to ~stats_file when set).
struct ScanStats {
  std::size_t received = 0, processed = 0, mapped = 0, seq_gaps = 0;
  std::map<std::string, std::size_t> skipped;  ///< by reason
  std::vector<double> cpu_seconds;             ///< thread CPU time of every process() call
  std::vector<double> wall_seconds;
};

class SlamRos {
 public:
  /// Reads the parameters from `pnh`, subscribes and advertises in `nh`'s namespace.
  /// Throws std::runtime_error / octoslam::Error for bad parameters.
  SlamRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~SlamRos();
  SlamRos(const SlamRos&) = delete;
  SlamRos& operator=(const SlamRos&) = delete;
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW  // holds Params (Eigen members of SlamConfig)

 private:
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  void onImu(const sensor_msgs::Imu::ConstPtr& msg);
  void onAltitude(const sensor_msgs::Range::ConstPtr& msg);
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  bool onSaveMap(octoslam_ros::SaveMap::Request& req, octoslam_ros::SaveMap::Response& res);
  bool onLoadMap(octoslam_ros::LoadMap::Request& req, octoslam_ros::LoadMap::Response& res);
  void checkPriorMap(const std::string& path) const;  ///< throws octoslam::Error if unloadable
  bool onReset(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void resetSlam();                               ///< map, pose and stamp matching back to start
  bool setPose(double x, double y, double yaw);  ///< the pose the next scan is matched from

  bool acceptScanStamp(const sensor_msgs::LaserScan& msg);
  void warnPush(octoslam::PushResult result, const char* what);
  void processReady();
  void processScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  bool ensureSlam(const std::string& laser_frame, double stamp);
  bool priorFor(double t, const octoslam::Attitude& attitude, octoslam::MotionPrior* prior);
  double coreStamp(double t);
  void publish(const octoslam::Estimate& estimate, const std_msgs::Header& scan_header);
  void skip(const std::string& reason);  ///< counts a skipped scan (see OCTOSLAM_SKIP)
  std::unique_ptr<octoslam::MapReader> mapReader();
  void reportStats() const;

  ros::NodeHandle nh_, pnh_;
  Params params_;
  std::string stats_file_;
  octoslam::SensorSync sync_;
  struct Pending {
    sensor_msgs::LaserScan::ConstPtr msg;
    ros::SteadyTime arrived;  ///< for pending_timeout (the end of a bag: no newer scan comes)
  };
  std::deque<Pending> pending_;
  ros::SteadyTimer pending_timer_;

  std::mutex slam_mutex_;  ///< guards slam_'s creation and reset against the map thread
  std::unique_ptr<octoslam::Slam> slam_;

  double newest_scan_ = -INFINITY;  ///< newest scan stamp received (s)
  double last_used_ = NAN;          ///< stamp of the last registered scan (s)
  double last_core_ = -INFINITY;    ///< the core's stamp of that scan (monotonic)
  double stamp_offset_ = 0.0;       ///< core stamp − message stamp (grows at backward jumps)
  uint32_t last_seq_ = 0;
  bool has_seq_ = false;
  double roll_pitch_variance_ = NAN;  ///< from the IMU message, NaN when it gives none
  bool paused_ = false;               ///< pause_mapping: scans are dropped
  ScanStats stats_;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Subscriber scan_sub_, imu_sub_, altitude_sub_, odom_sub_;
  ros::Publisher pose_pub_;
  ros::ServiceServer save_srv_, load_srv_, reset_srv_;
  std::unique_ptr<MapPublisher> map_publisher_;
  std::unique_ptr<OctomapPublisher> octomap_publisher_;  ///< octomap_msgs topics and services
  std::unique_ptr<HectorInterface> hector_;              ///< hector_mapping's topics and services
  std::unique_ptr<SdfSurfacePublisher> sdf_publisher_;
};

}  // namespace octoslam_ros
