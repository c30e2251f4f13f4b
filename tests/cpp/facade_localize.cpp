// Localization in a known map through the C++ facade: one Slam maps a synthetic box room
// (ranges ray-cast in this file) and saves it; a second Slam with Mapping::Off loads it, is
// given a start 0.4 m and 0.25 rad off the truth, and must track the truth without changing
// the map (docs/design.md §19). Map2D with Mapping::Off is refused.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "check.h"
#include "ray_cast_scan.h"
#include "octoslam.hpp"

namespace {

// The room: walls at x = -3, 6 and y = -2.5, 3.5 (m), a 0.8 m notch in the wall y = 3.5 at
// x in [2, 2.8], so that no two poses see the same ranges.
constexpr double kXMin = -3.0, kXMax = 6.0, kYMin = -2.5, kYMax = 3.5, kNotch = 0.8;
double range(double x, double y, double c, double s) {
  double t = std::numeric_limits<double>::infinity();
  if (c > 0) t = std::min(t, (kXMax - x) / c);
  if (c < 0) t = std::min(t, (kXMin - x) / c);
  if (s < 0) t = std::min(t, (kYMin - y) / s);
  if (s > 0) {
    const double ty = (kYMax - y) / s, hit_x = x + ty * c;
    const bool in_notch = hit_x > 2.0 && hit_x < 2.8;
    t = std::min(t, in_notch ? (kYMax + kNotch - y) / s : ty);
  }
  return t;
}

octoslam::LaserScan scanAt(double stamp, double x, double y, double yaw) {
  return ray_cast::scan(stamp, x, y, yaw, range);
}

const octoslam::Attitude kLevel{};
octoslam::Altitude heightAt(double stamp) { return octoslam::Altitude{stamp, 1.0, false}; }

// The true pose at step k: 2 cm forward and 0.004 rad per step.
Eigen::Vector3d truth(int k) { return Eigen::Vector3d(0.02 * k, 0.01 * k, 0.004 * k); }

void mapsAndLocalizes() {
  const std::string path = "octoslam_facade_localize.bt";
  {
    octoslam::Slam builder;
    for (int k = 0; k <= 40; ++k) {
      const Eigen::Vector3d t = truth(k);
      builder.process(scanAt(0.1 * k, t.x(), t.y(), t.z()), kLevel, heightAt(0.1 * k));
    }
    builder.saveMap(path);
  }
  octoslam::SlamConfig config = octoslam::SlamConfig::defaults();
  config.mapping = octoslam::Mapping::Off;
  octoslam::Slam slam(config);
  slam.loadMap(path);
  const std::string before = slam.mapBytes(octoslam::MapFormat::Ot);
  slam.setInitialPose(truth(0) + Eigen::Vector3d(0.4, 0.0, -0.25));
  double worst = 0;
  bool mapped = false;
  for (int k = 0; k <= 40; ++k) {
    const Eigen::Vector3d t = truth(k);
    const octoslam::Estimate e =
        slam.process(scanAt(0.1 * k, t.x(), t.y(), t.z()), kLevel, heightAt(0.1 * k));
    worst = std::max(worst, std::hypot(e.pose.x() - t.x(), e.pose.y() - t.y()));
    mapped = mapped || e.mapped;
  }
  std::printf("facade_localize: largest position error %.4f m\n", worst);
  CHECK(worst < 0.06);
  CHECK(!mapped);
  CHECK(slam.mapBytes(octoslam::MapFormat::Ot) == before);
  CHECK(octoslam::SlamConfig::fromToml("[map]\nmapping = \"off\"\n").mapping ==
        octoslam::Mapping::Off);
  std::remove(path.c_str());
}

void twoDRefusesMappingOff() {
  octoslam::SlamConfig config = octoslam::SlamConfig::defaults();
  config.mode = octoslam::MapMode::Map2D;
  config.mapping = octoslam::Mapping::Off;
  CHECK_THROWS_STATUS(octoslam::Slam{config}, 7);
}

}  // namespace

int main() {
  RUN(mapsAndLocalizes);
  RUN(twoDRefusesMappingOff);
  return check::report("facade_localize");
}
