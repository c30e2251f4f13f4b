//! Fuzz target `graph`: `octoslam_tools::fuzzing::graph` on every input.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| octoslam_tools::fuzzing::graph(data));
