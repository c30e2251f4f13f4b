// MapPublisher: the map thread (see map_publisher.hpp).
#include "map_publisher.hpp"

#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/PointCloud2.h>

#include <chrono>

#include "msg_convert.hpp"

namespace octoslam_ros {

MapPublisher::MapPublisher(ros::NodeHandle nh, const MapPublisherConfig& config,
                           ReaderSource source)
    : config_(config), source_(std::move(source)) {
  cloud_pub_ = nh.advertise<sensor_msgs::PointCloud2>(config_.cloud_topic, 1, true);
  grid_pub_ = nh.advertise<nav_msgs::OccupancyGrid>(config_.grid_topic, 1, true);
  metadata_pub_ = nh.advertise<nav_msgs::MapMetaData>(config_.metadata_topic, 1, true);
  if (config_.period > 0) thread_ = std::thread(&MapPublisher::run, this);
}

MapPublisher::~MapPublisher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void MapPublisher::run() {
  const auto period = std::chrono::duration<double>(config_.period);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, period, [this] { return stop_; })) {
    lock.unlock();
    try {
      publishOnce();
    } catch (const std::exception& e) {  // a failed read must not end the thread
      ROS_WARN_THROTTLE(10.0, "octoslam: map publishing failed: %s", e.what());
    }
    lock.lock();
  }
}

void MapPublisher::publishOnce() {
  const bool want_cloud = cloud_pub_.getNumSubscribers() > 0;
  const bool want_grid =
      grid_pub_.getNumSubscribers() > 0 || metadata_pub_.getNumSubscribers() > 0;
  if (!want_cloud && !want_grid) return;
  std::unique_ptr<octoslam::MapReader> reader = source_();
  if (!reader) return;
  const ros::Time now = ros::Time::now();
  if (want_cloud) {
    sensor_msgs::PointCloud2 cloud = toPointCloud(reader->occupiedVoxelCenters());
    cloud.header.stamp = now;
    cloud.header.frame_id = config_.map_frame;
    cloud_pub_.publish(cloud);
  }
  if (want_grid) {
    const double z = altitude_.load(), half = config_.slice_thickness / 2;
    nav_msgs::OccupancyGrid grid = toOccupancyGrid(reader->slice(z - half, z + half), z);
    grid.header.stamp = now;
    grid.header.frame_id = config_.map_frame;
    grid.info.map_load_time = now;
    grid_pub_.publish(grid);
    metadata_pub_.publish(grid.info);
  }
}

}  // namespace octoslam_ros
