//! Build script.
//!
//! Default build: does nothing (no system package needed).
//! With feature `octomap-reference`: finds Debian's liboctomap through pkg-config (`octomap`),
//! compiles the C shim in `cpp/reference/` with the C++ compiler (C++14, -O2, asserts left on as
//! in the Debian library) and links it with `octomap`, `octomath` and the C++ standard library.
//! With feature `cxx`: generates the C++ side of `src/bridge.rs` with cxx-build and compiles it
//! with the facade `cpp/facade/*.cc` (C++14, Eigen 3 found by pkg-config `eigen3`), so the
//! staticlib/cdylib holds the facade behind `include/octoslam.hpp`.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    // Shared library soname (major version) so consumers record liboctoslam.so.0, not a path.
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,liboctoslam.so.0");
    #[cfg(feature = "octomap-reference")]
    reference::build();
    #[cfg(feature = "cxx")]
    facade::build();
}

#[cfg(feature = "cxx")]
mod facade {
    use std::path::PathBuf;

    /// Every `.cc`/`.h` in `cpp/facade/`, sorted (one file per concept).
    fn facade_files() -> Vec<PathBuf> {
        let mut files: Vec<PathBuf> = std::fs::read_dir("cpp/facade")
            .expect("cpp/facade/ exists")
            .map(|e| e.expect("readable cpp/facade/ entry").path())
            .filter(|p| p.extension().is_some_and(|e| e == "cc" || e == "h"))
            .collect();
        files.sort();
        files
    }

    /// Eigen's include directories (pkg-config `eigen3`, else Debian's path).
    fn eigen_includes() -> Vec<PathBuf> {
        println!("cargo:rerun-if-env-changed=PKG_CONFIG_PATH");
        match pkg_config::Config::new()
            .cargo_metadata(false)
            .probe("eigen3")
        {
            Ok(lib) => lib.include_paths,
            Err(e) => {
                println!("cargo:warning=pkg-config eigen3: {e}; trying /usr/include/eigen3");
                vec![PathBuf::from("/usr/include/eigen3")]
            }
        }
    }

    /// Generates the bridge's C++ and compiles it with the facade into `liboctoslam_facade.a`,
    /// which rustc bundles into our staticlib/cdylib.
    pub fn build() {
        let files = facade_files();
        let mut build = cxx_build::bridge("src/bridge.rs");
        build
            .std("c++14")
            .warnings(true)
            .extra_warnings(true)
            .flag_if_supported("-Wno-unused-parameter")
            .include("include")
            .include("cpp/facade")
            .includes(eigen_includes());
        for f in files
            .iter()
            .filter(|p| p.extension().is_some_and(|e| e == "cc"))
        {
            build.file(f);
        }
        for path in &files {
            println!("cargo:rerun-if-changed={}", path.display());
        }
        for path in ["src/bridge.rs", "include/octoslam.hpp", "cpp/facade"] {
            println!("cargo:rerun-if-changed={path}");
        }
        build.compile("octoslam_facade");
    }
}

#[cfg(feature = "octomap-reference")]
mod reference {
    /// The shim's sources, one per concept; the header and internal header are tracked too.
    const SOURCES: [&str; 5] = [
        "cpp/reference/octomap_ref.cpp",
        "cpp/reference/octomap_ref_ray.cpp",
        "cpp/reference/octomap_ref_io.cpp",
        "cpp/reference/octomap_ref_math.cpp",
        "cpp/reference/octomap_ref_graph.cpp",
    ];
    const HEADERS: [&str; 2] = [
        "cpp/reference/octomap_ref.h",
        "cpp/reference/octomap_ref_internal.hpp",
    ];

    /// Probes liboctomap, compiles the shim and prints the link lines (shim first, then the
    /// libraries it needs, so `--as-needed` linkers keep them).
    pub fn build() {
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
            .include("cpp/reference")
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
                "feature `octomap-reference` needs OctoMap 1.9.7 found by pkg-config (`octomap`): \
                 install it with `apt-get install -y liboctomap-dev` (and a C++ compiler). \
                 pkg-config said: {e}"
            ),
        }
    }
}
