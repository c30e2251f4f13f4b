//! The simulator (docs/design.md §15): worlds made of exact primitives, a manually-flown-quadrotor
//! trajectory, and the sensors of the paper's UAV — a 2D laser (Hokuyo URG-04LX or UTM-30LX), an
//! IMU (roll, pitch, yaw rate) and an ultrasonic altimeter — producing the crate's input types.
//! Everything is seeded and deterministic (ChaCha8 streams).
//!
//! Entry points: [`simulate`] with a [`SimConfig`] → [`Flight`] (its beams' true endpoints:
//! [`Flight::beam_endpoints`]); [`World::by_name`] and the true surface
//! ([`World::distance_to_surface`], [`World::surface_samples`]);
//! the true surfaces as an octree, [`truth_octree`]; [`Trajectory::generate`], the pilots [`PilotStyle`]; the sensor models [`SensorModel`], [`ImuModel`],
//! [`AltimeterModel`]; the primitives in [`geometry`].
//!
//! ```
//! use octoslam_tools::sim::{simulate, SensorModel, SimConfig};
//! let config = SimConfig {
//!     world: "tilted_wall".into(),
//!     sensor: SensorModel::Urg04lx,
//!     duration_s: 1.0,
//!     ..Default::default()
//! };
//! let flight = simulate(&config).unwrap();
//! assert_eq!(flight.scans.len(), 10);
//! assert_eq!(flight.scans[0].ranges.len(), 683);
//! ```
//!
//! What is modelled and what is not:
//! - Geometry is exact (planes, boxes, cylinders); surfaces reflect every beam except for
//!   random dropouts (more at grazing incidence). No glass, multipath or mixed pixels.
//! - A scan is taken at one instant (no motion distortion during the sweep).
//! - The altimeter reads along its axis, not the nearest echo in its beam cone.
//! - IMU roll/pitch bias is a bounded sum of slow sinusoids; yaw rate is about the map z axis.
//! - The trajectory keeps `TrajectoryConfig::clearance` (0.3 m) from all geometry, certified
//!   by sphere tracing before it is returned.

mod altimeter;
mod endpoints;
mod flight;
pub mod geometry;
mod imu;
mod index;
mod laser;
mod pilot;
mod pilot_style;
mod planner;
mod profile;
mod seeding;
mod trajectory;
mod truth_map;
mod wobble;
mod world;
pub mod worlds;

pub use altimeter::AltimeterModel;
pub use flight::{simulate, simulate_in, Flight, SimConfig};
pub use imu::ImuModel;
pub use laser::{LaserModel, RangeNoise, SensorModel};
pub use pilot_style::PilotStyle;
pub use trajectory::{tilt_for_acceleration, Trajectory, TrajectoryConfig, VehicleState, GRAVITY};
pub use truth_map::truth_octree;
pub use world::World;
