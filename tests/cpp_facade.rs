//! The C++ facade (`include/octoslam.hpp`, feature `cxx`): builds the C++ test programs in
//! `tests/cpp/` against the staticlib that this `cargo test --features cxx` built, and runs
//! them (`scripts/build-cpp-tests --run`). Needs g++, pkg-config, Eigen 3 and liboctomap-dev;
//! libpcl-dev for `facade_pcl` (skipped without it).
#![cfg(feature = "cxx")]

use std::path::PathBuf;
use std::process::Command;

/// `target/<profile>/`: the directory of this test binary's `deps/`, where cargo put
/// `liboctoslam.a` (the library target is built with every crate type it declares).
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test binary path");
    let deps = exe.parent().expect("deps/");
    deps.parent().expect("target/<profile>/").to_path_buf()
}

#[test]
fn cpp_facade_tests_build_and_pass() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let lib_dir = profile_dir();
    assert!(
        lib_dir.join("liboctoslam.a").is_file(),
        "no liboctoslam.a in {}",
        lib_dir.display()
    );
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cpp-tests");
    let status = Command::new(root.join("scripts/build-cpp-tests"))
        .arg("--run")
        .arg("--lib")
        .arg(&lib_dir)
        .arg("--out")
        .arg(&out)
        .status()
        .expect("scripts/build-cpp-tests starts");
    assert!(status.success(), "scripts/build-cpp-tests --run: {status}");
}
