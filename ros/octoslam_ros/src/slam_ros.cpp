// SlamRos: subscriptions, the scan pipeline and publishing (services and statistics are in
// slam_ros_services.cpp).
#include "slam_ros.hpp"

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>

#include <chrono>
#include <ctime>
#include <stdexcept>

#include "msg_convert.hpp"

namespace octoslam_ros {
namespace {

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

MapPublisherConfig mapPublisherConfig(const Params& p) {
  MapPublisherConfig c;
  c.map_frame = p.map_frame;
  c.cloud_topic = p.cloud_topic;
  c.grid_topic = p.grid_topic;
  c.metadata_topic = p.grid_topic + "_metadata";
  c.period = p.map_pub_period;
  c.slice_thickness = p.slice_thickness;
  return c;
}

}  // namespace

SlamRos::SlamRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      params_(loadParams(pnh)),
      sync_(params_.sync),
      tf_listener_(tf_buffer_, nh) {
  pnh_.param<std::string>("stats_file", stats_file_, "");
  applyMapKind(pnh_, &params_.slam);
  sdf_publisher_.reset(new SdfSurfacePublisher(nh_, pnh_, params_.map_frame,
                                               params_.slam.map_kind,
                                               [this] { return slam_.get(); }));
  const int q = params_.scan_subscriber_queue_size;
  scan_sub_ = nh_.subscribe(params_.scan_topic, q, &SlamRos::onScan, this);
  if (!params_.imu_topic.empty()) {
    imu_sub_ = nh_.subscribe(params_.imu_topic, 200, &SlamRos::onImu, this);
  }
  if (!params_.altitude_topic.empty()) {
    altitude_sub_ = nh_.subscribe(params_.altitude_topic, 100, &SlamRos::onAltitude, this);
  }
  if (!params_.odom_topic.empty()) {
    odom_sub_ = nh_.subscribe(params_.odom_topic, 200, &SlamRos::onOdometry, this);
  }
  // One pose per scan: a queue of 2.5 s at 40 Hz so a subscriber that stalls briefly (a
  // loaded machine, a Python recorder) loses none.
  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>(params_.pose_topic, 100);
  if (!params_.map_file.empty()) {
    if (params_.slam.map_kind == octoslam::MapKind::Sdf) {
      throw std::runtime_error(
          "map_file loads an octree, but with map_kind sdf the scans are registered against "
          "the signed-distance map: use map_kind occupancy to localize in it");
    }
    checkPriorMap(params_.map_file);  // a bad ~map_file stops the node here
    ROS_INFO("octoslam: prior map %s (loaded at the first scan)", params_.map_file.c_str());
  }
  save_srv_ = pnh_.advertiseService("save_map", &SlamRos::onSaveMap, this);
  load_srv_ = pnh_.advertiseService("load_map", &SlamRos::onLoadMap, this);
  reset_srv_ = pnh_.advertiseService("reset", &SlamRos::onReset, this);
  pending_timer_ = nh_.createSteadyTimer(ros::WallDuration(params_.pending_timeout / 4),
                                         [this](const ros::SteadyTimerEvent&) { processReady(); });
  map_publisher_.reset(new MapPublisher(nh_, mapPublisherConfig(params_), [this] {
    return mapReader();
  }));
  octomap_publisher_.reset(new OctomapPublisher(
      nh_,
      OctomapPublisherConfig::load(pnh_, params_.map_frame, params_.map_pub_period,
                                   params_.slam.map_resolution),
      [this] { return mapReader(); }));
  HectorHooks hooks;
  hooks.reset = [this] { resetSlam(); };
  hooks.set_pose = [this](double x, double y, double yaw) { return setPose(x, y, yaw); };
  hooks.reader = [this] { return mapReader(); };
  hooks.pause = [this](bool pause) { paused_ = pause; };
  hector_.reset(new HectorInterface(
      nh_, HectorInterfaceConfig::load(pnh_, params_.map_frame, params_.slice_thickness),
      std::move(hooks)));
  ROS_INFO("octoslam %s: %s mode, %.3f m, scans on %s (queue %d)", octoslam::version().c_str(),
           params_.slam.mode == octoslam::MapMode::Map3D ? "3d" : "2d",
           params_.slam.map_resolution, scan_sub_.getTopic().c_str(), q);
}

SlamRos::~SlamRos() {
  octomap_publisher_.reset();  // joins the map threads before the Slam goes
  map_publisher_.reset();
  reportStats();
}

// --- inputs -----------------------------------------------------------------------------

void SlamRos::warnPush(octoslam::PushResult result, const char* what) {
  using octoslam::PushResult;
  if (result == PushResult::JumpedBack) {
    ROS_WARN_THROTTLE(5.0, "octoslam: %s stamps jumped back: older readings dropped", what);
  } else if (result == PushResult::OutOfOrder) {
    ROS_WARN_THROTTLE(5.0, "octoslam: %s message out of order: dropped", what);
  } else if (result == PushResult::NonFinite) {
    ROS_WARN_THROTTLE(5.0, "octoslam: %s message with a non-finite stamp or value: dropped", what);
  }
}

void SlamRos::onImu(const sensor_msgs::Imu::ConstPtr& msg) {
  octoslam::Attitude reading;
  if (!toAttitude(*msg, &reading)) {
    ROS_WARN_THROTTLE(5.0, "octoslam: IMU message without a usable orientation: ignored");
    return;
  }
  const double v = msg->orientation_covariance[0];
  roll_pitch_variance_ = v > 0 ? v : NAN;
  warnPush(sync_.pushImu(reading), "IMU");
  processReady();
}

void SlamRos::onAltitude(const sensor_msgs::Range::ConstPtr& msg) {
  double range = 0;
  if (!rangeValue(*msg, &range)) {
    ROS_WARN_THROTTLE(5.0, "octoslam: altitude %f m outside [%f, %f] or not finite: ignored",
                      msg->range, msg->min_range, msg->max_range);
    return;
  }
  const octoslam::Altitude reading{msg->header.stamp.toSec(), range, true};  // downward range
  warnPush(sync_.pushAltitude(reading), "altitude");
  processReady();
}

void SlamRos::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  Eigen::Isometry3d odom_from_base;
  if (!isometryFromPose(msg->pose.pose, &odom_from_base)) {
    ROS_WARN_THROTTLE(5.0, "octoslam: odometry with an invalid pose: ignored");
    return;
  }
  try {
    warnPush(sync_.pushOdometry(msg->header.stamp.toSec(), odom_from_base), "odometry");
  } catch (const octoslam::Error& e) {
    ROS_WARN_THROTTLE(5.0, "octoslam: odometry ignored: %s", e.what());
    return;
  }
  processReady();
}

// Counts seq gaps (scans lost before the callback) and rejects scans that go back in time by
// less than a stamp jump; a larger step back restarts the stamp matching.
bool SlamRos::acceptScanStamp(const sensor_msgs::LaserScan& msg) {
  if (has_seq_ && msg.header.seq > last_seq_ + 1) stats_.seq_gaps += msg.header.seq - last_seq_ - 1;
  has_seq_ = true;
  last_seq_ = msg.header.seq;
  const double t = msg.header.stamp.toSec();
  if (t - newest_scan_ > params_.max_stamp_gap && std::isfinite(newest_scan_)) {
    ROS_WARN_THROTTLE(2.0, "octoslam: scan stamps jumped forward by %.3f s (max_stamp_gap "
                      "%.3f s): no motion prior across the jump", t - newest_scan_,
                      params_.max_stamp_gap);
  }
  if (t >= newest_scan_) return true;
  if (newest_scan_ - t <= params_.sync.jump_back_s) {
    OCTOSLAM_SKIP("scan stamp out of order", t);
    return false;
  }
  ROS_WARN("octoslam: scan stamps jumped back by %.3f s: restarting the stamp matching",
           newest_scan_ - t);
  for (const auto& old : pending_) {
    OCTOSLAM_SKIP("pending when the stamps jumped back", old.msg->header.stamp.toSec());
  }
  pending_.clear();
  newest_scan_ = -INFINITY;
  last_used_ = NAN;  // no motion prior across the jump
  return true;
}

void SlamRos::onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  ++stats_.received;
  if (paused_) {
    OCTOSLAM_SKIP("scan processing paused (pause_mapping)", msg->header.stamp.toSec());
    return;
  }
  if (!acceptScanStamp(*msg)) return;
  newest_scan_ = msg->header.stamp.toSec();
  pending_.push_back(Pending{msg, ros::SteadyTime::now()});
  processReady();
}

// Processes the waiting scans, oldest first, as soon as their inputs are final: see
// octoslam::SensorSync::settled; or when the queue is full, or a scan waited pending_timeout (wall
// clock; the timer in the constructor calls this too, for the last scan of a bag).
void SlamRos::processReady() {
  const ros::SteadyTime now = ros::SteadyTime::now();
  while (!pending_.empty()) {
    const Pending& next = pending_.front();
    const double t = next.msg->header.stamp.toSec();
    const bool full = pending_.size() > static_cast<std::size_t>(params_.max_pending_scans);
    const bool waited = newest_scan_ >= t + params_.sync.wait_s ||
                        (now - next.arrived).toSec() >= params_.pending_timeout;
    const bool tf_ok = slam_ || !params_.use_tf_scan_transformation ||
                       tf_buffer_.canTransform(params_.base_frame, next.msg->header.frame_id,
                                               ros::Time(0));
    if (!full && !waited && !(sync_.settled(t, newest_scan_) && tf_ok)) return;
    const sensor_msgs::LaserScan::ConstPtr msg = next.msg;
    pending_.pop_front();
    processScan(msg);
  }
}

// --- the pipeline -----------------------------------------------------------------------

void SlamRos::processScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  const double t = msg->header.stamp.toSec();
  if (!ensureSlam(msg->header.frame_id, t)) return;
  octoslam::Attitude attitude;
  octoslam::Altitude alt;
  std::string why;
  if (!sync_.attitudeAt(t, &attitude, &why) || !sync_.altitudeAt(t, &alt, &why)) {
    OCTOSLAM_SKIP(why, t);
    return;
  }
  octoslam::LaserScan scan = toScan(*msg);
  scan.stamp = coreStamp(t);
  const octoslam::Attitude att{scan.stamp, attitude.roll, attitude.pitch};
  alt.stamp = scan.stamp;
  octoslam::MotionPrior prior;
  const bool has_prior = priorFor(t, attitude, &prior);
  const double cpu0 = threadCpuSeconds();
  const auto wall0 = std::chrono::steady_clock::now();
  try {
    const octoslam::Estimate e = slam_->process(scan, att, alt, has_prior ? &prior : nullptr);
    stats_.cpu_seconds.push_back(threadCpuSeconds() - cpu0);
    stats_.wall_seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
    ++stats_.processed;
    stats_.mapped += e.mapped ? 1 : 0;
    last_used_ = t;
    last_core_ = scan.stamp;
    publish(e, msg->header);
    sdf_publisher_->scanRegistered(msg->header.stamp);
  } catch (const octoslam::Error& e) {
    OCTOSLAM_SKIP(e.what(), t);
  }
}

// The core wants stamps that never go back; after a backward jump the message stamps are
// shifted so that the core's clock continues from the last registered scan.
double SlamRos::coreStamp(double t) {
  double core = t + stamp_offset_;
  if (core < last_core_) {
    stamp_offset_ += last_core_ - core;
    core = last_core_;
  }
  return core;
}

// The start of the match: the odometry increment since the last registered scan, or the IMU
// yaw rate over the elapsed time (what `octoslam run` uses without odometry), or none.
bool SlamRos::priorFor(double t, const octoslam::Attitude& attitude,
                       octoslam::MotionPrior* prior) {
  if (std::isnan(last_used_)) return false;
  const double dt = t - last_used_;
  if (dt < 0 || dt > params_.max_stamp_gap) {
    ROS_WARN_THROTTLE(5.0, "octoslam: %.3f s since the last registered scan (max_stamp_gap "
                      "%.3f s): no motion prior", dt, params_.max_stamp_gap);
    return false;
  }
  if (params_.sync.use_odometry) {
    if (!sync_.odometryIncrement(last_used_, t, prior)) {
      ROS_WARN_THROTTLE(5.0, "octoslam: no odometry around %.3f s: no motion prior", t);
      return false;
    }
    return true;
  }
  if (!params_.use_imu_yaw_rate || !std::isfinite(attitude.yaw_rate)) return false;
  // A yaw rate, not an increment: the core keeps its constant-velocity (x, y) prediction, as
  // `octoslam run` does with the IMU's yaw rate.
  *prior = octoslam::MotionPrior::yawRate(attitude.yaw_rate);
  return true;
}

void SlamRos::publish(const octoslam::Estimate& estimate, const std_msgs::Header& scan_header) {
  geometry_msgs::PoseWithCovarianceStamped pose;
  pose.header.stamp = scan_header.stamp;
  pose.header.frame_id = params_.map_frame;
  pose.pose.pose = poseFromIsometry(estimate.map_from_base);
  PoseVariances variances = params_.variances;
  if (std::isfinite(roll_pitch_variance_)) variances.roll_pitch = roll_pitch_variance_;
  fillPoseCovariance(estimate.covariance, variances, &pose.pose.covariance);
  pose_pub_.publish(pose);
  hector_->publishPose(pose);
  map_publisher_->setAltitude(estimate.map_from_base.translation().z());
  if (!params_.pub_map_odom_transform) return;
  geometry_msgs::TransformStamped tf;
  tf.header = pose.header;
  tf.child_frame_id = params_.base_frame;
  Eigen::Isometry3d parent_from_child = estimate.map_from_base;
  Eigen::Isometry3d odom_from_base;
  if (params_.sync.use_odometry && sync_.odometryAt(scan_header.stamp.toSec(), &odom_from_base)) {
    tf.child_frame_id = params_.odom_frame;  // REP 105: map → odom → base_frame
    parent_from_child = estimate.map_from_base * odom_from_base.inverse();
  }
  tf.transform = transformFromIsometry(parent_from_child);
  tf_broadcaster_.sendTransform(tf);
}

}  // namespace octoslam_ros
