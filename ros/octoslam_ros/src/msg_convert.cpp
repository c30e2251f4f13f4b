// ROS message ↔ facade conversions (conventions in msg_convert.hpp).
#include "msg_convert.hpp"

#include <cmath>
#include <cstring>

namespace octoslam_ros {

octoslam::LaserScan toScan(const sensor_msgs::LaserScan& msg) {
  octoslam::LaserScan scan;
  scan.stamp = msg.header.stamp.toSec();
  scan.angle_min = msg.angle_min;
  scan.angle_increment = msg.angle_increment;
  scan.range_min = msg.range_min;
  scan.range_max = msg.range_max;
  scan.ranges = msg.ranges;
  return scan;
}

namespace {
bool quaternionOk(double x, double y, double z, double w, Eigen::Quaterniond* out) {
  const Eigen::Quaterniond q(w, x, y, z);
  const double n = q.norm();
  if (!std::isfinite(n) || n < 1e-9) return false;
  *out = q.normalized();
  return true;
}

// Roll, pitch, yaw of a rotation (R = Rz(yaw)·Ry(pitch)·Rx(roll)), Slabaugh's extraction from
// the rotation matrix, as octoslam's bag reader does it.
Eigen::Vector3d rollPitchYaw(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  if (std::abs(r(2, 0)) < 1.0) {
    const double pitch = -std::asin(r(2, 0));
    const double c = std::cos(pitch);
    return {std::atan2(r(2, 1) / c, r(2, 2) / c), pitch, std::atan2(r(1, 0) / c, r(0, 0) / c)};
  }
  if (r(2, 0) <= -1.0) return {std::atan2(r(0, 1), r(0, 2)), M_PI / 2, 0.0};
  return {-std::atan2(-r(0, 1), -r(0, 2)), -M_PI / 2, 0.0};
}
}  // namespace

bool toAttitude(const sensor_msgs::Imu& msg, octoslam::Attitude* out) {
  if (msg.orientation_covariance[0] == -1.0) return false;
  const auto& o = msg.orientation;
  Eigen::Quaterniond q;
  if (!quaternionOk(o.x, o.y, o.z, o.w, &q)) return false;
  const Eigen::Vector3d rpy = rollPitchYaw(q);
  octoslam::Attitude a;
  a.stamp = msg.header.stamp.toSec();
  a.roll = rpy.x();
  a.pitch = rpy.y();
  if (msg.orientation_covariance[8] >= 0.0) a.yaw = rpy.z();
  const double wy = msg.angular_velocity.y, wz = msg.angular_velocity.z;
  const bool rates_known = msg.angular_velocity_covariance[0] != -1.0;
  if (rates_known && std::abs(std::cos(rpy.y())) > 1e-6 && std::isfinite(wy) &&
      std::isfinite(wz)) {
    a.yaw_rate = (wy * std::sin(rpy.x()) + wz * std::cos(rpy.x())) / std::cos(rpy.y());
  }
  *out = a;
  return true;
}

bool rangeValue(const sensor_msgs::Range& msg, double* range_m) {
  const float r = msg.range;
  if (!std::isfinite(r) || r < msg.min_range || r > msg.max_range) return false;
  *range_m = r;
  return true;
}

namespace {
bool isometryFrom(const Eigen::Vector3d& p, const Eigen::Quaterniond& q_raw,
                  Eigen::Isometry3d* out) {
  Eigen::Quaterniond q;
  if (!p.allFinite() || !quaternionOk(q_raw.x(), q_raw.y(), q_raw.z(), q_raw.w(), &q)) {
    return false;
  }
  out->setIdentity();
  out->linear() = q.toRotationMatrix();
  out->translation() = p;
  return true;
}
}  // namespace

bool isometryFromPose(const geometry_msgs::Pose& pose, Eigen::Isometry3d* out) {
  const geometry_msgs::Point& p = pose.position;
  const geometry_msgs::Quaternion& o = pose.orientation;
  return isometryFrom({p.x, p.y, p.z}, Eigen::Quaterniond(o.w, o.x, o.y, o.z), out);
}

bool isometryFromTransform(const geometry_msgs::Transform& t, Eigen::Isometry3d* out) {
  const geometry_msgs::Vector3& p = t.translation;
  const geometry_msgs::Quaternion& o = t.rotation;
  return isometryFrom({p.x, p.y, p.z}, Eigen::Quaterniond(o.w, o.x, o.y, o.z), out);
}

geometry_msgs::Pose poseFromIsometry(const Eigen::Isometry3d& t) {
  geometry_msgs::Pose pose;
  const Eigen::Quaterniond q(t.rotation());
  pose.position.x = t.translation().x();
  pose.position.y = t.translation().y();
  pose.position.z = t.translation().z();
  pose.orientation.x = q.x();
  pose.orientation.y = q.y();
  pose.orientation.z = q.z();
  pose.orientation.w = q.w();
  return pose;
}

geometry_msgs::Transform transformFromIsometry(const Eigen::Isometry3d& t) {
  const geometry_msgs::Pose pose = poseFromIsometry(t);
  geometry_msgs::Transform out;
  out.translation.x = pose.position.x;
  out.translation.y = pose.position.y;
  out.translation.z = pose.position.z;
  out.rotation = pose.orientation;
  return out;
}

void fillPoseCovariance(const Eigen::Matrix3d& xy_yaw, const PoseVariances& extra,
                        boost::array<double, 36>* out) {
  out->fill(0.0);
  const int index[3] = {0, 1, 5};  // x, y, yaw in (x, y, z, roll, pitch, yaw)
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) (*out)[index[r] * 6 + index[c]] = xy_yaw(r, c);
  }
  (*out)[2 * 6 + 2] = extra.z;
  (*out)[3 * 6 + 3] = extra.roll_pitch;
  (*out)[4 * 6 + 4] = extra.roll_pitch;
}

sensor_msgs::PointCloud2 toPointCloud(const Eigen::Matrix3Xf& points) {
  sensor_msgs::PointCloud2 cloud;
  const char* names[3] = {"x", "y", "z"};
  for (uint32_t i = 0; i < 3; ++i) {
    sensor_msgs::PointField field;
    field.name = names[i];
    field.offset = 4 * i;
    field.datatype = sensor_msgs::PointField::FLOAT32;
    field.count = 1;
    cloud.fields.push_back(field);
  }
  cloud.height = 1;
  cloud.width = static_cast<uint32_t>(points.cols());
  cloud.is_bigendian = false;
  cloud.point_step = 12;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_dense = true;
  cloud.data.resize(cloud.row_step);
  // Eigen's default column-major 3×N layout is exactly x, y, z per point.
  if (points.size() > 0) std::memcpy(cloud.data.data(), points.data(), cloud.data.size());
  return cloud;
}

nav_msgs::OccupancyGrid toOccupancyGrid(const octoslam::GridSlice& slice, double z) {
  nav_msgs::OccupancyGrid grid;
  grid.info.resolution = static_cast<float>(slice.resolution);
  grid.info.width = static_cast<uint32_t>(std::max(0, slice.width));
  grid.info.height = static_cast<uint32_t>(std::max(0, slice.height));
  grid.info.origin.position.x = slice.origin_x;
  grid.info.origin.position.y = slice.origin_y;
  grid.info.origin.position.z = z;
  grid.info.origin.orientation.w = 1.0;
  grid.data.assign(slice.cells.begin(), slice.cells.end());
  return grid;
}

}  // namespace octoslam_ros
