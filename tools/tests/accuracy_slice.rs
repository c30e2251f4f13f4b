//! A slice of the accuracy matrix for CI: short flights (20 s, tuning seed 1001) through the real
//! `octoslam bench-accuracy`, both lasers at 10 Hz, the normal pilot in three worlds and the brisk
//! pilot in the tilted-wall room and the long hall, with bounds on the position RMSE and the
//! largest position error of OctoSLAM's 3D map (constant mapping) that a divergence would break.
//!
//! The bounds come from the values measured with the defaults' evidence by novelty
//! (docs/design.md §4.6; the reference pairs below, RMSE / max error in m), with margin: RMSE ≤
//! 1.5 × measured + 0.03 m, max error ≤ 0.5 m (the matrix's divergence threshold; every measured
//! max error here is ≤ 0.33 m).

use std::path::{Path, PathBuf};
use std::process::Command;

/// Runs `bench-accuracy` with `args` into a fresh folder and returns `runs.csv`'s rows as
/// header → value maps.
fn bench(name: &str, args: &[&str]) -> Vec<std::collections::HashMap<String, String>> {
    let dir = scratch(name);
    let out = Command::new(env!("CARGO_BIN_EXE_octoslam"))
        .args([
            "bench-accuracy",
            "--seeds",
            "1001",
            "--duration",
            "20",
            "--out",
        ])
        .arg(&dir)
        .args(args)
        .output()
        .expect("run octoslam");
    assert!(
        out.status.success(),
        "bench-accuracy {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(dir.join("runs.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows = lines
        .map(|l| {
            header
                .iter()
                .zip(l.split(','))
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect()
        })
        .collect();
    std::fs::remove_dir_all(&dir).unwrap();
    rows
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("accuracy_slice_{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// Asserts the 3D-constant run of `world` / `sensor` within the bounds built from `reference`
/// = (RMSE, max error) (m), the values measured for that flight.
fn check(
    rows: &[std::collections::HashMap<String, String>],
    world: &str,
    sensor: &str,
    reference: (f64, f64),
) {
    let row = rows
        .iter()
        .find(|r| r["world"] == world && r["sensor"] == sensor && r["method"] == "3d_constant")
        .unwrap_or_else(|| panic!("no 3d_constant run for {world} / {sensor}"));
    let rmse: f64 = row["rmse_m"].parse().unwrap();
    let max: f64 = row["max_error_m"].parse().unwrap();
    let what = format!(
        "{world} / {sensor} / {}: RMSE {rmse:.4} m, max {max:.4} m",
        row["pilot"]
    );
    assert!(
        rmse <= 1.5 * reference.0 + 0.03,
        "{what} (reference {reference:?})"
    );
    assert!(max <= 0.5, "{what} diverged (reference {reference:?})");
    assert!(row["diverged"] == "0", "{what}");
}

#[test]
fn normal_pilot_both_lasers_three_worlds() {
    let rows = bench(
        "normal",
        &[
            "--worlds",
            "tilted_wall,long_hall,mezzanine",
            "--sensors",
            "urg04lx-10hz,utm30lx-10hz",
            "--pilots",
            "normal",
        ],
    );
    assert_eq!(rows.len(), 4 * 2 + 2 * 2 + 2 * 2);
    check(&rows, "tilted_wall", "urg04lx-10hz", (0.1111, 0.1636));
    check(&rows, "tilted_wall", "utm30lx-10hz", (0.0395, 0.0877));
    check(&rows, "long_hall", "urg04lx-10hz", (0.1622, 0.2220));
    check(&rows, "long_hall", "utm30lx-10hz", (0.1054, 0.1432));
    check(&rows, "mezzanine", "urg04lx-10hz", (0.1080, 0.1458));
    check(&rows, "mezzanine", "utm30lx-10hz", (0.0310, 0.0440));
}

#[test]
fn brisk_pilot_utm_tilted_wall() {
    let rows = bench(
        "brisk_utm",
        &[
            "--worlds",
            "tilted_wall",
            "--sensors",
            "utm30lx-10hz",
            "--pilots",
            "brisk",
        ],
    );
    check(&rows, "tilted_wall", "utm30lx-10hz", (0.0550, 0.2139));
}

#[test]
fn brisk_pilot_urg_tilted_wall() {
    let rows = bench(
        "brisk_urg_tilted",
        &[
            "--worlds",
            "tilted_wall",
            "--sensors",
            "urg04lx-10hz",
            "--pilots",
            "brisk",
        ],
    );
    check(&rows, "tilted_wall", "urg04lx-10hz", (0.1417, 0.2660));
}

#[test]
fn brisk_pilot_long_hall() {
    let rows = bench(
        "brisk_long_hall",
        &[
            "--worlds",
            "long_hall",
            "--sensors",
            "urg04lx-10hz,utm30lx-10hz",
            "--pilots",
            "brisk",
        ],
    );
    check(&rows, "long_hall", "urg04lx-10hz", (0.2700, 0.3215));
    check(&rows, "long_hall", "utm30lx-10hz", (0.1527, 0.2000));
}
