# ROS-side parameters of octoslam_node / OctoSlamNodelet (README.md lists them all, with the
# core's map_* / laser_* parameters). The SLAM's own tuning is best kept in one octoslam TOML
# file (~config_file, the file `octoslam run --config` reads): a core parameter set here
# overrides that file, so this file sets none of them.
base_frame: base_link
map_frame: map
odom_frame: odom
pub_map_odom_transform: true
use_tf_scan_transformation: true
scan_subscriber_queue_size: 5
map_pub_period: 2.0
slice_thickness: 0.3
