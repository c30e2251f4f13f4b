// Conversions between ROS messages and octoslam's facade types, with the conventions of
// octoslam's bag reader (tools/src/io/ros_convert.rs): an Imu whose orientation_covariance[0] is −1
// has no orientation; its orientation gives roll, pitch and yaw (REP 103, Rz(yaw)·Ry(pitch)·Rx(roll));
// a negative yaw variance (element 8) means "no yaw"; the body rates give the yaw rate about the
// map z axis, ψ̇ = (ωy·sin φ + ωz·cos φ) / cos θ; a Range outside [min_range, max_range] or not
// finite is no reading (REP 117).
//
// Entry points: toScan, toAttitude, rangeValue, isometryFromPose, poseFromIsometry,
// transformFromIsometry, fillPoseCovariance, toPointCloud, toOccupancyGrid.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/Range.h>

#include <Eigen/Geometry>
#include <octoslam.hpp>

namespace octoslam_ros {

/// The scan as the facade's LaserScan (stamp from the header, s).
octoslam::LaserScan toScan(const sensor_msgs::LaserScan& msg);

/// The IMU reading for octoslam::SensorSync::pushImu (stamp from the header; yaw and yaw rate
/// NaN when the message has none). False when the message carries no usable orientation.
bool toAttitude(const sensor_msgs::Imu& msg, octoslam::Attitude* out);

/// The range (m); false when it is not a valid distance.
bool rangeValue(const sensor_msgs::Range& msg, double* range_m);

/// False (and `out` untouched) for a non-finite position or a (near-)zero quaternion.
bool isometryFromPose(const geometry_msgs::Pose& pose, Eigen::Isometry3d* out);
geometry_msgs::Pose poseFromIsometry(const Eigen::Isometry3d& t);
geometry_msgs::Transform transformFromIsometry(const Eigen::Isometry3d& t);
/// Same as isometryFromPose for a geometry_msgs/Transform.
bool isometryFromTransform(const geometry_msgs::Transform& t, Eigen::Isometry3d* out);

/// Extra variances for the 6×6 pose covariance: the core estimates (x, y, yaw) only.
struct PoseVariances {
  double z = 0.0025;           ///< m² (altitude sensor)
  double roll_pitch = 0.0003;  ///< rad² (IMU), unless the IMU message gives one
};

/// Writes the core's 3×3 covariance over (x, y, yaw) (m², m·rad, rad²) into the 6×6 row-major
/// layout of geometry_msgs/PoseWithCovariance (x, y, z, roll, pitch, yaw).
void fillPoseCovariance(const Eigen::Matrix3d& xy_yaw, const PoseVariances& extra,
                        boost::array<double, 36>* out);

/// Points (3×N, map frame) as an x/y/z float32 PointCloud2 (unordered, dense).
sensor_msgs::PointCloud2 toPointCloud(const Eigen::Matrix3Xf& points);

/// The map slice as an OccupancyGrid (−1 unknown, 0 free, 100 occupied), placed at height z.
nav_msgs::OccupancyGrid toOccupancyGrid(const octoslam::GridSlice& slice, double z);

}  // namespace octoslam_ros
