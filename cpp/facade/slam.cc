// octoslam::Slam: the pimpl over bridge::RsSlam (src/bridge/slam.rs).
#include "config.h"

namespace octoslam {

using facade::call;
using facade::live;

namespace {

// The C ABI's estimate (the one conversion from the Rust estimate, src/ffi/slam_estimate.rs);
// its matrices are row-major.
Estimate toEstimate(const octoslam_estimate& o) {
  using RowMajor4d = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
  using RowMajor3d = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  Estimate e;
  e.stamp = o.stamp;
  e.map_from_base.matrix() = Eigen::Map<const RowMajor4d>(o.map_from_base_matrix);
  e.pose = Eigen::Vector3d(o.pose.x, o.pose.y, o.pose.yaw);
  e.covariance = Eigen::Map<const RowMajor3d>(o.covariance);
  e.mapped = o.mapped;
  e.points_matched = o.points_matched;
  e.points_used = o.points_used;
  e.beams_skipped = o.beams_skipped;
  e.final_residual = o.final_residual;
  e.filter_seconds = o.filter_seconds;
  e.matching_seconds = o.matching_seconds;
  e.mapping_seconds = o.mapping_seconds;
  return e;
}

}  // namespace

Slam::Slam(const SlamConfig& config) {
  bridge::ConfigFields f = facade::toFields(config);
  impl_.reset(new Impl(call([&] { return bridge::slam_new(f); })));
}

Slam::Slam(Slam&&) noexcept = default;
Slam& Slam::operator=(Slam&&) noexcept = default;
Slam::~Slam() = default;

Estimate Slam::process(const LaserScan& scan, const Attitude& attitude, const Altitude& altitude,
                       const MotionPrior* prior) {
  auto& s = live(impl_, "Slam").slam;
  const bridge::ScanHeader header{scan.stamp, scan.angle_min, scan.angle_increment,
                                  scan.range_min, scan.range_max};
  const rust::Slice<const float> ranges(scan.ranges.data(), scan.ranges.size());
  const bridge::AttitudeIn att{attitude.stamp, attitude.roll, attitude.pitch};
  const bridge::AltitudeIn alt{altitude.stamp, altitude.value, altitude.downward_range};
  bridge::PriorIn pri{false, 0.0, 0.0, 0.0, false, 0.0};
  if (prior != nullptr) {
    const bool rate = prior->kind == MotionPrior::Kind::YawRate;
    pri = bridge::PriorIn{true, prior->dx, prior->dy, prior->dyaw, rate, prior->yaw_rate};
  }
  return toEstimate(call([&] { return s->process(header, ranges, att, alt, pri); }));
}

Eigen::Vector3d Slam::pose() const {
  const auto& s = live(impl_, "Slam").slam;
  bridge::Pose2 p = call([&] { return s->pose(); });
  return Eigen::Vector3d(p.x, p.y, p.yaw);
}

void Slam::setInitialPose(const Eigen::Vector3d& x_y_yaw) {
  auto& s = live(impl_, "Slam").slam;
  const bridge::Pose2 p{x_y_yaw.x(), x_y_yaw.y(), x_y_yaw.z()};
  call([&] { s->set_initial_pose(p); });
}

void Slam::reset() {
  auto& s = live(impl_, "Slam").slam;
  call([&] { s->reset(); });
}

void Slam::saveMap(const std::string& path) const {
  const auto& s = live(impl_, "Slam").slam;
  call([&] { s->save_map(facade::bytes(path)); });
}

void Slam::loadMap(const std::string& path) {
  auto& s = live(impl_, "Slam").slam;
  call([&] { s->load_map(facade::bytes(path)); });
}

std::string Slam::mapBytes(MapFormat format) const {
  const auto& s = live(impl_, "Slam").slam;
  return facade::toString(call([&] { return s->map_bytes(facade::formatCode(format)); }));
}

MapReader Slam::mapReader() const {
  const auto& s = live(impl_, "Slam").slam;
  auto reader = call([&] { return s->map_reader(); });
  return MapReader(std::unique_ptr<MapReader::Impl>(new MapReader::Impl(std::move(reader))));
}

}  // namespace octoslam
