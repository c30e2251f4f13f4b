//! Fuzz target `bt`: `octoslam_tools::fuzzing::bt` on every input.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| octoslam_tools::fuzzing::bt(data));
