//! Fuzz target `sdf`: `octoslam_tools::fuzzing::sdf` on every input.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| octoslam_tools::fuzzing::sdf(data));
