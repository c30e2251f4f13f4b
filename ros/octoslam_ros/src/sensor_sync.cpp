// SensorSync: the stamp matching (rules in sensor_sync.hpp).
#include "sensor_sync.hpp"

#include <cmath>
#include <utility>
#include <vector>

namespace octoslam_ros {

double wrapAngle(double a) {
  const double two_pi = 2.0 * M_PI;
  double w = std::fmod(a, two_pi);
  if (w < 0) w += two_pi;
  if (w > M_PI) w -= two_pi;
  return w;
}

Eigen::Vector3d rollPitchYaw(const Eigen::Quaterniond& q) {
  // Slabaugh's extraction from the rotation matrix (the one octoslam's Rust side uses).
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  if (std::abs(r(2, 0)) < 1.0) {
    const double pitch = -std::asin(r(2, 0));
    const double c = std::cos(pitch);
    return {std::atan2(r(2, 1) / c, r(2, 2) / c), pitch, std::atan2(r(1, 0) / c, r(0, 0) / c)};
  }
  if (r(2, 0) <= -1.0) return {std::atan2(r(0, 1), r(0, 2)), M_PI / 2, 0.0};
  return {-std::atan2(-r(0, 1), -r(0, 2)), -M_PI / 2, 0.0};
}

Eigen::Quaterniond slerpShorter(const Eigen::Quaterniond& a, Eigen::Quaterniond b, double f) {
  if (a.coeffs().dot(b.coeffs()) < 0.0) b.coeffs() = -b.coeffs();
  return a.slerp(f, b);  // Eigen's slerp falls back to lerp for nearly equal rotations
}

namespace {
double lerp(double a, double b, double f) { return a + (b - a) * f; }
double lerpAngle(double a, double b, double f) { return wrapAngle(a + wrapAngle(b - a) * f); }

// A usable stream: enabled and newest reading at or after t, or given up waiting.
bool streamSettled(bool enabled, double newest, double t, double newest_scan, double wait_s) {
  return !enabled || newest >= t || newest_scan >= t + wait_s;
}

// The value at τ = 0 of the least-squares line through (τ, v); false when all τ are equal.
// Centred sums, as octoslam::io::attitude_fit_at.
bool lineAtZero(const std::vector<std::pair<double, double>>& points, double* value) {
  const double n = static_cast<double>(points.size());
  double st = 0, sv = 0;
  for (const auto& p : points) st += p.first, sv += p.second;
  const double mt = st / n, mv = sv / n;
  double stt = 0, stv = 0;
  for (const auto& p : points) {
    stt += (p.first - mt) * (p.first - mt);
    stv += (p.first - mt) * (p.second - mv);
  }
  if (!(stt > 0)) return false;
  *value = mv - (stv / stt) * mt;
  return true;
}
}  // namespace

SensorSync::SensorSync(const SyncConfig& config)
    : config_(config),
      imu_(config.capacity, config.jump_back_s),
      altitude_(config.capacity, config.jump_back_s),
      odometry_(config.capacity, config.jump_back_s) {}

PushResult SensorSync::addImu(double stamp, const ImuReading& reading) {
  imu_seen_ = true;
  return imu_.push(stamp, reading);
}

PushResult SensorSync::addAltitude(double stamp, double range_m) {
  altitude_seen_ = true;
  return altitude_.push(stamp, range_m);
}

PushResult SensorSync::addOdometry(double stamp, const Eigen::Isometry3d& odom_from_base) {
  return odometry_.push(stamp, odom_from_base);
}

bool SensorSync::settled(double t, double newest_scan) const {
  const double w = config_.wait_s;
  const double window = config_.attitude_window_s;
  return streamSettled(config_.use_imu, imu_.newest(), t + window, newest_scan, w) &&
         streamSettled(config_.use_altitude, altitude_.newest(), t, newest_scan, w) &&
         streamSettled(config_.use_odometry, odometry_.newest(), t, newest_scan, w);
}

bool SensorSync::attitudeAt(double t, AttitudeSample* out, std::string* why) const {
  *out = AttitudeSample();
  if (!config_.use_imu || !imu_seen_) return true;  // no IMU: a level vehicle
  const StampBuffer<ImuReading>::Entry *a = nullptr, *b = nullptr;
  double f = 0.0;
  if (!imu_.bracket(t, &a, &b, &f)) {
    a = b = imu_.nearest(t, config_.nearest_tolerance_s);
    if (a == nullptr) {
      *why = "no IMU reading within 0.1 s";
      return false;
    }
  }
  const ImuReading &ra = a->value, &rb = b->value;
  const bool rates = std::isfinite(ra.yaw_rate) && std::isfinite(rb.yaw_rate);
  out->yaw_rate = rates ? lerp(ra.yaw_rate, rb.yaw_rate, f) : NAN;
  if (ra.has_yaw && rb.has_yaw) {
    const Eigen::Vector3d rpy = rollPitchYaw(slerpShorter(ra.orientation, rb.orientation, f));
    out->roll = rpy.x();
    out->pitch = rpy.y();
    fitRollPitch(t, out);
    return true;
  }
  const Eigen::Vector3d pa = rollPitchYaw(ra.orientation), pb = rollPitchYaw(rb.orientation);
  out->roll = lerpAngle(pa.x(), pb.x(), f);
  out->pitch = lerpAngle(pa.y(), pb.y(), f);
  fitRollPitch(t, out);
  return true;
}

void SensorSync::fitRollPitch(double t, AttitudeSample* out) const {
  const double w = config_.attitude_window_s;
  if (!(std::isfinite(w) && w > 0)) return;
  std::vector<std::pair<double, double>> roll, pitch;
  bool before = false, after = false;
  imu_.forEachIn(t - w, t + w, [&](const StampBuffer<ImuReading>::Entry& e) {
    const Eigen::Vector3d rpy = rollPitchYaw(e.value.orientation);
    roll.emplace_back(e.stamp - t, wrapAngle(rpy.x() - out->roll));
    pitch.emplace_back(e.stamp - t, wrapAngle(rpy.y() - out->pitch));
    before = before || e.stamp < t;
    after = after || e.stamp > t;
  });
  if (roll.size() < 3 || !before || !after) return;
  double dr = 0, dp = 0;
  if (lineAtZero(roll, &dr)) out->roll = wrapAngle(out->roll + dr);
  if (lineAtZero(pitch, &dp)) out->pitch = wrapAngle(out->pitch + dp);
}

bool SensorSync::altitudeAt(double t, double* value, bool* is_z, std::string* why) const {
  *is_z = false;
  if (!config_.use_altitude || !altitude_seen_) {
    *value = 0.0;  // no altitude sensor: z = 0
    *is_z = true;
    return true;
  }
  const StampBuffer<double>::Entry *a = nullptr, *b = nullptr;
  double f = 0.0;
  if (!altitude_.bracket(t, &a, &b, &f)) {
    a = b = altitude_.nearest(t, config_.nearest_tolerance_s);
    if (a == nullptr) {
      *why = "no altitude reading within 0.1 s";
      return false;
    }
  }
  *value = lerp(a->value, b->value, f);
  return true;
}

bool SensorSync::odometryAt(double t, Eigen::Isometry3d* odom_from_base) const {
  const StampBuffer<Eigen::Isometry3d>::Entry *a = nullptr, *b = nullptr;
  double f = 0.0;
  if (!odometry_.bracket(t, &a, &b, &f)) return false;
  const Eigen::Quaterniond qa(a->value.rotation()), qb(b->value.rotation());
  odom_from_base->setIdentity();
  odom_from_base->linear() = slerpShorter(qa, qb, f).toRotationMatrix();
  odom_from_base->translation() =
      a->value.translation() + (b->value.translation() - a->value.translation()) * f;
  return true;
}

void SensorSync::clear() {
  imu_.clear();
  altitude_.clear();
  odometry_.clear();
}

}  // namespace octoslam_ros
