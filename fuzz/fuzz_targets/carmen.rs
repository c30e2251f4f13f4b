//! Fuzz target `carmen`: `octoslam_tools::fuzzing::carmen` on every input.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| octoslam_tools::fuzzing::carmen(data));
