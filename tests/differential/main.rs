//! Differential tests: our octree against Debian's real liboctomap 1.9.7 on identical seeded
//! random inputs, compared exactly (f32 bits, keys, depths, file bytes).
//!
//! Run with `cargo test --features octomap-reference --test differential`. The default run has
//! ≥ 10,000 random cases; `OCTOSLAM_DIFF_SCALE=100` runs 100× more.
#![cfg(feature = "octomap-reference")]

mod compare;
mod gen;
mod insert_cases;
mod io_cases;
mod ops_cases;
mod pose_cases;
mod ray_cases;

/// Silences liboctomap's stderr chatter once per process (see `silence_octomap_stderr`).
pub fn quiet() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        octomap_ref::silence_octomap_stderr();
    });
}

/// Multiplier of the case counts (env `OCTOSLAM_DIFF_SCALE`, default 1).
pub fn scale() -> usize {
    quiet();
    std::env::var("OCTOSLAM_DIFF_SCALE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1)
}

/// Prints how many cases a topic ran (the CI log shows the suite's size).
pub fn report(topic: &str, cases: usize) {
    println!("differential[{topic}]: {cases} random cases matched liboctomap exactly");
}
