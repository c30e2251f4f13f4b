// octoslam::OcTree through the C++ facade: insert, query, castRay, bytes round trip, moves.
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "check.h"
#include "octoslam.hpp"

namespace {

// A wall of points at x = 2 m seen from the origin.
Eigen::Matrix3Xf wall() {
  Eigen::Matrix3Xf points(3, 21 * 11);
  int n = 0;
  for (int i = 0; i <= 20; ++i) {
    for (int k = 0; k <= 10; ++k) {
      points.col(n++) = Eigen::Vector3f(2.0f, -1.0f + 0.1f * i, -0.5f + 0.1f * k);
    }
  }
  return points;
}

void insertAndQuery() {
  octoslam::OcTree tree(0.1);
  CHECK(tree.resolution() == 0.1);
  CHECK(tree.size() == 0);
  tree.insertPointCloud(wall(), Eigen::Vector3f::Zero());
  CHECK(tree.size() > 0 && tree.leafCount() > 0 && tree.memoryBytes() > 0);
  double p = -1.0;
  CHECK(tree.occupancy(Eigen::Vector3f(2.05f, 0.05f, 0.05f), &p) && p > 0.5);
  CHECK(tree.occupancy(Eigen::Vector3f(1.0f, 0.05f, 0.05f), &p) && p < 0.5);
  p = -1.0;
  CHECK(!tree.occupancy(Eigen::Vector3f(-5.0f, 0.0f, 0.0f), &p) && p == -1.0);
  const Eigen::Matrix3Xf centers = tree.occupiedVoxelCenters();
  CHECK(centers.cols() > 100);
  CHECK((centers.row(0).array() > 1.99f).all() && (centers.row(0).array() < 2.11f).all());
  tree.updateNode(Eigen::Vector3f(-5.0f, 0.0f, 0.0f), true);
  CHECK(tree.occupancy(Eigen::Vector3f(-5.0f, 0.0f, 0.0f), &p) && p > 0.5);
}

void castRay() {
  octoslam::OcTree tree(0.1);
  tree.insertPointCloud(wall(), Eigen::Vector3f::Zero());
  Eigen::Vector3f end;
  CHECK(tree.castRay(Eigen::Vector3f(0.05f, 0.05f, 0.05f), Eigen::Vector3f(1, 0, 0), &end));
  CHECK(std::abs(end.x() - 2.05f) < 1e-4f);
  // Backwards the ray leaves known space at once; with ignore_unknown it runs to max_range.
  CHECK(!tree.castRay(Eigen::Vector3f(0.05f, 0.05f, 0.05f), Eigen::Vector3f(-1, 0, 0), &end));
  CHECK(!tree.castRay(Eigen::Vector3f(0.05f, 0.05f, 0.05f), Eigen::Vector3f(-1, 0, 0), nullptr,
                      true, 1.0));
  CHECK_THROWS_STATUS(tree.castRay(Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), &end), 1);
  CHECK_THROWS_STATUS(
      tree.castRay(Eigen::Vector3f(NAN, 0, 0), Eigen::Vector3f(1, 0, 0), &end), 2);
}

void bytesRoundTrip() {
  octoslam::OcTree tree(0.05);
  tree.insertPointCloud(wall(), Eigen::Vector3f(0.0f, 0.0f, 0.1f));
  const std::string ot = tree.toBytes(octoslam::MapFormat::Ot);
  const std::string bt = tree.toBytes(octoslam::MapFormat::Bt);
  CHECK(ot.compare(0, 20, "# Octomap OcTree fil") == 0);
  CHECK(bt.compare(0, 28, "# Octomap OcTree binary file") == 0);
  octoslam::OcTree from_ot = octoslam::OcTree::fromBytes(ot);
  CHECK(from_ot.toBytes(octoslam::MapFormat::Ot) == ot);
  CHECK(from_ot.size() == tree.size());
  octoslam::OcTree from_bt = octoslam::OcTree::fromBytes(bt);
  CHECK(from_bt.toBytes(octoslam::MapFormat::Bt) == bt);
  const std::string path = "octoslam_facade_octree_test.ot";
  tree.write(path, octoslam::MapFormat::Ot);
  CHECK(octoslam::OcTree::read(path).toBytes(octoslam::MapFormat::Ot) == ot);
  std::remove(path.c_str());
  CHECK_THROWS_STATUS(octoslam::OcTree::fromBytes("not a tree"), 5);
  CHECK_THROWS_STATUS(octoslam::OcTree::fromBytes(ot.substr(0, ot.size() - 3)), 5);
  CHECK_THROWS_STATUS(octoslam::OcTree::read("/nonexistent/dir/x.bt"), 4);
  CHECK_THROWS_STATUS(tree.write("/nonexistent/dir/x.bt", octoslam::MapFormat::Bt), 4);
}

void badInput() {
  CHECK_THROWS_STATUS(octoslam::OcTree(0.0), 1);
  CHECK_THROWS_STATUS(octoslam::OcTree(-0.1), 1);
  CHECK_THROWS_STATUS(octoslam::OcTree(NAN), 1);
  octoslam::OcTree tree(0.1);
  CHECK_THROWS_STATUS(tree.updateNode(Eigen::Vector3f(NAN, 0, 0), true), 2);
  CHECK_THROWS_STATUS(tree.updateNode(Eigen::Vector3f(1e6f, 0, 0), true), 3);
  CHECK_THROWS_STATUS(tree.insertPointCloud(wall(), Eigen::Vector3f(NAN, 0, 0)), 2);
  CHECK(tree.size() == 0);
}

void moves() {
  octoslam::OcTree a(0.1);
  a.insertPointCloud(wall(), Eigen::Vector3f::Zero());
  const std::size_t size = a.size();
  octoslam::OcTree b(std::move(a));
  CHECK(b.size() == size);
  CHECK_THROWS_STATUS(a.size(), 100);  // NOLINT(bugprone-use-after-move): the point
  octoslam::OcTree c(0.2);
  c = std::move(b);
  CHECK(c.size() == size && c.resolution() == 0.1);
  CHECK_THROWS_STATUS(b.toBytes(octoslam::MapFormat::Bt), 100);  // NOLINT
  a = std::move(c);
  CHECK(a.size() == size);
}

}  // namespace

int main() {
  RUN(insertAndQuery);
  RUN(castRay);
  RUN(bytesRoundTrip);
  RUN(badInput);
  RUN(moves);
  return check::report("facade_octree");
}
