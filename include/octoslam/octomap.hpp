// octoslam <-> liboctomap (header-only, C++14): the consumer links OctoMap (pkg-config
// `octomap`, CMake find_package(octomap)); octoslam itself does not.
//
// Both directions go through the exact `.ot` bytes (our writer <-> OctoMap's
// AbstractOcTree::read / OcTree::write): structure and log-odds f32 bits are kept exactly, so
// the trees compare equal with OctoMap's operator== and write identical .bt/.ot bytes. The .ot
// format does not store the sensor model, so the five occupancy parameters are copied beside
// it (through their probabilities, which give the same f32 log-odds back).
// Entry points: toOctomap, fromOctomap.
#ifndef OCTOSLAM_OCTOMAP_HPP
#define OCTOSLAM_OCTOMAP_HPP

#include <memory>
#include <sstream>
#include <string>

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include "octoslam.hpp"

namespace octoslam {

// A native octomap::OcTree equal to `tree`. Throws octoslam::Error (status 5) if OctoMap
// cannot read the bytes.
inline std::unique_ptr<octomap::OcTree> toOctomap(const OcTree& tree) {
  std::istringstream in(tree.toBytes(MapFormat::Ot), std::ios::in | std::ios::binary);
  std::unique_ptr<octomap::AbstractOcTree> read(octomap::AbstractOcTree::read(in));
  auto* octree = dynamic_cast<octomap::OcTree*>(read.get());
  if (octree == nullptr) {
    throw Error(5, "liboctomap could not read octoslam's .ot bytes as an OcTree");
  }
  read.release();
  std::unique_ptr<octomap::OcTree> out(octree);
  const OccupancyParams p = tree.occupancyParams();
  out->setProbHit(p.prob_hit);
  out->setProbMiss(p.prob_miss);
  out->setClampingThresMin(p.clamping_thres_min);
  out->setClampingThresMax(p.clamping_thres_max);
  out->setOccupancyThres(p.occupancy_thres);
  return out;
}

// An octoslam::OcTree equal to `tree`. Throws octoslam::Error (status 4) if OctoMap's writer
// fails, or what OcTree::fromBytes / setOccupancyParams throw.
inline OcTree fromOctomap(const octomap::OcTree& tree) {
  std::ostringstream out(std::ios::out | std::ios::binary);
  if (!tree.write(out)) {
    throw Error(4, "octomap::OcTree::write failed");
  }
  OcTree result = OcTree::fromBytes(out.str());
  OccupancyParams p;
  p.prob_hit = tree.getProbHit();
  p.prob_miss = tree.getProbMiss();
  p.clamping_thres_min = tree.getClampingThresMin();
  p.clamping_thres_max = tree.getClampingThresMax();
  p.occupancy_thres = tree.getOccupancyThres();
  result.setOccupancyParams(p);
  return result;
}

}  // namespace octoslam

#endif  // OCTOSLAM_OCTOMAP_HPP
