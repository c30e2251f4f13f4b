//! # octoslam
//!
//! OctoSLAM (Fossel et al., 2013) in Rust: a vehicle moving in 6 DoF with a 2D laser scanner, an
//! IMU (roll, pitch) and an altitude sensor is tracked in (x, y, yaw) by Gauss–Newton registration
//! against a 3D occupancy octree that is byte-for-byte OctoMap 1.9.7.
//!
//! Modules:
//! - [`math`]: the pose and vector types used everywhere.
//! - [`octree`]: the OctoMap-exact occupancy octree and its file formats.
//! - [`scan`]: sensor inputs (laser scans, attitude, altitude, motion priors).
//! - [`matching`]: Gauss–Newton scan-to-map registration on any interpolated map.
//! - [`grid2d`]: the Hector-style 2D multi-resolution grid (the paper's baseline).
//! - [`sim`]: the simulator: worlds, a quadrotor trajectory, laser/IMU/altimeter models.
//! - [`io`]: CARMEN logs, TUM trajectories, ROS 1 bags (read and write), stamp interpolation.
//! - [`config`]: the one configuration tree ([`config::SlamConfig`]), TOML load/save.
//! - [`slam`]: the pipeline: one scan in, one 6-DoF pose out ([`slam::Slam`]).
//! - [`eval`]: trajectory metrics (the paper's RMSE, ATE, RPE, keyframe error) and trial statistics.
//! - [`report`]: PNG plots (Fig. 2 box plots, trajectories, map slices, errors) and the Markdown summary.
//! - [`error`]: the crate's error type.
//! - [`ffi`]: the C ABI behind `include/octoslam.h` (handles, status codes, panic boundary).
//! - `bridge` (feature `cxx`): the cxx bridge behind the C++ facade `include/octoslam.hpp`.
#![deny(missing_docs)]

/// The cxx bridge behind the C++ facade `include/octoslam.hpp` (feature `cxx`).
#[cfg(feature = "cxx")]
pub mod bridge;
pub mod config;
pub mod error;
pub mod eval;
pub mod ffi;
pub mod grid2d;
pub mod io;
pub mod matching;
pub mod math;
pub mod octree;
/// The real C++ OctoMap 1.9.7 (liboctomap) beside our octree, for differential tests and benchmarks.
#[cfg(feature = "octomap-reference")]
pub mod reference;
pub mod report;
pub mod scan;
pub mod sim;
pub mod slam;

pub use error::{Error, Result};
