// OctomapPublisher: the octomap_msgs topics and services (see octomap_publisher.hpp).
#include "octomap_publisher.hpp"

#include <chrono>

#include "octomap_msg.hpp"

namespace octoslam_ros {

OctomapPublisherConfig OctomapPublisherConfig::load(const ros::NodeHandle& pnh,
                                                    const std::string& map_frame, double period,
                                                    double resolution) {
  OctomapPublisherConfig c;
  c.map_frame = map_frame;
  c.period = period;
  c.resolution = resolution;
  pnh.param<std::string>("octomap_binary_topic", c.binary_topic, c.binary_topic);
  pnh.param<std::string>("octomap_full_topic", c.full_topic, c.full_topic);
  return c;
}

OctomapPublisher::OctomapPublisher(ros::NodeHandle nh, const OctomapPublisherConfig& config,
                                   MapPublisher::ReaderSource source)
    : config_(config), source_(std::move(source)) {
  binary_pub_ = nh.advertise<octomap_msgs::Octomap>(config_.binary_topic, 1, true);
  full_pub_ = nh.advertise<octomap_msgs::Octomap>(config_.full_topic, 1, true);
  binary_srv_ = nh.advertiseService(config_.binary_topic, &OctomapPublisher::onBinary, this);
  full_srv_ = nh.advertiseService(config_.full_topic, &OctomapPublisher::onFull, this);
  if (config_.period > 0) thread_ = std::thread(&OctomapPublisher::run, this);
}

OctomapPublisher::~OctomapPublisher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void OctomapPublisher::run() {
  const auto period = std::chrono::duration<double>(config_.period);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, period, [this] { return stop_; })) {
    lock.unlock();
    try {
      publishOnce();
    } catch (const std::exception& e) {  // a failed read must not end the thread
      ROS_WARN_THROTTLE(10.0, "octoslam: octomap publishing failed: %s", e.what());
    }
    lock.lock();
  }
}

void OctomapPublisher::publishOnce() {
  std::string why;
  octomap_msgs::Octomap msg;
  if (binary_pub_.getNumSubscribers() > 0 && message(true, &msg, &why)) binary_pub_.publish(msg);
  if (full_pub_.getNumSubscribers() > 0 && message(false, &msg, &why)) full_pub_.publish(msg);
}

bool OctomapPublisher::message(bool binary, octomap_msgs::Octomap* msg, std::string* why) const {
  const std::unique_ptr<octoslam::MapReader> reader = source_();
  if (!reader) {
    *why = "no map yet: no scan has been processed";
    return false;
  }
  const std::string bytes = reader->toBytes(binary ? octoslam::MapFormat::Bt
                                                   : octoslam::MapFormat::Ot);
  if (!toOctomapMsg(bytes, binary, config_.resolution, msg, why)) return false;
  msg->header.stamp = ros::Time::now();
  msg->header.frame_id = config_.map_frame;
  return true;
}

// GetOctomap has no status field: a failed request returns false (the caller sees an error).
bool OctomapPublisher::answer(bool binary, octomap_msgs::Octomap* map) const {
  std::string why;
  try {
    if (message(binary, map, &why)) return true;
  } catch (const std::exception& e) {
    why = e.what();
  }
  ROS_WARN("octoslam: %s request failed: %s",
           (binary ? config_.binary_topic : config_.full_topic).c_str(), why.c_str());
  return false;
}

bool OctomapPublisher::onBinary(octomap_msgs::GetOctomap::Request&,
                                octomap_msgs::GetOctomap::Response& res) {
  return answer(true, &res.map);
}

bool OctomapPublisher::onFull(octomap_msgs::GetOctomap::Request&,
                              octomap_msgs::GetOctomap::Response& res) {
  return answer(false, &res.map);
}

}  // namespace octoslam_ros
