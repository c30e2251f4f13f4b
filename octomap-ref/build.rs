//! Build script: finds Debian's liboctomap through pkg-config (`octomap`), compiles the C shim
//! in `cpp/` with the C++ compiler (C++14, -O2, asserts left on as in the Debian library) and
//! links it with `octomap`, `octomath` and the C++ standard library.
/// The shim's sources, one per concept; the header and internal header are tracked too.
const SOURCES: [&str; 5] = [
    "cpp/octomap_ref.cpp",
    "cpp/octomap_ref_ray.cpp",
    "cpp/octomap_ref_io.cpp",
    "cpp/octomap_ref_math.cpp",
    "cpp/octomap_ref_graph.cpp",
];
const HEADERS: [&str; 2] = ["cpp/octomap_ref.h", "cpp/octomap_ref_internal.hpp"];

/// Probes liboctomap, compiles the shim and prints the link lines (shim first, then the
/// libraries it needs, so `--as-needed` linkers keep them).
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let octomap = probe_octomap();
    if octomap.version != "1.9.7" {
        println!(
            "cargo:warning=liboctomap is {}, not 1.9.7: differential results may differ (e.g. BBX)",
            octomap.version
        );
    }
    let mut cc = cc::Build::new();
    cc.cpp(true)
        .std("c++14")
        .opt_level(2)
        .warnings(true)
        .cpp_link_stdlib(None)
        .include("cpp")
        .includes(&octomap.include_paths);
    for src in SOURCES {
        cc.file(src);
    }
    for path in SOURCES.iter().chain(HEADERS.iter()) {
        println!("cargo:rerun-if-changed={path}");
    }
    cc.compile("octoslam_octomap_ref");
    for dir in &octomap.link_paths {
        println!("cargo:rustc-link-search=native={}", dir.display());
    }
    for lib in &octomap.libs {
        println!("cargo:rustc-link-lib={lib}");
    }
    println!("cargo:rustc-link-lib=stdc++");
}

/// pkg-config `octomap`, without letting it print link lines before the shim's.
fn probe_octomap() -> pkg_config::Library {
    for var in [
        "PKG_CONFIG",
        "PKG_CONFIG_PATH",
        "PKG_CONFIG_LIBDIR",
        "PKG_CONFIG_SYSROOT_DIR",
    ] {
        println!("cargo:rerun-if-env-changed={var}");
    }
    match pkg_config::Config::new()
        .cargo_metadata(false)
        .probe("octomap")
    {
        Ok(lib) => lib,
        Err(e) => panic!(
            "octomap-ref needs OctoMap 1.9.7 found by pkg-config (`octomap`): \
             install it with `apt-get install -y liboctomap-dev` (and a C++ compiler). \
             pkg-config said: {e}"
        ),
    }
}
