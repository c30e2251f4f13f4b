//! Build script.
//!
//! Default build: does nothing (no system package needed).
//! With feature `cxx`: generates the C++ side of `src/bridge.rs` with cxx-build and compiles it
//! with the facade `cpp/facade/*.cc` (C++14, Eigen 3 found by pkg-config `eigen3`), so the
//! staticlib/cdylib holds the facade behind `include/octoslam.hpp`.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    // Shared library soname (major version) so consumers record liboctoslam.so.0, not a path.
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,liboctoslam.so.0");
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
        // Whole archive: nothing in Rust calls the facade, so without it the cdylib's linker
        // would drop every facade object and liboctoslam.so would lack the C++ API.
        build.link_lib_modifier("+whole-archive");
        build.compile("octoslam_facade");
    }
}
