//! [`SensorSync`]: the online stamp matching (docs/design.md §17.2). IMU attitudes, altitude
//! readings and odometry poses arrive as separate streams, each kept in a bounded
//! [`StampBuffer`]; for a scan at stamp t it answers whether the readings that belong to t can
//! still change ([`SensorSync::settled`]) and what attitude, altitude and odometry belong to t,
//! with the rules `octoslam run` applies offline ([`super::attitude_for_scan`],
//! [`super::altitude_for_scan`], [`super::odometry_increment`]), so an online run computes the
//! same inputs as the replay of its bag.
//!
//! Entry points: [`SyncConfig`] (defaults = the ROS node's and `octoslam run`'s), [`SensorSync`]
//! ([`SensorSync::push_imu`], [`SensorSync::push_altitude`], [`SensorSync::push_odometry`],
//! [`SensorSync::settled`], [`SensorSync::attitude_at`], [`SensorSync::altitude_at`],
//! [`SensorSync::odometry_at`], [`SensorSync::odometry_increment`], [`SensorSync::clear`]).

use super::interpolate::{odometry_increment, pose_at};
use super::scan_inputs::{altitude_for_scan, attitude_for_scan};
use super::{PushResult, StampBuffer, StampedPose};
use crate::math::Iso3;
use crate::scan::{Altitude, AltitudeKind, Attitude, MotionPrior};
use crate::{Error, Result};

/// Limits of the matching. Times are in s of the readings' stamps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SyncConfig {
    /// A scan just outside a stream's span takes the nearest reading this close (≥ 0; 0.1, as
    /// `octoslam run`).
    pub nearest_tolerance_s: f64,
    /// Half-width of the IMU readings whose least-squares line gives roll and pitch at a scan
    /// (docs/design.md §13; finite, ≥ 0; 0 = interpolate the two readings around it; 0.1, as
    /// `octoslam run --attitude-window`). A scan waits for IMU readings up to its stamp + this.
    pub attitude_window_s: f64,
    /// How much newer a scan must be before an older one stops waiting for late readings
    /// (≥ 0, may be +∞; 0.1).
    pub wait_s: f64,
    /// A reading older than its stream's newest by more than this empties the stream's buffer
    /// (the clock jumped back; ≥ 0, may be +∞; 1.0).
    pub jump_back_s: f64,
    /// Readings kept per stream (at least 2; smaller values are raised to 2; 2000 ≈ 10 s of a
    /// 200 Hz IMU).
    pub capacity: usize,
    /// Whether an IMU stream is expected; without one every scan is level.
    pub use_imu: bool,
    /// Whether an altitude stream is expected; without one every scan is at z = 0.
    pub use_altitude: bool,
    /// Whether an odometry stream is expected (only [`SensorSync::settled`] looks at this).
    pub use_odometry: bool,
}

impl Default for SyncConfig {
    fn default() -> Self {
        SyncConfig {
            nearest_tolerance_s: 0.1,
            attitude_window_s: 0.1,
            wait_s: 0.1,
            jump_back_s: 1.0,
            capacity: 2000,
            use_imu: true,
            use_altitude: true,
            use_odometry: false,
        }
    }
}

impl SyncConfig {
    /// Checks the ranges documented on the fields.
    ///
    /// # Errors
    /// [`Error::Config`] naming the first field out of range.
    pub fn validate(&self) -> Result<()> {
        let checks = [
            ("nearest_tolerance_s", self.nearest_tolerance_s, true),
            ("attitude_window_s", self.attitude_window_s, false),
            ("wait_s", self.wait_s, true),
            ("jump_back_s", self.jump_back_s, true),
        ];
        for (name, value, infinite_ok) in checks {
            if !(value >= 0.0 && (infinite_ok || value.is_finite())) {
                let range = if infinite_ok {
                    "≥ 0"
                } else {
                    "finite and ≥ 0"
                };
                return Err(Error::Config(format!(
                    "sync: {name} = {value} must be {range}"
                )));
            }
        }
        Ok(())
    }
}

/// The buffered streams of one vehicle and the rules that match them to scan stamps.
#[derive(Debug, Clone)]
pub struct SensorSync {
    config: SyncConfig,
    imu: StampBuffer<Attitude>,
    altitude: StampBuffer<Altitude>,
    odometry: StampBuffer<StampedPose>,
    imu_seen: bool,
    altitude_seen: bool,
}

/// A stream is final for stamp `t` when it is not expected, has a reading at or after `t`, or
/// a scan `wait_s` newer than `t` has arrived (the reading is late or lost: stop waiting).
fn stream_settled(enabled: bool, newest: f64, t: f64, newest_scan: f64, wait_s: f64) -> bool {
    !enabled || newest >= t || newest_scan >= t + wait_s
}

impl SensorSync {
    /// Empty buffers with `config`'s limits.
    ///
    /// # Errors
    /// [`Error::Config`] when `config` does not validate ([`SyncConfig::validate`]).
    pub fn new(config: SyncConfig) -> Result<Self> {
        config.validate()?;
        let (capacity, jump) = (config.capacity, config.jump_back_s);
        Ok(SensorSync {
            config,
            imu: StampBuffer::new(capacity, jump),
            altitude: StampBuffer::new(capacity, jump),
            odometry: StampBuffer::new(capacity, jump),
            imu_seen: false,
            altitude_seen: false,
        })
    }

    /// The limits this was made with (capacity as given).
    pub fn config(&self) -> &SyncConfig {
        &self.config
    }

    /// Adds an IMU reading (roll, pitch, optional yaw and yaw rate). From the first call on,
    /// the IMU counts as present, even if this reading is dropped.
    pub fn push_imu(&mut self, reading: Attitude) -> PushResult {
        self.imu_seen = true;
        self.imu.push(reading)
    }

    /// Adds an altitude reading. From the first call on, the altitude sensor counts as present.
    pub fn push_altitude(&mut self, reading: Altitude) -> PushResult {
        self.altitude_seen = true;
        self.altitude.push(reading)
    }

    /// Adds an odometry pose (`odom_from_base` at `reading.stamp`).
    pub fn push_odometry(&mut self, reading: StampedPose) -> PushResult {
        self.odometry.push(reading)
    }

    /// Whether every expected stream is final for a scan at `t`, given the newest scan stamp
    /// seen: the IMU once it has a reading at or after `t + attitude_window_s` (the fit's whole
    /// window), the others at or after `t`; a stream stops being waited for once `newest_scan`
    /// is `wait_s` past that stamp.
    pub fn settled(&self, t: f64, newest_scan: f64) -> bool {
        let (c, w) = (&self.config, self.config.wait_s);
        let imu_t = t + c.attitude_window_s;
        stream_settled(c.use_imu, self.imu.newest(), imu_t, newest_scan, w)
            && stream_settled(c.use_altitude, self.altitude.newest(), t, newest_scan, w)
            && stream_settled(c.use_odometry, self.odometry.newest(), t, newest_scan, w)
    }

    /// The attitude at `t` ([`attitude_for_scan`] over the buffered readings). Without an IMU
    /// (`use_imu` false, or no reading pushed yet) the vehicle is level: roll = pitch = 0 at
    /// `t`, no yaw, no yaw rate, as `octoslam run` without IMU data.
    ///
    /// # Errors
    /// [`Error::Rejected`] ("no IMU reading within … s") when no reading is close enough.
    pub fn attitude_at(&self, t: f64) -> Result<Attitude> {
        if !self.config.use_imu || !self.imu_seen {
            return Ok(Attitude {
                stamp: t,
                ..Attitude::default()
            });
        }
        let (w, tol) = (
            self.config.attitude_window_s,
            self.config.nearest_tolerance_s,
        );
        attitude_for_scan(self.imu.as_slice(), t, w, tol)
            .ok_or_else(|| Error::Rejected(format!("no IMU reading within {tol} s")))
    }

    /// The altitude at `t` ([`altitude_for_scan`] over the buffered readings). Without an
    /// altitude sensor (`use_altitude` false, or no reading pushed yet): z = 0 at `t`
    /// ([`AltitudeKind::Z`]), as `octoslam run` without altitude data.
    ///
    /// # Errors
    /// [`Error::Rejected`] ("no altitude reading within … s") when no reading is close enough.
    pub fn altitude_at(&self, t: f64) -> Result<Altitude> {
        if !self.config.use_altitude || !self.altitude_seen {
            return Ok(Altitude {
                stamp: t,
                value: 0.0,
                kind: AltitudeKind::Z,
            });
        }
        let tol = self.config.nearest_tolerance_s;
        altitude_for_scan(self.altitude.as_slice(), t, tol)
            .ok_or_else(|| Error::Rejected(format!("no altitude reading within {tol} s")))
    }

    /// `odom_from_base` at `t`, interpolated ([`pose_at`]; never extrapolated: `None` outside
    /// the buffered span).
    pub fn odometry_at(&self, t: f64) -> Option<Iso3> {
        pose_at(self.odometry.as_slice(), t)
    }

    /// The odometry motion from `t_prev` to `t` in the base frame at `t_prev`
    /// ([`odometry_increment`]); `None` when either stamp is outside the buffered span.
    pub fn odometry_increment(&self, t_prev: f64, t: f64) -> Option<MotionPrior> {
        odometry_increment(self.odometry.as_slice(), t_prev, t)
    }

    /// Whether an IMU reading was ever pushed.
    pub fn imu_seen(&self) -> bool {
        self.imu_seen
    }

    /// Whether an altitude reading was ever pushed.
    pub fn altitude_seen(&self) -> bool {
        self.altitude_seen
    }

    /// Drops every buffered reading (the streams still count as present if they were).
    pub fn clear(&mut self) {
        self.imu.clear();
        self.altitude.clear();
        self.odometry.clear();
    }
}

#[cfg(test)]
#[path = "sensor_sync_tests.rs"]
mod tests;
