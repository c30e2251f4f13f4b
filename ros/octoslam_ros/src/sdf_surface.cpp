// The signed-distance map in the node: the map_kind parameter and the zero-crossing cloud
// (sdf_surface.hpp).
#include "sdf_surface.hpp"

#include <sensor_msgs/PointCloud2.h>

#include <stdexcept>
#include <utility>

#include "msg_convert.hpp"

namespace octoslam_ros {

void applyMapKind(const ros::NodeHandle& pnh, octoslam::SlamConfig* config) {
  std::string kind;
  if (!pnh.getParam("map_kind", kind)) return;
  if (kind == "occupancy") {
    config->map_kind = octoslam::MapKind::Occupancy;
  } else if (kind == "sdf") {
    config->map_kind = octoslam::MapKind::Sdf;
  } else {
    throw std::runtime_error("parameter map_kind: \"" + kind + "\" (occupancy or sdf)");
  }
}

SdfSurfacePublisher::SdfSurfacePublisher(ros::NodeHandle nh, const ros::NodeHandle& pnh,
                                         const std::string& map_frame, octoslam::MapKind kind,
                                         SlamSource source)
    : source_(std::move(source)), map_frame_(map_frame) {
  if (kind != octoslam::MapKind::Sdf) return;
  std::string topic;
  double period = 2.0;
  pnh.param<std::string>("sdf_surface_topic", topic, "sdf_surface");
  pnh.param("sdf_pub_period", period, 2.0);
  if (period <= 0) return;
  pub_ = nh.advertise<sensor_msgs::PointCloud2>(topic, 1, true);
  timer_ = nh.createSteadyTimer(ros::WallDuration(period),
                                [this](const ros::SteadyTimerEvent&) { onTimer(); });
}

void SdfSurfacePublisher::onTimer() {
  if (!changed_ || pub_.getNumSubscribers() == 0) return;
  const octoslam::Slam* slam = source_();
  if (slam == nullptr) return;
  changed_ = false;
  try {
    sensor_msgs::PointCloud2 cloud = toPointCloud(slam->sdfSurface().occupiedVoxelCenters());
    cloud.header.stamp = stamp_;
    cloud.header.frame_id = map_frame_;
    pub_.publish(cloud);
  } catch (const octoslam::Error& e) {
    ROS_WARN_THROTTLE(5.0, "octoslam: sdf surface not published: %s", e.what());
  }
}

}  // namespace octoslam_ros
