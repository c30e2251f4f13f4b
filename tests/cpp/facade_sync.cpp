// octoslam::SensorSync through the C++ facade: the stamp matching the ROS node uses
// (interpolation with a yaw through ±π, the line fit against noisy roll, the nearest-reading
// fallback, the waiting rule, odometry), readings out of order and across a clock jump, bad
// limits, and a moved-from object.
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "check.h"
#include "octoslam.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

bool near(double a, double b, double tol = 1e-9) { return std::abs(a - b) <= tol; }

octoslam::Attitude imu(double stamp, double roll, double pitch, double yaw, double rate) {
  octoslam::Attitude a;
  a.stamp = stamp;
  a.roll = roll;
  a.pitch = pitch;
  a.yaw = yaw;
  a.yaw_rate = rate;
  return a;
}

const double kNone = std::numeric_limits<double>::quiet_NaN();

void attitudeInterpolation() {
  octoslam::SensorSync s;
  octoslam::Attitude out;
  std::string why;
  CHECK(s.attitudeAt(5.0, &out, &why) && out.roll == 0 && out.pitch == 0);  // no IMU: level
  CHECK(std::isnan(out.yaw_rate));
  CHECK(s.pushImu(imu(1.0, 0.1, -0.2, 3.1, 0.5)) == octoslam::PushResult::Stored);
  CHECK(s.pushImu(imu(2.0, 0.3, 0.0, -3.1, 1.5)) == octoslam::PushResult::Stored);  // yaw wraps
  CHECK(s.pushImu(imu(1.5, 0.0, 0.0, kNone, kNone)) == octoslam::PushResult::OutOfOrder);
  CHECK(s.attitudeAt(1.5, &out, &why));
  CHECK(near(out.roll, 0.2, 5e-3) && near(out.pitch, -0.1, 5e-3) && near(out.yaw_rate, 1.0));
  CHECK(s.attitudeAt(2.05, &out, &why) && near(out.roll, 0.3) && out.stamp == 2.0);  // nearest
  CHECK(!s.attitudeAt(2.2, &out, &why) && why == "no IMU reading within 0.1 s");
  octoslam::SensorSync flat;  // without a yaw: roll and pitch linear along the shorter arc
  flat.pushImu(imu(1.0, 0.1, -0.2, kNone, kNone));
  flat.pushImu(imu(2.0, 0.3, 0.0, kNone, kNone));
  CHECK(flat.attitudeAt(1.5, &out, &why) && near(out.roll, 0.2) && near(out.pitch, -0.1));
  CHECK(std::isnan(out.yaw_rate) && std::isnan(out.yaw));
  CHECK(flat.pushImu(imu(-3.0, 0.0, 0.0, kNone, kNone)) == octoslam::PushResult::JumpedBack);
  CHECK(!flat.attitudeAt(1.5, &out, &why));
  CHECK(flat.pushImu(imu(0.0, kNone, 0.0, kNone, kNone)) == octoslam::PushResult::NonFinite);
}

void attitudeFit() {
  // 50 Hz readings of a linear roll/pitch with ±1° alternating noise on roll.
  octoslam::SensorSync s;  // attitude_window_s = 0.1 by default
  for (int k = 0; k <= 100; ++k) {
    const double t = 1.0 + 0.02 * k;
    const double noise = (k % 2 == 0 ? 1 : -1) * 0.0175;
    s.pushImu(imu(t, 0.1 + 0.3 * (t - 1.0) + noise, -0.05 - 0.2 * (t - 1.0), 0.5, 0.0));
  }
  octoslam::Attitude out;
  std::string why;
  CHECK(s.attitudeAt(2.0, &out, &why));
  // 11 readings, 6 of one sign: the line is off by 0.0175/11 at most; one reading by 0.0175.
  CHECK(near(out.roll, 0.1 + 0.3, 0.0175 / 5) && near(out.pitch, -0.05 - 0.2, 1e-9));
  CHECK(s.attitudeAt(1.0, &out, &why) && near(out.roll, 0.1 + 0.0175));  // edge: as read
  octoslam::SyncConfig off;
  off.attitude_window_s = 0;
  octoslam::SensorSync plain(off);
  plain.pushImu(imu(1.0, 0.1, 0, kNone, 0));
  plain.pushImu(imu(1.02, 0.3, 0, kNone, 0));
  plain.pushImu(imu(1.04, 0.1, 0, kNone, 0));
  CHECK(plain.attitudeAt(1.02, &out, &why) && near(out.roll, 0.3));
  // The IMU is settled once it reaches the scan stamp + the window (or given up waiting for
  // wait_s + the window of scan stamps).
  octoslam::SyncConfig imu_only;
  imu_only.use_altitude = false;
  octoslam::SensorSync w(imu_only);
  w.pushImu(imu(3.0, 0, 0, kNone, 0));
  CHECK(!w.settled(2.95, 2.95) && w.settled(2.9, 2.95));
  CHECK(!w.settled(3.5, 3.65) && w.settled(3.5, 3.75));
}

void settledAltitudeAndOdometry() {
  octoslam::SyncConfig c;
  c.use_imu = false;
  c.use_odometry = true;
  octoslam::SensorSync s(c);
  CHECK(!s.settled(1.0, 1.0));  // waiting for altitude and odometry at/after 1.0
  s.pushAltitude(octoslam::Altitude{0.9, 1.0, true});
  s.pushAltitude(octoslam::Altitude{1.1, 2.0, true});
  CHECK(!s.settled(1.0, 1.05) && s.settled(1.0, 1.1));  // odometry given up 0.1 s later
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = a;
  a.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  a.translation() = Eigen::Vector3d(1, 1, 0);
  b.linear() = Eigen::AngleAxisd(kPi / 2 + 0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.translation() = Eigen::Vector3d(1, 3, 0);
  CHECK(s.pushOdometry(0.0, a) == octoslam::PushResult::Stored);
  CHECK(s.pushOdometry(2.0, b) == octoslam::PushResult::Stored);
  CHECK(s.settled(1.0, 1.0));
  octoslam::Altitude h;
  std::string why;
  CHECK(s.altitudeAt(1.0, &h, &why) && near(h.value, 1.5) && h.downward_range);
  CHECK(!s.altitudeAt(1.3, &h, &why) && why == "no altitude reading within 0.1 s");
  Eigen::Isometry3d mid;
  CHECK(s.odometryAt(1.0, &mid) && near(mid.translation().y(), 2.0));
  octoslam::MotionPrior d;
  CHECK(s.odometryIncrement(0.0, 1.0, &d));
  CHECK(d.kind == octoslam::MotionPrior::Kind::OdometryIncrement);
  CHECK(near(d.dx, 1.0) && near(d.dy, 0.0) && near(d.dyaw, 0.2));
  CHECK(!s.odometryIncrement(-0.1, 1.0, &d) && !s.odometryAt(2.5, &mid));
  Eigen::Isometry3d sheared = Eigen::Isometry3d::Identity();
  sheared.matrix()(0, 1) = 0.5;
  CHECK_THROWS_STATUS(s.pushOdometry(3.0, sheared), 1);
  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = kNone;
  CHECK(s.pushOdometry(3.0, nan) == octoslam::PushResult::NonFinite);
  s.clear();
  CHECK(!s.odometryAt(1.0, &mid) && !s.altitudeAt(1.0, &h, &why));
  octoslam::SensorSync none;
  CHECK(none.altitudeAt(4.0, &h, &why) && h.value == 0.0 && !h.downward_range);  // z = 0
}

void badLimitsAndMovedFrom() {
  octoslam::SyncConfig bad;
  bad.attitude_window_s = std::numeric_limits<double>::infinity();
  CHECK_THROWS_STATUS(octoslam::SensorSync{bad}, 7);
  bad = octoslam::SyncConfig();
  bad.wait_s = -0.5;
  CHECK_THROWS_STATUS(octoslam::SensorSync{bad}, 7);
  octoslam::SensorSync a;
  octoslam::SensorSync b(std::move(a));
  CHECK(b.settled(0.0, 1.0));
  CHECK_THROWS_STATUS(a.settled(0.0, 0.0), 100);  // use after move, on purpose
}

}  // namespace

int main() {
  RUN(attitudeInterpolation);
  RUN(attitudeFit);
  RUN(settledAltitudeAndOdometry);
  RUN(badLimitsAndMovedFrom);
  return check::report("facade_sync");
}
