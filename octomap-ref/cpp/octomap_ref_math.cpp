// octomap_ref_math.cpp — octomath pose / quaternion arithmetic of the liboctomap reference shim
// (see octomap_ref.h for the conventions every function follows).
#include "octomap_ref_internal.hpp"

using octomath::Quaternion;
using octomath::Vector3;
using octoslam_ref::from_point;
using octoslam_ref::from_quat;
using octoslam_ref::guarded;
using octoslam_ref::non_null;
using octoslam_ref::to_point;
using octoslam_ref::to_pose;
using octoslam_ref::to_quat;

extern "C" {

octoslam_ref_status octoslam_ref_quat_from_rpy(const double rpy[3], float out[4]) {
  return guarded([&] {
    if (!non_null({rpy, out})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    from_quat(Quaternion(rpy[0], rpy[1], rpy[2]), out);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_quat_mul(const float a[4], const float b[4], float out[4]) {
  return guarded([&] {
    if (!non_null({a, b, out})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    from_quat(to_quat(a) * to_quat(b), out);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_quat_rotate(const float q[4], const float v[3], float out[3]) {
  return guarded([&] {
    if (!non_null({q, v, out})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    from_point(to_quat(q).rotate(to_point(v)), out);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_pose_transform(const octoslam_ref_pose* pose, const float v[3], float out[3]) {
  return guarded([&] {
    if (!non_null({pose, v, out})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    from_point(to_pose(*pose).transform(to_point(v)), out);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_pose_inv(const octoslam_ref_pose* pose, octoslam_ref_pose* out) {
  return guarded([&] {
    if (!non_null({pose, out})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    *out = octoslam_ref::from_pose(to_pose(*pose).inv());
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_pose_mul(const octoslam_ref_pose* a, const octoslam_ref_pose* b,
                                          octoslam_ref_pose* out) {
  return guarded([&] {
    if (!non_null({a, b, out})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    *out = octoslam_ref::from_pose(to_pose(*a) * to_pose(*b));
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_rotate_ip(const float v[3], const double rpy[3], float out[3]) {
  return guarded([&] {
    if (!non_null({v, rpy, out})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    Vector3 p = to_point(v);
    p.rotate_IP(rpy[0], rpy[1], rpy[2]);
    from_point(p, out);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

}  // extern "C"
