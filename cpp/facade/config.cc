// octoslam::SlamConfig <-> bridge::ConfigFields (src/bridge/config.rs) and version().
#include <stdexcept>

#include "config.h"
#include "octoslam.h"

namespace octoslam {

using facade::call;

namespace facade {

bridge::ConfigFields toFields(const SlamConfig& c) {
  bridge::ConfigFields f;
  f.mode = c.mode == MapMode::Map2D ? 1 : 0;
  f.mapping = c.mapping == Mapping::Threshold ? 1 : c.mapping == Mapping::Off ? 2 : 0;
  f.map_kind = c.map_kind == MapKind::Sdf ? 1 : 0;
  f.map_resolution = c.map_resolution;
  f.map_multi_res_levels = c.map_multi_res_levels;
  f.map_update_distance_thresh = c.map_update_distance_thresh;
  f.map_update_angle_thresh = c.map_update_angle_thresh;
  f.laser_min_dist = c.laser_min_dist;
  f.laser_max_dist = c.laser_max_dist;
  f.laser_z_min_value = c.laser_z_min_value;
  f.laser_z_max_value = c.laser_z_max_value;
  f.widen_unknown_space = c.widen_unknown_space;
  Eigen::Map<Eigen::Matrix4d>(f.base_from_laser.data()) = c.base_from_laser.matrix();
  f.altitude_offset = c.altitude_offset;
  for (int i = 0; i < 3; ++i) {
    f.initial_pose[i] = c.initial_pose[i];
  }
  try {
    f.toml = rust::String(c.full_toml);
  } catch (const std::invalid_argument&) {  // cxx checks UTF-8
    throw Error(7, "invalid configuration: SlamConfig::full_toml is not UTF-8");
  }
  return f;
}

SlamConfig fromFields(const bridge::ConfigFields& f) {
  SlamConfig c;
  c.mode = f.mode == 1 ? MapMode::Map2D : MapMode::Map3D;
  c.mapping = f.mapping == 1   ? Mapping::Threshold
              : f.mapping == 2 ? Mapping::Off
                               : Mapping::Constant;
  c.map_kind = f.map_kind == 1 ? MapKind::Sdf : MapKind::Occupancy;
  c.map_resolution = f.map_resolution;
  c.map_multi_res_levels = f.map_multi_res_levels;
  c.map_update_distance_thresh = f.map_update_distance_thresh;
  c.map_update_angle_thresh = f.map_update_angle_thresh;
  c.laser_min_dist = f.laser_min_dist;
  c.laser_max_dist = f.laser_max_dist;
  c.laser_z_min_value = f.laser_z_min_value;
  c.laser_z_max_value = f.laser_z_max_value;
  c.widen_unknown_space = f.widen_unknown_space;
  c.base_from_laser.matrix() = Eigen::Map<const Eigen::Matrix4d>(f.base_from_laser.data());
  c.altitude_offset = f.altitude_offset;
  c.initial_pose = Eigen::Vector3d(f.initial_pose[0], f.initial_pose[1], f.initial_pose[2]);
  c.full_toml = std::string(f.toml);
  return c;
}

}  // namespace facade

SlamConfig SlamConfig::defaults() {
  return facade::fromFields(call([] { return bridge::config_defaults(); }));
}

SlamConfig SlamConfig::fromToml(const std::string& toml_text) {
  return facade::fromFields(
      call([&] { return bridge::config_from_toml(facade::bytes(toml_text)); }));
}

std::string SlamConfig::toToml() const {
  bridge::ConfigFields f = facade::toFields(*this);
  return std::string(call([&] { return bridge::config_to_toml(f); }));
}

std::string version() { return std::string(octoslam_version()); }

}  // namespace octoslam
