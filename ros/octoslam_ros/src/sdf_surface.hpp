// The signed-distance map in the node (octoslam's docs/design.md §18): the `map_kind`
// parameter ("occupancy", the default, or "sdf": scans are registered against a signed-distance
// map) and, with "sdf", the map's zero crossing (§18.8: the cells within half a cell of the
// surface) published as a latched sensor_msgs/PointCloud2 of cell centres on `sdf_surface_topic`
// (default "sdf_surface"): a timer on the node's (single-threaded) callback queue checks every
// `sdf_pub_period` seconds (default 2; ≤ 0 disables it) and publishes when someone subscribes and
// a scan was registered since the last cloud, so it never runs while a scan is processed.
//
// Entry points: applyMapKind, SdfSurfacePublisher.
#pragma once

#include <ros/ros.h>

#include <functional>
#include <octoslam.hpp>
#include <string>

namespace octoslam_ros {

/// Reads the private parameter `map_kind` into `config` (unset: the config's kind stays).
/// Throws std::runtime_error for another value.
void applyMapKind(const ros::NodeHandle& pnh, octoslam::SlamConfig* config);

class SdfSurfacePublisher {
 public:
  /// The pipeline, or null while there is none yet.
  using SlamSource = std::function<const octoslam::Slam*()>;

  /// Advertises the topic and starts the timer when the pipeline's kind is "sdf" (otherwise
  /// does nothing).
  SdfSurfacePublisher(ros::NodeHandle nh, const ros::NodeHandle& pnh, const std::string& map_frame,
                      octoslam::MapKind kind, SlamSource source);

  /// A scan stamped `stamp` changed the map (the next cloud carries that stamp).
  void scanRegistered(const ros::Time& stamp) {
    stamp_ = stamp;
    changed_ = true;
  }

 private:
  void onTimer();

  SlamSource source_;
  ros::Publisher pub_;
  ros::SteadyTimer timer_;
  std::string map_frame_;
  ros::Time stamp_;
  bool changed_ = false;
};

}  // namespace octoslam_ros
