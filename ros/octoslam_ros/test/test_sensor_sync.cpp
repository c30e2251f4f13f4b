// Unit test of the stamp matching (StampBuffer, SensorSync); ROS-free, no framework:
// `cmake -DOCTOSLAM_ROS_BUILD_TESTS=ON … && ctest` (scripts/test-ros runs it).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sensor_sync.hpp"

using octoslam_ros::AttitudeSample;
using octoslam_ros::ImuReading;
using octoslam_ros::PushResult;
using octoslam_ros::SensorSync;
using octoslam_ros::StampBuffer;
using octoslam_ros::SyncConfig;

static int failures = 0;
#define CHECK(cond)                                                 \
  do {                                                              \
    if (!(cond)) {                                                  \
      std::fprintf(stderr, "%s:%d: CHECK(%s)\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                   \
    }                                                               \
  } while (0)
static bool near(double a, double b, double tol = 1e-9) { return std::abs(a - b) <= tol; }

static ImuReading tilted(double roll, double pitch, double yaw, double rate) {
  ImuReading r;
  r.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  r.yaw_rate = rate;
  return r;
}

static void bufferRules() {
  StampBuffer<double> b(3, 1.0);
  CHECK(b.push(1.0, 10) == PushResult::Stored);
  CHECK(b.push(2.0, 20) == PushResult::Stored);
  CHECK(b.push(1.5, 15) == PushResult::OutOfOrder);
  CHECK(b.push(NAN, 0) == PushResult::NonFinite);
  const StampBuffer<double>::Entry *a = nullptr, *c = nullptr;
  double f = -1;
  CHECK(b.bracket(1.25, &a, &c, &f) && a->value == 10 && c->value == 20 && near(f, 0.25));
  CHECK(b.bracket(2.0, &a, &c, &f) && a == c && a->value == 20);
  CHECK(!b.bracket(2.01, &a, &c, &f));  // never extrapolates
  CHECK(b.nearest(2.05, 0.1) != nullptr && b.nearest(2.2, 0.1) == nullptr);
  b.push(3.0, 30);
  b.push(4.0, 40);  // capacity 3: 1.0 dropped
  CHECK(b.size() == 3 && near(b.oldest(), 2.0));
  CHECK(b.push(0.5, 5) == PushResult::JumpedBack && b.size() == 1);
}

static void attitudeInterpolation() {
  SensorSync s;
  std::string why;
  AttitudeSample out;
  CHECK(s.attitudeAt(5.0, &out, &why) && out.roll == 0 && out.pitch == 0);  // no IMU: level
  s.addImu(1.0, tilted(0.1, -0.2, 3.1, 0.5));
  s.addImu(2.0, tilted(0.3, 0.0, -3.1, 1.5));  // yaw wraps through ±π
  CHECK(s.attitudeAt(1.5, &out, &why));
  CHECK(near(out.roll, 0.2, 5e-3) && near(out.pitch, -0.1, 5e-3) && near(out.yaw_rate, 1.0));
  CHECK(s.attitudeAt(2.05, &out, &why) && near(out.roll, 0.3, 1e-9));  // nearest within 0.1 s
  CHECK(!s.attitudeAt(2.2, &out, &why) && why.find("IMU") != std::string::npos);
  SensorSync level;  // without yaw: roll and pitch linear along the shorter arc
  ImuReading a = tilted(0.1, -0.2, 0, NAN), b = tilted(0.3, 0.0, 0, NAN);
  a.has_yaw = b.has_yaw = false;
  level.addImu(1.0, a);
  level.addImu(2.0, b);
  CHECK(level.attitudeAt(1.5, &out, &why) && near(out.roll, 0.2) && near(out.pitch, -0.1));
  CHECK(std::isnan(out.yaw_rate));
}

static void attitudeFit() {
  // 50 Hz readings of a linear roll/pitch with ±1° alternating noise on roll.
  SensorSync s;  // attitude_window_s = 0.1 by default
  for (int k = 0; k <= 100; ++k) {
    const double t = 1.0 + 0.02 * k;
    const double noise = (k % 2 == 0 ? 1 : -1) * 0.0175;
    s.addImu(t, tilted(0.1 + 0.3 * (t - 1.0) + noise, -0.05 - 0.2 * (t - 1.0), 0.5, 0.0));
  }
  std::string why;
  AttitudeSample out;
  CHECK(s.attitudeAt(2.0, &out, &why));
  // 11 readings, 6 of one sign: the line is off by 0.0175/11 at most; one reading is off by 0.0175.
  CHECK(near(out.roll, 0.1 + 0.3, 0.0175 / 5) && near(out.pitch, -0.05 - 0.2, 1e-9));
  CHECK(s.attitudeAt(1.0, &out, &why) && near(out.roll, 0.1 + 0.0175, 1e-9));  // edge: as read
  SyncConfig off;
  off.attitude_window_s = 0;
  SensorSync plain(off);
  plain.addImu(1.0, tilted(0.1, 0, 0, 0));
  plain.addImu(1.02, tilted(0.3, 0, 0, 0));
  plain.addImu(1.04, tilted(0.1, 0, 0, 0));
  CHECK(plain.attitudeAt(1.02, &out, &why) && near(out.roll, 0.3, 1e-9));
  // The IMU is settled only once it reaches the scan stamp + the window (or given up waiting
  // for sensor_timeout + the window of scan stamps).
  SyncConfig imu_only;
  imu_only.use_altitude = false;
  SensorSync w(imu_only);
  w.addImu(3.0, tilted(0, 0, 0, 0));
  CHECK(!w.settled(2.95, 2.95) && w.settled(2.9, 2.95));
  CHECK(!w.settled(3.5, 3.65) && w.settled(3.5, 3.75));
}

static void settledAndAltitude() {
  SyncConfig c;
  c.use_imu = false;
  SensorSync s(c);
  CHECK(!s.settled(1.0, 1.0));  // waiting for the altitude at/after 1.0
  s.addAltitude(0.9, 1.0);
  CHECK(!s.settled(1.0, 1.05) && s.settled(1.0, 1.1));  // …or a scan 0.1 s newer
  s.addAltitude(1.1, 2.0);
  CHECK(s.settled(1.0, 1.0));
  double z = 0;
  bool is_z = true;
  std::string why;
  CHECK(s.altitudeAt(1.0, &z, &is_z, &why) && near(z, 1.5) && !is_z);
  Eigen::Isometry3d odom;
  CHECK(!s.odometryAt(1.0, &odom));
}

static void rollPitchYaw() {
  const Eigen::Vector3d rpy = octoslam_ros::rollPitchYaw(tilted(0.4, -0.3, 2.0, 0).orientation);
  CHECK(near(rpy.x(), 0.4) && near(rpy.y(), -0.3) && near(rpy.z(), 2.0));
  CHECK(near(octoslam_ros::wrapAngle(3 * M_PI), M_PI) && near(octoslam_ros::wrapAngle(-0.5), -0.5));
}

int main() {
  bufferRules();
  attitudeInterpolation();
  attitudeFit();
  settledAndAltitude();
  rollPitchYaw();
  std::printf("test_sensor_sync: %s\n", failures == 0 ? "ok" : "FAILED");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
