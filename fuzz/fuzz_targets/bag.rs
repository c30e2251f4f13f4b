//! Fuzz target `bag`: `octoslam_tools::fuzzing::bag` on every input.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| octoslam_tools::fuzzing::bag(data));
