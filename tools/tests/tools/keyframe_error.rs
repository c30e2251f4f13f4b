//! The keyframe error's means from `octoslam run` / `eval` output, for the CARMEN tests.

/// The keyframe error's means (m, °) from a summary line
/// "keyframe relative error over N pairs: T ± t m, R ± r°".
pub fn keyframe_error(stdout: &str) -> (f64, f64) {
    let line = stdout
        .lines()
        .find(|l| l.contains("keyframe relative error over"))
        .unwrap_or_else(|| panic!("no keyframe error in\n{stdout}"));
    let figures = line.split("pairs: ").nth(1).unwrap();
    let (translation, rotation) = figures.split_once(", ").unwrap();
    let mean = |part: &str| -> f64 { part.split(' ').next().unwrap().parse().unwrap() };
    (mean(translation), mean(rotation.trim_end_matches('°')))
}
