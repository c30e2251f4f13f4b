// <octoslam/octomap.hpp>: our map → toOctomap equals liboctomap's own map of the same inputs
// (OctoMap's operator==, identical writeBinary / write bytes); fromOctomap gives our bytes back.
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include <octomap/OcTree.h>

#include "check.h"
#include "octoslam.hpp"
#include "octoslam/octomap.hpp"

namespace {

// Two scans of a curved wall and a floor patch, in the map frame (m).
Eigen::Matrix3Xf scanPoints(int scan) {
  Eigen::Matrix3Xf points(3, 400);
  for (int i = 0; i < 400; ++i) {
    const float a = -1.2f + 0.006f * i + 0.1f * scan;
    const float r = 2.5f + 0.3f * std::sin(3.0f * a);
    const float z = (i % 4 == 0) ? -0.8f : 0.05f * (i % 7) - 0.1f;
    points.col(i) = Eigen::Vector3f(r * std::cos(a), r * std::sin(a), z);
  }
  return points;
}

const Eigen::Vector3f kOrigins[2] = {Eigen::Vector3f(0.01f, 0.02f, 0.3f),
                                     Eigen::Vector3f(0.31f, -0.12f, 0.35f)};

std::string writeBinaryBytes(const octomap::OcTree& tree) {
  octomap::OcTree copy(tree);
  std::ostringstream out(std::ios::out | std::ios::binary);
  CHECK(copy.writeBinary(out));
  return out.str();
}

std::string writeBytes(const octomap::OcTree& tree) {
  std::ostringstream out(std::ios::out | std::ios::binary);
  CHECK(tree.write(out));
  return out.str();
}

void sameAsLiboctomap() {
  octoslam::OcTree ours(0.05);
  octomap::OcTree native(0.05);
  for (int scan = 0; scan < 2; ++scan) {
    const Eigen::Matrix3Xf points = scanPoints(scan);
    ours.insertPointCloud(points, kOrigins[scan], 3.0);
    octomap::Pointcloud cloud;
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      cloud.push_back(points(0, i), points(1, i), points(2, i));
    }
    const Eigen::Vector3f& o = kOrigins[scan];
    native.insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), 3.0);
  }
  std::unique_ptr<octomap::OcTree> converted = octoslam::toOctomap(ours);
  CHECK(converted != nullptr);
  CHECK(converted->size() == native.size());
  CHECK(*converted == native);
  CHECK(writeBinaryBytes(*converted) == writeBinaryBytes(native));
  CHECK(writeBinaryBytes(native) == ours.toBytes(octoslam::MapFormat::Bt));
  CHECK(writeBytes(native) == ours.toBytes(octoslam::MapFormat::Ot));

  const octoslam::OcTree back = octoslam::fromOctomap(native);
  CHECK(back.toBytes(octoslam::MapFormat::Ot) == ours.toBytes(octoslam::MapFormat::Ot));
  CHECK(back.toBytes(octoslam::MapFormat::Bt) == ours.toBytes(octoslam::MapFormat::Bt));
  // A query agrees too.
  double p = 0;
  const bool known = back.occupancy(Eigen::Vector3f(1.0f, 0.0f, 0.0f), &p);
  octomap::OcTreeNode* node = native.search(1.0, 0.0, 0.0);
  CHECK(known == (node != nullptr));
  if (known && node != nullptr) CHECK(p == node->getOccupancy());
}

void emptyTrees() {
  const octoslam::OcTree empty(0.1);
  std::unique_ptr<octomap::OcTree> converted = octoslam::toOctomap(empty);
  CHECK(converted->size() == 0 && converted->getResolution() == 0.1);
  CHECK(octoslam::fromOctomap(*converted).size() == 0);
}

// The sensor model crosses both ways; further updates then clamp identically.
void parametersCross() {
  octoslam::OcTree ours(0.1);
  octoslam::OccupancyParams p;
  p.prob_hit = 0.8;
  p.prob_miss = 0.3;
  p.clamping_thres_min = 0.12;
  p.clamping_thres_max = 0.97;
  p.occupancy_thres = 0.6;
  ours.setOccupancyParams(p);
  const Eigen::Vector3f cell(0.55f, 0.05f, 0.05f);
  ours.updateNode(cell, true);
  std::unique_ptr<octomap::OcTree> native = octoslam::toOctomap(ours);
  CHECK(native->getProbHit() == ours.occupancyParams().prob_hit);
  CHECK(native->getClampingThresMax() == ours.occupancyParams().clamping_thres_max);
  CHECK(native->getOccupancyThres() == ours.occupancyParams().occupancy_thres);
  for (int i = 0; i < 6; ++i) {
    ours.updateNode(cell, true);
    native->updateNode(octomap::point3d(cell.x(), cell.y(), cell.z()), true);
  }
  CHECK(ours.toBytes(octoslam::MapFormat::Ot) == writeBytes(*native));
  const octoslam::OcTree back = octoslam::fromOctomap(*native);
  const octoslam::OccupancyParams q = back.occupancyParams();
  CHECK(q.prob_hit == native->getProbHit() && q.prob_miss == native->getProbMiss());
  CHECK(q.clamping_thres_min == native->getClampingThresMin());
  CHECK(q.occupancy_thres == native->getOccupancyThres());
  octoslam::OccupancyParams bad = p;
  bad.prob_hit = 1.5;
  CHECK_THROWS_STATUS(ours.setOccupancyParams(bad), 1);
  CHECK(ours.occupancyParams().prob_hit == q.prob_hit);
}

}  // namespace

int main() {
  RUN(sameAsLiboctomap);
  RUN(emptyTrees);
  RUN(parametersCross);
  return check::report("facade_octomap");
}
