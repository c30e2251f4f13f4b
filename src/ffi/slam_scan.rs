//! One step of the pipeline from C: [`octoslam_slam_process`] takes an [`octoslam_slam_input`]
//! (an [`octoslam_laser_scan`], an [`octoslam_attitude`], an [`octoslam_altitude`] and an
//! optional [`octoslam_motion_prior`]) and writes an [`octoslam_estimate`] (in
//! `slam_estimate`).

use std::ffi::c_float;

use super::boundary::{arg_ref, arg_slice, status_boundary, Failure, FfiResult, Out};
use super::slam::{octoslam_slam, slam_update};
use super::slam_estimate::octoslam_estimate;
use super::status::octoslam_status;
use crate::scan::{Altitude, AltitudeKind, Attitude, LaserScan, MotionPrior};

/// A planar laser scan in the laser frame, as `sensor_msgs/LaserScan` carries it: beam `i`
/// points at `angle_min + i * angle_increment` (rad) and measured `ranges[i]` (m). Ranges
/// follow REP 117 (+inf = no return, -inf = too close, NaN = invalid); such beams and beams
/// outside the limits are skipped and counted, never an error.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct octoslam_laser_scan {
    /// Acquisition time of the first beam (s); must not be older than the previous scan's.
    pub stamp: f64,
    /// Angle of the first beam (rad).
    pub angle_min: f64,
    /// Angle between consecutive beams (rad).
    pub angle_increment: f64,
    /// Smallest valid range (m).
    pub range_min: f64,
    /// Largest valid range (m).
    pub range_max: f64,
    /// `count` ranges (m); may be NULL only when `count` is 0 (such a scan is rejected: it has
    /// no usable beam).
    pub ranges: *const c_float,
    /// Number of beams.
    pub count: usize,
}

/// Roll and pitch of the base frame w.r.t. gravity (rad), as an IMU estimates them.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct octoslam_attitude {
    /// Measurement time (s).
    pub stamp: f64,
    /// Rotation about the base x axis (rad).
    pub roll: f64,
    /// Rotation about the base y axis (rad).
    pub pitch: f64,
}

/// What an altitude reading measures: `OCTOSLAM_ALTITUDE_*`.
pub type octoslam_altitude_kind = u32;
/// A range (m) along the base's downward axis to flat ground: z = r·cos(roll)·cos(pitch) +
/// `altitude_offset`.
pub const OCTOSLAM_ALTITUDE_DOWNWARD_RANGE: octoslam_altitude_kind = 1;
/// The height z of the base origin in the map frame (m), taken as is.
pub const OCTOSLAM_ALTITUDE_Z: octoslam_altitude_kind = 2;

/// One altitude reading.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct octoslam_altitude {
    /// Measurement time (s).
    pub stamp: f64,
    /// The reading (m); its meaning is given by `kind`.
    pub value: f64,
    /// `OCTOSLAM_ALTITUDE_DOWNWARD_RANGE` or `OCTOSLAM_ALTITUDE_Z`.
    pub kind: octoslam_altitude_kind,
}

/// Which motion prior an [`octoslam_motion_prior`] holds: `OCTOSLAM_MOTION_PRIOR_*`.
pub type octoslam_motion_prior_kind = u32;
/// Odometry increment since the previous scan, in the previous base frame: `dx`, `dy`, `dyaw`.
pub const OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT: octoslam_motion_prior_kind = 1;
/// Yaw rate (`yaw_rate`, rad/s) integrated over the time since the previous scan.
pub const OCTOSLAM_MOTION_PRIOR_YAW_RATE: octoslam_motion_prior_kind = 2;

/// A prediction of the motion since the previous scan: it moves the start of the match.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct octoslam_motion_prior {
    /// `OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT` or `OCTOSLAM_MOTION_PRIOR_YAW_RATE`.
    pub kind: octoslam_motion_prior_kind,
    /// Odometry increment: forward motion (m).
    pub dx: f64,
    /// Odometry increment: leftward motion (m).
    pub dy: f64,
    /// Odometry increment: yaw change (rad).
    pub dyaw: f64,
    /// Yaw rate about the map z axis (rad/s).
    pub yaw_rate: f64,
}

/// Everything one step needs.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct octoslam_slam_input {
    /// The laser scan.
    pub scan: octoslam_laser_scan,
    /// Roll and pitch at the scan's time.
    pub attitude: octoslam_attitude,
    /// Height at the scan's time.
    pub altitude: octoslam_altitude,
    /// NULL (the match starts from the last pose) or a motion prior.
    pub prior: *const octoslam_motion_prior,
}

/// The scan with its ranges copied.
///
/// # Safety
/// `scan.ranges` must be NULL or point to `scan.count` readable floats.
unsafe fn laser_scan(scan: &octoslam_laser_scan) -> FfiResult<LaserScan> {
    // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
    let ranges = unsafe { arg_slice(scan.ranges, scan.count, "input->scan.ranges") }?;
    Ok(LaserScan {
        stamp: scan.stamp,
        angle_min: scan.angle_min,
        angle_increment: scan.angle_increment,
        range_min: scan.range_min,
        range_max: scan.range_max,
        ranges: ranges.to_vec(),
        intensities: Vec::new(),
    })
}

/// The reading `a` (named `name` in the error): `INVALID_ARGUMENT` for an unknown kind.
pub(crate) fn altitude_from_c(a: &octoslam_altitude, name: &str) -> FfiResult<Altitude> {
    let kind = match a.kind {
        OCTOSLAM_ALTITUDE_DOWNWARD_RANGE => AltitudeKind::DownwardRange,
        OCTOSLAM_ALTITUDE_Z => AltitudeKind::Z,
        other => {
            return Err(Failure::invalid(format!(
                "{name}.kind {other} (1 = DOWNWARD_RANGE, 2 = Z)"
            )))
        }
    };
    Ok(Altitude {
        stamp: a.stamp,
        value: a.value,
        kind,
    })
}

/// The C form of `a`.
pub(crate) fn altitude_to_c(a: &Altitude) -> octoslam_altitude {
    let kind = match a.kind {
        AltitudeKind::DownwardRange => OCTOSLAM_ALTITUDE_DOWNWARD_RANGE,
        AltitudeKind::Z => OCTOSLAM_ALTITUDE_Z,
    };
    octoslam_altitude {
        stamp: a.stamp,
        value: a.value,
        kind,
    }
}

/// # Safety
/// `p` must be NULL or point to a readable prior.
unsafe fn motion_prior(p: *const octoslam_motion_prior) -> FfiResult<Option<MotionPrior>> {
    if p.is_null() {
        return Ok(None);
    }
    // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
    let p = unsafe { arg_ref(p, "input->prior") }?;
    match p.kind {
        OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT => Ok(Some(MotionPrior::OdometryIncrement {
            dx: p.dx,
            dy: p.dy,
            dyaw: p.dyaw,
        })),
        OCTOSLAM_MOTION_PRIOR_YAW_RATE => Ok(Some(MotionPrior::YawRate(p.yaw_rate))),
        other => Err(Failure::invalid(format!(
            "input->prior->kind {other} (1 = ODOMETRY_INCREMENT, 2 = YAW_RATE)"
        ))),
    }
}

/// Registers one scan against the map and, as the mapping policy says, inserts it: filter the
/// beams, project them with roll, pitch and z, match from the last pose (moved by the prior),
/// map. Writes the pose, its covariance and the step's figures to `*out`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_REJECTED` for a stamp older than the previous
/// scan's (equal is fine), a non-finite stamp, attitude, altitude or prior, a bad scan header
/// (non-finite angles or limits), a negative downward range, or a scan without a usable beam;
/// `OCTOSLAM_STATUS_OUT_OF_BOUNDS` / `OCTOSLAM_STATUS_NON_FINITE` when a mapped scan leaves the
/// 2D grid's maximum size (mode 2d); `OCTOSLAM_STATUS_INVALID_ARGUMENT` for an unknown altitude
/// or prior kind; `OCTOSLAM_STATUS_NULL_ARGUMENT` (`slam`, `input`, `out`, or `ranges` with
/// `count` > 0); `OCTOSLAM_STATUS_POISONED`. On every failure the pose, the maps and `*out`
/// are unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `slam`: no other call may use it at the same time.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `input` NULL or a readable input whose `ranges`
/// holds `count` floats and whose `prior` is NULL or readable; `out` NULL or valid for one
/// write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_process(
    slam: *mut octoslam_slam,
    input: *const octoslam_slam_input,
    out: *mut octoslam_estimate,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
        let (out, input) = (Out::new(out, "out")?, unsafe { arg_ref(input, "input") }?);
        let (scan, alt) = (
            // SAFETY: the struct's pointers are NULL or valid per `# Safety`.
            unsafe { laser_scan(&input.scan) }?,
            altitude_from_c(&input.altitude, "input->altitude")?,
        );
        // SAFETY: the struct's pointers are NULL or valid per `# Safety`.
        let prior = unsafe { motion_prior(input.prior) }?;
        let a = &input.attitude;
        let attitude = Attitude {
            stamp: a.stamp,
            roll: a.roll,
            pitch: a.pitch,
            ..Attitude::default()
        };
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let estimate =
            unsafe { slam_update(slam, |s| Ok(s.process(&scan, &attitude, &alt, prior)?)) }?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(octoslam_estimate::from(&estimate)) };
        Ok(())
    })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::ffi::slam::{octoslam_slam_free, octoslam_slam_new_from_toml, octoslam_slam_pose};
    use crate::ffi::slam_config::octoslam_planar_pose;
    use std::ptr::{null, null_mut};

    /// Beams per scan of [`room_ranges`]: a full turn.
    pub(crate) const BEAMS: usize = 360;

    /// Ranges from (x, y, yaw) to the walls of the box room [−2, 5] × [−3, 2.5] (m).
    pub(crate) fn room_ranges(x: f64, y: f64, yaw: f64) -> Vec<f32> {
        let (lo, hi) = ([-2.0, -3.0], [5.0, 2.5]);
        (0..BEAMS)
            .map(|i| {
                let a = yaw - std::f64::consts::PI + i as f64 * beam_step();
                let (d, p) = ([a.cos(), a.sin()], [x, y]);
                let hit = |k: usize| {
                    let wall = if d[k] > 0.0 { hi[k] } else { lo[k] };
                    // A beam along the other axis (d = 0 exactly) never reaches these walls.
                    if d[k] == 0.0 {
                        f64::INFINITY
                    } else {
                        (wall - p[k]) / d[k]
                    }
                };
                hit(0).min(hit(1)) as f32
            })
            .collect()
    }

    pub(crate) fn beam_step() -> f64 {
        2.0 * std::f64::consts::PI / BEAMS as f64
    }

    /// An input for `ranges` at `stamp`, level, 1 m up.
    pub(crate) fn input(stamp: f64, ranges: &[f32]) -> octoslam_slam_input {
        octoslam_slam_input {
            scan: octoslam_laser_scan {
                stamp,
                angle_min: -std::f64::consts::PI,
                angle_increment: beam_step(),
                range_min: 0.1,
                range_max: 20.0,
                ranges: ranges.as_ptr(),
                count: ranges.len(),
            },
            attitude: octoslam_attitude::default(),
            altitude: octoslam_altitude {
                stamp,
                value: 1.0,
                kind: OCTOSLAM_ALTITUDE_Z,
            },
            prior: null(),
        }
    }

    /// A default pipeline, as C gets it from "".
    pub(crate) fn new_slam() -> *mut octoslam_slam {
        let mut s = null_mut();
        // SAFETY: test code: live handles and valid pointers made above.
        let st = unsafe { octoslam_slam_new_from_toml(crate::ffi::boundary::EMPTY_C_STR, &mut s) };
        assert_eq!(st, octoslam_status::Ok);
        s
    }

    /// Drives `s` along x by 2 cm per scan for `n` scans; returns the last estimate.
    pub(crate) fn drive(s: *mut octoslam_slam, n: usize) -> octoslam_estimate {
        let mut e = octoslam_estimate::default();
        for k in 0..n {
            let ranges = room_ranges(0.02 * k as f64, 0.0, 0.0);
            // SAFETY: test code: live handles and valid pointers made above.
            let st = unsafe { octoslam_slam_process(s, &input(0.1 * k as f64, &ranges), &mut e) };
            assert_eq!(st, octoslam_status::Ok, "scan {k}");
        }
        e
    }

    #[test]
    fn tracks_a_vehicle_through_the_box_room() {
        let s = new_slam();
        let e = drive(s, 20);
        assert!(
            (e.pose.x - 0.38).abs() < 0.03 && e.pose.y.abs() < 0.03,
            "{:?}",
            e.pose
        );
        assert!(e.pose.yaw.abs() < 0.02 && e.mapped && e.points_used > 100);
        assert_eq!(e.map_from_base_xyz[2], 1.0);
        assert!(e.covariance.iter().all(|v| v.is_finite()));
        assert!(e.covariance[0] > 0.0 && e.covariance[4] > 0.0 && e.covariance[8] > 0.0);
        let mut p = octoslam_planar_pose::default();
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe { octoslam_slam_pose(s, &mut p) };
        assert_eq!(p, e.pose);
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe { octoslam_slam_free(s) };
    }

    #[test]
    fn rejected_scans_change_nothing() {
        let s = new_slam();
        let before = drive(s, 3);
        let mut ranges = room_ranges(0.04, 0.0, 0.0);
        let marker = octoslam_estimate {
            stamp: -7.0,
            ..Default::default()
        };
        let mut e = marker;
        // SAFETY: test code: live handles and valid pointers made above.
        let process = |inp: &octoslam_slam_input, e: &mut octoslam_estimate| unsafe {
            octoslam_slam_process(s, inp, e)
        };
        assert_eq!(
            process(&input(0.1, &ranges), &mut e),
            octoslam_status::Rejected
        );
        assert_eq!(process(&input(1.0, &[]), &mut e), octoslam_status::Rejected);
        let mut bad_kind = input(1.0, &ranges);
        bad_kind.altitude.kind = 0;
        assert_eq!(process(&bad_kind, &mut e), octoslam_status::InvalidArgument);
        let nan_prior = octoslam_motion_prior {
            kind: OCTOSLAM_MOTION_PRIOR_YAW_RATE,
            yaw_rate: f64::NAN,
            ..Default::default()
        };
        let mut with_prior = input(1.0, &ranges);
        with_prior.prior = &nan_prior;
        assert_eq!(process(&with_prior, &mut e), octoslam_status::Rejected);
        let mut null_ranges = input(1.0, &ranges);
        null_ranges.scan.ranges = null();
        assert_eq!(process(&null_ranges, &mut e), octoslam_status::NullArgument);
        assert_eq!(e, marker);
        let mut p = octoslam_planar_pose::default();
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe { octoslam_slam_pose(s, &mut p) };
        assert_eq!(p, before.pose);
        ranges[..10].fill(f32::NAN);
        assert_eq!(process(&input(1.0, &ranges), &mut e), octoslam_status::Ok);
        assert_eq!(e.beams_skipped, 10);
        assert_eq!(
            // SAFETY: test code: live handles and valid pointers made above.
            unsafe { octoslam_slam_process(s, null(), &mut e) },
            octoslam_status::NullArgument
        );
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe { octoslam_slam_free(s) };
    }
}
