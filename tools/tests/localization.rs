//! Localization in a known map through the real `octoslam sim` and `octoslam run`: short
//! flights (20 s, the normal pilot, both lasers at 10 Hz) in two of the demo's worlds (the
//! tilted-wall room and the warehouse), tracked in
//! the world's true-surface map (`sim --truth-map`) with `--mapping off`, from the true start
//! and from a start 0.5 m and 20° off (docs/design.md §19); and a map built by one flight's SLAM
//! (seed A, 60 s, the UTM-30LX) localizing another flight of the same world (seed B, 20 s).
//!
//! Bounds: position RMSE ≤ 0.04 m with the UTM-30LX and ≤ 0.06 m with the URG-04LX in the
//! truth map; for the SLAM-built map 1.5 × the value measured at the commit that added this
//! test + 0.03 m (in the comments). `localization_table` (ignored in CI) flies every demo world
//! and prints the table of docs/results.md §15.

use std::path::{Path, PathBuf};
use std::process::Command;

use octoslam::math::Iso3;
use octoslam_tools::io::read_tum_file;

/// The demo's worlds (`octoslam demo --worlds`).
const DEMO_WORLDS: [&str; 5] = ["corridor", "tilted_wall", "office", "atrium", "warehouse"];
/// The lasers and their RMSE bounds in the truth map (m).
const SENSORS: [(&str, f64); 2] = [("utm30lx", 0.04), ("urg04lx", 0.06)];
/// The seeds of the flights: A builds a map, B localizes in it.
const SEED_A: &str = "1001";
const SEED_B: &str = "1002";
/// Length of seed A's flight (s), longer than the localizing one's so that its map covers
/// where seed B flies.
const MAP_FLIGHT_S: &str = "60";

fn octoslam(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_octoslam"))
        .args(args)
        .output()
        .expect("run octoslam");
    assert!(
        out.status.success(),
        "octoslam {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// One world's files in a fresh folder.
struct Flights {
    dir: PathBuf,
    world: String,
}

impl Flights {
    fn new(world: &str) -> Self {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("localization_{world}"));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Self {
            dir,
            world: world.into(),
        }
    }

    fn path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// Simulates `sensor`'s flight with `seed` → (bag, ground truth TUM); with `truth`, the
    /// world's true-surface map too.
    fn fly(
        &self,
        sensor: &str,
        seed: &str,
        secs: &str,
        truth: Option<&Path>,
    ) -> (PathBuf, PathBuf) {
        let bag = self.path(&format!("{sensor}_{seed}_{secs}.bag"));
        let tum = self.path(&format!("{sensor}_{seed}_{secs}.tum"));
        let mut args = vec![
            "sim",
            "--world",
            &self.world,
            "--seed",
            seed,
            "--sensor",
            sensor,
            "--scan-rate",
            "10",
            "--duration",
            secs,
            "--pilot",
            "normal",
            "--out",
            s(&bag),
            "--ground-truth-tum",
            s(&tum),
        ];
        if let Some(truth) = truth {
            args.extend(["--truth-map", s(truth)]);
        }
        octoslam(&args);
        (bag, tum)
    }
}

/// `run`'s "position RMSE X m" line.
fn rmse(stdout: &str) -> f64 {
    let line = stdout
        .lines()
        .find(|l| l.contains("position RMSE"))
        .unwrap_or_else(|| panic!("no RMSE in {stdout}"));
    let after = line.split("position RMSE ").nth(1).unwrap();
    after.split(' ').next().unwrap().parse().unwrap()
}

/// `run --mapping off` in `map` from the true start (`offset` = None) or from the true start
/// moved by `offset` = (dx, dy, dyaw) (m, m, rad); returns (RMSE, first position error).
fn localize(bag: &Path, tum: &Path, map: &Path, offset: Option<(f64, f64, f64)>) -> (f64, f64) {
    let truth = read_tum_file(tum).unwrap();
    let out_tum = bag.with_extension("loc.tum");
    let mut args = vec![
        "run".to_string(),
        "--bag".into(),
        s(bag).into(),
        "--map-in".into(),
        s(map).into(),
        "--mapping".into(),
        "off".into(),
        "--trajectory".into(),
        s(&out_tum).into(),
    ];
    match offset {
        None => args.push("--init-from-ground-truth".into()),
        Some((dx, dy, dyaw)) => {
            let t = &truth[0].pose;
            let yaw = t.rotation.euler_angles().2;
            let (x, y) = (t.translation.x + dx, t.translation.y + dy);
            args.push(format!("--initial-pose={x},{y},{}", yaw + dyaw));
        }
    }
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let stdout = octoslam(&args);
    assert!(stdout.contains("0 inserted into the map"), "{stdout}");
    let estimated = read_tum_file(&out_tum).unwrap();
    let first = distance(&estimated[0].pose, &truth[0].pose);
    (rmse(&stdout), first)
}

fn distance(a: &Iso3, b: &Iso3) -> f64 {
    (a.translation.vector - b.translation.vector).norm()
}

/// SLAM of a flight from its true start (constant mapping), its map written to `map`.
fn build_map(bag: &Path, map: &Path) -> f64 {
    let stdout = octoslam(&[
        "run",
        "--bag",
        s(bag),
        "--init-from-ground-truth",
        "--map",
        s(map),
    ]);
    rmse(&stdout)
}

/// 0.5 m and 20° off, in a direction that differs per world.
fn start_offset(k: usize) -> (f64, f64, f64) {
    let angle = (45.0 + 90.0 * k as f64).to_radians();
    let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
    (
        0.5 * angle.cos(),
        0.5 * angle.sin(),
        sign * 20f64.to_radians(),
    )
}

/// One world's figures: per laser, (truth-map RMSE, offset-start RMSE and first error), and
/// the UTM-30LX's (seed-A SLAM RMSE, seed-B localization RMSE in that map).
struct WorldFigures {
    truth: Vec<(&'static str, f64, f64, (f64, f64))>,
    cross: (f64, f64),
}

fn world_figures(world: &str, k: usize, offset_lasers: &[&str]) -> WorldFigures {
    let flights = Flights::new(world);
    let truth_map = flights.path("truth.bt");
    let mut truth = Vec::new();
    for (i, (sensor, bound)) in SENSORS.into_iter().enumerate() {
        let map = (i == 0).then_some(truth_map.as_path());
        let (bag, tum) = flights.fly(sensor, SEED_A, "20", map);
        let (from_truth, _) = localize(&bag, &tum, &truth_map, None);
        let offset = if offset_lasers.contains(&sensor) {
            localize(&bag, &tum, &truth_map, Some(start_offset(k)))
        } else {
            (f64::NAN, f64::NAN)
        };
        truth.push((sensor, bound, from_truth, offset));
    }
    let (bag_a, _) = flights.fly("utm30lx", SEED_A, MAP_FLIGHT_S, None);
    let built = flights.path("slam_a.bt");
    let slam_a = build_map(&bag_a, &built);
    let (bag_b, tum_b) = flights.fly("utm30lx", SEED_B, "20", None);
    let (in_built, _) = localize(&bag_b, &tum_b, &built, None);
    std::fs::remove_dir_all(&flights.dir).unwrap();
    println!("{world}: truth map {truth:?}; seed A SLAM {slam_a:.4} m, seed B in its map {in_built:.4} m");
    WorldFigures {
        truth,
        cross: (slam_a, in_built),
    }
}

fn check_truth(world: &str, figures: &WorldFigures) {
    for (sensor, bound, rmse, (offset_rmse, first)) in &figures.truth {
        let what = format!("{world} / {sensor}");
        assert!(
            *rmse <= *bound,
            "{what}: RMSE {rmse:.4} m in the truth map, bound {bound}"
        );
        if !offset_rmse.is_nan() {
            assert!(
                *offset_rmse <= *bound && *first <= 0.1,
                "{what}: start 0.5 m / 20° off: RMSE {offset_rmse:.4} m, first error {first:.3} m"
            );
        }
    }
}

#[test]
fn tilted_wall_truth_map_offset_start_and_another_flights_map() {
    let f = world_figures("tilted_wall", 1, &["utm30lx", "urg04lx"]);
    check_truth("tilted_wall", &f);
    // Measured: SLAM of seed A 0.1109 m, seed B in that map 0.0854 m.
    let bound = 1.5 * 0.0854 + 0.03;
    assert!(f.cross.1 <= bound, "seed B in seed A's map: {:?}", f.cross);
}

#[test]
fn warehouse_truth_map_offset_start_and_another_flights_map() {
    let f = world_figures("warehouse", 4, &["utm30lx"]);
    check_truth("warehouse", &f);
    // Measured: SLAM of seed A 0.0544 m, seed B in that map 0.0503 m.
    let bound = 1.5 * 0.0503 + 0.03;
    assert!(f.cross.1 <= bound, "seed B in seed A's map: {:?}", f.cross);
}

/// The table of docs/results.md §15: every demo world, both lasers, the start offsets of all
/// four directions in turn. `cargo test --release -p octoslam-tools --test localization --
/// --ignored --nocapture localization_table`.
#[test]
#[ignore]
fn localization_table() {
    println!("| world | laser | RMSE in the truth map (m) | start 0.5 m / 20° off: RMSE (m) | first error (m) | SLAM seed A (m) | seed B in A's map (m) |");
    println!("|---|---|---|---|---|---|---|");
    for (k, world) in DEMO_WORLDS.into_iter().enumerate() {
        let f = world_figures(world, k, &["utm30lx", "urg04lx"]);
        for (sensor, _, rmse, (offset_rmse, first)) in &f.truth {
            let cross = match *sensor {
                "utm30lx" => format!("{:.4} | {:.4}", f.cross.0, f.cross.1),
                _ => "– | –".into(),
            };
            println!(
                "| {world} | {sensor} | {rmse:.4} | {offset_rmse:.4} | {first:.3} | {cross} |"
            );
        }
    }
}

/// `octoslam` with `args`, expected to fail; its stderr.
fn refused(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_octoslam"))
        .args(args)
        .output()
        .expect("run octoslam");
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!out.status.success(), "octoslam {args:?} succeeded");
    stderr
}

#[test]
fn foreign_maps_are_refused_whole_and_never_overwritten() {
    let flights = Flights::new("refusals");
    let (fine, coarse) = (flights.path("fine.bt"), flights.path("coarse.bt"));
    let bag = flights.path("flight.bag");
    octoslam(&[
        "sim",
        "--world",
        "tilted_wall",
        "--duration",
        "1",
        "--out",
        s(&bag),
        "--truth-map",
        s(&fine),
    ]);
    let unused = flights.path("unused.bag");
    octoslam(&[
        "sim",
        "--world",
        "tilted_wall",
        "--duration",
        "1",
        "--out",
        s(&unused),
        "--truth-map",
        s(&coarse),
        "--truth-resolution",
        "0.1",
    ]);
    let run = |extra: &[&str]| {
        let mut args = vec!["run", "--bag", s(&bag)];
        args.extend_from_slice(extra);
        refused(&args)
    };
    let e = run(&["--map-in", s(&coarse), "--mapping", "off"]);
    assert!(
        e.contains("resolution 0.1") && e.contains("coarse.bt"),
        "{e}"
    );
    let garbage = flights.path("garbage.bt");
    std::fs::write(
        &garbage,
        b"# Octomap OcTree binary file\nres 0.05\nsize 99\ndata\n\x07",
    )
    .unwrap();
    let e = run(&["--map-in", s(&garbage)]);
    assert!(e.contains("garbage.bt"), "{e}");
    let bytes = std::fs::read(&fine).unwrap();
    let e = run(&["--map-in", s(&fine), "--map", s(&fine)]);
    assert!(e.contains("input"), "{e}");
    assert_eq!(
        std::fs::read(&fine).unwrap(),
        bytes,
        "the input is untouched"
    );
    let small = flights.path("small.toml");
    std::fs::write(&small, "[map]\nmax_memory_bytes = 1048576\n").unwrap();
    let e = run(&["--map-in", s(&fine), "--config", s(&small)]);
    assert!(e.contains("max_memory_bytes"), "{e}");
    let e = run(&["--map-in", s(&fine), "--mapping", "off", "--mode", "2d"]);
    assert!(e.contains("mode \"3d\""), "{e}");
    let e = run(&["--initial-pose=1,2", "--map-in", s(&fine)]);
    assert!(e.contains("x,y,yaw"), "{e}");
    std::fs::remove_dir_all(&flights.dir).unwrap();
}
