//! The simulator (spec `slam.md` §7): worlds made of exact primitives, a manually-flown-quadrotor
//! trajectory, and the sensors of the paper's UAV — a 2D laser (Hokuyo URG-04LX or UTM-30LX), an
//! IMU (roll, pitch, yaw rate) and an ultrasonic altimeter — producing the crate's input types.
//! Everything is seeded and deterministic (ChaCha8 streams).
//!
//! Entry points: [`simulate`] with a [`SimConfig`] → [`Flight`]; [`World::by_name`];
//! [`Trajectory::generate`]; the sensor models [`SensorModel`], [`ImuModel`],
//! [`AltimeterModel`]; the primitives in [`geometry`].

mod altimeter;
mod flight;
pub mod geometry;
mod imu;
mod index;
mod laser;
mod pilot;
mod planner;
mod profile;
mod seeding;
mod trajectory;
mod wobble;
mod world;
pub mod worlds;

pub use altimeter::AltimeterModel;
pub use flight::{simulate, simulate_in, Flight, SimConfig};
pub use imu::ImuModel;
pub use laser::{LaserModel, RangeNoise, SensorModel};
pub use trajectory::{tilt_for_acceleration, Trajectory, TrajectoryConfig, VehicleState, GRAVITY};
pub use world::World;
