//! Fuzz target `abi`: `octoslam_tools::fuzzing::abi` on every input (the C ABI driven by a
//! program read from the bytes).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| octoslam_tools::fuzzing::abi(data));
