//! Fuzz target `tum`: `octoslam_tools::fuzzing::tum` on every input.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| octoslam_tools::fuzzing::tum(data));
