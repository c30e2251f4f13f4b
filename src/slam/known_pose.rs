//! The pipeline's two halves on their own, for poses that come from elsewhere: matching a scan
//! from a chosen start without touching pose or map ([`Slam::match_from`]), and inserting a
//! scan at a known pose ([`Slam::map_at`]: a ground truth, or another run's trajectory).

use super::{sensors, MappedAt, Slam};
use crate::matching::MatchResult;
use crate::scan::{Altitude, Attitude, LaserScan, PlanarPose};
use crate::Result;

impl Slam {
    /// Registers `scan` against the current map, Gauss–Newton started at `start` (no prior, no
    /// constant-velocity prediction), and returns the match. Neither the pose nor the maps change.
    ///
    /// # Errors
    /// As [`Slam::process`] for the scan, attitude and altitude; the matcher's errors.
    pub fn match_from(
        &self,
        scan: &LaserScan,
        attitude: &Attitude,
        altitude: &Altitude,
        start: &PlanarPose,
    ) -> Result<MatchResult> {
        sensors::check_inputs(scan.stamp, self.track.stamp, attitude, altitude, None)?;
        let (prepared, _) = self.prepare(scan, attitude, altitude)?;
        self.maps
            .register(&prepared.matched(), start, &self.config.matcher)
    }

    /// Inserts `scan` at `pose` (whatever the mapping policy says) and makes `pose` the tracked
    /// pose, as if a match had returned it.
    ///
    /// # Errors
    /// As [`Slam::process`]; on an error the pose and the maps are unchanged.
    pub fn map_at(
        &mut self,
        scan: &LaserScan,
        attitude: &Attitude,
        altitude: &Altitude,
        pose: &PlanarPose,
    ) -> Result<()> {
        sensors::check_inputs(scan.stamp, self.track.stamp, attitude, altitude, None)?;
        self.config
            .bounds
            .check_pose("given", pose.x, pose.y, pose.yaw)?;
        let (prepared, floor) = self.prepare(scan, attitude, altitude)?;
        let here = MappedAt {
            pose: *pose,
            z: prepared.z,
            roll: attitude.roll,
            pitch: attitude.pitch,
        };
        self.insert_mapped(&prepared, &here)?;
        self.track.floor = floor;
        self.track.pose = *pose;
        self.track.stamp = Some(scan.stamp);
        self.track.kinematics = Default::default();
        self.track.last_mapped = Some(here);
        self.track.scans_mapped += 1;
        Ok(())
    }
}
