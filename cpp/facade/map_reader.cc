// octoslam::MapReader: the pimpl over bridge::RsMapReader (src/bridge/map_reader.rs).
#include "internal.h"

namespace octoslam {

using facade::call;
using facade::live;

MapReader::MapReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

MapReader::MapReader(const MapReader& other) {
  if (other.impl_) {
    impl_.reset(new Impl(call([&] { return other.impl_->reader->clone_reader(); })));
  }
}

MapReader& MapReader::operator=(const MapReader& other) {
  if (this != &other) {
    MapReader copy(other);
    impl_ = std::move(copy.impl_);
  }
  return *this;
}

MapReader::MapReader(MapReader&&) noexcept = default;
MapReader& MapReader::operator=(MapReader&&) noexcept = default;
MapReader::~MapReader() = default;

std::vector<float> MapReader::occupiedVoxelCentersXyz() const {
  const auto& r = live(impl_, "MapReader").reader;
  return facade::floats(call([&] { return r->occupied_centers(); }));
}

GridSlice MapReader::slice(double z_min, double z_max) const {
  const auto& r = live(impl_, "MapReader").reader;
  bridge::SliceOut out = call([&] { return r->slice(z_min, z_max); });
  GridSlice s;
  s.origin_x = out.origin_x;
  s.origin_y = out.origin_y;
  s.resolution = out.resolution;
  s.width = out.width;
  s.height = out.height;
  s.cells.assign(out.cells.begin(), out.cells.end());
  return s;
}

std::string MapReader::toBytes(MapFormat format) const {
  const auto& r = live(impl_, "MapReader").reader;
  return facade::toString(call([&] { return r->to_bytes(facade::formatCode(format)); }));
}

OcTree MapReader::snapshot() const {
  const auto& r = live(impl_, "MapReader").reader;
  auto tree = call([&] { return r->snapshot(); });
  return OcTree(std::unique_ptr<OcTree::Impl>(new OcTree::Impl(std::move(tree))));
}

std::size_t MapReader::size() const {
  const auto& r = live(impl_, "MapReader").reader;
  return call([&] { return r->size(); });
}

}  // namespace octoslam
