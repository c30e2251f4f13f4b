//! Fuzz target `config`: `octoslam_tools::fuzzing::config` on every input.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| octoslam_tools::fuzzing::config(data));
