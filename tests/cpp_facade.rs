//! The C++ facade (`include/octoslam.hpp`, feature `cxx`): builds the C++ test programs in
//! `tests/cpp/` against the staticlib that this `cargo test --features cxx` built, and runs
//! them (`scripts/build-cpp-tests --run`). Needs g++, pkg-config, Eigen 3 and liboctomap-dev;
//! libpcl-dev for `facade_pcl` (skipped without it).
#![cfg(feature = "cxx")]

use std::path::PathBuf;
use std::process::Command;

/// `target/<profile>/deps/`, this test binary's directory: cargo builds the library for this
/// test with every crate type it declares, so the staticlib `liboctoslam.a` of this very build
/// lies there (it is only copied up to `target/<profile>/` by a `cargo build`).
fn deps_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test binary path");
    exe.parent().expect("deps/").to_path_buf()
}

#[test]
fn cpp_facade_tests_build_and_pass() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let lib_dir = deps_dir();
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
