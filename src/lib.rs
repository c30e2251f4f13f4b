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
//! - [`sdf`]: signed-distance maps (2D grid, sparse 3D volume), their registration and files.
//! - [`config`]: the one configuration tree ([`config::SlamConfig`]), TOML load/save.
//! - [`slam`]: the pipeline: one scan in, one 6-DoF pose out ([`slam::Slam`]).
//! - [`sync`]: IMU, altitude and odometry readings matched to scan stamps, offline and online
//!   ([`sync::SensorSync`]).
//! - [`error`]: the crate's error type.
//! - [`ffi`]: the C ABI behind `include/octoslam.h` (handles, status codes, panic boundary).
//! - `bridge` (feature `cxx`): the cxx bridge behind the C++ facade `include/octoslam.hpp`.
//!
//! The simulator, bag / CARMEN / TUM io, evaluation, plots and the `octoslam` command-line
//! program are the workspace member `octoslam-tools` (`tools/`); the library needs none of them.
#![deny(missing_docs)]
#![deny(unsafe_op_in_unsafe_fn)]

/// The cxx bridge behind the C++ facade `include/octoslam.hpp` (feature `cxx`).
#[cfg(feature = "cxx")]
pub mod bridge;
pub mod config;
pub mod error;
pub mod ffi;
pub mod grid2d;
pub mod matching;
pub mod math;
pub mod octree;
pub mod scan;
pub mod sdf;
pub mod slam;
pub mod sync;

pub use error::{Error, Result};
