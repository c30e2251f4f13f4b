// The facade's error translation and the small conversions every file uses.
#include <cstdlib>
#include <cstring>

#include "internal.h"

namespace octoslam {
namespace facade {

void rethrow(const rust::Error& e) {
  // The bridge writes "<status>|<text>" (src/bridge/status.rs).
  const char* what = e.what();
  const char* bar = std::strchr(what, '|');
  char* end = nullptr;
  long status = std::strtol(what, &end, 10);
  if (bar == nullptr || end != bar || status <= 0) {
    throw Error(102, std::string("unexpected error from the Rust side: ") + what);
  }
  throw Error(static_cast<int>(status), std::string(bar + 1));
}

rust::Slice<const uint8_t> bytes(const std::string& s) {
  return rust::Slice<const uint8_t>(reinterpret_cast<const uint8_t*>(s.data()), s.size());
}

std::string toString(const rust::Vec<uint8_t>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size());
}

uint8_t formatCode(MapFormat f) { return f == MapFormat::Bt ? 0 : 1; }

bridge::Vec3f vec3f(const Eigen::Vector3f& v) { return bridge::Vec3f{v.x(), v.y(), v.z()}; }

std::vector<float> floats(const rust::Vec<float>& xyz) {
  return std::vector<float>(xyz.begin(), xyz.end());
}

}  // namespace facade

namespace detail {
void forcePanicForTesting(const std::string& message) {
  facade::call([&] { bridge::debug_force_panic(facade::bytes(message)); });
}
}  // namespace detail

}  // namespace octoslam
