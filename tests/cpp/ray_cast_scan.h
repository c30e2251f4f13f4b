// The scan the C++ facade tests feed their synthetic rooms: 270° of 1081 beams, 0.25° apart,
// like a Hokuyo UTM-30LX, from a level laser at (x, y, yaw); each beam's range comes from the
// test's own room, range(x, y, cos a, sin a) in metres.
#ifndef OCTOSLAM_TESTS_CPP_RAY_CAST_SCAN_H
#define OCTOSLAM_TESTS_CPP_RAY_CAST_SCAN_H

#include <cmath>

#include "octoslam.hpp"

namespace ray_cast {

template <class Range>
octoslam::LaserScan scan(double stamp, double x, double y, double yaw, Range range) {
  constexpr double kPi = 3.14159265358979323846;
  octoslam::LaserScan scan;
  scan.stamp = stamp;
  scan.angle_min = -0.75 * kPi;
  scan.angle_increment = 0.25 * kPi / 180.0;
  scan.range_min = 0.1;
  scan.range_max = 30.0;
  for (int i = 0; i < 1081; ++i) {
    const double a = yaw + scan.angle_min + i * scan.angle_increment;
    scan.ranges.push_back(static_cast<float>(range(x, y, std::cos(a), std::sin(a))));
  }
  return scan;
}

}  // namespace ray_cast

#endif
