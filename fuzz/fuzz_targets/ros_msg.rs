//! Fuzz target `ros_msg`: `octoslam_tools::fuzzing::ros_msg` on every input.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| octoslam_tools::fuzzing::ros_msg(data));
