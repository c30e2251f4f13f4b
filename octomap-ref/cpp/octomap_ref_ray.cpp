// octomap_ref_ray.cpp — ray casting, scan insertion, bounding box and change detection of the
// liboctomap reference shim (see octomap_ref.h for the conventions every function follows).
#include <vector>

#include "octomap_ref_internal.hpp"

using octomap::point3d;
using octoslam_ref::from_bool;
using octoslam_ref::guarded;
using octoslam_ref::non_null;
using octoslam_ref::to_cloud;
using octoslam_ref::to_point;

extern "C" {

octoslam_ref_status octoslam_ref_tree_compute_ray_keys(octoslam_ref_tree* tree, const float origin[3],
                                                       const float end[3], octoslam_ref_sink sink,
                                                       void* ctx) {
  return guarded([&] {
    if (sink == nullptr || !non_null({tree, origin, end})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    octomap::KeyRay& ray = tree->ray;
    if (!tree->tree->computeRayKeys(to_point(origin), to_point(end), ray)) return OCTOSLAM_REF_STATUS_FALSE;
    std::vector<uint16_t> keys;
    keys.reserve(3 * ray.size());
    for (const octomap::OcTreeKey& k : ray) {
      keys.insert(keys.end(), {k[0], k[1], k[2]});
    }
    sink(ctx, keys.data(), ray.size());
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_cast_ray(const octoslam_ref_tree* tree, const float origin[3],
                                               const float direction[3], const octoslam_ref_cast_opts* opts,
                                               float out_end[3], int* out_hit) {
  return guarded([&] {
    if (!non_null({tree, origin, direction, opts, out_end, out_hit})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    const point3d o = to_point(origin);
    point3d end = o;  // "untouched" is then well defined: castRay left end at the origin
    const bool hit = tree->tree->castRay(o, to_point(direction), end, opts->ignore_unknown != 0, opts->max_range);
    octoslam_ref::from_point(end, out_end);
    *out_hit = hit ? 1 : 0;
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_insert_point_cloud(octoslam_ref_tree* tree, const octoslam_ref_cloud* cloud,
                                                         const float origin[3],
                                                         const octoslam_ref_insert_opts* opts) {
  return guarded([&] {
    if (!non_null({tree, cloud, origin, opts})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    if (cloud->len > 0 && cloud->xyz == nullptr) return OCTOSLAM_REF_STATUS_NULL_ARG;
    tree->tree->insertPointCloud(to_cloud(*cloud), to_point(origin), opts->max_range, opts->lazy != 0,
                                 opts->discretize != 0);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_insert_point_cloud_pose(octoslam_ref_tree* tree,
                                                              const octoslam_ref_cloud* cloud,
                                                              const float sensor_origin[3],
                                                              const octoslam_ref_pose* frame_origin,
                                                              const octoslam_ref_insert_opts* opts) {
  return guarded([&] {
    if (!non_null({tree, cloud, sensor_origin, frame_origin, opts})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    if (cloud->len > 0 && cloud->xyz == nullptr) return OCTOSLAM_REF_STATUS_NULL_ARG;
    tree->tree->insertPointCloud(to_cloud(*cloud), to_point(sensor_origin), octoslam_ref::to_pose(*frame_origin),
                                 opts->max_range, opts->lazy != 0, opts->discretize != 0);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_insert_point_cloud_rays(octoslam_ref_tree* tree,
                                                              const octoslam_ref_cloud* cloud,
                                                              const float origin[3],
                                                              const octoslam_ref_insert_opts* opts) {
  return guarded([&] {
    if (!non_null({tree, cloud, origin, opts})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    if (cloud->len > 0 && cloud->xyz == nullptr) return OCTOSLAM_REF_STATUS_NULL_ARG;
    tree->tree->insertPointCloudRays(to_cloud(*cloud), to_point(origin), opts->max_range, opts->lazy != 0);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_insert_ray(octoslam_ref_tree* tree, const float origin[3],
                                                 const float end[3], const octoslam_ref_insert_opts* opts) {
  return guarded([&] {
    if (!non_null({tree, origin, end, opts})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    return from_bool(tree->tree->insertRay(to_point(origin), to_point(end), opts->max_range, opts->lazy != 0));
  });
}

octoslam_ref_status octoslam_ref_tree_use_bbx_limit(octoslam_ref_tree* tree, int enable) {
  return guarded([&] {
    if (!non_null({tree})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    tree->tree->useBBXLimit(enable != 0);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_set_bbx(octoslam_ref_tree* tree, int is_max, const float p[3]) {
  return guarded([&] {
    if (!non_null({tree, p})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    point3d corner = to_point(p);  // setBBXMin/Max take a non-const reference
    if (is_max != 0) {
      tree->tree->setBBXMax(corner);
    } else {
      tree->tree->setBBXMin(corner);
    }
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_enable_change_detection(octoslam_ref_tree* tree, int enable) {
  return guarded([&] {
    if (!non_null({tree})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    tree->tree->enableChangeDetection(enable != 0);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_reset_change_detection(octoslam_ref_tree* tree) {
  return guarded([&] {
    if (!non_null({tree})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    tree->tree->resetChangeDetection();
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_changed_keys(const octoslam_ref_tree* tree, octoslam_ref_sink sink,
                                                   void* ctx) {
  return guarded([&] {
    if (sink == nullptr || !non_null({tree})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    const octomap::OcTree& t = *tree->tree;
    std::vector<octoslam_ref_changed_key> out;
    out.reserve(t.numChangesDetected());
    for (auto it = t.changedKeysBegin(); it != t.changedKeysEnd(); ++it) {
      octoslam_ref_changed_key rec{};
      for (int i = 0; i < 3; ++i) rec.key[i] = it->first[i];
      rec.occupied = it->second ? 1 : 0;
      out.push_back(rec);
    }
    octoslam_ref::emit_vector(sink, ctx, out);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

}  // extern "C"
