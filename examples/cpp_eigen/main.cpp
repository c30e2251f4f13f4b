#include <algorithm>
#include <cmath>
#include <iostream>
#include <octoslam.hpp>

// A robot standing still in a 10 m x 8 m room scans it five times; the map goes to room.bt.
int main() {
    octoslam::Slam slam;  // octoslam::SlamConfig::defaults()
    octoslam::LaserScan scan;
    scan.angle_min = -M_PI, scan.angle_increment = M_PI / 180, scan.range_max = 30;
    for (int i = 0; i < 360; i++) {  // the distance to the nearest wall along each beam
        const double a = scan.angle_min + i * scan.angle_increment;
        const double to_x = (std::cos(a) > 0 ? 4.0 : 6.0) / std::abs(std::cos(a));
        const double to_y = (std::sin(a) > 0 ? 3.5 : 4.5) / std::abs(std::sin(a));
        scan.ranges.push_back(float(std::min(to_x, to_y)));
    }
    for (int k = 0; k < 5; k++) {
        scan.stamp = 0.1 * k;
        const octoslam::Estimate e = slam.process(scan, {scan.stamp}, {scan.stamp, 0.3});
        std::cout << "map_from_base t = " << e.map_from_base.translation().transpose()
                  << ", yaw = " << e.pose.z() << " rad\n";
    }
    slam.saveMap("room.bt");
}
