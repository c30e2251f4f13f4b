// octoslam::Slam's signed-distance map through the C++ facade: a pipeline configured with
// `[map] kind = "sdf"` tracks a synthetic box room (ranges cast analytically in this file), its
// map round-trips through a file and bytes, its zero crossing comes out as an OcTree and a .bt
// file; an occupancy pipeline and refused files throw the documented status and change nothing.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "check.h"
#include "ray_cast_scan.h"
#include "octoslam.hpp"

namespace {

// Range from (x, y) along (c, s) to the walls x = -3, 5 and y = -2.5, 3.5 (m).
double range(double x, double y, double c, double s) {
  double t = std::numeric_limits<double>::infinity();
  if (c > 0) t = std::min(t, (5.0 - x) / c);
  if (c < 0) t = std::min(t, (-3.0 - x) / c);
  if (s > 0) t = std::min(t, (3.5 - y) / s);
  if (s < 0) t = std::min(t, (-2.5 - y) / s);
  return t;
}

// A 270° scan of 0.25° beams from the laser at (x, y), yaw 0, level.
octoslam::LaserScan scanAt(double stamp, double x, double y) {
  return ray_cast::scan(stamp, x, y, 0.0, range);
}

octoslam::Slam driven(const std::string& toml) {
  octoslam::Slam slam(octoslam::SlamConfig::fromToml(toml));
  for (int step = 0; step <= 30; ++step) {
    const double stamp = 0.1 * step;
    slam.process(scanAt(stamp, 0.02 * step, 0.01 * step), octoslam::Attitude{},
                 octoslam::Altitude{stamp, 1.0, false});
  }
  return slam;
}

void roundTrips() {
  octoslam::Slam slam = driven("[map]\nkind = \"sdf\"\n");
  CHECK(slam.hasSdfMap());
  CHECK(std::hypot(slam.pose().x() - 0.6, slam.pose().y() - 0.3) < 0.05);
  const std::string bytes = slam.sdfMapBytes();
  CHECK(bytes.size() > 1000 && bytes.compare(0, 6, "OSLSDF") == 0);
  const std::string path = "octoslam_facade_sdf_test.sdf";
  slam.saveSdfMap(path);
  slam.reset();
  CHECK(slam.sdfMapBytes() != bytes);
  slam.loadSdfMap(path);
  CHECK(slam.sdfMapBytes() == bytes);
  std::remove(path.c_str());
  CHECK_THROWS_STATUS(slam.loadSdfMapBytes(bytes.substr(0, bytes.size() / 2)), 5);
  CHECK(slam.sdfMapBytes() == bytes);
  slam.reset();
  slam.loadSdfMapBytes(bytes);
  CHECK(slam.sdfMapBytes() == bytes);

  const octoslam::OcTree surface = slam.sdfSurface();
  CHECK(surface.occupiedVoxelCenters().cols() > 100);
  const std::string bt = "octoslam_facade_sdf_surface.bt";
  slam.saveSdfSurfaceBt(bt);
  const octoslam::OcTree read = octoslam::OcTree::read(bt);
  CHECK(read.toBytes(octoslam::MapFormat::Bt) == surface.toBytes(octoslam::MapFormat::Bt));
  std::remove(bt.c_str());
}

void theKindField() {
  CHECK(octoslam::SlamConfig::defaults().map_kind == octoslam::MapKind::Occupancy);
  const octoslam::SlamConfig from_toml = octoslam::SlamConfig::fromToml("[map]\nkind = \"sdf\"\n");
  CHECK(from_toml.map_kind == octoslam::MapKind::Sdf);
  CHECK(from_toml.toToml().find("kind = \"sdf\"") != std::string::npos);
  octoslam::SlamConfig c = octoslam::SlamConfig::defaults();
  c.map_kind = octoslam::MapKind::Sdf;
  CHECK(octoslam::Slam(c).hasSdfMap());
  c.full_toml = "[map]\nkind = \"sdf\"\n";
  c.map_kind = octoslam::MapKind::Occupancy;  // the named field wins over full_toml
  CHECK(!octoslam::Slam(c).hasSdfMap());
}

void occupancyRefuses() {
  octoslam::Slam slam = driven("");
  CHECK(!slam.hasSdfMap());
  CHECK_THROWS_STATUS(slam.sdfMapBytes(), 1);
  CHECK_THROWS_STATUS(slam.sdfSurface(), 1);
  CHECK_THROWS_STATUS(slam.saveSdfMap("x.sdf"), 1);
  CHECK_THROWS_STATUS(slam.loadSdfMapBytes("OSLSDF"), 1);
  octoslam::Slam two = driven("[map]\nkind = \"sdf\"\nmode = \"2d\"\n");
  CHECK(two.hasSdfMap());
  octoslam::Slam three = driven("[map]\nkind = \"sdf\"\n");
  CHECK_THROWS_STATUS(two.loadSdfMapBytes(three.sdfMapBytes()), 1);
}

}  // namespace

int main() {
  RUN(theKindField);
  RUN(roundTrips);
  RUN(occupancyRefuses);
  return check::report("facade_sdf");
}
