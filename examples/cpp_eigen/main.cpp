#include <algorithm>
#include <cmath>
#include <iostream>
#include <octoslam.hpp>

// Five scans of a 10 m x 8 m room from a robot standing at (1, 0.5); the map goes to room.bt.
int main() {
    octoslam::Slam slam;  // octoslam::SlamConfig::defaults()
    octoslam::LaserScan scan;
    scan.angle_min = -M_PI, scan.angle_increment = M_PI / 180, scan.range_min = 0.1, scan.range_max = 30;
    for (int i = 0; i < 360; i++) {
        const double a = scan.angle_min + i * scan.angle_increment, c = std::cos(a), s = std::sin(a);
        scan.ranges.push_back(float(std::min((c > 0 ? 4.0 : 6.0) / std::abs(c), (s > 0 ? 3.5 : 4.5) / std::abs(s))));
    }
    for (int k = 0; k < 5; k++) {
        scan.stamp = 0.1 * k;
        const octoslam::Estimate e = slam.process(scan, {scan.stamp}, {scan.stamp, 0.3});
        const Eigen::Vector3d t = e.map_from_base.translation();
        std::cout << "t = " << t.transpose() << "  yaw = " << e.pose.z() << "  matched " << e.points_matched << "\n";
    }
    slam.saveMap("room.bt");
}
