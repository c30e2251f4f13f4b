// SlamRos: creating the Slam (laser mount from tf2), the services, skip bookkeeping and the
// statistics printed at shutdown.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>

#include "msg_convert.hpp"
#include "slam_ros.hpp"

namespace octoslam_ros {

// The Slam is created at the first scan, once the laser mount base_frame ← scan frame is known.
bool SlamRos::ensureSlam(const std::string& laser_frame, double stamp) {
  if (slam_) return true;
  octoslam::SlamConfig config = params_.slam;
  if (params_.use_tf_scan_transformation) {
    geometry_msgs::TransformStamped tf;
    try {
      tf = tf_buffer_.lookupTransform(params_.base_frame, laser_frame, ros::Time(0),
                                      ros::Duration(params_.tf_timeout));
    } catch (const tf2::TransformException& e) {
      OCTOSLAM_SKIP("no transform " + params_.base_frame + " <- " + laser_frame + " yet", stamp);
      ROS_WARN_THROTTLE(5.0, "octoslam: %s", e.what());
      return false;
    }
    if (!isometryFromTransform(tf.transform, &config.base_from_laser)) {
      OCTOSLAM_SKIP("invalid laser transform", stamp);
      return false;
    }
  }
  std::unique_ptr<octoslam::Slam> slam(new octoslam::Slam(config));
  if (!params_.map_file.empty()) {
    try {
      slam->loadMap(params_.map_file);  // checked at start; the next scan searches (§19)
    } catch (const octoslam::Error& e) {
      OCTOSLAM_SKIP(std::string("prior map refused: ") + e.what(), stamp);
      ROS_ERROR_THROTTLE(5.0, "octoslam: map_file %s: %s", params_.map_file.c_str(), e.what());
      return false;
    }
  }
  std::lock_guard<std::mutex> lock(slam_mutex_);
  slam_ = std::move(slam);
  const Eigen::Vector3d t = config.base_from_laser.translation();
  ROS_INFO("octoslam: laser mount %s <- %s at (%.3f, %.3f, %.3f) m", params_.base_frame.c_str(),
           laser_frame.c_str(), t.x(), t.y(), t.z());
  return true;
}

std::unique_ptr<octoslam::MapReader> SlamRos::mapReader() {
  std::lock_guard<std::mutex> lock(slam_mutex_);
  if (!slam_) return nullptr;
  return std::unique_ptr<octoslam::MapReader>(new octoslam::MapReader(slam_->mapReader()));
}

void SlamRos::skip(const std::string& reason) {
  // Group reasons without their numbers (as `octoslam run` does).
  std::string key;
  for (char c : reason) {
    const bool digit = (c >= '0' && c <= '9') || c == '.';
    if (!digit) key.push_back(c);
    else if (key.empty() || key.back() != '#') key.push_back('#');
  }
  ++stats_.skipped[key];
}

bool SlamRos::onSaveMap(octoslam_ros::SaveMap::Request& req,
                        octoslam_ros::SaveMap::Response& res) {
  res.success = false;
  if (!slam_) {
    res.message = "no map yet: no scan has been processed";
    return true;
  }
  try {
    slam_->saveMap(req.path);
    res.success = true;
    res.message = "wrote " + req.path;
    ROS_INFO("octoslam: %s", res.message.c_str());
  } catch (const octoslam::Error& e) {
    res.message = e.what();
    ROS_WARN("octoslam: save_map %s failed: %s", req.path.c_str(), e.what());
  }
  return true;
}

// Loads `path` into a throw-away Slam of the node's configuration: the same checks (format,
// resolution, memory budget) as the real load, before any scan has created the Slam.
void SlamRos::checkPriorMap(const std::string& path) const {
  octoslam::Slam probe(params_.slam);
  probe.loadMap(path);
}

// Before the first scan the path becomes the node's map_file (loaded when the Slam is created);
// afterwards the octree is replaced at once. A refused file changes nothing.
bool SlamRos::onLoadMap(octoslam_ros::LoadMap::Request& req,
                        octoslam_ros::LoadMap::Response& res) {
  res.success = false;
  try {
    if (slam_) {
      slam_->loadMap(req.path);
    } else {
      checkPriorMap(req.path);
      params_.map_file = req.path;
    }
    res.success = true;
    res.message = "loaded " + req.path + (slam_ ? "" : " (into the pipeline at the first scan)");
    ROS_INFO("octoslam: %s", res.message.c_str());
  } catch (const octoslam::Error& e) {
    res.message = e.what();
    ROS_WARN("octoslam: load_map %s failed: %s", req.path.c_str(), e.what());
  }
  return true;
}

bool SlamRos::onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  resetSlam();
  res.success = true;
  res.message = "map and pose reset";
  return true;
}

void SlamRos::resetSlam() {
  {
    std::lock_guard<std::mutex> lock(slam_mutex_);
    if (slam_) slam_->reset();
  }
  pending_.clear();
  sync_.clear();
  last_used_ = NAN;
  newest_scan_ = -INFINITY;
  ROS_INFO("octoslam: map and pose reset");
}

// Before the first scan the pose becomes the initial pose of the Slam to be created.
bool SlamRos::setPose(double x, double y, double yaw) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw)) return false;
  if (!slam_) {
    params_.slam.initial_pose = Eigen::Vector3d(x, y, yaw);
    return true;
  }
  try {
    slam_->setInitialPose(Eigen::Vector3d(x, y, yaw));
  } catch (const octoslam::Error& e) {
    ROS_WARN("octoslam: set pose: %s", e.what());
    return false;
  }
  return true;
}

namespace {
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}
double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
}  // namespace

// Printed to stderr: at shutdown roscpp has already closed rosconsole.
void SlamRos::reportStats() const {
  const ScanStats& s = stats_;
  std::fprintf(stderr,
               "octoslam: %zu scans received, %zu registered, %zu mapped, %zu lost before the "
               "callback (seq gaps); CPU per scan mean %.2f ms, p95 %.2f ms\n",
               s.received, s.processed, s.mapped, s.seq_gaps, 1e3 * mean(s.cpu_seconds),
               1e3 * percentile(s.cpu_seconds, 0.95));
  for (const auto& kv : s.skipped) {
    std::fprintf(stderr, "octoslam:   skipped %zu: %s\n", kv.second, kv.first.c_str());
  }
  if (stats_file_.empty()) return;
  std::ofstream out(stats_file_);
  out << "received " << s.received << "\nprocessed " << s.processed << "\nmapped " << s.mapped
      << "\nseq_gaps " << s.seq_gaps << "\ncpu_mean_ms " << 1e3 * mean(s.cpu_seconds)
      << "\ncpu_p95_ms " << 1e3 * percentile(s.cpu_seconds, 0.95) << "\nwall_mean_ms "
      << 1e3 * mean(s.wall_seconds) << "\nwall_max_ms "
      << 1e3 * percentile(s.wall_seconds, 1.0) << "\n";
  for (const auto& kv : s.skipped) out << "skipped " << kv.second << " " << kv.first << "\n";
}

}  // namespace octoslam_ros
