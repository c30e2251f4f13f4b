// octoslam::Slam's signed-distance map (docs/design.md §18): the pimpl calls over
// bridge::RsSlam (src/bridge/slam_sdf.rs).
#include "config.h"

namespace octoslam {

using facade::call;
using facade::live;

bool Slam::hasSdfMap() const {
  const auto& s = live(impl_, "Slam").slam;
  return call([&] { return s->has_sdf_map(); });
}

void Slam::saveSdfMap(const std::string& path) const {
  const auto& s = live(impl_, "Slam").slam;
  call([&] { s->save_sdf_map(facade::bytes(path)); });
}

void Slam::loadSdfMap(const std::string& path) {
  auto& s = live(impl_, "Slam").slam;
  call([&] { s->load_sdf_map(facade::bytes(path)); });
}

std::string Slam::sdfMapBytes() const {
  const auto& s = live(impl_, "Slam").slam;
  return facade::toString(call([&] { return s->sdf_map_bytes(); }));
}

void Slam::loadSdfMapBytes(const std::string& bytes) {
  auto& s = live(impl_, "Slam").slam;
  call([&] { s->load_sdf_map_bytes(facade::bytes(bytes)); });
}

OcTree Slam::sdfSurface() const {
  const auto& s = live(impl_, "Slam").slam;
  auto tree = call([&] { return s->sdf_surface(); });
  return OcTree(std::unique_ptr<OcTree::Impl>(new OcTree::Impl(std::move(tree))));
}

void Slam::saveSdfSurfaceBt(const std::string& path) const {
  const auto& s = live(impl_, "Slam").slam;
  call([&] { s->save_sdf_surface_bt(facade::bytes(path)); });
}

}  // namespace octoslam
