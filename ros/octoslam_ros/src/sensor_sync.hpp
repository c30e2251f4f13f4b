// Matches IMU, altitude and odometry readings to scan stamps (docs/design.md §17.2; the line fit:
// §13, eq. (34)), with the rules of `octoslam run` so that the node and the offline replay compute
// the same inputs:
// - attitude: orientations slerped when both neighbours carry a yaw, roll/pitch interpolated
//   along the shorter arc otherwise; the yaw rate linearly (when both have one); then roll and
//   pitch from the least-squares line through the readings within ±attitude_window_s (0.1 s)
//   when there are ≥ 3 with some on each side (`run --attitude-window`);
// - altitude: linear;
// - when the scan lies just outside the buffered span, the nearest reading within
//   `nearest_tolerance_s` (0.1 s) is used; with none, the scan cannot be used.
// Online the readings after a scan may still be on their way, so a scan waits until every
// enabled stream has a reading at or after its stamp (the IMU: its stamp + attitude_window_s),
// or until a scan `wait_s` (+ attitude_window_s for the IMU) newer arrived.
//
// Entry points: SensorSync (addImu, addAltitude, addOdometry, settled, attitudeAt, altitudeAt,
// odometryAt), ImuReading. ROS-free (test/test_sensor_sync.cpp).
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "stamp_buffer.hpp"

namespace octoslam_ros {

/// One IMU message, as read by octoslam's bag reader (orientation → roll, pitch, yaw; body
/// rates → yaw rate about the map z axis).
struct ImuReading {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  bool has_yaw = true;            ///< false when orientation_covariance[8] < 0
  double yaw_rate = NAN;          ///< rad/s; NaN when the message has no angular velocity
};

/// Attitude at a scan stamp.
struct AttitudeSample {
  double roll = 0, pitch = 0;     ///< rad
  double yaw_rate = NAN;          ///< rad/s, NaN when unknown
};

/// Limits of the matching.
struct SyncConfig {
  double nearest_tolerance_s = 0.1;  ///< as `octoslam run`
  /// Half-width (s) of the IMU readings whose least-squares line gives roll and pitch at a scan
  /// (`octoslam run --attitude-window`, same default); 0 = interpolate the two around it. A
  /// scan waits for IMU readings up to its stamp + this.
  double attitude_window_s = 0.1;
  double wait_s = 0.1;               ///< how long (in scan stamps) a scan waits for late readings
  double jump_back_s = 1.0;          ///< an older stamp by more than this clears a buffer
  std::size_t capacity = 2000;       ///< readings per stream (≈ 10 s of a 200 Hz IMU)
  bool use_imu = true, use_altitude = true, use_odometry = false;
};

class SensorSync {
 public:
  explicit SensorSync(const SyncConfig& config = SyncConfig());

  PushResult addImu(double stamp, const ImuReading& reading);
  PushResult addAltitude(double stamp, double range_m);
  PushResult addOdometry(double stamp, const Eigen::Isometry3d& odom_from_base);

  /// Whether every enabled stream is final for a scan at `t`, given the newest scan stamp seen.
  bool settled(double t, double newest_scan) const;

  /// Attitude at t; false (and `why` set) when there is no reading close enough. An IMU that
  /// never sent anything counts as absent: level (roll = pitch = 0), like `octoslam run`.
  bool attitudeAt(double t, AttitudeSample* out, std::string* why) const;
  /// Downward range at t (m); false when none is close enough. No altitude stream: z = 0 is
  /// reported through `*is_z = true` (a z value, not a range).
  bool altitudeAt(double t, double* value, bool* is_z, std::string* why) const;
  /// odom_from_base at t (interpolated, never extrapolated).
  bool odometryAt(double t, Eigen::Isometry3d* odom_from_base) const;

  bool imuSeen() const { return imu_seen_; }
  bool altitudeSeen() const { return altitude_seen_; }
  void clear();

 private:
  /// Roll and pitch of `out` (interpolated at t) replaced by the value at t of the line through
  /// the IMU readings within ±attitude_window_s, when there are ≥ 3 with some on each side.
  void fitRollPitch(double t, AttitudeSample* out) const;

  SyncConfig config_;
  StampBuffer<ImuReading> imu_;
  StampBuffer<double> altitude_;
  StampBuffer<Eigen::Isometry3d> odometry_;
  bool imu_seen_ = false, altitude_seen_ = false;
};

/// Roll, pitch, yaw of a rotation (REP 103: R = Rz(yaw)·Ry(pitch)·Rx(roll)).
Eigen::Vector3d rollPitchYaw(const Eigen::Quaterniond& q);
/// Shorter-arc slerp that never fails on opposite quaternions.
Eigen::Quaterniond slerpShorter(const Eigen::Quaterniond& a, Eigen::Quaterniond b, double f);
/// Wraps an angle to (−π, π].
double wrapAngle(double a);

}  // namespace octoslam_ros
