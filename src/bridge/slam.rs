//! `octoslam::Slam` over [`Slam`]: [`RsSlam`] and [`slam_new`]; the sensor structs of the
//! facade become [`LaserScan`], [`Attitude`], [`Altitude`] and [`MotionPrior`] here, and each
//! estimate leaves as the C ABI's [`octoslam_estimate`] (one conversion for both interfaces).

use super::config::to_slam_config;
use super::ffi::{AltitudeIn, AttitudeIn, ConfigFields, Pose2, PriorIn, ScanHeader};
use super::map_reader::RsMapReader;
use super::octree::{encode, path_of};
use super::status::{guard, guard_change, guard_read, BridgeResult};
use crate::ffi::failure::Guarded;
use crate::ffi::octoslam_estimate;
use crate::scan::{Altitude, AltitudeKind, Attitude, LaserScan, MotionPrior, PlanarPose};
use crate::slam::Slam;
use crate::Result;

#[path = "slam_sdf.rs"]
mod sdf;

/// A pipeline owned by a C++ `octoslam::Slam`.
#[derive(Debug)]
pub struct RsSlam {
    slam: Guarded<Slam>,
}

/// `Slam(config)`.
pub fn slam_new(config: &ConfigFields) -> BridgeResult<Box<RsSlam>> {
    guard(|| {
        let slam = Slam::new(to_slam_config(config)?)?;
        Ok(Box::new(RsSlam {
            slam: Guarded::new(slam),
        }))
    })
}

fn scan_of(h: &ScanHeader, ranges: &[f32]) -> LaserScan {
    LaserScan {
        stamp: h.stamp,
        angle_min: h.angle_min,
        angle_increment: h.angle_increment,
        range_min: h.range_min,
        range_max: h.range_max,
        ranges: ranges.to_vec(),
        intensities: Vec::new(),
    }
}

fn inputs_of(
    a: &AttitudeIn,
    h: &AltitudeIn,
    p: &PriorIn,
) -> (Attitude, Altitude, Option<MotionPrior>) {
    let attitude = Attitude {
        stamp: a.stamp,
        roll: a.roll,
        pitch: a.pitch,
        ..Attitude::default()
    };
    let kind = if h.downward_range {
        AltitudeKind::DownwardRange
    } else {
        AltitudeKind::Z
    };
    let altitude = Altitude {
        stamp: h.stamp,
        value: h.value,
        kind,
    };
    let prior = p.present.then_some(if p.yaw_rate_kind {
        MotionPrior::YawRate(p.yaw_rate)
    } else {
        MotionPrior::OdometryIncrement {
            dx: p.dx,
            dy: p.dy,
            dyaw: p.dyaw,
        }
    });
    (attitude, altitude, prior)
}

fn pose2(p: &PlanarPose) -> Pose2 {
    Pose2 {
        x: p.x,
        y: p.y,
        yaw: p.yaw,
    }
}

impl RsSlam {
    fn read<T>(&self, body: impl FnOnce(&Slam) -> Result<T>) -> BridgeResult<T> {
        guard_read(&self.slam, body)
    }

    fn change<T>(&mut self, body: impl FnOnce(&mut Slam) -> Result<T>) -> BridgeResult<T> {
        guard_change(&mut self.slam, body)
    }

    /// `Slam::process`: one scan; on an error the pose and the map are unchanged.
    pub fn process(
        &mut self,
        header: &ScanHeader,
        ranges: &[f32],
        attitude: &AttitudeIn,
        altitude: &AltitudeIn,
        prior: &PriorIn,
    ) -> BridgeResult<octoslam_estimate> {
        self.change(|s| {
            let scan = scan_of(header, ranges);
            let (attitude, altitude, prior) = inputs_of(attitude, altitude, prior);
            let estimate = s.process(&scan, &attitude, &altitude, prior)?;
            Ok(octoslam_estimate::from(&estimate))
        })
    }

    /// The current (x, y, yaw).
    pub fn pose(&self) -> BridgeResult<Pose2> {
        self.read(|s| Ok(pose2(&s.pose())))
    }

    /// `Slam::set_initial_pose`.
    pub fn set_initial_pose(&mut self, p: &Pose2) -> BridgeResult<()> {
        self.change(|s| s.set_initial_pose(PlanarPose::new(p.x, p.y, p.yaw)))
    }

    /// `Slam::reset`.
    pub fn reset(&mut self) -> BridgeResult<()> {
        self.change(|s| s.reset())
    }

    /// `Slam::save_map` (format by extension).
    pub fn save_map(&self, path: &[u8]) -> BridgeResult<()> {
        self.read(|s| s.save_map(path_of(path)?))
    }

    /// `Slam::load_map` (format by extension).
    pub fn load_map(&mut self, path: &[u8]) -> BridgeResult<()> {
        self.change(|s| s.load_map(path_of(path)?))
    }

    /// The octree as `.bt` (0, `writeBinary` on a copy) or `.ot` (1) bytes.
    pub fn map_bytes(&self, format: u8) -> BridgeResult<Vec<u8>> {
        self.read(|s| encode(&*s.map_handle().read()?, format))
    }

    /// A reader on the live map.
    pub fn map_reader(&self) -> BridgeResult<Box<RsMapReader>> {
        self.read(|s| Ok(RsMapReader::boxed(s.map_handle())))
    }
}
