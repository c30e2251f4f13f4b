// octoslam <-> PCL (header-only, C++14): the consumer links PCL (pcl_common).
// Entry points: insertPointCloud (a PointCloud<PointXYZ> as one OctoMap insertPointCloud),
// occupiedVoxels (the occupied leaf centers as a cloud).
#ifndef OCTOSLAM_PCL_HPP
#define OCTOSLAM_PCL_HPP

#include <cstdint>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "octoslam.hpp"

namespace octoslam {

// OctoMap insertPointCloud of `cloud` (map frame, m) from `origin`; points with a NaN
// coordinate (a dense=false cloud's holes) are skipped. max_range < 0 = unlimited.
inline void insertPointCloud(OcTree& tree, const pcl::PointCloud<pcl::PointXYZ>& cloud,
                             const Eigen::Vector3f& origin, double max_range = -1.0) {
  Eigen::Matrix3Xf points(3, static_cast<Eigen::Index>(cloud.size()));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    points.col(static_cast<Eigen::Index>(i)) = cloud[i].getVector3fMap();
  }
  tree.insertPointCloud(points, origin, max_range);
}

// The centers of the occupied leaves (OctoMap leaf order), as an unorganised dense cloud.
inline pcl::PointCloud<pcl::PointXYZ> occupiedVoxels(const OcTree& tree) {
  const Eigen::Matrix3Xf centers = tree.occupiedVoxelCenters();
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(static_cast<std::size_t>(centers.cols()));
  for (Eigen::Index i = 0; i < centers.cols(); ++i) {
    cloud.push_back(pcl::PointXYZ(centers(0, i), centers(1, i), centers(2, i)));
  }
  cloud.width = static_cast<std::uint32_t>(cloud.size());
  cloud.height = 1;
  cloud.is_dense = true;
  return cloud;
}

}  // namespace octoslam

#endif  // OCTOSLAM_PCL_HPP
