// MapPublisher: a thread that publishes the live map every `map_pub_period` seconds as
// sensor_msgs/PointCloud2 (occupied voxel centres) and nav_msgs/OccupancyGrid (the slice
// z ± slice_thickness / 2 around the current altitude, with its nav_msgs/MapMetaData), latched, without blocking scan
// processing: it reads the map through an octoslam::MapReader, never through the Slam. A
// topic without subscribers costs nothing.
//
// Entry points: MapPublisher (constructor starts the thread, destructor joins it).
#pragma once

#include <ros/ros.h>

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <octoslam.hpp>
#include <string>
#include <thread>

namespace octoslam_ros {

struct MapPublisherConfig {
  std::string map_frame = "map";
  std::string cloud_topic = "octomap_point_cloud_centers", grid_topic = "map";
  std::string metadata_topic = "map_metadata";  ///< nav_msgs/MapMetaData of the grid
  double period = 2.0;           ///< s
  double slice_thickness = 0.3;  ///< m
};

class MapPublisher {
 public:
  /// A reader of the live map, or null while there is no map yet.
  using ReaderSource = std::function<std::unique_ptr<octoslam::MapReader>()>;

  MapPublisher(ros::NodeHandle nh, const MapPublisherConfig& config, ReaderSource source);
  ~MapPublisher();
  MapPublisher(const MapPublisher&) = delete;
  MapPublisher& operator=(const MapPublisher&) = delete;

  /// The base height the grid slice follows (m); called after every scan.
  void setAltitude(double z) { altitude_.store(z); }

 private:
  void run();
  void publishOnce();

  MapPublisherConfig config_;
  ReaderSource source_;
  ros::Publisher cloud_pub_, grid_pub_, metadata_pub_;
  std::atomic<double> altitude_{0.0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace octoslam_ros
