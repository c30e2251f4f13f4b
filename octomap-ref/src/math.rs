//! octomath's f32 pose and quaternion arithmetic (`Quaternion`, `Pose6D`, `Vector3::rotate_IP`),
//! for differential tests of our own pose code. Quaternions are (w, x, y, z); angles in rad.

use super::{check, ffi, RefPose};

fn to_c(p: RefPose) -> ffi::Pose {
    ffi::Pose { t: p.0, q: p.1 }
}

fn from_c(p: ffi::Pose) -> RefPose {
    (p.t, p.q)
}

/// `octomath::Quaternion(roll, pitch, yaw)` (ZYX Euler angles, rad).
pub fn quaternion_from_rpy(roll: f64, pitch: f64, yaw: f64) -> [f32; 4] {
    let (rpy, mut out) = ([roll, pitch, yaw], [0.0f32; 4]);
    // SAFETY: 3-double input and 4-float output arrays.
    check(
        unsafe { ffi::octoslam_ref_quat_from_rpy(rpy.as_ptr(), out.as_mut_ptr()) },
        "Quaternion(r,p,y)",
    );
    out
}

/// `a * b` (Hamilton product, f32, OctoMap's term order).
pub fn quat_mul(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    let mut out = [0.0f32; 4];
    // SAFETY: two 4-float inputs and a 4-float output.
    check(
        unsafe { ffi::octoslam_ref_quat_mul(a.as_ptr(), b.as_ptr(), out.as_mut_ptr()) },
        "Quaternion*",
    );
    out
}

/// `q.rotate(v)` = `q * (0, v) * conj(q)`.
pub fn quat_rotate(q: [f32; 4], v: [f32; 3]) -> [f32; 3] {
    let mut out = [0.0f32; 3];
    // SAFETY: 4-float and 3-float inputs and a 3-float output.
    check(
        unsafe { ffi::octoslam_ref_quat_rotate(q.as_ptr(), v.as_ptr(), out.as_mut_ptr()) },
        "rotate",
    );
    out
}

/// `Pose6D(t, q).transform(v)` = `q.rotate(v) + t`.
pub fn pose_transform(t: [f32; 3], q: [f32; 4], v: [f32; 3]) -> [f32; 3] {
    let (pose, mut out) = (to_c((t, q)), [0.0f32; 3]);
    // SAFETY: a pose, a 3-float input and a 3-float output.
    check(
        unsafe { ffi::octoslam_ref_pose_transform(&pose, v.as_ptr(), out.as_mut_ptr()) },
        "transform",
    );
    out
}

/// `Pose6D(t, q).inv()`.
pub fn pose_inv(t: [f32; 3], q: [f32; 4]) -> RefPose {
    let mut out = to_c((t, q));
    let pose = out;
    // SAFETY: an input pose and an output pose.
    check(
        unsafe { ffi::octoslam_ref_pose_inv(&pose, &mut out) },
        "Pose6D::inv",
    );
    from_c(out)
}

/// `a * b` (`Pose6D::operator*`).
pub fn pose_mul(a: RefPose, b: RefPose) -> RefPose {
    let (ca, cb) = (to_c(a), to_c(b));
    let mut out = ca;
    // SAFETY: two input poses and an output pose.
    check(
        unsafe { ffi::octoslam_ref_pose_mul(&ca, &cb, &mut out) },
        "Pose6D*",
    );
    from_c(out)
}

/// `Vector3(v).rotate_IP(roll, pitch, yaw)` (pitch, then yaw, then roll; f32 after each axis).
pub fn rotate_ip(v: [f32; 3], roll: f64, pitch: f64, yaw: f64) -> [f32; 3] {
    let (rpy, mut out) = ([roll, pitch, yaw], [0.0f32; 3]);
    // SAFETY: 3-float and 3-double inputs and a 3-float output.
    check(
        unsafe { ffi::octoslam_ref_rotate_ip(v.as_ptr(), rpy.as_ptr(), out.as_mut_ptr()) },
        "rotate_IP",
    );
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotate_ip_matches_octomaps_unit_test_within_its_tolerance() {
        let r = rotate_ip([1.0, 1.0, 1.0], std::f64::consts::PI, 1.0, 0.1);
        let want = [1.275_036_7_f32, -1.132_951_3, 0.301_168_68];
        for (a, b) in r.iter().zip(want) {
            assert!((a - b).abs() <= 1e-5, "{r:?}");
        }
    }

    #[test]
    fn pose_times_inverse_is_identity() {
        let q = quaternion_from_rpy(0.1, -0.2, 0.5);
        let p = ([1.0, 2.0, -0.5], q);
        let (t, r) = pose_mul(p, pose_inv(p.0, p.1));
        assert!(t.iter().all(|c| c.abs() < 1e-5), "{t:?}");
        assert!(
            (r[0] - 1.0).abs() < 1e-6 && r[1..].iter().all(|c| c.abs() < 1e-6),
            "{r:?}"
        );
        let v = pose_transform(p.0, p.1, [0.0; 3]);
        assert_eq!(v, p.0);
        assert_eq!(quat_mul([1.0, 0.0, 0.0, 0.0], q), q);
        assert_eq!(
            quat_rotate([1.0, 0.0, 0.0, 0.0], [1.0, 2.0, 3.0]),
            [1.0, 2.0, 3.0]
        );
    }
}
