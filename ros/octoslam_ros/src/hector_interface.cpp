// HectorInterface: hector_mapping's topics and services (see hector_interface.hpp).
#include "hector_interface.hpp"

#include <geometry_msgs/PoseStamped.h>

#include <cmath>

#include "msg_convert.hpp"

namespace octoslam_ros {
namespace {

// The yaw of a quaternion (REP 103: z-y-x), rad.
double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

}  // namespace

HectorInterfaceConfig HectorInterfaceConfig::load(const ros::NodeHandle& pnh,
                                                  const std::string& map_frame,
                                                  double slice_thickness) {
  HectorInterfaceConfig c;
  c.map_frame = map_frame;
  c.slice_thickness = slice_thickness;
  pnh.param<std::string>("slam_out_pose_topic", c.slam_out_pose_topic, c.slam_out_pose_topic);
  pnh.param<std::string>("pose_update_topic", c.pose_update_topic, c.pose_update_topic);
  pnh.param<std::string>("sys_msg_topic", c.sys_msg_topic, c.sys_msg_topic);
  pnh.param<std::string>("initial_pose_topic", c.initial_pose_topic, c.initial_pose_topic);
  pnh.param("advertise_map_service", c.advertise_map_service, c.advertise_map_service);
  return c;
}

HectorInterface::HectorInterface(ros::NodeHandle nh, const HectorInterfaceConfig& config,
                                 HectorHooks hooks)
    : config_(config), hooks_(std::move(hooks)) {
  // Queues of 100 as the `pose` topic: one message per scan, a slow subscriber loses none.
  slam_out_pose_pub_ = nh.advertise<geometry_msgs::PoseStamped>(config_.slam_out_pose_topic, 100);
  pose_update_pub_ =
      nh.advertise<geometry_msgs::PoseWithCovarianceStamped>(config_.pose_update_topic, 100);
  sys_sub_ = nh.subscribe(config_.sys_msg_topic, 2, &HectorInterface::onSysCommand, this);
  initial_pose_sub_ =
      nh.subscribe(config_.initial_pose_topic, 2, &HectorInterface::onInitialPose, this);
  if (config_.advertise_map_service) {
    dynamic_map_srv_ = nh.advertiseService("dynamic_map", &HectorInterface::onDynamicMap, this);
  }
  reset_map_srv_ = nh.advertiseService("reset_map", &HectorInterface::onResetMap, this);
  pause_srv_ = nh.advertiseService("pause_mapping", &HectorInterface::onPause, this);
}

void HectorInterface::publishPose(const geometry_msgs::PoseWithCovarianceStamped& pose) {
  altitude_ = pose.pose.pose.position.z;
  if (slam_out_pose_pub_.getNumSubscribers() > 0) {
    geometry_msgs::PoseStamped out;
    out.header = pose.header;
    out.pose = pose.pose.pose;
    slam_out_pose_pub_.publish(out);
  }
  pose_update_pub_.publish(pose);
}

void HectorInterface::onSysCommand(const std_msgs::String::ConstPtr& msg) {
  if (msg->data != "reset") return;  // hector_mapping ignores other commands too
  ROS_INFO("octoslam: %s \"reset\": map and pose reset", config_.sys_msg_topic.c_str());
  hooks_.reset();
}

void HectorInterface::onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  const std::string& frame = msg->header.frame_id;
  if (!frame.empty() && frame != config_.map_frame) {
    ROS_WARN("octoslam: %s in frame %s ignored: expected %s", config_.initial_pose_topic.c_str(),
             frame.c_str(), config_.map_frame.c_str());
    return;
  }
  const geometry_msgs::Pose& p = msg->pose.pose;
  const double yaw = yawOf(p.orientation);
  if (!hooks_.set_pose(p.position.x, p.position.y, yaw)) {
    ROS_WARN("octoslam: %s (%f, %f, %f) refused", config_.initial_pose_topic.c_str(),
             p.position.x, p.position.y, yaw);
    return;
  }
  ROS_INFO("octoslam: the next scan is matched from (%.3f m, %.3f m, %.3f rad)", p.position.x,
           p.position.y, yaw);
}

bool HectorInterface::onDynamicMap(nav_msgs::GetMap::Request&, nav_msgs::GetMap::Response& res) {
  const std::unique_ptr<octoslam::MapReader> reader = hooks_.reader();
  if (!reader) return false;  // no map yet (hector answers with its empty grid)
  const double half = config_.slice_thickness / 2;
  try {
    res.map = toOccupancyGrid(reader->slice(altitude_ - half, altitude_ + half), altitude_);
  } catch (const std::exception& e) {
    ROS_WARN("octoslam: dynamic_map failed: %s", e.what());
    return false;
  }
  res.map.header.stamp = ros::Time::now();
  res.map.header.frame_id = config_.map_frame;
  res.map.info.map_load_time = res.map.header.stamp;
  return true;
}

bool HectorInterface::onResetMap(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  hooks_.reset();
  res.success = true;
  res.message = "map and pose reset";
  return true;
}

bool HectorInterface::onPause(std_srvs::SetBool::Request& req,
                              std_srvs::SetBool::Response& res) {
  hooks_.pause(req.data);
  res.success = true;
  res.message = req.data ? "scan processing paused" : "scan processing resumed";
  ROS_INFO("octoslam: %s", res.message.c_str());
  return true;
}

}  // namespace octoslam_ros
