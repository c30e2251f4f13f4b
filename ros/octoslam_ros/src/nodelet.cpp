// The nodelet octoslam_ros/OctoSlamNodelet: SlamRos on the nodelet's single-threaded handles.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "slam_ros.hpp"

namespace octoslam_ros {

class OctoSlamNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      slam_.reset(new SlamRos(getNodeHandle(), getPrivateNodeHandle()));
    } catch (const std::exception& e) {
      NODELET_FATAL("octoslam: %s", e.what());
      throw;
    }
  }
  std::unique_ptr<SlamRos> slam_;
};

}  // namespace octoslam_ros

PLUGINLIB_EXPORT_CLASS(octoslam_ros::OctoSlamNodelet, nodelet::Nodelet)
