//! Fuzz target `ot`: `octoslam_tools::fuzzing::ot` on every input.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| octoslam_tools::fuzzing::ot(data));
