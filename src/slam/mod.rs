//! The pipeline: one scan in, one 6-DoF pose out (the OctoSLAM paper; docs/design.md §1–§14,
//! the loop: §1).
//!
//! Entry points: [`Slam::new`], [`Slam::process`] → [`Estimate`] (with [`Diagnostics`]),
//! [`Slam::map_handle`] ([`MapHandle`], for a publisher thread), [`Slam::save_map`] /
//! [`Slam::load_map`] / [`Slam::load_map_bytes`], [`Slam::reset`], [`Slam::set_initial_pose`], [`Slam::pose`];
//! the signed-distance map (`map.kind = "sdf"`): [`Slam::sdf_map`], [`Slam::save_sdf_map`] /
//! [`Slam::load_sdf_map`], [`Slam::save_sdf_surface_bt`].
//!
//! ```
//! use octoslam::config::SlamConfig;
//! use octoslam::scan::{Altitude, AltitudeKind, Attitude, LaserScan};
//! use octoslam::slam::Slam;
//!
//! let mut slam = Slam::new(SlamConfig::default())?;
//! let scan = LaserScan {
//!     stamp: 0.1,
//!     angle_min: -1.0,
//!     angle_increment: 0.01,
//!     range_min: 0.1,
//!     range_max: 10.0,
//!     ranges: vec![2.0; 200],
//!     ..Default::default()
//! };
//! let altitude = Altitude { stamp: 0.1, value: 1.2, kind: AltitudeKind::DownwardRange };
//! let estimate = slam.process(&scan, &Attitude::default(), &altitude, None)?;
//! assert!(estimate.diagnostics.mapped);
//! let bytes = slam.map_handle().bytes_bt()?; // what a publisher thread sends
//! # let _ = bytes;
//! # Ok::<(), octoslam::Error>(())
//! ```

mod estimate;
mod evidence;
mod floor;
mod known_pose;
mod localization;
mod maps;
pub mod motion;
#[cfg(test)]
pub(crate) use maps::test_hooks as maps_test_hooks;
mod projection;
mod sdf_access;
mod sdf_maps;
mod sensors;

pub use estimate::{Diagnostics, Estimate, StageTimes};
pub use maps::MapHandle;
pub use projection::{PreparedScan, StabilizedBeams};
pub use sdf_access::SdfMapRef;

use crate::config::{MapConfig, MapKind, MapMode, MappingPolicy, SlamConfig};
use crate::grid2d::GridPyramid;
use crate::matching::{MatchResult, PredictionSource};
use crate::math::{wrap_angle, Iso3};
use crate::scan::{
    filter_scan, Altitude, AltitudeKind, Attitude, LaserScan, MotionPrior, PlanarPose,
};
use crate::{Error, Result};
use estimate::Stopwatch;
use floor::FloorTrack;
use localization::LocalizationStart;
use maps::Maps;
use motion::{displaced, tilt_acceleration, Kinematics};
use std::path::Path;

/// The tracked state between scans.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Track {
    pose: PlanarPose,
    stamp: Option<f64>,
    last_mapped: Option<MappedAt>,
    scans_mapped: usize,
    /// Estimated (ẋ, ẏ) in the map frame (m/s) and the last acceleration (motion model).
    kinematics: Kinematics,
    /// Floor steps under the downward range sensor.
    floor: FloorTrack,
}

/// Where the last inserted scan was taken: planar pose, height (m), roll and pitch (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
struct MappedAt {
    pose: PlanarPose,
    z: f64,
    roll: f64,
    pitch: f64,
}

/// OctoSLAM: registers each scan against the map (3D octree, or the 2D baseline grid) and
/// inserts it (constant or threshold mapping).
#[derive(Debug)]
pub struct Slam {
    config: SlamConfig,
    base_from_laser: Iso3,
    maps: Maps,
    track: Track,
    /// The search that starts tracking in a loaded prior map (docs/design.md §19).
    start: LocalizationStart,
}

impl Slam {
    /// A pipeline with empty maps at the configured initial pose.
    ///
    /// # Errors
    /// [`Error::Config`] if `config` does not validate.
    pub fn new(config: SlamConfig) -> Result<Self> {
        config.validate()?;
        Ok(Self {
            base_from_laser: config.base_from_laser(),
            maps: Maps::new(&config)?,
            track: Track {
                pose: config.initial_pose,
                ..Track::default()
            },
            start: LocalizationStart::default(),
            config,
        })
    }

    /// One step of the paper's loop: filter, project with roll, pitch and z, predict, register,
    /// map. `prior` (odometry increment or yaw rate) moves the start of the match; without one
    /// the match starts from the last pose, as hector's does (`attitude.yaw_rate` is not used
    /// unless passed as a prior). Stamps may repeat but not go back.
    ///
    /// # Errors
    /// [`Error::Rejected`] for a stamp going backwards, a non-finite attitude, altitude or prior,
    /// a prior, altitude or pose beyond `[bounds]` ([`crate::config::BoundsConfig`]), a bad scan
    /// header, or a scan without usable beams; the grid's errors when a mapped scan leaves its
    /// maximum size; the octree's [`Error::OverBudget`] / [`Error::Poisoned`]. On every error
    /// the pose and the maps are unchanged.
    pub fn process(
        &mut self,
        scan: &LaserScan,
        attitude: &Attitude,
        altitude: &Altitude,
        prior: Option<MotionPrior>,
    ) -> Result<Estimate> {
        // Nothing changes before `commit`: on an error the pose and the maps stay as they were.
        let last_stamp = self.track.stamp;
        sensors::check_inputs(scan.stamp, last_stamp, attitude, altitude, prior.as_ref())?;
        let bounds = &self.config.bounds;
        bounds.check_prior(prior.as_ref())?;
        bounds.check_altitude("altitude reading", altitude.value)?;
        let mut clock = Stopwatch::start();
        // Endpoints dᵢ = (rᵢ cos αᵢ, rᵢ sin αᵢ, 0), turned by roll φ and pitch θ from the IMU,
        // d'ᵢ = Ry(θ)·Rx(φ)·dᵢ, at height z from the altitude sensor, so that T ⊗ dᵢ =
        // (x + cos ψ·dxᵢ − sin ψ·dyᵢ, y + sin ψ·dxᵢ + cos ψ·dyᵢ, z + dzᵢ) (docs/design.md §3,
        // eqs. (2)–(4)).
        let (prepared, floor) = self.prepare(scan, attitude, altitude)?;
        let filter = clock.lap();
        // Start from T_{t−1}, moved by the prior: the match estimates ΔT = T_t − T_{t−1}.
        let dt = last_stamp.map_or(0.0, |last| scan.stamp - last);
        let mut predicted = sensors::predict(&self.track.pose, prior.as_ref(), dt);
        let odometry = matches!(prior, Some(MotionPrior::OdometryIncrement { .. }));
        let acceleration = self.acceleration(attitude, predicted.yaw);
        let velocity_model = self.config.matcher.constant_velocity && !odometry;
        if velocity_model {
            let horizon = self.config.matcher.constant_velocity_horizon;
            let moved = self
                .track
                .kinematics
                .predict(acceleration, motion::extrapolated(dt, horizon));
            predicted = displaced(&predicted, moved);
        }
        // The pull towards the prediction weighs each source by how good it is (eq. (51)).
        let gyro = matches!(prior, Some(MotionPrior::YawRate(_)));
        let tilt_model = velocity_model && self.config.matcher.tilt_acceleration;
        let matcher = self.config.matcher.for_prediction(PredictionSource {
            yaw_from_gyro: gyro,
            tilt_model,
            unaided: prior.is_none(),
        });
        // After a map load or a pose set in a prior map: the localization start (eq. (54)).
        let matcher = self.start.matcher(matcher, &self.config.localization);
        bounds.check_pose("predicted", predicted.x, predicted.y, predicted.yaw)?;
        // Gauss–Newton, coarse to fine: ΔT = H⁻¹ Σ [∇M(T⊗dᵢ) ∂(T⊗dᵢ)/∂T]ᵀ [1 − M(T⊗dᵢ)],
        // H = Σ [∇M ∂(T⊗dᵢ)/∂T]ᵀ [∇M ∂(T⊗dᵢ)/∂T], ∇M interpolated bilinearly (docs/design.md
        // §6.2, eq. (18); ∇M: §5.1, eqs. (11)–(12)).
        let mut matched = self
            .maps
            .register(&prepared.matched(), &predicted, &matcher)?;
        let matching = clock.lap();
        let m = &matched.pose;
        bounds.check_pose("matched", m.x, m.y, m.yaw)?;
        // A match that puts its endpoints in free space is rejected: keep the prediction and
        // do not map the scan (docs/design.md §8.5).
        let rejected = self.rejects(&matched);
        if rejected {
            matched.pose = predicted;
        }
        // Constant mapping inserts every scan, threshold mapping only after enough motion
        // (docs/design.md §11, eq. (31)).
        let here = MappedAt {
            pose: matched.pose,
            z: prepared.z,
            roll: attitude.roll,
            pitch: attitude.pitch,
        };
        let mapped = !rejected && self.wants_map(&here);
        if mapped {
            self.insert_mapped(&prepared, &here)?;
        }
        let times = StageTimes {
            filter,
            matching,
            mapping: clock.lap(),
        };
        self.commit(
            scan.stamp,
            &matched,
            mapped.then_some(here),
            (floor, acceleration),
        );
        Ok(Estimate {
            stamp: scan.stamp,
            map_from_base: matched.pose.map_from_base(prepared.z, attitude),
            pose: matched.pose,
            covariance: matched.covariance,
            diagnostics: Diagnostics::new(&prepared, matched, (mapped, rejected), times),
        })
    }

    /// Filters the beams and projects them with roll, pitch and z (a downward range through
    /// the floor-step track, which is returned for [`Slam::commit`]).
    ///
    /// # Errors
    /// [`Error::Rejected`] for a bad scan header or altitude, or no endpoint to match.
    fn prepare(
        &self,
        scan: &LaserScan,
        attitude: &Attitude,
        altitude: &Altitude,
    ) -> Result<(PreparedScan, FloorTrack)> {
        let beams = filter_scan(scan, &self.config.filter)?;
        let h = sensors::base_height(altitude, attitude, self.config.frames.altitude_offset)?;
        let (z, floor) = match altitude.kind {
            AltitudeKind::DownwardRange => {
                self.track
                    .floor
                    .height(scan.stamp, h, &self.config.altitude)
            }
            AltitudeKind::Z => (h, self.track.floor),
        };
        self.config.bounds.check_altitude("base height z", z)?;
        let filter = &self.config.filter;
        let below = (altitude.kind == AltitudeKind::DownwardRange).then_some(-h);
        let prepared = PreparedScan {
            beams: StabilizedBeams::new(&beams, attitude, &self.base_from_laser, filter, below),
            z,
            skipped: beams.skipped,
            mode: self.config.map.mode,
        };
        if prepared.matched().points_in_stabilized.is_empty() {
            return Err(Error::Rejected(format!(
                "scan at {} s has no usable beams (none returned, or all outside the 2D z band or floor hits)",
                scan.stamp
            )));
        }
        Ok((prepared, floor))
    }

    /// Inserts the prepared scan at `here`, adding the share of the sensor model's log-odds
    /// that its motion since the last mapped scan gives (evidence by novelty, eq. (57)).
    fn insert_mapped(&mut self, prepared: &PreparedScan, here: &MappedAt) -> Result<()> {
        let last = self.track.last_mapped.as_ref();
        let beams = &prepared.beams;
        let fraction = evidence::evidence_fraction(here, last, &beams.points, &self.config.map);
        self.maps
            .insert(beams, &here.pose, prepared.z, &self.config, fraction)
    }

    /// The motion model's horizontal acceleration at this scan (docs/design.md §8.1, eq. (47)):
    /// from the tilt with [`crate::matching::MatcherConfig::tilt_acceleration`], else 0.
    fn acceleration(&self, attitude: &Attitude, yaw: f64) -> (f64, f64) {
        if self.config.matcher.tilt_acceleration {
            tilt_acceleration(attitude, yaw)
        } else {
            (0.0, 0.0)
        }
    }

    /// Whether the match is rejected by [`crate::matching::MatcherConfig::reject_below_fraction`].
    fn rejects(&self, matched: &MatchResult) -> bool {
        let m = &self.config.matcher;
        m.reject_below_fraction > 0.0
            && matched
                .fit
                .is_poor(m.reject_below_fraction, m.quality_min_known)
    }

    /// Constant: always. Threshold: on the first scan, then after moving more than
    /// `map_update_distance_thresh` or turning more than `map_update_angle_thresh`, and in mode
    /// "3d" after a height or roll/pitch change beyond `map_update_height_thresh` /
    /// `map_update_tilt_thresh` (when set). Off: never.
    fn wants_map(&self, here: &MappedAt) -> bool {
        let map = &self.config.map;
        match (map.effective_mapping(), self.track.last_mapped) {
            (MappingPolicy::Off, _) => false,
            (MappingPolicy::Constant | MappingPolicy::Auto, _) | (_, None) => true,
            (MappingPolicy::Threshold, Some(last)) => {
                let (pose, at) = (&here.pose, &last.pose);
                let moved = (pose.x - at.x).hypot(pose.y - at.y);
                let turned = wrap_angle(pose.yaw - at.yaw).abs();
                let planar =
                    moved > map.map_update_distance_thresh || turned > map.map_update_angle_thresh;
                planar || (map.mode == MapMode::ThreeD && moved_in_3d(here, &last, map))
            }
        }
    }

    fn commit(
        &mut self,
        stamp: f64,
        matched: &MatchResult,
        mapped: Option<MappedAt>,
        (floor, acceleration): (FloorTrack, (f64, f64)),
    ) {
        self.track.floor = floor;
        let dt = self.track.stamp.map_or(0.0, |last| stamp - last);
        if dt > 0.0 && self.track.stamp.is_some() {
            let last = self.track.pose;
            let moved = (matched.pose.x - last.x, matched.pose.y - last.y);
            let gain = motion::velocity_gain(dt, self.config.matcher.velocity_time_constant);
            self.track.kinematics = self.track.kinematics.update(moved, acceleration, dt, gain);
        }
        self.track.pose = matched.pose;
        self.track.stamp = Some(stamp);
        self.start.registered();
        if mapped.is_some() {
            self.track.last_mapped = mapped;
            self.track.scans_mapped += 1;
        }
    }

    /// The current T = (x, y, ψ) (m, m, rad): the last registered pose, or the initial one.
    pub fn pose(&self) -> PlanarPose {
        self.track.pose
    }

    /// Sets T for the next match; the maps and the mapping policy's reference stay. With a
    /// prior map loaded ([`Slam::load_map`]) the next scan starts with the localization
    /// search around `pose` (`[localization]`, docs/design.md §19).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for a non-finite pose; nothing changes then.
    pub fn set_initial_pose(&mut self, pose: PlanarPose) -> Result<()> {
        if ![pose.x, pose.y, pose.yaw].iter().all(|v| v.is_finite()) {
            return Err(Error::invalid(format!("initial pose {pose:?}")));
        }
        self.track.pose = pose;
        self.track.kinematics = Kinematics::default();
        self.start.pose_set();
        Ok(())
    }

    /// Whether a prior map was loaded into the registration target ([`Slam::load_map`] in mode
    /// "3d" with the occupancy map; [`Slam::reset`] forgets it).
    pub fn has_prior_map(&self) -> bool {
        self.start.has_prior_map()
    }

    /// Whether the next registered scan runs the localization search (docs/design.md §19).
    pub fn localization_pending(&self) -> bool {
        self.start.is_pending()
    }

    /// Arms the localization start after a load into the registration target: the octree is
    /// it in mode "3d" with the occupancy map; in mode "2d" (the grid) and with the
    /// signed-distance map it is only the recorded 3D map.
    fn map_loaded(&mut self) {
        let map = &self.config.map;
        if map.mode == MapMode::ThreeD && map.kind == MapKind::Occupancy {
            self.start.map_loaded();
        }
    }

    /// Empties the maps and returns to the configured initial pose, forgetting the last stamp.
    ///
    /// # Errors
    /// Never for a validated configuration (map construction errors are passed on).
    pub fn reset(&mut self) -> Result<()> {
        self.maps.reset(&self.config)?;
        self.track = Track {
            pose: self.config.initial_pose,
            ..Track::default()
        };
        self.start.cleared();
        Ok(())
    }

    /// The configuration in use.
    pub fn config(&self) -> &SlamConfig {
        &self.config
    }

    /// Scans inserted into the map so far.
    pub fn scans_mapped(&self) -> usize {
        self.track.scans_mapped
    }

    /// A handle on the octree for other threads (see [`MapHandle`] for the locking rules).
    pub fn map_handle(&self) -> MapHandle {
        self.maps.handle().clone()
    }

    /// The octree as `.bt` bytes, as it is (OctoMap `writeBinaryConst`).
    ///
    /// # Errors
    /// [`Error::Poisoned`] after a panic during an insertion.
    pub fn map_bytes_bt(&self) -> Result<Vec<u8>> {
        self.maps.handle().bytes_bt()
    }

    /// The 2D grid pyramid (mode "2d" only).
    pub fn grid(&self) -> Option<&GridPyramid> {
        self.maps.grid()
    }

    /// Writes the octree to a `.bt` (OctoMap `writeBinary`, on a copy) or `.ot` file.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for another extension, [`Error::Io`] if writing fails.
    pub fn save_map(&self, path: impl AsRef<Path>) -> Result<()> {
        self.maps.save(path.as_ref())
    }

    /// Replaces the octree by a `.bt` / `.ot` file of the configured resolution (the pose and
    /// the 2D grid stay as they are), e.g. a prior map to localize in (`[map] mapping =
    /// "off"` keeps it unchanged; "constant" / "threshold" map on top of it). In mode "3d" with
    /// the occupancy map the octree is the registration target and the next scan starts with
    /// the localization search ([`Slam::set_initial_pose`], docs/design.md §19); in mode "2d"
    /// the grid is the target and a loaded octree is only the recorded 3D map.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for another extension or resolution, [`Error::Io`],
    /// [`Error::Format`] for a malformed file, [`Error::OverBudget`] for a file or tree larger
    /// than `[map] max_memory_bytes`; the map is unchanged then.
    pub fn load_map(&mut self, path: impl AsRef<Path>) -> Result<()> {
        self.maps.load(path.as_ref())?;
        self.map_loaded();
        Ok(())
    }

    /// [`Slam::load_map`] from the bytes of a `.bt` or `.ot` file, the format told by its
    /// header line (no temporary file, e.g. for the C ABI).
    ///
    /// # Errors
    /// [`Error::Format`] for bytes that are neither or are malformed, [`Error::InvalidArgument`]
    /// for another resolution, [`Error::OverBudget`] beyond `[map] max_memory_bytes`; the map
    /// is unchanged then.
    pub fn load_map_bytes(&mut self, data: &[u8]) -> Result<()> {
        self.maps.load_map_bytes(data)?;
        self.map_loaded();
        Ok(())
    }
}

/// The 3D part of the threshold rule: height or roll/pitch changed beyond its (set) threshold.
fn moved_in_3d(here: &MappedAt, last: &MappedAt, map: &MapConfig) -> bool {
    let beyond = |change: f64, thresh: f64| thresh > 0.0 && change.abs() > thresh;
    beyond(here.z - last.z, map.map_update_height_thresh)
        || beyond(
            wrap_angle(here.roll - last.roll),
            map.map_update_tilt_thresh,
        )
        || beyond(
            wrap_angle(here.pitch - last.pitch),
            map.map_update_tilt_thresh,
        )
}

#[cfg(test)]
mod localization_tests;
#[cfg(test)]
mod quality_tests;
#[cfg(test)]
mod tests;
