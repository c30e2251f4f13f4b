//! The C API from C: builds `tests/c/octree_api.c` (the octree handle), `tests/c/slam_api.c`
//! (the SLAM pipeline), `tests/c/slam_threads.c` (its thread-safety claims) and
//! `tests/c/sync_api.c` (the stamp matching, driving a pipeline online) against
//! `include/octoslam.h` and the staticlib cargo just built, each once as C99 and once as C++14
//! (`-Wall -Wextra -Wpedantic -Werror`), under AddressSanitizer + UBSan when the compiler
//! supports them, and runs them. Skips (with a note) when `cc`/`c++` are missing, unless
//! `OCTOSLAM_REQUIRE_REFERENCE=1` (CI), which also makes the sanitizers mandatory.

use std::path::{Path, PathBuf};
use std::process::Command;

const WARNINGS: [&str; 4] = ["-Wall", "-Wextra", "-Wpedantic", "-Werror"];
const SANITIZE: [&str; 3] = [
    "-fsanitize=address,undefined",
    "-fno-sanitize-recover=all",
    "-fno-omit-frame-pointer",
];

fn required() -> bool {
    std::env::var("OCTOSLAM_REQUIRE_REFERENCE").is_ok_and(|v| v == "1")
}

fn have(compiler: &str) -> bool {
    let found = Command::new(compiler)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        assert!(
            !required(),
            "{compiler} is required (OCTOSLAM_REQUIRE_REFERENCE=1) but missing"
        );
        eprintln!("skipping: {compiler} not installed (apt-get install g++)");
    }
    found
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("octoslam-c-api-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The staticlib of the library this test binary was built against: cargo writes it next to
/// the test executable (`deps/liboctoslam.a`, rebuilt whenever the features change); failing
/// that, the newest other copy (`deps/liboctoslam-HASH.a`, the dev profile's one level up).
fn staticlib() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    if deps.join("liboctoslam.a").exists() {
        return deps.join("liboctoslam.a");
    }
    let is_archive = |p: &PathBuf| {
        p.file_name()
            .and_then(|n| n.to_str())
            .is_some_and(|n| n.starts_with("liboctoslam-") && n.ends_with(".a"))
    };
    let mut found: Vec<PathBuf> = std::fs::read_dir(deps)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(is_archive)
        .collect();
    found.push(deps.parent().unwrap().join("liboctoslam.a"));
    let mtime = |p: &PathBuf| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    found
        .into_iter()
        .filter(|p| p.exists())
        .max_by_key(mtime)
        .expect("liboctoslam.a next to the test binary")
}

/// What the staticlib needs at link time. liboctomap only matters for an archive built with
/// `octomap-reference`; it is added whenever pkg-config finds it (harmless otherwise).
fn link_libs() -> Vec<&'static str> {
    let mut libs = vec!["-lstdc++", "-lpthread", "-ldl", "-lm"];
    let octomap = Command::new("pkg-config")
        .args(["--exists", "octomap"])
        .status()
        .is_ok_and(|s| s.success());
    if cfg!(feature = "octomap-reference") || octomap {
        libs.splice(0..0, ["-loctomap", "-loctomath"]);
    }
    libs
}

/// Whether `compiler` can build and run a sanitized program here.
fn sanitizers_work(compiler: &str, dir: &Path) -> bool {
    let src = dir.join("probe.c");
    let exe = dir.join("probe");
    std::fs::write(&src, "int main(void) { return 0; }\n").unwrap();
    let built = Command::new(compiler)
        .args(["-x", "c"])
        .arg(&src)
        .args(SANITIZE)
        .arg("-o")
        .arg(&exe)
        .status();
    let ok =
        built.is_ok_and(|s| s.success()) && Command::new(&exe).status().is_ok_and(|s| s.success());
    if !ok {
        assert!(
            !required(),
            "{compiler} cannot build with -fsanitize=address,undefined here"
        );
        eprintln!(
            "note: {compiler} without sanitizers (-fsanitize=address,undefined does not work here)"
        );
    }
    ok
}

/// Compiles `tests/c/{program}.c` in `lang_args` mode and runs it; panics with its output on
/// failure.
fn build_and_run(program: &str, compiler: &str, lang_args: &[&str], name: &str) {
    let dir = scratch(&format!("{program}-{name}"));
    let exe = dir.join(program);
    let mut cmd = Command::new(compiler);
    cmd.args(lang_args)
        .args(WARNINGS)
        .arg("-g")
        .arg("-I")
        .arg(root().join("include"));
    if sanitizers_work(compiler, &dir) {
        cmd.args(SANITIZE);
    }
    cmd.arg(root().join(format!("tests/c/{program}.c")))
        .args(["-x", "none"])
        .arg(staticlib())
        .args(link_libs());
    let out = cmd.arg("-o").arg(&exe).output().expect("run the compiler");
    assert!(
        out.status.success(),
        "{cmd:?} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run = Command::new(&exe)
        .arg(&dir)
        .env("ASAN_OPTIONS", "detect_leaks=1")
        .env("UBSAN_OPTIONS", "print_stacktrace=1:halt_on_error=1")
        .output()
        .unwrap_or_else(|e| panic!("run {program}: {e}"));
    let (stdout, stderr) = (
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr),
    );
    assert!(
        run.status.success(),
        "{name}: {program} failed ({}):\n{stdout}\n{stderr}",
        run.status
    );
    assert!(stdout.contains("all checks passed"), "{stdout}");
    println!("{program} {name}: {stdout}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn octree_api_as_c99() {
    if have("cc") {
        build_and_run("octree_api", "cc", &["-x", "c", "-std=c99"], "c99");
    }
}

#[test]
fn octree_api_as_cxx14() {
    if have("c++") {
        build_and_run("octree_api", "c++", &["-x", "c++", "-std=c++14"], "cxx14");
    }
}

#[test]
fn slam_api_as_c99() {
    if have("cc") {
        build_and_run("slam_api", "cc", &["-x", "c", "-std=c99"], "c99");
    }
}

#[test]
fn slam_api_as_cxx14() {
    if have("c++") {
        build_and_run("slam_api", "c++", &["-x", "c++", "-std=c++14"], "cxx14");
    }
}

#[test]
fn slam_threads_as_c99() {
    if have("cc") {
        build_and_run("slam_threads", "cc", &["-x", "c", "-std=c99"], "c99");
    }
}

#[test]
fn slam_threads_as_cxx14() {
    if have("c++") {
        build_and_run("slam_threads", "c++", &["-x", "c++", "-std=c++14"], "cxx14");
    }
}

#[test]
fn sync_api_as_c99() {
    if have("cc") {
        build_and_run("sync_api", "cc", &["-x", "c", "-std=c99"], "c99");
    }
}

#[test]
fn sync_api_as_cxx14() {
    if have("c++") {
        build_and_run("sync_api", "c++", &["-x", "c++", "-std=c++14"], "cxx14");
    }
}
