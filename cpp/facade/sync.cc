// octoslam::SensorSync: the pimpl over bridge::RsSensorSync (src/bridge/sync.rs).
#include "internal.h"

namespace octoslam {

using facade::call;
using facade::live;

namespace {

bridge::SyncConfigFields toFields(const SyncConfig& c) {
  return bridge::SyncConfigFields{c.nearest_tolerance_s, c.attitude_window_s, c.wait_s,
                                  c.jump_back_s,         c.capacity,          c.use_imu,
                                  c.use_altitude,        c.use_odometry};
}

PushResult pushResult(uint8_t code) {
  switch (code) {
    case 0: return PushResult::Stored;
    case 1: return PushResult::OutOfOrder;
    case 2: return PushResult::JumpedBack;
    default: return PushResult::NonFinite;
  }
}

std::array<double, 16> columnMajor(const Eigen::Isometry3d& t) {
  std::array<double, 16> m{};
  Eigen::Map<Eigen::Matrix4d>(m.data()) = t.matrix();
  return m;
}

}  // namespace

SensorSync::SensorSync(const SyncConfig& config) {
  const bridge::SyncConfigFields f = toFields(config);
  impl_.reset(new Impl(call([&] { return bridge::sensor_sync_new(f); })));
}

SensorSync::SensorSync(SensorSync&&) noexcept = default;
SensorSync& SensorSync::operator=(SensorSync&&) noexcept = default;
SensorSync::~SensorSync() = default;

PushResult SensorSync::pushImu(const Attitude& r) {
  auto& s = live(impl_, "SensorSync").sync;
  const bridge::AttitudeSample in{r.stamp, r.roll, r.pitch, r.yaw, r.yaw_rate};
  return pushResult(call([&] { return s->push_imu(in); }));
}

PushResult SensorSync::pushAltitude(const Altitude& r) {
  auto& s = live(impl_, "SensorSync").sync;
  const bridge::AltitudeIn in{r.stamp, r.value, r.downward_range};
  return pushResult(call([&] { return s->push_altitude(in); }));
}

PushResult SensorSync::pushOdometry(double stamp, const Eigen::Isometry3d& odom_from_base) {
  auto& s = live(impl_, "SensorSync").sync;
  const bridge::OdometryIn in{stamp, columnMajor(odom_from_base)};
  return pushResult(call([&] { return s->push_odometry(in); }));
}

bool SensorSync::settled(double t, double newest_scan) const {
  const auto& s = live(impl_, "SensorSync").sync;
  return call([&] { return s->settled(t, newest_scan); });
}

bool SensorSync::attitudeAt(double t, Attitude* out, std::string* why) const {
  const auto& s = live(impl_, "SensorSync").sync;
  const bridge::AttitudeAt a = call([&] { return s->attitude_at(t); });
  if (!a.found) {
    if (why != nullptr) *why = std::string(a.why);
    return false;
  }
  const bridge::AttitudeSample& v = a.attitude;
  *out = Attitude{v.stamp, v.roll, v.pitch, v.yaw, v.yaw_rate};
  return true;
}

bool SensorSync::altitudeAt(double t, Altitude* out, std::string* why) const {
  const auto& s = live(impl_, "SensorSync").sync;
  const bridge::AltitudeAt a = call([&] { return s->altitude_at(t); });
  if (!a.found) {
    if (why != nullptr) *why = std::string(a.why);
    return false;
  }
  *out = Altitude{a.altitude.stamp, a.altitude.value, a.altitude.downward_range};
  return true;
}

bool SensorSync::odometryAt(double t, Eigen::Isometry3d* odom_from_base) const {
  const auto& s = live(impl_, "SensorSync").sync;
  const bridge::PoseAt p = call([&] { return s->odometry_at(t); });
  if (!p.found) return false;
  odom_from_base->matrix() = Eigen::Map<const Eigen::Matrix4d>(p.odom_from_base.data());
  return true;
}

bool SensorSync::odometryIncrement(double t_prev, double t, MotionPrior* out) const {
  const auto& s = live(impl_, "SensorSync").sync;
  const bridge::IncrementAt d = call([&] { return s->odometry_increment(t_prev, t); });
  if (!d.found) return false;
  MotionPrior p;
  p.kind = MotionPrior::Kind::OdometryIncrement;
  p.dx = d.dx;
  p.dy = d.dy;
  p.dyaw = d.dyaw;
  *out = p;
  return true;
}

void SensorSync::clear() {
  auto& s = live(impl_, "SensorSync").sync;
  call([&] { s->clear(); });
}

}  // namespace octoslam
