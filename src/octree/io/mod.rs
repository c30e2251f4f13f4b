//! OctoMap's file formats: `.bt` ([`bt`]), `.ot` ([`ot`]) and their shared text [`header`].

pub mod bt;
pub mod header;
pub mod ot;
