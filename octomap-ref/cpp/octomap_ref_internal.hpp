// octomap_ref_internal.hpp — shared pieces of the liboctomap reference shim (not installed).
//
// The handle type, the exception boundary every exported body runs in, and conversions between
// the C structs of octomap_ref.h and octomap's types. No OctoMap logic lives here.
#ifndef OCTOSLAM_OCTOMAP_REF_INTERNAL_HPP
#define OCTOSLAM_OCTOMAP_REF_INTERNAL_HPP

#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>
#include <octomap/math/Pose6D.h>

#include "octomap_ref.h"

/// The opaque handle: one heap OcTree (owned) and the KeyRay reused by computeRayKeys.
struct octoslam_ref_tree {
  explicit octoslam_ref_tree(std::unique_ptr<octomap::OcTree> t) : tree(std::move(t)) {}
  std::unique_ptr<octomap::OcTree> tree;
  octomap::KeyRay ray;
};

// The Rust side mirrors these layouts (#[repr(C)]) and asserts the same sizes.
static_assert(sizeof(octoslam_ref_node) == 48, "octoslam_ref_node layout");
static_assert(sizeof(octoslam_ref_changed_key) == 8, "octoslam_ref_changed_key layout");
static_assert(sizeof(octoslam_ref_pose) == 28, "octoslam_ref_pose layout");

namespace octoslam_ref {

/// Stores `msg` as this thread's last error (never throws).
void set_last_error(const char* msg) noexcept;

/// Runs `body` (returning a status) and turns any C++ exception into STATUS_EXCEPTION.
template <typename F>
octoslam_ref_status guarded(F&& body) noexcept {
  try {
    return body();
  } catch (const std::exception& e) {
    set_last_error(e.what());
  } catch (...) {
    set_last_error("unknown C++ exception");
  }
  return OCTOSLAM_REF_STATUS_EXCEPTION;
}

/// True when every pointer is non-NULL.
inline bool non_null(std::initializer_list<const void*> ptrs) {
  for (const void* p : ptrs) {
    if (p == nullptr) return false;
  }
  return true;
}

/// Status for a bool result of OctoMap.
inline octoslam_ref_status from_bool(bool ok) {
  return ok ? OCTOSLAM_REF_STATUS_OK : OCTOSLAM_REF_STATUS_FALSE;
}

inline octomap::OcTreeKey to_key(const uint16_t k[3]) { return octomap::OcTreeKey(k[0], k[1], k[2]); }

inline octomap::point3d to_point(const float p[3]) { return octomap::point3d(p[0], p[1], p[2]); }

inline void from_point(const octomap::point3d& p, float out[3]) {
  out[0] = p.x();
  out[1] = p.y();
  out[2] = p.z();
}

inline octomath::Quaternion to_quat(const float q[4]) { return octomath::Quaternion(q[0], q[1], q[2], q[3]); }

inline void from_quat(const octomath::Quaternion& q, float out[4]) {
  out[0] = q.u();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

inline octomap::pose6d to_pose(const octoslam_ref_pose& p) {
  return octomap::pose6d(to_point(p.t), to_quat(p.q));
}

inline octoslam_ref_pose from_pose(const octomap::pose6d& p) {
  octoslam_ref_pose out;
  from_point(p.trans(), out.t);
  from_quat(p.rot(), out.q);
  return out;
}

/// Copies a borrowed C cloud into an octomap::Pointcloud.
inline octomap::Pointcloud to_cloud(const octoslam_ref_cloud& c) {
  octomap::Pointcloud pc;
  pc.reserve(c.len);
  for (size_t i = 0; i < c.len; ++i) pc.push_back(c.xyz[3 * i], c.xyz[3 * i + 1], c.xyz[3 * i + 2]);
  return pc;
}

/// Hands a string's characters to `sink` (if any).
inline void emit_string(octoslam_ref_sink sink, void* ctx, const std::string& s) {
  if (sink != nullptr) sink(ctx, s.data(), s.size());
}

/// Hands a vector's elements to `sink` in one call.
template <typename T>
void emit_vector(octoslam_ref_sink sink, void* ctx, const std::vector<T>& v) {
  sink(ctx, v.data(), v.size());
}

}  // namespace octoslam_ref

#endif  // OCTOSLAM_OCTOMAP_REF_INTERNAL_HPP
