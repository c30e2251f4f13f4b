//! The whole CARMEN logs (Intel, ACES, FR079; docs/results.md §7) through the real binary, with
//! and without odometry, scored by the keyframe error against the corrected poses. Opt-in: the
//! logs are not in the repository; `OCTOSLAM_CARMEN_DIR` names the folder that holds
//! `intel-corrected.log.gz`, `aces-corrected.log.gz` and `freiburg-079-corrected.log.gz`, and
//! the test is ignored by default (about 5 min on two cores):
//!
//! ```sh
//! OCTOSLAM_CARMEN_DIR=../shared/data/carmen cargo test --release -p octoslam-tools \
//!     --test carmen_logs -- --ignored
//! ```

use std::path::Path;
use std::process::Command;

#[path = "tools/keyframe_error.rs"]
mod keyframe_error;
use keyframe_error::keyframe_error;

/// The bounds each replay must meet (mean keyframe error, m and °): the figures of
/// docs/results.md §7 with a margin, so that a divergence fails and a small change does not.
const BOUNDS: [(&str, &str, f64, f64); 6] = [
    ("intel-corrected.log.gz", "auto", 0.031, 0.50),
    ("aces-corrected.log.gz", "auto", 0.046, 0.36),
    ("freiburg-079-corrected.log.gz", "auto", 0.027, 0.52),
    ("intel-corrected.log.gz", "none", 0.30, 3.0),
    ("aces-corrected.log.gz", "none", 0.55, 3.5),
    ("freiburg-079-corrected.log.gz", "none", 0.03, 0.6),
];

#[test]
#[ignore = "replays the whole CARMEN logs named by OCTOSLAM_CARMEN_DIR (minutes)"]
fn whole_logs_meet_their_figures() {
    let Some(dir) = std::env::var_os("OCTOSLAM_CARMEN_DIR") else {
        println!("note: OCTOSLAM_CARMEN_DIR is not set: nothing replayed");
        return;
    };
    let mut failures = Vec::new();
    for (log, odometry, max_translation, max_rotation) in BOUNDS {
        let path = Path::new(&dir).join(log);
        assert!(path.is_file(), "{} is missing", path.display());
        let out = Command::new(env!("CARGO_BIN_EXE_octoslam"))
            .args([
                "run",
                "--carmen",
                path.to_str().unwrap(),
                "--odometry",
                odometry,
            ])
            .output()
            .expect("run octoslam");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{log} {odometry}: {stdout}");
        let (translation, rotation) = keyframe_error(&stdout);
        println!("{log} --odometry {odometry}: {translation} m, {rotation}°");
        if translation > max_translation || rotation > max_rotation {
            failures.push(format!(
                "{log} --odometry {odometry}: {translation} m, {rotation}° (bounds {max_translation} m, {max_rotation}°)"
            ));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
