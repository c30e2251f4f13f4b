//! [`RefOcTree`] ray casting, scan insertion, bounding box and change detection.

use std::ffi::c_int;

use super::{c_bool, check, ffi, RefOcTree, RefPose};

/// A borrowed C view of a point slice.
fn cloud(points: &[[f32; 3]]) -> ffi::Cloud {
    ffi::Cloud {
        xyz: points.as_ptr().cast::<f32>(),
        len: points.len(),
    }
}

fn opts(max_range: f64, lazy: bool, discretize: bool) -> ffi::InsertOpts {
    ffi::InsertOpts {
        max_range,
        lazy: c_bool(lazy),
        discretize: c_bool(discretize),
    }
}

impl RefOcTree {
    /// `computeRayKeys(origin, end, ray)`: the keys from the origin cell (included) to the end
    /// cell (excluded); `None` when OctoMap returns false (an end point out of bounds).
    pub fn compute_ray_keys(&self, origin: [f32; 3], end: [f32; 3]) -> Option<Vec<[u16; 3]>> {
        // SAFETY: valid handle, two 3-float arrays, and a sink over [u16; 3] matching the shim's
        // uint16_t triples. The KeyRay reuse mutates only shim state (see RefOcTree::raw_mut).
        let (s, keys) = ffi::collect::<[u16; 3]>(|sink, ctx| unsafe {
            ffi::octoslam_ref_tree_compute_ray_keys(
                self.raw_mut(),
                origin.as_ptr(),
                end.as_ptr(),
                sink,
                ctx,
            )
        });
        check(s, "computeRayKeys").then_some(keys)
    }

    /// `castRay(origin, direction, end, ignore_unknown, max_range)` → (return value, `end`).
    ///
    /// `end` is initialised to `origin` before the call, so where OctoMap leaves it untouched
    /// (origin out of bounds, zero direction) the returned point equals `origin`.
    /// `max_range` in m; `<= 0` means unlimited.
    pub fn cast_ray(
        &self,
        origin: [f32; 3],
        direction: [f32; 3],
        ignore_unknown: bool,
        max_range: f64,
    ) -> (bool, [f32; 3]) {
        let o = ffi::CastOpts {
            ignore_unknown: c_bool(ignore_unknown),
            max_range,
        };
        let mut end = origin;
        let mut hit: c_int = 0;
        // SAFETY: valid handle, 3-float arrays, options and out-pointers.
        let s = unsafe {
            ffi::octoslam_ref_tree_cast_ray(
                self.raw(),
                origin.as_ptr(),
                direction.as_ptr(),
                &o,
                end.as_mut_ptr(),
                &mut hit,
            )
        };
        check(s, "castRay");
        (hit != 0, end)
    }

    /// `insertPointCloud(scan, origin, max_range, lazy, discretize)` (points and origin in the
    /// map frame; `max_range < 0` means unlimited).
    pub fn insert_point_cloud(
        &mut self,
        points: &[[f32; 3]],
        origin: [f32; 3],
        max_range: f64,
        lazy: bool,
        discretize: bool,
    ) {
        let (c, o) = (cloud(points), opts(max_range, lazy, discretize));
        // SAFETY: valid handle; `c` borrows `points` for the duration of the call.
        let s = unsafe {
            ffi::octoslam_ref_tree_insert_point_cloud(self.raw_mut(), &c, origin.as_ptr(), &o)
        };
        check(s, "insertPointCloud");
    }

    /// `insertPointCloudRays(scan, origin, max_range, lazy)` (OctoMap ignores `max_range`).
    pub fn insert_point_cloud_rays(
        &mut self,
        points: &[[f32; 3]],
        origin: [f32; 3],
        max_range: f64,
        lazy: bool,
    ) {
        let (c, o) = (cloud(points), opts(max_range, lazy, false));
        // SAFETY: valid handle; `c` borrows `points` for the duration of the call.
        let s = unsafe {
            ffi::octoslam_ref_tree_insert_point_cloud_rays(self.raw_mut(), &c, origin.as_ptr(), &o)
        };
        check(s, "insertPointCloudRays");
    }

    /// `insertRay(origin, end, max_range, lazy)` (`max_range <= 0` means unlimited); its return
    /// value.
    pub fn insert_ray(
        &mut self,
        origin: [f32; 3],
        end: [f32; 3],
        max_range: f64,
        lazy: bool,
    ) -> bool {
        let o = opts(max_range, lazy, false);
        // SAFETY: valid handle, two 3-float arrays and options.
        let s = unsafe {
            ffi::octoslam_ref_tree_insert_ray(self.raw_mut(), origin.as_ptr(), end.as_ptr(), &o)
        };
        check(s, "insertRay")
    }

    /// `insertPointCloud(scan, sensor_origin, frame_origin, max_range, lazy, discretize)`:
    /// `points` and `sensor_origin` are in the frame `frame_origin` places in the map
    /// (`map_from_frame` as (translation, quaternion w, x, y, z)).
    pub fn insert_point_cloud_pose(
        &mut self,
        points: &[[f32; 3]],
        sensor_origin: [f32; 3],
        frame_origin: RefPose,
        max_range: f64,
        lazy: bool,
        discretize: bool,
    ) {
        let (c, o) = (cloud(points), opts(max_range, lazy, discretize));
        let pose = ffi::Pose {
            t: frame_origin.0,
            q: frame_origin.1,
        };
        // SAFETY: valid handle; `c` borrows `points` for the duration of the call.
        let s = unsafe {
            ffi::octoslam_ref_tree_insert_point_cloud_pose(
                self.raw_mut(),
                &c,
                sensor_origin.as_ptr(),
                &pose,
                &o,
            )
        };
        check(s, "insertPointCloud(pose)");
    }

    /// `useBBXLimit(enable)`.
    pub fn use_bbx_limit(&mut self, enable: bool) {
        // SAFETY: valid handle.
        check(
            unsafe { ffi::octoslam_ref_tree_use_bbx_limit(self.raw_mut(), c_bool(enable)) },
            "useBBXLimit",
        );
    }

    /// `setBBXMin(p)` (m).
    pub fn set_bbx_min(&mut self, p: [f32; 3]) {
        // SAFETY: valid handle and a 3-float array.
        check(
            unsafe { ffi::octoslam_ref_tree_set_bbx(self.raw_mut(), 0, p.as_ptr()) },
            "setBBXMin",
        );
    }

    /// `setBBXMax(p)` (m).
    pub fn set_bbx_max(&mut self, p: [f32; 3]) {
        // SAFETY: valid handle and a 3-float array.
        check(
            unsafe { ffi::octoslam_ref_tree_set_bbx(self.raw_mut(), 1, p.as_ptr()) },
            "setBBXMax",
        );
    }

    /// `enableChangeDetection(enable)`.
    pub fn enable_change_detection(&mut self, enable: bool) {
        // SAFETY: valid handle.
        let s = unsafe {
            ffi::octoslam_ref_tree_enable_change_detection(self.raw_mut(), c_bool(enable))
        };
        check(s, "enableChangeDetection");
    }

    /// `resetChangeDetection()`.
    pub fn reset_change_detection(&mut self) {
        // SAFETY: valid handle.
        check(
            unsafe { ffi::octoslam_ref_tree_reset_change_detection(self.raw_mut()) },
            "resetChangeDetection",
        );
    }

    /// The change-detection map (`changedKeysBegin..End`) as (key, flag) pairs sorted by key
    /// (lexicographic x, y, z; OctoMap's own order is its hash order).
    pub fn changed_keys(&self) -> Vec<([u16; 3], bool)> {
        // SAFETY: valid handle and a sink over the shim's octoslam_ref_changed_key records.
        let (s, recs) = ffi::collect::<ffi::ChangedKey>(|sink, ctx| unsafe {
            ffi::octoslam_ref_tree_changed_keys(self.raw(), sink, ctx)
        });
        check(s, "changedKeys");
        let mut out: Vec<([u16; 3], bool)> =
            recs.iter().map(|r| (r.key, r.occupied != 0)).collect();
        out.sort_unstable();
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn change_detection_reports_new_leaves() {
        let mut t = RefOcTree::new(0.1);
        t.enable_change_detection(true);
        t.update_node_point([0.05, 0.05, 0.05], true, false);
        t.update_node_point([-0.05, 0.05, 0.05], false, false);
        let keys = t.changed_keys();
        assert_eq!(
            keys,
            vec![([32767, 32768, 32768], true), ([32768, 32768, 32768], true)]
        );
        t.reset_change_detection();
        assert!(t.changed_keys().is_empty());
    }

    #[test]
    fn ray_with_end_out_of_bounds_is_none() {
        let t = RefOcTree::new(0.1);
        assert_eq!(t.compute_ray_keys([0.0; 3], [1.0e5, 0.0, 0.0]), None);
        assert_eq!(t.compute_ray_keys([0.0; 3], [0.01, 0.0, 0.0]), Some(vec![]));
    }

    #[test]
    fn insert_ray_marks_the_end_occupied() {
        let mut t = RefOcTree::new(0.1);
        assert!(t.insert_ray([0.05, 0.05, 0.05], [0.55, 0.05, 0.05], -1.0, false));
        assert!(t
            .search_point([0.55, 0.05, 0.05], 0)
            .is_some_and(|v| v > 0.0));
        assert!(t
            .search_point([0.25, 0.05, 0.05], 0)
            .is_some_and(|v| v < 0.0));
    }
}
