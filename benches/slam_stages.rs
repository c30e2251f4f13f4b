//! Per-stage cost of one OctoSLAM step: a simulated UTM-30LX flight (1081 beams, 270°, 40 Hz)
//! through the office world, 3D mode at 5 cm with constant mapping. Prints the time per scan of
//! preprocessing (filter + projection), registration (all levels), map insertion and the whole
//! `Slam::process` step; our own `OcTree::insert_point_cloud` of the same scans' endpoints and,
//! when built with `--features octomap-reference`, liboctomap's `insertPointCloud` of them; and
//! the 2D grid's step (mode "2d", constant mapping, grid only as hector_mapping maps). The
//! stage rows are wall clock (the pipeline's own stopwatch); the rows marked "thread CPU" are
//! the thread's time on the CPU from /proc (Linux), which a loaded machine's preemption does
//! not inflate, the measure hector_mapping's figures use.
//!
//! The flight is repeated `OCTOSLAM_BENCH_RUNS` times (default 5): each row gives the median
//! over the runs of the per-run median (and of the per-run 90th percentile), and the range of
//! the per-run medians. The machine (CPU model, logical cores, load average at the start) is
//! printed first, since the figures are only comparable on one machine under one load.
//!
//! The same flight is then registered once against the 3D signed-distance map (`map.kind =
//! "sdf"`, docs/design.md §18.9), with the same rows, and the maps' memory per m² of mapped
//! surface (the occupied finest voxels of the occupancy run's octree × s²); `OCTOSLAM_BENCH_SDF=0`
//! skips it, and `OCTOSLAM_BENCH_ONLY=3d` runs only the 3D pipeline (for profiling).
//!
//! `cargo bench --features octomap-reference --bench slam_stages`. `OCTOSLAM_BENCH_SCANS=N`
//! changes the number of scans (default 300), `OCTOSLAM_BENCH_WORLD=corridor` the world,
//! `OCTOSLAM_BENCH_THREADS=2` the matcher's threads (`[matcher] threads`, default 1).

use std::time::{Duration, Instant};

use octoslam::config::{MapKind, MapMode, MappingPolicy, MountPose, SlamConfig};
use octoslam::math::Iso3;
use octoslam::octree::{InsertOptions, OcTree, Point3f};
use octoslam::scan::PlanarPose;
use octoslam::slam::Slam;
use octoslam_tools::io::{altitude_at, attitude_at};
use octoslam_tools::sim::{simulate, Flight, SensorModel, SimConfig};

#[cfg(feature = "octomap-reference")]
use octomap_ref::RefOcTree;

/// Per-scan times of the pipeline's stages.
#[derive(Default)]
struct Samples {
    filter: Vec<Duration>,
    matching: Vec<Duration>,
    mapping: Vec<Duration>,
    step: Vec<Duration>,
    /// The whole steps' thread CPU time, summed over the flight (`None` where /proc gives
    /// none).
    step_cpu: Option<Duration>,
}

/// CPU time of the calling thread so far, from `/proc/thread-self/schedstat` (Linux; ns on the
/// CPU, not counting time preempted by other processes); `None` elsewhere. The kernel may
/// account it in scheduler ticks (4 ms here), so only sums over many scans are meaningful.
/// Reading it costs a few µs, included in each timed interval.
fn thread_cpu() -> Option<Duration> {
    let stat = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns = stat.split_whitespace().next()?.parse().ok()?;
    Some(Duration::from_nanos(ns))
}

/// Wall clock and thread CPU time of `f`.
fn timed<T>(f: impl FnOnce() -> T) -> (T, Duration, Option<Duration>) {
    let (cpu, t) = (thread_cpu(), Instant::now());
    let out = f();
    let wall = t.elapsed();
    let cpu = thread_cpu().zip(cpu).map(|(b, a)| b.saturating_sub(a));
    (out, wall, cpu)
}

fn median_ms(v: &[Duration]) -> f64 {
    let mut s: Vec<f64> = v.iter().map(|d| d.as_secs_f64() * 1e3).collect();
    s.sort_by(f64::total_cmp);
    match s.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => s[n / 2],
        n => 0.5 * (s[n / 2 - 1] + s[n / 2]),
    }
}

fn p90_ms(v: &[Duration]) -> f64 {
    let mut s: Vec<f64> = v.iter().map(|d| d.as_secs_f64() * 1e3).collect();
    s.sort_by(f64::total_cmp);
    s.get((s.len() * 9) / 10).copied().unwrap_or(f64::NAN)
}

fn mount_pose(iso: &Iso3) -> MountPose {
    let (roll, pitch, yaw) = iso.rotation.euler_angles();
    let t = iso.translation.vector;
    MountPose {
        x: t.x,
        y: t.y,
        z: t.z,
        roll,
        pitch,
        yaw,
    }
}

fn planar(iso: &Iso3) -> PlanarPose {
    let t = iso.translation.vector;
    PlanarPose::new(t.x, t.y, iso.rotation.euler_angles().2)
}

/// (origin, endpoints in the map frame, from the ground truth) per scan, as a mapper gets them.
fn clouds(flight: &Flight) -> Vec<(Point3f, Vec<Point3f>)> {
    let f = |v: f64| v as f32;
    flight
        .scans
        .iter()
        .zip(&flight.ground_truth)
        .map(|(scan, (_, map_from_base))| {
            let map_from_laser = map_from_base * flight.base_from_laser;
            let o = map_from_laser.translation.vector;
            let pts = (0..scan.ranges.len())
                .filter_map(|i| {
                    let r = f64::from(scan.ranges[i]);
                    let ok = r.is_finite() && r >= scan.range_min && r < scan.range_max;
                    let a = scan.beam_angle(i);
                    let p = map_from_laser * nalgebra::Point3::new(r * a.cos(), r * a.sin(), 0.0);
                    ok.then(|| [f(p.x), f(p.y), f(p.z)])
                })
                .collect();
            ([f(o.x), f(o.y), f(o.z)], pts)
        })
        .collect()
}

/// What one pipeline run left: the octree's and the signed-distance map's heap bytes and the
/// octree's occupied finest voxels.
struct Maps {
    octree_bytes: usize,
    sdf_bytes: Option<usize>,
    occupied_voxels: usize,
}

fn run_slam(flight: &Flight, kind: MapKind) -> (Samples, Vec<f64>, Maps) {
    run_slam_in(flight, kind, MapMode::ThreeD)
}

fn run_slam_in(flight: &Flight, kind: MapKind, mode: MapMode) -> (Samples, Vec<f64>, Maps) {
    let mut config = SlamConfig::default();
    config.map.kind = kind;
    config.map.mode = mode;
    // The 2D step as hector_mapping's: the grid pyramid only, no octree beside it.
    config.map.octree_in_2d_mode = mode == MapMode::ThreeD;
    config.map.mapping = MappingPolicy::Constant;
    config.map.map_resolution = 0.05;
    config.matcher.threads = env_usize("OCTOSLAM_BENCH_THREADS", config.matcher.threads);
    config.frames.base_from_laser = mount_pose(&flight.base_from_laser);
    let mut slam = Slam::new(config).expect("default config");
    slam.set_initial_pose(planar(&flight.ground_truth[0].1))
        .expect("finite pose");
    let (mut s, mut errors, mut rejected) = (Samples::default(), Vec::new(), 0usize);
    for (i, scan) in flight.scans.iter().enumerate() {
        let prior = flight.motion_priors.get(i).copied();
        // The IMU and altimeter run on their own clocks: interpolate to the scan's stamp.
        let (Some(attitude), Some(altitude)) = (
            attitude_at(&flight.attitudes, scan.stamp),
            altitude_at(&flight.altitudes, scan.stamp),
        ) else {
            continue;
        };
        let (est, step, cpu) = timed(|| slam.process(scan, &attitude, &altitude, prior));
        let Ok(est) = est else {
            rejected += 1;
            continue;
        };
        let times = est.diagnostics.times;
        s.filter.push(times.filter);
        s.matching.push(times.matching);
        s.mapping.push(times.mapping);
        s.step.push(step);
        s.step_cpu = cpu.map(|c| s.step_cpu.unwrap_or_default() + c);
        let truth = planar(&flight.ground_truth[i].1);
        errors.push((est.pose.x - truth.x).hypot(est.pose.y - truth.y));
    }
    if rejected > 0 {
        println!("{rejected} scans rejected by Slam::process");
    }
    let handle = slam.map_handle();
    let tree = handle.read().expect("the map is not poisoned");
    let maps = Maps {
        octree_bytes: tree.heap_bytes(),
        sdf_bytes: slam.sdf_map().map(|m| m.heap_bytes()),
        occupied_voxels: octoslam_tools::eval::occupied_centres(&tree).len(),
    };
    (s, errors, maps)
}

fn rmse(errors: &[f64]) -> f64 {
    (errors.iter().map(|e| e * e).sum::<f64>() / errors.len().max(1) as f64).sqrt()
}

/// The signed-distance run's rows and both maps' memory per m² of surface.
fn sdf_rows(flight: &Flight, occupancy: &Maps) {
    let (s, errors, maps) = run_slam(flight, MapKind::Sdf);
    println!("map.kind = \"sdf\" (3D volume pyramid; the octree is built as well), one run:");
    let mut rows = Rows::default();
    rows.add("registration (all levels, signed distance)", &s.matching);
    rows.add("map insertion (volume pyramid + octree)", &s.mapping);
    rows.add("whole step (Slam::process, wall clock)", &s.step);
    rows.print();
    println!(
        "tracking (sdf): {} scans registered, xy RMSE vs ground truth {:.3} m",
        errors.len(),
        rmse(&errors)
    );
    let area = occupancy.occupied_voxels as f64 * 0.05 * 0.05;
    let per_m2 = |bytes: usize| bytes as f64 / area / 1024.0;
    println!(
        "memory per m² of mapped surface ({area:.1} m², {} occupied 5 cm voxels): octree {:.1} KiB, \
         signed-distance pyramid {:.1} KiB (all levels)",
        occupancy.occupied_voxels,
        per_m2(occupancy.octree_bytes),
        per_m2(maps.sdf_bytes.unwrap_or(0)),
    );
}

/// Per-scan wall clock times, and the thread CPU time summed over all scans (`None` where
/// /proc gives none).
type Times = (Vec<Duration>, Option<Duration>);

fn time_ours(clouds: &[(Point3f, Vec<Point3f>)]) -> Times {
    let mut tree = OcTree::new(0.05).expect("resolution");
    let opts = InsertOptions::default();
    let (mut wall, mut cpu) = (Vec::new(), Some(Duration::ZERO));
    for (o, pts) in clouds {
        let (_, w, c) = timed(|| tree.insert_point_cloud(pts, *o, &opts));
        wall.push(w);
        cpu = cpu.zip(c).map(|(a, b)| a + b);
    }
    (wall, cpu)
}

#[cfg(feature = "octomap-reference")]
fn time_octomap(clouds: &[(Point3f, Vec<Point3f>)]) -> Option<Times> {
    let mut tree = RefOcTree::new(0.05);
    let (mut wall, mut cpu) = (Vec::new(), Some(Duration::ZERO));
    for (o, pts) in clouds {
        let (_, w, c) = timed(|| tree.insert_point_cloud(pts, *o, -1.0, false, false));
        wall.push(w);
        cpu = cpu.zip(c).map(|(a, b)| a + b);
    }
    Some((wall, cpu))
}

#[cfg(not(feature = "octomap-reference"))]
fn time_octomap(_: &[(Point3f, Vec<Point3f>)]) -> Option<Times> {
    None
}

/// Per-run medians and 90th percentiles of each named row, in the order first added.
#[derive(Default)]
struct Rows(Vec<(&'static str, Vec<f64>, Vec<f64>)>);

impl Rows {
    fn index(&mut self, name: &'static str) -> usize {
        match self.0.iter().position(|(n, ..)| *n == name) {
            Some(i) => i,
            None => {
                self.0.push((name, Vec::new(), Vec::new()));
                self.0.len() - 1
            }
        }
    }

    fn add(&mut self, name: &'static str, v: &[Duration]) {
        let i = self.index(name);
        self.0[i].1.push(median_ms(v));
        self.0[i].2.push(p90_ms(v));
    }

    /// A row of the mean thread CPU time per scan, `total` over `scans` (no 90th percentile:
    /// the clock's ticks are too coarse per scan); nothing without a thread CPU clock.
    fn add_cpu(&mut self, name: &'static str, total: Option<Duration>, scans: usize) {
        let Some(total) = total else { return };
        let mean = total.as_secs_f64() * 1e3 / scans.max(1) as f64;
        let i = self.index(name);
        self.0[i].1.push(mean);
        self.0[i].2.push(f64::NAN);
    }

    fn print(&self) {
        println!(
            "{:<48} {:>9} {:>9} {:>15} {:>4}",
            "stage (per scan)", "median ms", "p90 ms", "run medians ms", "runs"
        );
        for (name, medians, p90s) in &self.0 {
            let lo = medians.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = medians.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let p90 = median_of(p90s);
            let p90 = if p90.is_nan() {
                "—".to_owned()
            } else {
                format!("{p90:.3}")
            };
            println!(
                "{name:<48} {:>9.3} {p90:>9} {:>15} {:>4}",
                median_of(medians),
                format!("{lo:.3}–{hi:.3}"),
                medians.len()
            );
        }
    }
}

fn median_of(v: &[f64]) -> f64 {
    if v.iter().any(|x| x.is_nan()) {
        return f64::NAN;
    }
    let d: Vec<Duration> = v
        .iter()
        .map(|ms| Duration::from_secs_f64(ms / 1e3))
        .collect();
    median_ms(&d)
}

/// CPU model, logical cores and the load average, from /proc (Linux; "unknown" elsewhere).
fn machine() -> String {
    let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let model = cpuinfo
        .lines()
        .find_map(|l| {
            l.strip_prefix("model name")?
                .split_once(':')
                .map(|(_, m)| m.trim())
        })
        .unwrap_or("unknown CPU")
        .to_owned();
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    let load: Vec<&str> = load.split_whitespace().take(3).collect();
    format!(
        "machine: {model}, {cores} logical cores, load average {} at the start",
        load.join(" ")
    )
}

fn env_usize(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// One repetition of the flight: every row of the table, and the 3D run's tracking and maps.
fn one_run(
    flight: &Flight,
    clouds: &[(Point3f, Vec<Point3f>)],
    rows: &mut Rows,
) -> (Vec<f64>, Maps) {
    let (s, errors, maps) = run_slam(flight, MapKind::Occupancy);
    rows.add("preprocessing (filter + projection)", &s.filter);
    rows.add("registration (all levels)", &s.matching);
    rows.add("map insertion (octree, constant mapping)", &s.mapping);
    rows.add("whole step (Slam::process, wall clock)", &s.step);
    rows.add_cpu("whole step, mean thread CPU", s.step_cpu, s.step.len());
    if std::env::var("OCTOSLAM_BENCH_ONLY").as_deref() == Ok("3d") {
        return (errors, maps);
    }
    let (wall, cpu) = time_ours(clouds);
    rows.add("our OcTree::insert_point_cloud (same endpoints)", &wall);
    rows.add_cpu("our insert_point_cloud, mean thread CPU", cpu, wall.len());
    if let Some((wall, cpu)) = time_octomap(clouds) {
        rows.add("liboctomap insertPointCloud (same endpoints)", &wall);
        rows.add_cpu(
            "liboctomap insertPointCloud, mean thread CPU",
            cpu,
            wall.len(),
        );
    }
    let (grid, ..) = run_slam_in(flight, MapKind::Occupancy, MapMode::TwoD);
    rows.add("2D grid: registration", &grid.matching);
    rows.add("2D grid: map insertion", &grid.mapping);
    rows.add("2D grid: whole step (wall clock)", &grid.step);
    rows.add_cpu(
        "2D grid: whole step, mean thread CPU",
        grid.step_cpu,
        grid.step.len(),
    );
    (errors, maps)
}

fn main() {
    println!("{}", machine());
    let n = env_usize("OCTOSLAM_BENCH_SCANS", 300);
    let runs = env_usize("OCTOSLAM_BENCH_RUNS", 5).max(1);
    let world = std::env::var("OCTOSLAM_BENCH_WORLD").unwrap_or_else(|_| "office".into());
    let cfg = SimConfig {
        world: world.clone(),
        seed: 7,
        sensor: SensorModel::Utm30lx,
        duration_s: n as f64 / 40.0 + 0.01,
        ..Default::default()
    };
    let mut flight = simulate(&cfg).expect("simulated flight");
    flight.scans.truncate(n);
    let beams = flight.scans.first().map_or(0, |s| s.ranges.len());
    println!(
        "slam_stages: world {world}, {} scans of {beams} beams, 3D mode, 5 cm, constant mapping, \
         {runs} runs (median of the per-run medians)",
        flight.scans.len()
    );
    let clouds = clouds(&flight);
    let mut rows = Rows::default();
    let mut last = None;
    for _ in 0..runs {
        last = Some(one_run(&flight, &clouds, &mut rows));
    }
    rows.print();
    if time_octomap(&[]).is_none() {
        println!("liboctomap not built (run with --features octomap-reference)");
    }
    let Some((errors, maps)) = last else { return };
    println!(
        "tracking: {} scans registered, xy RMSE vs ground truth {:.3} m (3D run)",
        errors.len(),
        rmse(&errors)
    );
    if std::env::var("OCTOSLAM_BENCH_SDF").as_deref() != Ok("0") {
        sdf_rows(&flight, &maps);
    }
}
