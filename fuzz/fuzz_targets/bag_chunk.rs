//! Fuzz target `bag_chunk`: `octoslam_tools::fuzzing::bag_chunk` on every input.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| octoslam_tools::fuzzing::bag_chunk(data));
