// A panic inside the Rust boundary becomes octoslam::Error (status 102), never an abort, and
// the library keeps working afterwards.
#include <string>

#include "check.h"
#include "octoslam.hpp"

namespace {

void panicBecomesAnException() {
  bool caught = false;
  try {
    octoslam::detail::forcePanicForTesting("forced by facade_panic");
  } catch (const octoslam::Error& e) {
    caught = true;
    CHECK(e.status() == 102);
    CHECK(std::string(e.what()).find("forced by facade_panic") != std::string::npos);
  }
  CHECK(caught);
  octoslam::OcTree tree(0.1);
  tree.updateNode(Eigen::Vector3f(0.05f, 0.05f, 0.05f), true);
  CHECK(tree.size() == 17);
}

}  // namespace

int main() {
  RUN(panicBecomesAnException);
  return check::report("facade_panic");
}
