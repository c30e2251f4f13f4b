// octoslam::Slam through the C++ facade: a scan-in/pose-out run in a synthetic box room
// (ranges ray-cast in this file), the map reader, config round trips and rejected inputs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include "check.h"
#include "ray_cast_scan.h"
#include "octoslam.hpp"

namespace {

// The room: walls at x = -3, 5 and y = -2.5, 3.5 (m), a box pillar at x, y in [1.5, 2.0].
constexpr double kXMin = -3.0, kXMax = 5.0, kYMin = -2.5, kYMax = 3.5;
// Distance from (x, y) along (c, s) to the axis-aligned box [x0, x1] x [y0, y1] seen from
// outside (infinity when missed).
double toBox(double x, double y, double c, double s, double x0, double x1, double y0,
             double y1) {
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  const double o[2] = {x, y}, d[2] = {c, s}, lo[2] = {x0, y0}, hi[2] = {x1, y1};
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < lo[i] || o[i] > hi[i]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double t0 = (lo[i] - o[i]) / d[i], t1 = (hi[i] - o[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  return (t_near <= t_far && t_near > 0) ? t_near : std::numeric_limits<double>::infinity();
}

// Range from (x, y) along (c, s) to the room's walls or the pillar.
double range(double x, double y, double c, double s) {
  double t = std::numeric_limits<double>::infinity();
  if (c > 0) t = std::min(t, (kXMax - x) / c);
  if (c < 0) t = std::min(t, (kXMin - x) / c);
  if (s > 0) t = std::min(t, (kYMax - y) / s);
  if (s < 0) t = std::min(t, (kYMin - y) / s);
  return std::min(t, toBox(x, y, c, s, 1.5, 2.0, 1.5, 2.0));
}

// A 270° scan of 0.25° beams from the laser at (x, y, yaw), level.
octoslam::LaserScan scanAt(double stamp, double x, double y, double yaw) {
  return ray_cast::scan(stamp, x, y, yaw, range);
}

const octoslam::Attitude kLevel{};
octoslam::Altitude heightAt(double stamp) { return octoslam::Altitude{stamp, 1.0, false}; }

void scanInPoseOut() {
  octoslam::Slam slam;
  octoslam::Estimate last;
  double x = 0, y = 0, yaw = 0;
  for (int step = 0; step <= 40; ++step) {
    x = 0.02 * step;
    y = 0.01 * step;
    yaw = 0.005 * step;
    const double stamp = 0.1 * step;
    last = slam.process(scanAt(stamp, x, y, yaw), kLevel, heightAt(stamp));
    CHECK(last.mapped && last.points_matched > 500);
  }
  const double err = std::hypot(last.pose.x() - x, last.pose.y() - y);
  std::printf("facade_slam: final pose (%.4f, %.4f, %.4f), truth (%.4f, %.4f, %.4f)\n",
              last.pose.x(), last.pose.y(), last.pose.z(), x, y, yaw);
  CHECK(err < 0.05);
  CHECK(std::abs(last.pose.z() - yaw) < 0.02);
  CHECK((slam.pose() - last.pose).norm() == 0.0);
  CHECK(std::abs(last.map_from_base.translation().z() - 1.0) < 1e-9);
  CHECK(std::abs(last.map_from_base.translation().x() - last.pose.x()) < 1e-12);
  CHECK(last.covariance.allFinite() && last.covariance(0, 0) >= 0.0);
  CHECK(last.beams_skipped == 0);

  octoslam::MapReader reader = slam.mapReader();
  octoslam::MapReader copy = reader;
  CHECK(reader.size() > 0 && copy.size() == reader.size());
  const octoslam::GridSlice grid = reader.slice(0.9, 1.1);
  CHECK(grid.width > 100 && grid.height > 100);
  CHECK(static_cast<int>(grid.cells.size()) == grid.width * grid.height);
  CHECK(std::count(grid.cells.begin(), grid.cells.end(), 100) > 100);
  CHECK(std::count(grid.cells.begin(), grid.cells.end(), 0) > 1000);
  CHECK(reader.occupiedVoxelCenters().cols() > 100);
  const octoslam::OcTree snapshot = reader.snapshot();
  CHECK(snapshot.toBytes(octoslam::MapFormat::Ot) == slam.mapBytes(octoslam::MapFormat::Ot));
  CHECK(reader.toBytes(octoslam::MapFormat::Bt) == slam.mapBytes(octoslam::MapFormat::Bt));

  const std::string path = "octoslam_facade_slam_test.bt";
  slam.saveMap(path);
  octoslam::Slam other;
  other.loadMap(path);
  CHECK(other.mapBytes(octoslam::MapFormat::Bt) == slam.mapBytes(octoslam::MapFormat::Bt));
  std::remove(path.c_str());
  CHECK_THROWS_STATUS(other.saveMap("map.txt"), 1);

  // The reader outlives its Slam and sees an empty map after reset.
  slam.reset();
  CHECK(slam.pose().norm() == 0.0 && reader.size() == 0);
  { octoslam::Slam gone(std::move(slam)); }
  CHECK(copy.size() == 0);
}

void rejectedInputsChangeNothing() {
  octoslam::Slam slam;
  slam.process(scanAt(1.0, 0, 0, 0), kLevel, heightAt(1.0));
  const octoslam::Estimate e = slam.process(scanAt(1.1, 0.02, 0, 0), kLevel, heightAt(1.1));
  const std::string map = slam.mapBytes(octoslam::MapFormat::Ot);
  octoslam::LaserScan nan_scan = scanAt(1.2, 0.04, 0, 0);
  std::fill(nan_scan.ranges.begin(), nan_scan.ranges.end(), std::nanf(""));
  CHECK_THROWS_STATUS(slam.process(nan_scan, kLevel, heightAt(1.2)), 8);
  CHECK_THROWS_STATUS(slam.process(scanAt(0.5, 0.04, 0, 0), kLevel, heightAt(0.5)), 8);
  const octoslam::Attitude bad_roll{1.2, std::nan(""), 0.0};
  CHECK_THROWS_STATUS(slam.process(scanAt(1.2, 0.04, 0, 0), bad_roll, heightAt(1.2)), 8);
  const octoslam::MotionPrior bad_prior{std::nan(""), 0, 0};
  CHECK_THROWS_STATUS(
      slam.process(scanAt(1.2, 0.04, 0, 0), kLevel, heightAt(1.2), &bad_prior), 8);
  CHECK((slam.pose() - e.pose).norm() == 0.0);
  CHECK(slam.mapBytes(octoslam::MapFormat::Ot) == map);
  const octoslam::MotionPrior prior{0.02, 0.0, 0.0};
  const octoslam::Estimate next =
      slam.process(scanAt(1.2, 0.04, 0, 0), kLevel, heightAt(1.2), &prior);
  CHECK(std::abs(next.pose.x() - 0.04) < 0.03);
  CHECK_THROWS_STATUS(slam.setInitialPose(Eigen::Vector3d(NAN, 0, 0)), 1);
  slam.setInitialPose(Eigen::Vector3d(1, 2, 0.5));
  CHECK((slam.pose() - Eigen::Vector3d(1, 2, 0.5)).norm() == 0.0);
}

// A yaw-rate prior is the core's YawRate: its yaw is weighed as a gyro's (docs/design.md §8.2,
// eq. (51)), so with rate 0 the poses differ from those without a prior, but both track the
// truth; an odometry increment of zero replaces the velocity prediction (the start is the last
// pose), so it may differ too.
void yawRatePrior() {
  octoslam::Slam none, rate;
  const octoslam::MotionPrior zero_rate = octoslam::MotionPrior::yawRate(0.0);
  CHECK(zero_rate.kind == octoslam::MotionPrior::Kind::YawRate);
  for (int step = 0; step <= 20; ++step) {
    const double stamp = 0.1 * step, x = 0.05 * step;
    const octoslam::Estimate a = none.process(scanAt(stamp, x, 0, 0), kLevel, heightAt(stamp));
    const octoslam::Estimate b =
        rate.process(scanAt(stamp, x, 0, 0), kLevel, heightAt(stamp), &zero_rate);
    CHECK(std::hypot(a.pose.x() - x, a.pose.y()) < 0.05 && std::abs(a.pose.z()) < 0.02);
    CHECK(std::hypot(b.pose.x() - x, b.pose.y()) < 0.05 && std::abs(b.pose.z()) < 0.02);
  }
  const octoslam::MotionPrior nan_rate = octoslam::MotionPrior::yawRate(std::nan(""));
  const Eigen::Vector3d before = rate.pose();
  CHECK_THROWS_STATUS(rate.process(scanAt(2.1, 1.05, 0, 0), kLevel, heightAt(2.1), &nan_rate), 8);
  CHECK((rate.pose() - before).norm() == 0.0);
}

void configs() {
  const octoslam::SlamConfig d = octoslam::SlamConfig::defaults();
  const octoslam::SlamConfig plain;
  CHECK(d.mode == plain.mode && d.mapping == plain.mapping);
  CHECK(d.map_resolution == plain.map_resolution);
  CHECK(d.map_multi_res_levels == plain.map_multi_res_levels);
  CHECK(d.map_update_distance_thresh == plain.map_update_distance_thresh);
  CHECK(d.map_update_angle_thresh == plain.map_update_angle_thresh);
  CHECK(d.laser_min_dist == plain.laser_min_dist && d.laser_max_dist == plain.laser_max_dist);
  CHECK(d.laser_z_min_value == plain.laser_z_min_value);
  CHECK(d.laser_z_max_value == plain.laser_z_max_value);
  CHECK(d.widen_unknown_space == plain.widen_unknown_space);
  CHECK(d.base_from_laser.isApprox(plain.base_from_laser));
  CHECK(d.altitude_offset == plain.altitude_offset && d.initial_pose == plain.initial_pose);

  octoslam::SlamConfig c = octoslam::SlamConfig::fromToml(
      "[map]\nmode = \"2d\"\nmap_resolution = 0.1\n[matcher]\nfine_iterations = 9\n"
      "[frames]\nbase_from_laser = { z = 0.2, yaw = 0.1 }\n");
  CHECK(c.mode == octoslam::MapMode::Map2D && c.mapping == octoslam::Mapping::Threshold);
  CHECK(c.map_resolution == 0.1);
  CHECK(std::abs(c.base_from_laser.translation().z() - 0.2) < 1e-12);
  c.laser_max_dist = 12.0;
  c.initial_pose = Eigen::Vector3d(0.5, 0.0, 0.0);
  const std::string toml = c.toToml();
  CHECK(toml.find("fine_iterations = 9") != std::string::npos);
  CHECK(toml.find("laser_max_dist = 12.0") != std::string::npos);
  const octoslam::SlamConfig back = octoslam::SlamConfig::fromToml(toml);
  CHECK(back.laser_max_dist == 12.0 && back.initial_pose.x() == 0.5);
  CHECK(back.base_from_laser.isApprox(c.base_from_laser, 1e-12));
  octoslam::Slam two_d(back);
  CHECK(two_d.pose().x() == 0.5);

  CHECK_THROWS_STATUS(octoslam::SlamConfig::fromToml("[map]\nnope = 1\n"), 7);
  octoslam::SlamConfig zero = d;
  zero.map_resolution = 0.0;
  CHECK_THROWS_STATUS(octoslam::Slam{zero}, 7);
  CHECK_THROWS_STATUS(zero.toToml(), 7);
  octoslam::SlamConfig scaled = d;
  scaled.base_from_laser.matrix()(0, 0) = 2.0;
  CHECK_THROWS_STATUS(octoslam::Slam{scaled}, 7);
}

void movedFrom() {
  octoslam::Slam a;
  octoslam::Slam b(std::move(a));
  CHECK_THROWS_STATUS(a.pose(), 100);  // NOLINT(bugprone-use-after-move): the point
  CHECK_THROWS_STATUS(a.process(scanAt(0, 0, 0, 0), kLevel, heightAt(0)), 100);  // NOLINT
  CHECK(b.pose().norm() == 0.0);
  a = std::move(b);
  CHECK(a.mapReader().size() == 0);
  CHECK(octoslam::version() == "0.1.0");
}

}  // namespace

int main() {
  RUN(scanInPoseOut);
  RUN(rejectedInputsChangeNothing);
  RUN(yawRatePrior);
  RUN(configs);
  RUN(movedFrom);
  return check::report("facade_slam");
}
