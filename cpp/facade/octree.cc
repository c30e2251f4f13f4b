// octoslam::OcTree: the pimpl over bridge::RsOcTree (src/bridge/octree.rs).
#include "internal.h"

namespace octoslam {

using facade::call;
using facade::live;

OcTree::OcTree(double resolution)
    : impl_(new Impl(call([&] { return bridge::octree_new(resolution); }))) {}

OcTree::OcTree(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OcTree::OcTree(OcTree&&) noexcept = default;
OcTree& OcTree::operator=(OcTree&&) noexcept = default;
OcTree::~OcTree() = default;

OcTree OcTree::read(const std::string& path) {
  auto tree = call([&] { return bridge::octree_read(facade::bytes(path)); });
  return OcTree(std::unique_ptr<Impl>(new Impl(std::move(tree))));
}

OcTree OcTree::fromBytes(const std::string& bytes) {
  auto tree = call([&] { return bridge::octree_from_bytes(facade::bytes(bytes)); });
  return OcTree(std::unique_ptr<Impl>(new Impl(std::move(tree))));
}

void OcTree::write(const std::string& path, MapFormat format) const {
  const auto& t = live(impl_, "OcTree").tree;
  call([&] { t->write(facade::bytes(path), facade::formatCode(format)); });
}

std::string OcTree::toBytes(MapFormat format) const {
  const auto& t = live(impl_, "OcTree").tree;
  return facade::toString(call([&] { return t->to_bytes(facade::formatCode(format)); }));
}

double OcTree::resolution() const {
  const auto& t = live(impl_, "OcTree").tree;
  return call([&] { return t->resolution(); });
}

void OcTree::insertPointCloud(const Eigen::Matrix3Xf& points_in_map,
                              const Eigen::Vector3f& origin, double max_range) {
  auto& t = live(impl_, "OcTree").tree;
  rust::Slice<const float> xyz(points_in_map.data(),
                               static_cast<std::size_t>(points_in_map.size()));
  call([&] { t->insert_point_cloud(xyz, facade::vec3f(origin), max_range); });
}

void OcTree::updateNode(const Eigen::Vector3f& point, bool occupied) {
  auto& t = live(impl_, "OcTree").tree;
  call([&] { t->update_node(facade::vec3f(point), occupied); });
}

bool OcTree::occupancy(const Eigen::Vector3f& point, double* probability) const {
  const auto& t = live(impl_, "OcTree").tree;
  bridge::OccupancyOut out = call([&] { return t->occupancy(facade::vec3f(point)); });
  if (out.known && probability != nullptr) {
    *probability = out.probability;
  }
  return out.known;
}

bool OcTree::castRay(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                     Eigen::Vector3f* end, bool ignore_unknown, double max_range) const {
  const auto& t = live(impl_, "OcTree").tree;
  bridge::RayOut out = call([&] {
    return t->cast_ray(facade::vec3f(origin), facade::vec3f(direction), ignore_unknown,
                       max_range);
  });
  if (end != nullptr) {
    *end = Eigen::Vector3f(out.end.x, out.end.y, out.end.z);
  }
  return out.hit;
}

std::size_t OcTree::size() const {
  const auto& t = live(impl_, "OcTree").tree;
  return call([&] { return t->size(); });
}

std::size_t OcTree::leafCount() const {
  const auto& t = live(impl_, "OcTree").tree;
  return call([&] { return t->leaf_count(); });
}

std::size_t OcTree::memoryBytes() const {
  const auto& t = live(impl_, "OcTree").tree;
  return call([&] { return t->memory_bytes(); });
}

std::vector<float> OcTree::occupiedVoxelCentersXyz() const {
  const auto& t = live(impl_, "OcTree").tree;
  return facade::floats(call([&] { return t->occupied_centers(); }));
}

OccupancyParams OcTree::occupancyParams() const {
  const auto& t = live(impl_, "OcTree").tree;
  const bridge::ParamsIO p = call([&] { return t->params(); });
  OccupancyParams out;
  out.prob_hit = p.prob_hit;
  out.prob_miss = p.prob_miss;
  out.clamping_thres_min = p.clamping_thres_min;
  out.clamping_thres_max = p.clamping_thres_max;
  out.occupancy_thres = p.occupancy_thres;
  return out;
}

void OcTree::setOccupancyParams(const OccupancyParams& params) {
  auto& t = live(impl_, "OcTree").tree;
  const bridge::ParamsIO p{params.prob_hit, params.prob_miss, params.clamping_thres_min,
                           params.clamping_thres_max, params.occupancy_thres};
  call([&] { t->set_params(p); });
}

}  // namespace octoslam
