//! The built-in simulated worlds (docs/design.md §15.2, paper Fig. 1), each a function returning a
//! [`World`](super::World): [`corridor`], [`tilted_wall`], [`office`], [`atrium`],
//! [`warehouse`]. All have the floor at z = 0 and a flight region at 0.5–2.5 m (or lower
//! where the ceiling is low), and are the same in every flight.

mod atrium;
mod corridor;
#[cfg(test)]
mod coverage_tests;
mod long_hall;
mod mezzanine;
mod office;
mod parts;
mod tilted_wall;
mod warehouse;

pub use atrium::atrium;
pub use corridor::corridor;
pub use long_hall::{long_hall, LEANS_DEG as LONG_HALL_LEANS_DEG};
pub use mezzanine::mezzanine;
pub use office::office;
pub use tilted_wall::{tilted_wall, LEANS_DEG as TILTED_WALL_LEANS_DEG};
pub use warehouse::warehouse;
