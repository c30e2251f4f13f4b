//! Generates Rust declarations from the committed C header with bindgen (libclang).

use std::path::PathBuf;

fn main() {
    let header = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../include/octoslam.h");
    println!("cargo:rerun-if-changed={}", header.display());
    let bindings = bindgen::Builder::default()
        .header(header.to_string_lossy())
        .allowlist_item("(octoslam|OCTOSLAM)_.*")
        .prepend_enum_name(false)
        .layout_tests(true)
        .generate()
        .expect("bindgen could not parse include/octoslam.h (is libclang-dev installed?)");
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR")).join("octoslam_sys.rs");
    bindings.write_to_file(out).expect("write the bindings");
}
