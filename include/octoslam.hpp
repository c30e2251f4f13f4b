// octoslam C++ facade (C++14): OctoSLAM — 6-DoF 2D-laser SLAM on an OctoMap 1.9.7-exact octree.
//
// The library is Rust; this header hides it behind std and Eigen types (no rust/cxx.h). Link
// liboctoslam (built with `cargo build --features cxx`) and -lstdc++ -lpthread -ldl -lm; the
// CMake target octoslam::octoslam carries all of it.
//
// Rules for every function below:
// - a failure throws octoslam::Error; status() is the octoslam_status number of the same error
//   kind as the C ABI (include/octoslam.h): 1 invalid argument, 2 non-finite, 3 out of bounds,
//   4 I/O, 5 malformed data, 6 unsupported tree type, 7 configuration, 8 rejected input,
//   9 over the memory budget, 100 use of a moved-from object, 102 internal panic (caught, never aborts), 103 poisoned;
// - a throwing call changes nothing (Slam::process keeps pose and map);
// - units SI (m, rad, s); poses named by frames (map_from_base: base → map).
// Entry points: Slam (+ SlamConfig, LaserScan, Attitude, Altitude, MotionPrior, Estimate),
// MapReader (+ GridSlice), OcTree, SensorSync (+ SyncConfig, PushResult), version(). OctoMap
// interop: <octoslam/octomap.hpp>, PCL helpers: <octoslam/pcl.hpp>.
#ifndef OCTOSLAM_HPP
#define OCTOSLAM_HPP

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

// The structs below hold fixed-size Eigen members (Isometry3d, Matrix3d, Vector3d), whose layout
// follows Eigen's static alignment. The library is built with Eigen's default on x86-64 and
// arm64 (16 bytes); a consumer compiled with -mavx or -march=native gets 32 and would disagree
// silently, so it must define EIGEN_MAX_STATIC_ALIGN_BYTES=16 (or build octoslam with the same
// flags and define OCTOSLAM_EIGEN_STATIC_ALIGN to match).
#ifndef OCTOSLAM_EIGEN_STATIC_ALIGN
#define OCTOSLAM_EIGEN_STATIC_ALIGN 16
#endif
static_assert(EIGEN_MAX_STATIC_ALIGN_BYTES == OCTOSLAM_EIGEN_STATIC_ALIGN,
              "octoslam.hpp: Eigen's static alignment differs from the library's: define "
              "EIGEN_MAX_STATIC_ALIGN_BYTES=16 (see the comment above)");

namespace octoslam {

// Every failure. what() is the detail ("input rejected: scan stamp 0.9 s goes back from 1 s").
class Error : public std::runtime_error {
 public:
  Error(int status, const std::string& message) : std::runtime_error(message), status_(status) {}
  // The octoslam_status number (never 0).
  int status() const noexcept { return status_; }

 private:
  int status_;
};

enum class MapFormat { Bt, Ot };     // .bt = binary (max-likelihood), .ot = full
enum class MapMode { Map3D, Map2D };  // OctoSLAM / Hector-style baseline
// Off: scans are registered against a map given by loadMap() and never inserted (localization
// in a known map, Map3D only; docs/design.md §19).
enum class Mapping { Constant, Threshold, Off };
// What scans are registered against: the occupancy octree / grid, or a signed-distance map
// (docs/design.md §18; TOML `[map] kind`).
enum class MapKind { Occupancy, Sdf };

// The pipeline's configuration. The named fields mirror the Rust SlamConfig's; the rest of the
// Rust tree (matcher, grid, sensor model, …) travels in full_toml, so fromToml → Slam keeps
// everything a file says. The named fields win over full_toml.
struct SlamConfig {
  MapMode mode = MapMode::Map3D;
  // Rust's "auto" is resolved here: Constant in 3D, Threshold in 2D (defaults() gives Constant;
  // set Threshold yourself with Map2D for hector_mapping's behaviour).
  Mapping mapping = Mapping::Constant;
  MapKind map_kind = MapKind::Occupancy;
  double map_resolution = 0.05;              // m
  int map_multi_res_levels = 3;
  double map_update_distance_thresh = 0.4;   // m
  double map_update_angle_thresh = 0.9;      // rad
  double laser_min_dist = 0.4, laser_max_dist = 30.0;          // m
  double laser_z_min_value = -1.0, laser_z_max_value = 1.0;    // m (2D band)
  bool widen_unknown_space = false;          // the paper's unknown-space heuristic
  Eigen::Isometry3d base_from_laser = Eigen::Isometry3d::Identity();  // laser mount (rigid)
  double altitude_offset = 0.0;              // m
  Eigen::Vector3d initial_pose = Eigen::Vector3d::Zero();  // x, y, yaw (m, m, rad)
  // Extension of the contract: the whole Rust tree as TOML ("" = Rust defaults).
  std::string full_toml;

  // Rust SlamConfig::default().
  static SlamConfig defaults();
  // The full Rust config tree (missing keys take the defaults); throws status 7 on bad TOML.
  static SlamConfig fromToml(const std::string& toml_text);
  // The full tree with the named fields applied; throws status 7 if it does not validate.
  std::string toToml() const;

  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

struct LaserScan {  // sensor_msgs/LaserScan semantics
  double stamp = 0, angle_min = 0, angle_increment = 0, range_min = 0, range_max = 0;
  std::vector<float> ranges;  // NaN/inf/negative allowed: skipped and counted
};
// From the IMU (rad, rad/s). yaw and yaw_rate are optional (NaN = none): SensorSync interpolates
// them, Slam::process uses roll and pitch only (give a yaw rate to it as a MotionPrior).
struct Attitude {
  double stamp = 0, roll = 0, pitch = 0;
  double yaw = std::numeric_limits<double>::quiet_NaN();       // absolute (magnetometer)
  double yaw_rate = std::numeric_limits<double>::quiet_NaN();  // about the map z axis
};
struct Altitude { double stamp = 0, value = 0; bool downward_range = true; };  // m; false = z
// Optional start of the match: an odometry increment in the previous base frame
// (MotionPrior{dx, dy, dyaw}), or a yaw rate integrated over the time since the last scan
// (MotionPrior::yawRate(r)). Only the yaw-rate kind keeps the core's constant-velocity
// prediction of (x, y) (SlamConfig's matcher.constant_velocity); an increment replaces it.
struct MotionPrior {
  enum class Kind { OdometryIncrement, YawRate };
  double dx = 0, dy = 0, dyaw = 0;  // m, m, rad (OdometryIncrement)
  double yaw_rate = 0;              // rad/s (YawRate)
  Kind kind = Kind::OdometryIncrement;

  static MotionPrior yawRate(double rad_per_s) {
    MotionPrior p;
    p.yaw_rate = rad_per_s;
    p.kind = Kind::YawRate;
    return p;
  }
};

struct Estimate {
  double stamp = 0;
  Eigen::Isometry3d map_from_base = Eigen::Isometry3d::Identity();  // 6 DoF
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();                   // x, y, yaw
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // over (x, y, yaw): m², m·rad, rad²
  bool mapped = false;
  std::size_t points_matched = 0, points_used = 0, beams_skipped = 0;
  double final_residual = 0;
  double filter_seconds = 0, matching_seconds = 0, mapping_seconds = 0;

  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

class MapReader;
class Slam;

// OctoMap's occupancy parameters, as probabilities (getProbHit() … getOccupancyThres()).
// Extension of the contract: toOctomap/fromOctomap copy them (the .ot format does not).
struct OccupancyParams {
  double prob_hit = 0.7, prob_miss = 0.4;
  double clamping_thres_min = 0.1192, clamping_thres_max = 0.971;
  double occupancy_thres = 0.5;
};

// An occupancy octree, byte-for-byte OctoMap 1.9.7 (default parameters: hit 0.7, miss 0.4,
// clamping 0.1192/0.971, threshold 0.5). Move-only; a moved-from tree throws status 100.
class OcTree {
 public:
  explicit OcTree(double resolution);  // m; throws on 0/NaN/negative
  static OcTree read(const std::string& path);        // .bt or .ot by content
  static OcTree fromBytes(const std::string& bytes);  // .bt or .ot by content
  void write(const std::string& path, MapFormat format) const;
  // .bt = OctoMap writeBinary (max-likelihood, pruned; on a copy), .ot = OctoMap write.
  std::string toBytes(MapFormat format) const;
  double resolution() const;
  // OctoMap insertPointCloud(points, origin, max_range) (max_range < 0 = unlimited); points with
  // a NaN coordinate are skipped.
  void insertPointCloud(const Eigen::Matrix3Xf& points_in_map, const Eigen::Vector3f& origin,
                        double max_range = -1.0);
  void updateNode(const Eigen::Vector3f& point, bool occupied);  // OctoMap updateNode
  // Occupancy probability of the leaf at point; false when unknown (probability untouched).
  bool occupancy(const Eigen::Vector3f& point, double* probability) const;
  // OctoMap castRay: true iff an occupied cell was reached; *end = the cell center where the
  // ray stopped (may be nullptr).
  bool castRay(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
               Eigen::Vector3f* end, bool ignore_unknown = false, double max_range = -1.0) const;
  std::size_t size() const;         // OctoMap's node count
  std::size_t leafCount() const;    // OctoMap getNumLeafNodes
  std::size_t memoryBytes() const;  // bytes this tree holds (ours, not OctoMap's formula)
  // OctoMap leaf order. Built inline from occupiedVoxelCentersXyz(), so the Eigen heap block
  // is allocated and freed by the caller's code (its Eigen allocator, its flags).
  Eigen::Matrix3Xf occupiedVoxelCenters() const;
  std::vector<float> occupiedVoxelCentersXyz() const;  // x0 y0 z0 x1 y1 z1 …
  // Extension of the contract: the sensor model (stored as f32 log-odds, as OctoMap does).
  OccupancyParams occupancyParams() const;
  // All or nothing; throws status 1 for a value outside (0, 1).
  void setOccupancyParams(const OccupancyParams& params);

  OcTree(OcTree&&) noexcept;
  OcTree& operator=(OcTree&&) noexcept;
  ~OcTree();
  OcTree(const OcTree&) = delete;
  OcTree& operator=(const OcTree&) = delete;

  struct Impl;  // the facade's own

 private:
  explicit OcTree(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  friend class MapReader;
  friend class Slam;
};

// A 2D slice of the 3D map (for nav_msgs/OccupancyGrid): cells of `resolution` covering the
// map's known x/y extent; value per cell −1 unknown, 0 free, 100 occupied, taken over the
// z band [z_min, z_max] (occupied wins over free, free over unknown). Row-major, row 0 = min y.
struct GridSlice {
  double origin_x = 0, origin_y = 0, resolution = 0;  // m: lower-left corner, cell edge
  int width = 0, height = 0;
  std::vector<int8_t> cells;
};

// Reads the live map of a Slam without blocking scan processing for long: copyable, thread-safe,
// keeps the map alive itself (it may outlive its Slam).
class MapReader {
 public:
  Eigen::Matrix3Xf occupiedVoxelCenters() const;       // inline, as OcTree's
  std::vector<float> occupiedVoxelCentersXyz() const;  // x0 y0 z0 x1 y1 z1 …
  GridSlice slice(double z_min, double z_max) const;  // m
  std::string toBytes(MapFormat format) const;
  OcTree snapshot() const;  // an independent copy
  std::size_t size() const;

  MapReader(const MapReader& other);
  MapReader& operator=(const MapReader& other);
  MapReader(MapReader&&) noexcept;
  MapReader& operator=(MapReader&&) noexcept;
  ~MapReader();

  struct Impl;  // the facade's own

 private:
  explicit MapReader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  friend class Slam;
};

// The pipeline: one scan in, one 6-DoF pose out. Move-only; not thread-safe except mapReader()
// (and the MapReaders it gives). A moved-from Slam throws status 100.
class Slam {
 public:
  explicit Slam(const SlamConfig& config = SlamConfig::defaults());
  // One scan; throws octoslam::Error (status 8 REJECTED etc.) and leaves pose and map unchanged.
  Estimate process(const LaserScan& scan, const Attitude& attitude, const Altitude& altitude,
                   const MotionPrior* prior = nullptr);
  Eigen::Vector3d pose() const;  // x, y, yaw
  // After loadMap() (Map3D) the next scan searches around this pose (TOML [localization]).
  void setInitialPose(const Eigen::Vector3d& x_y_yaw);
  void reset();
  void saveMap(const std::string& path) const;  // format by extension .bt/.ot
  // Same resolution as configured; a prior map to localize in (Mapping::Off keeps it as loaded):
  // the next scan starts with the localization search. Refused files change nothing.
  void loadMap(const std::string& path);
  std::string mapBytes(MapFormat format) const;
  MapReader mapReader() const;

  // The signed-distance map scans are registered against with `[map] kind = "sdf"` in the
  // configuration's TOML (SlamConfig::fromToml); docs/design.md §18. Without it (kind
  // "occupancy") every call below but hasSdfMap() throws status 1 (INVALID_ARGUMENT).
  bool hasSdfMap() const;
  void saveSdfMap(const std::string& path) const;  // file format §18.6, written atomically
  // Same dimension, cell edge and levels as configured (else status 1); a refused file (status 5
  // FORMAT) leaves the map unchanged.
  void loadSdfMap(const std::string& path);
  std::string sdfMapBytes() const;
  void loadSdfMapBytes(const std::string& bytes);
  // The zero crossing (§18.8): cells within half a cell of the surface occupied, free space
  // free; a 2D map as one layer at z = 0.
  OcTree sdfSurface() const;
  void saveSdfSurfaceBt(const std::string& path) const;  // that tree as .bt, atomically

  Slam(Slam&&) noexcept;
  Slam& operator=(Slam&&) noexcept;
  ~Slam();
  Slam(const Slam&) = delete;
  Slam& operator=(const Slam&) = delete;

  struct Impl;  // the facade's own

 private:
  std::unique_ptr<Impl> impl_;
};

// Limits of SensorSync (times in s of the readings' stamps); the defaults are `octoslam run`'s.
struct SyncConfig {
  double nearest_tolerance_s = 0.1;  // a scan just outside a stream takes the nearest reading
  double attitude_window_s = 0.1;    // ± of the IMU readings fitted by a line (0 = interpolate)
  double wait_s = 0.1;               // how much newer a scan must be to stop an older one waiting
  double jump_back_s = 1.0;          // an older stamp by more than this empties the stream
  std::size_t capacity = 2000;       // readings kept per stream (at least 2)
  bool use_imu = true, use_altitude = true, use_odometry = false;  // streams expected
};

enum class PushResult { Stored, OutOfOrder, JumpedBack, NonFinite };  // NonFinite: dropped

// The stamp matching of `octoslam run` for readings that arrive one by one (a ROS node): IMU,
// altitude and odometry readings in bounded per-stream buffers, matched to each scan's stamp:
// roll and pitch from the least-squares line through the IMU readings within ±attitude_window_s
// (at least 3, some on each side), else interpolated (slerped when both carry a yaw), else the
// nearest reading within nearest_tolerance_s; altitude linear (same fallback); odometry
// interpolated, never extrapolated. Move-only; not thread-safe. A moved-from one throws 100.
class SensorSync {
 public:
  explicit SensorSync(const SyncConfig& config = SyncConfig());  // throws status 7 (bad limit)
  // A reading older than the stream's newest is dropped (OutOfOrder) or, more than jump_back_s
  // older, empties the stream first (JumpedBack). From the first pushImu / pushAltitude on, the
  // stream counts as present.
  PushResult pushImu(const Attitude& reading);
  PushResult pushAltitude(const Altitude& reading);
  // Throws status 1 when the rotation is not orthonormal (tolerance 1e-6).
  PushResult pushOdometry(double stamp, const Eigen::Isometry3d& odom_from_base);
  // Whether a scan at t may be processed: each expected stream has a reading at or after t (the
  // IMU: t + attitude_window_s), or newest_scan is wait_s past that stamp (stop waiting).
  bool settled(double t, double newest_scan) const;
  // The scan's attitude / altitude; false (and *why set) when no reading is close enough. No
  // IMU (use_imu false or nothing pushed yet): level. No altitude sensor: z = 0
  // (downward_range = false).
  bool attitudeAt(double t, Attitude* out, std::string* why) const;
  bool altitudeAt(double t, Altitude* out, std::string* why) const;
  // odom_from_base at t; the motion t_prev → t in the base frame at t_prev (an
  // OdometryIncrement). False when a stamp is outside the buffered poses.
  bool odometryAt(double t, Eigen::Isometry3d* odom_from_base) const;
  bool odometryIncrement(double t_prev, double t, MotionPrior* out) const;
  void clear();  // drops every reading; present streams stay present

  SensorSync(SensorSync&&) noexcept;
  SensorSync& operator=(SensorSync&&) noexcept;
  ~SensorSync();
  SensorSync(const SensorSync&) = delete;
  SensorSync& operator=(const SensorSync&) = delete;

  struct Impl;  // the facade's own

 private:
  std::unique_ptr<Impl> impl_;
};

std::string version();  // "0.1.0"

namespace detail {
// For octoslam's own tests: panics inside the Rust boundary; throws Error with status 102.
void forcePanicForTesting(const std::string& message);
}  // namespace detail


// No Eigen heap object crosses the library boundary: the matrices are built here, in the
// caller's translation unit, from a std::vector the library fills.
namespace detail {
inline Eigen::Matrix3Xf toMatrix3Xf(const std::vector<float>& xyz) {
  const Eigen::Index n = static_cast<Eigen::Index>(xyz.size() / 3);
  Eigen::Matrix3Xf out(3, n);
  if (n > 0) out = Eigen::Map<const Eigen::Matrix3Xf>(xyz.data(), 3, n);
  return out;
}
}  // namespace detail

inline Eigen::Matrix3Xf OcTree::occupiedVoxelCenters() const {
  return detail::toMatrix3Xf(occupiedVoxelCentersXyz());
}

inline Eigen::Matrix3Xf MapReader::occupiedVoxelCenters() const {
  return detail::toMatrix3Xf(occupiedVoxelCentersXyz());
}

}  // namespace octoslam

#endif  // OCTOSLAM_HPP
