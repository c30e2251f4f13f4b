//! Registration on synthetic maps: known start offsets up to ±0.3 m / ±15° are recovered in a
//! box room, a corridor with a few features and a room with tilted walls, against the 2D grid
//! pyramid (the Hector baseline) and the octree (OctoSLAM, via `OctreeMap`) ([`recovery`]);
//! the covariance of a featureless corridor is large along it and small across (for the
//! octree: mapped without grazing rays, which texture its walls) ([`corridor`]); 2D and 3D
//! agree on vertical walls with roll = pitch = 0; the matcher at its defaults on the 2D grid
//! of extruded floor plans ([`planar`]); what the octree's unknown-space widening buys
//! ([`basin`]).
//!
//! The worlds are the simulator's primitives ray-cast by the simulator ([`worlds`],
//! `octoslam_tools::sim`); the maps are built from perfect scans, the matched scan is a perfect
//! scan from the truth ([`scans`]).

mod basin;
mod corridor;
mod matchers;
mod planar;
mod recovery;
mod scans;
mod worlds;
