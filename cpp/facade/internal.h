// Internal to the facade (cpp/facade/*.cc): the pimpl structs over the cxx bridge, the error
// translation and the Eigen <-> bridge conversions. Not installed.
#ifndef OCTOSLAM_FACADE_INTERNAL_H
#define OCTOSLAM_FACADE_INTERNAL_H

#include <string>
#include <utility>

#include "octoslam.hpp"
#include "octoslam/src/bridge.rs.h"
#include "rust/cxx.h"

namespace octoslam {

struct OcTree::Impl {
  rust::Box<bridge::RsOcTree> tree;
  explicit Impl(rust::Box<bridge::RsOcTree> t) : tree(std::move(t)) {}
};

struct MapReader::Impl {
  rust::Box<bridge::RsMapReader> reader;
  explicit Impl(rust::Box<bridge::RsMapReader> r) : reader(std::move(r)) {}
};

struct Slam::Impl {
  rust::Box<bridge::RsSlam> slam;
  explicit Impl(rust::Box<bridge::RsSlam> s) : slam(std::move(s)) {}
};

struct SensorSync::Impl {
  rust::Box<bridge::RsSensorSync> sync;
  explicit Impl(rust::Box<bridge::RsSensorSync> s) : sync(std::move(s)) {}
};

namespace facade {

// status of a moved-from object (OCTOSLAM_STATUS_NULL_ARGUMENT).
constexpr int kMovedFrom = 100;

// rust::Error ("<status>|<text>") -> octoslam::Error.
[[noreturn]] void rethrow(const rust::Error& e);

// Runs f, rethrowing a rust::Error (or cxx's std::invalid_argument) as octoslam::Error.
template <class F>
auto call(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const rust::Error& e) {
    rethrow(e);
  }
}

// The pimpl of a live object; throws status 100 for a moved-from one.
template <class ImplT>
ImplT& live(const std::unique_ptr<ImplT>& impl, const char* what) {
  if (!impl) {
    throw Error(kMovedFrom, std::string("use of a moved-from octoslam::") + what);
  }
  return *impl;
}

rust::Slice<const uint8_t> bytes(const std::string& s);
std::string toString(const rust::Vec<uint8_t>& v);
uint8_t formatCode(MapFormat f);
bridge::Vec3f vec3f(const Eigen::Vector3f& v);
std::vector<float> floats(const rust::Vec<float>& xyz);

}  // namespace facade
}  // namespace octoslam

#endif  // OCTOSLAM_FACADE_INTERNAL_H
