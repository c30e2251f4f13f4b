// C++ facade stress test: several std::threads read the live map through copies of one
// octoslam::MapReader (size, snapshot, .bt bytes, occupied centers) while the main thread
// keeps calling Slam::process. Every snapshot is a whole tree (its size is at least the size
// read just before), sizes never shrink while mapping, and the readers outlive the Slam.
// ctest builds it against the shared and the static library under ASan + UBSan
// (tests/CMakeLists.txt) and runs it as `facade_readers SCRATCH_DIR`.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <thread>
#include <utility>
#include <vector>

#include "check.h"
#include "ray_cast_scan.h"
#include "octoslam.hpp"

namespace {

// Range from (x, y) along (c, s) to the walls of the box room x in [-3, 5], y in [-2.5, 3.5]
// (m).
double range(double x, double y, double c, double s) {
  double t = 1e9;
  if (c > 0) t = std::min(t, (5.0 - x) / c);
  if (c < 0) t = std::min(t, (-3.0 - x) / c);
  if (s > 0) t = std::min(t, (3.5 - y) / s);
  if (s < 0) t = std::min(t, (-2.5 - y) / s);
  return t;
}

// A 270° scan of 1081 beams from (x, 0, 0).
octoslam::LaserScan scanAt(double stamp, double x) { return ray_cast::scan(stamp, x, 0.0, 0.0, range); }

void readersWhileMapping() {
  octoslam::Slam slam;
  const octoslam::MapReader reader = slam.mapReader();
  std::atomic<bool> done{false};
  std::vector<std::thread> threads;
  std::vector<int> ok(4, 1), reads(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      const octoslam::MapReader mine = reader;  // a copy per thread
      std::size_t last = 0;
      while (!done.load() || reads[t] == 0) {
        const std::size_t n = mine.size();
        ok[t] &= n >= last;
        last = n;
        const octoslam::OcTree snapshot = mine.snapshot();
        ok[t] &= snapshot.size() >= n;
        if (t % 2 == 0) ok[t] &= !mine.toBytes(octoslam::MapFormat::Bt).empty();
        else ok[t] &= mine.occupiedVoxelCentersXyz().size() % 3 == 0;
        ++reads[t];
      }
    });
  }
  for (int k = 0; k < 40; ++k) {
    const octoslam::Estimate e =
        slam.process(scanAt(0.1 * k, 0.02 * k), octoslam::Attitude{},
                     octoslam::Altitude{0.1 * k, 1.0, false});
    CHECK(std::abs(e.pose.x() - 0.02 * k) < 0.05);
  }
  done.store(true);
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < 4; ++t) CHECK(ok[t] == 1 && reads[t] > 0);
  const std::size_t size = reader.size();
  { octoslam::Slam gone = std::move(slam); }
  CHECK(reader.size() == size && size > 1000);
}

}  // namespace

int main() {
  RUN(readersWhileMapping);
  return check::report("facade_readers");
}
