// <octoslam/pcl.hpp>: a pcl::PointCloud in, the occupied voxels out.
#include <cmath>
#include <limits>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "check.h"
#include "octoslam.hpp"
#include "octoslam/pcl.hpp"

namespace {

void cloudInVoxelsOut() {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 50; ++i) {
    cloud.push_back(pcl::PointXYZ(1.55f, -1.18f + 0.05f * i, 0.25f));
  }
  cloud.push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f));
  cloud.is_dense = false;
  octoslam::OcTree tree(0.1);
  octoslam::insertPointCloud(tree, cloud, Eigen::Vector3f::Zero());
  const pcl::PointCloud<pcl::PointXYZ> voxels = octoslam::occupiedVoxels(tree);
  CHECK(voxels.size() == 25);  // 50 points, two per 0.1 m cell along y
  CHECK(voxels.width == voxels.size() && voxels.height == 1 && voxels.is_dense);
  for (const pcl::PointXYZ& v : voxels) {
    CHECK(std::abs(v.x - 1.55f) < 1e-5f && std::abs(v.z - 0.25f) < 1e-5f);
    double p = 0;
    CHECK(tree.occupancy(v.getVector3fMap(), &p) && p > 0.5);
  }
  // A range limit turns every point into free space.
  octoslam::OcTree limited(0.1);
  octoslam::insertPointCloud(limited, cloud, Eigen::Vector3f::Zero(), 1.0);
  CHECK(octoslam::occupiedVoxels(limited).empty() && limited.size() > 0);
}

}  // namespace

int main() {
  RUN(cloudInVoxelsOut);
  return check::report("facade_pcl");
}
