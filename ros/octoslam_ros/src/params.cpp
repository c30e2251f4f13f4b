// loadParams: ROS parameters → Params (names and defaults in README.md).
#include "params.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace octoslam_ros {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("config_file: cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Sets `value` from the parameter when it is set (so the config file's value stays otherwise).
template <typename T>
bool overrideWith(const ros::NodeHandle& pnh, const std::string& name, T* value) {
  T v;
  if (!pnh.getParam(name, v)) return false;
  *value = v;
  return true;
}

bool overrideSize(const ros::NodeHandle& pnh, const std::string& name, std::size_t* value) {
  int v = 0;
  if (!pnh.getParam(name, v)) return false;
  if (v < 0) throw std::runtime_error(name + " must be ≥ 0");
  *value = static_cast<std::size_t>(v);
  return true;
}

void readMode(const ros::NodeHandle& pnh, octoslam::SlamConfig* c) {
  std::string mode, mapping;
  const bool has_mode = pnh.getParam("mode", mode);
  if (has_mode) {
    if (mode != "3d" && mode != "2d") throw std::runtime_error("mode must be 3d or 2d");
    c->mode = mode == "3d" ? octoslam::MapMode::Map3D : octoslam::MapMode::Map2D;
  }
  if (pnh.getParam("mapping", mapping) && mapping != "auto") {
    if (mapping != "constant" && mapping != "threshold" && mapping != "off") {
      throw std::runtime_error("mapping must be constant, threshold, off or auto");
    }
    c->mapping = mapping == "constant"    ? octoslam::Mapping::Constant
                 : mapping == "threshold" ? octoslam::Mapping::Threshold
                                          : octoslam::Mapping::Off;
  } else if (has_mode || mapping == "auto") {
    // "auto" (octoslam's default): constant in 3D, threshold in 2D (hector_mapping's).
    c->mapping = c->mode == octoslam::MapMode::Map3D ? octoslam::Mapping::Constant
                                                     : octoslam::Mapping::Threshold;
  }
}

// The core's parameters: config_file first, then the individual parameters.
octoslam::SlamConfig readSlamConfig(const ros::NodeHandle& pnh) {
  std::string path;
  octoslam::SlamConfig c = pnh.getParam("config_file", path) && !path.empty()
                               ? octoslam::SlamConfig::fromToml(readFile(path))
                               : octoslam::SlamConfig::defaults();
  readMode(pnh, &c);
  overrideWith(pnh, "map_resolution", &c.map_resolution);
  overrideWith(pnh, "map_multi_res_levels", &c.map_multi_res_levels);
  overrideWith(pnh, "map_update_distance_thresh", &c.map_update_distance_thresh);
  overrideWith(pnh, "map_update_angle_thresh", &c.map_update_angle_thresh);
  overrideWith(pnh, "laser_min_dist", &c.laser_min_dist);
  overrideWith(pnh, "laser_max_dist", &c.laser_max_dist);
  overrideWith(pnh, "laser_z_min_value", &c.laser_z_min_value);
  overrideWith(pnh, "laser_z_max_value", &c.laser_z_max_value);
  overrideWith(pnh, "widen_unknown_space", &c.widen_unknown_space);
  overrideWith(pnh, "altitude_offset", &c.altitude_offset);
  overrideWith(pnh, "initial_pose_x", &c.initial_pose.x());
  overrideWith(pnh, "initial_pose_y", &c.initial_pose.y());
  overrideWith(pnh, "initial_pose_yaw", &c.initial_pose.z());
  return c;
}

void readTopicsAndFrames(const ros::NodeHandle& pnh, Params* p) {
  overrideWith(pnh, "scan_topic", &p->scan_topic);
  overrideWith(pnh, "imu_topic", &p->imu_topic);
  overrideWith(pnh, "altitude_topic", &p->altitude_topic);
  overrideWith(pnh, "odom_topic", &p->odom_topic);
  overrideWith(pnh, "pose_topic", &p->pose_topic);
  overrideWith(pnh, "cloud_topic", &p->cloud_topic);
  overrideWith(pnh, "grid_topic", &p->grid_topic);
  overrideWith(pnh, "scan_subscriber_queue_size", &p->scan_subscriber_queue_size);
  overrideWith(pnh, "max_pending_scans", &p->max_pending_scans);
  overrideWith(pnh, "pending_timeout", &p->pending_timeout);
  overrideWith(pnh, "base_frame", &p->base_frame);
  overrideWith(pnh, "map_frame", &p->map_frame);
  overrideWith(pnh, "odom_frame", &p->odom_frame);
  overrideWith(pnh, "pub_map_odom_transform", &p->pub_map_odom_transform);
  overrideWith(pnh, "use_tf_scan_transformation", &p->use_tf_scan_transformation);
  overrideWith(pnh, "tf_timeout", &p->tf_timeout);
  if (p->scan_subscriber_queue_size < 1 || p->max_pending_scans < 1 ||
      !(p->pending_timeout > 0)) {
    throw std::runtime_error(
        "scan_subscriber_queue_size, max_pending_scans must be ≥ 1, pending_timeout > 0");
  }
}

void readTiming(const ros::NodeHandle& pnh, Params* p) {
  overrideWith(pnh, "map_pub_period", &p->map_pub_period);
  overrideWith(pnh, "slice_thickness", &p->slice_thickness);
  overrideWith(pnh, "max_stamp_gap", &p->max_stamp_gap);
  overrideWith(pnh, "use_imu_yaw_rate", &p->use_imu_yaw_rate);
  overrideWith(pnh, "sensor_timeout", &p->sync.wait_s);
  overrideWith(pnh, "nearest_tolerance", &p->sync.nearest_tolerance_s);
  overrideWith(pnh, "attitude_window", &p->sync.attitude_window_s);
  overrideSize(pnh, "sensor_buffer_size", &p->sync.capacity);
  overrideWith(pnh, "pose_z_variance", &p->variances.z);
  overrideWith(pnh, "pose_roll_pitch_variance", &p->variances.roll_pitch);
  p->sync.use_imu = !p->imu_topic.empty();
  p->sync.use_altitude = !p->altitude_topic.empty();
  p->sync.use_odometry = !p->odom_topic.empty();
  if (!(p->slice_thickness > 0) || !(p->max_stamp_gap > 0) || !(p->sync.wait_s >= 0) ||
      !(p->sync.attitude_window_s >= 0 && std::isfinite(p->sync.attitude_window_s))) {
    throw std::runtime_error("slice_thickness, max_stamp_gap must be > 0, sensor_timeout and attitude_window ≥ 0");
  }
}

}  // namespace

Params loadParams(const ros::NodeHandle& pnh) {
  Params p;
  p.slam = readSlamConfig(pnh);
  readTopicsAndFrames(pnh, &p);
  readTiming(pnh, &p);
  pnh.param<std::string>("map_file", p.map_file, "");
  return p;
}

}  // namespace octoslam_ros
