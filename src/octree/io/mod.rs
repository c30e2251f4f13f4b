//! OctoMap's file formats: `.bt` ([`bt`]), `.ot` ([`ot`]) and their shared text [`header`];
//! the ScanGraph `.graph` ([`graph`]), `log2graph`'s text log ([`ascii_log`]) and `x y z` point
//! clouds, plain or bzip2 ([`pointcloud`]).

pub mod ascii_log;
pub mod bt;
pub mod graph;
pub mod header;
pub mod ot;
pub mod pointcloud;
