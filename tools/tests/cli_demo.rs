//! The SLAM subcommands end to end through the real binary: a small `demo` (one trial, short
//! flights) and its report folder; `sim` → bag (checked by Debian's `rosbag info` when installed)
//! → `run` → `eval`; a bag with a missing topic; a CARMEN replay scored against the corrected
//! poses.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use octoslam::octree::OcTree;
use octoslam_tools::io::read_tum_file;
use octoslam_tools::report::check_png;

#[path = "tools/keyframe_error.rs"]
mod keyframe_error;
use keyframe_error::keyframe_error;

fn octoslam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_octoslam"))
        .args(args)
        .output()
        .expect("run octoslam")
}

/// Runs and insists on success; returns stdout.
fn ok(args: &[&str]) -> String {
    let out = octoslam(args);
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "octoslam {args:?} failed\nstdout:\n{stdout}\nstderr:\n{stderr}"
    );
    stdout
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("octoslam-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// `rosbag info` from Debian's python3-rosbag, or `None` (skipped with a note; a failure when
/// `OCTOSLAM_REQUIRE_REFERENCE=1`, as CI sets it) when it is not installed.
fn debian_rosbag_info(bag: &Path) -> Option<String> {
    let path = format!("/usr/bin:{}", std::env::var("PATH").unwrap_or_default());
    let out = Command::new("/usr/bin/python3")
        .args(["/usr/bin/rosbag", "info", s(bag)])
        .env("PATH", path)
        .output();
    match out {
        Ok(o) if o.status.success() => Some(String::from_utf8_lossy(&o.stdout).into_owned()),
        other => {
            let why = format!("Debian's rosbag info did not run: {other:?}");
            if std::env::var_os("OCTOSLAM_REQUIRE_REFERENCE").is_some_and(|v| v == "1") {
                panic!("{why}");
            }
            println!("note: skipping the rosbag check: {why}");
            None
        }
    }
}

#[test]
fn demo_one_trial_writes_the_report() {
    let dir = scratch("demo");
    let out = dir.join("report");
    let stdout = ok(&[
        "demo",
        "--trials",
        "1",
        "--duration",
        "3",
        "--seed",
        "5",
        "--out",
        s(&out),
    ]);
    assert!(
        stdout.contains("mean RMSE (m)") && stdout.contains("95 % CI (m)"),
        "{stdout}"
    );
    for world in ["corridor", "tilted_wall"] {
        let rows = stdout
            .lines()
            .filter(|l| l.split_whitespace().next() == Some(world) && l.contains(" map "))
            .count();
        assert_eq!(rows, 4, "four methods for {world}:\n{stdout}");
        for plot in ["fig2", "trajectories", "error", "map_slice", "map_view"] {
            let found: Vec<_> = std::fs::read_dir(out.join("plots"))
                .unwrap()
                .map(|e| e.unwrap().path())
                .filter(|p| {
                    p.file_name()
                        .unwrap()
                        .to_str()
                        .unwrap()
                        .starts_with(&format!("{plot}_{world}"))
                })
                .collect();
            assert!(!found.is_empty(), "no {plot} plot for {world}");
            for p in found {
                check_png(&std::fs::read(&p).unwrap())
                    .unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            }
        }
        let map = out.join(format!("maps/{world}_seed5_3d_constant.bt"));
        let tree = OcTree::from_bt(&std::fs::read(&map).unwrap()).unwrap();
        assert!(
            tree.size() > 100,
            "{}: {} nodes",
            map.display(),
            tree.size()
        );
        let estimate =
            read_tum_file(out.join(format!("trajectories/{world}_seed5_3d_threshold.tum")))
                .unwrap();
        let truth = read_tum_file(out.join(format!("trajectories/{world}_seed5_ground_truth.tum")))
            .unwrap();
        assert_eq!((estimate.len(), truth.len()), (30, 30));
    }
    let summary = std::fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(
        summary.contains("| tilted_wall | 3D map | constant |"),
        "{summary}"
    );
    assert!(summary.contains("![plots/fig2_corridor.png]"), "{summary}");
    let csv = std::fs::read_to_string(out.join("trials.csv")).unwrap();
    assert_eq!(csv.lines().count(), 9, "{csv}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn sim_bag_run_eval_round_trip() {
    let dir = scratch("roundtrip");
    let (bag, gt, est, map) = (
        dir.join("f.bag"),
        dir.join("gt.tum"),
        dir.join("est.tum"),
        dir.join("m.bt"),
    );
    let diag = dir.join("diag.csv");
    let stdout = ok(&[
        "sim",
        "--world",
        "tilted_wall",
        "--seed",
        "2",
        "--duration",
        "4",
        "--out",
        s(&bag),
        "--ground-truth-tum",
        s(&gt),
    ]);
    assert!(stdout.contains("40 scans"), "{stdout}");
    if let Some(info) = debian_rosbag_info(&bag) {
        for (topic, kind) in [
            ("/scan", "sensor_msgs/LaserScan"),
            ("/imu", "sensor_msgs/Imu"),
            ("/altitude", "sensor_msgs/Range"),
            ("/ground_truth", "geometry_msgs/PoseStamped"),
            ("/tf_static", "tf2_msgs/TFMessage"),
        ] {
            let line = info.lines().find(|l| l.contains(topic) && l.contains(kind));
            assert!(
                line.is_some(),
                "{topic} {kind} missing from rosbag info:\n{info}"
            );
        }
        assert!(info.contains("40 msgs"), "{info}");
    }
    let stdout = ok(&[
        "run",
        "--bag",
        s(&bag),
        "--init-from-ground-truth",
        "--trajectory",
        s(&est),
        "--map",
        s(&map),
        "--diagnostics",
        s(&diag),
    ]);
    let csv = std::fs::read_to_string(&diag).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 41, "{csv}");
    assert!(lines[0].starts_with("stamp,x,y,yaw,") && lines[1].starts_with("1.000000000,"));
    let columns = lines[0].split(',').count();
    assert!(
        lines.iter().all(|l| l.split(',').count() == columns),
        "{csv}"
    );
    assert!(
        stdout.contains("scans: 40 total, 40 used, 0 skipped"),
        "{stdout}"
    );
    assert!(
        stdout.contains("laser transform: base_link → laser from the data"),
        "{stdout}"
    );
    assert!(
        stdout.contains("real-time factor") && stdout.contains("position RMSE"),
        "{stdout}"
    );
    let estimate = read_tum_file(&est).unwrap();
    assert_eq!(estimate.len(), 40);
    // The sim clock starts at --start-time (default 1 s): ROS tools drop record time 0.
    let truth = read_tum_file(&gt).unwrap();
    assert_eq!((truth[0].stamp, estimate[0].stamp), (1.0, 1.0));
    assert!(
        OcTree::from_bt(&std::fs::read(&map).unwrap())
            .unwrap()
            .size()
            > 100
    );
    let stdout = ok(&["eval", "--estimate", s(&est), "--ground-truth", s(&gt)]);
    assert!(
        stdout.contains("40 of 40 estimated poses matched"),
        "{stdout}"
    );
    for line in [
        "position RMSE",
        "ATE translation",
        "ATE aligned (SE(3))",
        "RPE",
    ] {
        assert!(stdout.contains(line), "{line}: {stdout}");
    }
    // A topic the bag does not have: the run goes on and says which topic.
    let stdout = ok(&[
        "run",
        "--bag",
        s(&bag),
        "--imu-topic",
        "/no_such_imu",
        "--mode",
        "2d",
    ]);
    assert!(stdout.contains("/no_such_imu"), "{stdout}");
    assert!(stdout.contains("2D map"), "{stdout}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn bag_without_laser_transform_assumes_identity() {
    use octoslam_tools::io::{write_sensor_log, BagTopics, SensorLog};
    use octoslam_tools::sim::{simulate, SimConfig};
    let dir = scratch("notf");
    let flight = simulate(&SimConfig {
        world: "corridor".into(),
        seed: 4,
        duration_s: 2.0,
        ..Default::default()
    })
    .unwrap();
    let log = SensorLog {
        scans: flight.scans.clone(),
        attitudes: flight.attitudes.clone(),
        altitudes: flight.altitudes.clone(),
        laser_frame: "laser".into(),
        base_from_laser: None,
        ..Default::default()
    };
    let topics = BagTopics {
        imu: Some("/imu".into()),
        ..Default::default()
    };
    let bag = dir.join("notf.bag");
    write_sensor_log(std::fs::File::create(&bag).unwrap(), &log, &topics).unwrap();
    let stdout = ok(&["run", "--bag", s(&bag)]);
    assert!(
        stdout.contains("laser transform: none found for frame \"laser\": identity assumed"),
        "{stdout}"
    );
    assert!(stdout.contains("scans: 20 total, 20 used"), "{stdout}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn carmen_replay_scored_by_keyframe_error() {
    let dir = scratch("carmen");
    let log = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/data/intel-corrected-head300.log.gz"
    );
    let est = dir.join("intel.tum");
    let stdout = ok(&["run", "--carmen", log, "--trajectory", s(&est)]);
    assert!(
        stdout.contains("2D map") && stdout.contains("11 total, 11 used"),
        "{stdout}"
    );
    assert!(
        stdout.contains("keyframe relative error over 10 pairs"),
        "{stdout}"
    );
    let stdout = ok(&["eval", "--estimate", s(&est), "--carmen-corrected", log]);
    assert!(
        stdout.contains("keyframe relative error over 10 pairs"),
        "{stdout}"
    );
    let bad = octoslam(&["eval", "--estimate", s(&est)]);
    assert!(!bad.status.success(), "eval needs a reference");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn carmen_replay_without_odometry() {
    use std::io::Read;
    let dir = scratch("carmen_none");
    let log = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/data/intel-corrected-head300.log.gz"
    );
    // --odometry none: no prior even though the log has ODOM lines.
    let stdout = ok(&["run", "--carmen", log, "--odometry", "none"]);
    assert!(
        stdout.contains("prior from None") && stdout.contains("11 total, 11 used"),
        "{stdout}"
    );
    assert!(
        stdout.contains("keyframe relative error over 10 pairs"),
        "{stdout}"
    );
    // Without its ODOM lines the laser lines' odometry is the corrected pose: auto refuses it
    // as the prior, loudly, and replays without one.
    let mut text = String::new();
    let file = std::fs::File::open(log).unwrap();
    flate2::read::GzDecoder::new(file)
        .read_to_string(&mut text)
        .unwrap();
    let stripped: String = text
        .lines()
        .filter(|l| !l.starts_with("ODOM"))
        .map(|l| format!("{l}\n"))
        .collect();
    let plain = dir.join("no-odom.log");
    std::fs::write(&plain, stripped).unwrap();
    let out = octoslam(&["run", "--carmen", s(&plain)]);
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert!(out.status.success(), "{stdout}\n{stderr}");
    assert!(
        stderr.contains("WARNING") && stderr.contains("WITHOUT a motion prior"),
        "{stderr}"
    );
    assert!(stdout.contains("prior from None"), "{stdout}");
    // Asked for, they are used, and the run does not score against them.
    let stdout = ok(&["run", "--carmen", s(&plain), "--odometry", "laser-lines"]);
    assert!(
        stdout.contains("prior from LaserLines") && stdout.contains("no score"),
        "{stdout}"
    );
    assert!(!stdout.contains("keyframe relative error"), "{stdout}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn carmen_without_odometry_keeps_the_turns() {
    // The fixture's 11 keyframes turn in place by ~30° between keyframes and move up to 1 m;
    // from the constant-velocity prediction alone Gauss–Newton loses every turn (30° per pair
    // without the correlative start); the preset's start for an unaided prediction keeps them.
    let log = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/data/intel-corrected-head300.log.gz"
    );
    let (translation, rotation) =
        keyframe_error(&ok(&["run", "--carmen", log, "--odometry", "none"]));
    assert!(
        translation < 0.3 && rotation < 1.0,
        "keyframe error {translation} m, {rotation}°"
    );
    // With odometry the search is off: the error stays at the odometry-aided figure.
    let (translation, rotation) = keyframe_error(&ok(&["run", "--carmen", log]));
    assert!(
        translation < 0.04 && rotation < 0.5,
        "keyframe error {translation} m, {rotation}°"
    );
}

#[test]
fn scan_rate_keeps_every_nth_scan_and_refuses_more_than_the_laser_gives() {
    let dir = scratch("scan_rate");
    let bag = dir.join("f.bag");
    let stdout = ok(&[
        "sim",
        "--world",
        "corridor",
        "--sensor",
        "utm30lx",
        "--scan-rate",
        "20",
        "--duration",
        "2",
        "--out",
        s(&bag),
    ]);
    assert!(stdout.contains(" 40 scans,"), "{stdout}");
    for (sensor, rate) in [("urg04lx", "40"), ("utm30lx", "0"), ("utm30lx", "NaN")] {
        let out = octoslam(&[
            "demo",
            "--sensor",
            sensor,
            "--scan-rate",
            rate,
            "--trials",
            "1",
            "--duration",
            "1",
            "--out",
            s(&dir.join("report")),
        ]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{sensor} at {rate} Hz accepted");
        assert!(stderr.contains("--scan-rate"), "{stderr}");
    }
    assert!(!dir.join("report").exists());
    std::fs::remove_dir_all(dir).unwrap();
}
