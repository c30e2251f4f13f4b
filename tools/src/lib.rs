//! # octoslam-tools
//!
//! Everything around the octoslam library that an embedder does not need: the simulator, the
//! data formats of recorded flights, the evaluation and the plots, used by the `octoslam`
//! command-line program (its `demo`, `sim`, `run`, `eval` and octomap-tools subcommands), the
//! examples and the integration tests.
//!
//! Modules:
//! - [`sim`]: the simulator: worlds, a quadrotor trajectory, laser/IMU/altimeter models.
//! - [`io`]: CARMEN logs, TUM trajectories, ROS 1 bags (read and write), stamp interpolation.
//! - [`eval`]: trajectory metrics (the paper's RMSE, ATE, RPE, keyframe error) and trial statistics.
//! - [`fuzzing`]: the entry points of the fuzz targets and of the corpus replay test.
//! - [`report`]: PNG plots (Fig. 2 box plots, trajectories, map slices, errors) and the Markdown summary.
#![deny(missing_docs)]

pub mod eval;
pub mod fuzzing;
pub mod io;
pub mod report;
pub mod sim;
