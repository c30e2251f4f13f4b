// OctomapPublisher: octomap_server's map interface. A thread publishes the live map every
// `map_pub_period` seconds as octomap_msgs/Octomap on `octomap_binary` (the binary stream,
// binary = true) and `octomap_full` (the full stream with log-odds, binary = false), both
// latched, each only while it has subscribers; the services `octomap_binary` and
// `octomap_full` (octomap_msgs/GetOctomap) return the same messages on request. The map is
// read through an octoslam::MapReader, so scan processing is never held up for long.
//
// Parameters (private): `octomap_binary_topic`, `octomap_full_topic` (topic and service names;
// defaults as octomap_server's).
//
// Entry points: OctomapPublisherConfig::load, OctomapPublisher (constructor starts the thread,
// destructor joins it).
#pragma once

#include <octomap_msgs/GetOctomap.h>
#include <ros/ros.h>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <octoslam.hpp>
#include <string>
#include <thread>

#include "map_publisher.hpp"

namespace octoslam_ros {

struct OctomapPublisherConfig {
  std::string map_frame = "map";
  std::string binary_topic = "octomap_binary", full_topic = "octomap_full";
  double period = 2.0;       ///< s; ≤ 0: the topics are never published (the services answer)
  double resolution = 0.05;  ///< m, the octree's finest cell

  /// The topic names from the private parameters; the rest as given.
  static OctomapPublisherConfig load(const ros::NodeHandle& pnh, const std::string& map_frame,
                                     double period, double resolution);
};

class OctomapPublisher {
 public:
  OctomapPublisher(ros::NodeHandle nh, const OctomapPublisherConfig& config,
                   MapPublisher::ReaderSource source);
  ~OctomapPublisher();
  OctomapPublisher(const OctomapPublisher&) = delete;
  OctomapPublisher& operator=(const OctomapPublisher&) = delete;

 private:
  void run();
  void publishOnce();
  /// The map as a message (binary or full stream); false while there is no map.
  bool message(bool binary, octomap_msgs::Octomap* msg, std::string* why) const;
  bool answer(bool binary, octomap_msgs::Octomap* map) const;  ///< a service's reply
  bool onBinary(octomap_msgs::GetOctomap::Request&, octomap_msgs::GetOctomap::Response& res);
  bool onFull(octomap_msgs::GetOctomap::Request&, octomap_msgs::GetOctomap::Response& res);

  OctomapPublisherConfig config_;
  MapPublisher::ReaderSource source_;
  ros::Publisher binary_pub_, full_pub_;
  ros::ServiceServer binary_srv_, full_srv_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace octoslam_ros
