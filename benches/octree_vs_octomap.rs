//! Our octree against Debian's liboctomap 1.9.7 on the same inputs, in the same process:
//! per workload both times, the ratio, node counts and bytes per node.
//!
//! `cargo bench --features octomap-reference --bench octree_vs_octomap` (without the feature
//! only our column is printed). Environment:
//! - `OCTOSLAM_BENCH_SCANS=N`: simulated stream length (default 1000);
//! - `OCTOSLAM_BENCH_QUICK=1`: skip the 2.5 cm stream;
//! - `OCTOSLAM_BENCH_ONLY=a,b,p`: run only these workload groups (default all; `c` and `d` need
//!   the maps of `a`/`b`, so they run with them);
//! - `OCTOSLAM_BENCH_NO_REF=1`: skip OctoMap's column (for profiling ours alone).
//!
//! Workloads: (a) `scan.dat` at 0.2/0.1/0.05 m; (b) 1,000 simulated UTM-30LX scans
//! (1081 beams, 270°) of a flight through the office world at 0.05/0.025 m; (c) random `search`
//! and `castRay` on those maps; (d) `.bt`/`.ot` write and read of the largest map (by nodes);
//! (p) the parallel insertion path on 1 and 2 threads (same trees as the serial path).

use std::io::Read;
use std::time::Instant;

use octoslam::octree::{InsertOptions, OcTree, Point3f};
use octoslam_tools::sim::{simulate, SensorModel, SimConfig};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

#[cfg(feature = "octomap-reference")]
use octomap_ref::RefOcTree;

/// One printed row.
struct Row {
    name: String,
    ours_s: f64,
    theirs_s: Option<f64>,
    nodes: usize,
    ours_bytes_per_node: f64,
    theirs_bytes_per_node: Option<(f64, f64)>,
}

fn print_header() {
    println!(
        "{:<44} {:>10} {:>10} {:>7} {:>10} {:>8} {:>16}",
        "workload", "ours [s]", "OctoMap", "ratio", "nodes", "B/node", "OctoMap B/node"
    );
}

fn print_row(r: &Row) {
    let theirs = r.theirs_s.map_or("-".to_string(), |t| format!("{t:.4}"));
    let ratio = r
        .theirs_s
        .map_or("-".to_string(), |t| format!("{:.1}x", t / r.ours_s));
    let tb = r
        .theirs_bytes_per_node
        .map_or("-".to_string(), |(f, h)| format!("{f:.1} / {h:.1}"));
    let ob = if r.ours_bytes_per_node > 0.0 {
        format!("{:.2}", r.ours_bytes_per_node)
    } else {
        "-".into()
    };
    println!(
        "{:<44} {:>10.4} {:>10} {:>7} {:>10} {:>8} {:>16}",
        r.name, r.ours_s, theirs, ratio, r.nodes, ob, tb
    );
}

/// True unless `OCTOSLAM_BENCH_NO_REF` is set (the OctoMap column is wanted).
#[cfg(feature = "octomap-reference")]
fn with_reference() -> bool {
    std::env::var_os("OCTOSLAM_BENCH_NO_REF").is_none()
}

/// True when workload group `g` is selected by `OCTOSLAM_BENCH_ONLY` (or no filter is set).
fn selected(g: &str) -> bool {
    std::env::var("OCTOSLAM_BENCH_ONLY").map_or(true, |s| s.split(',').any(|x| x.trim() == g))
}

fn time<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = Instant::now();
    let v = f();
    (v, t.elapsed().as_secs_f64())
}

fn scan_dat() -> Vec<Point3f> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/scan.dat.bz2");
    let mut text = String::new();
    bzip2::read::BzDecoder::new(std::fs::File::open(path).expect("tests/data/scan.dat.bz2"))
        .read_to_string(&mut text)
        .expect("bz2");
    let v: Vec<f32> = text
        .split_whitespace()
        .map_while(|t| t.parse().ok())
        .collect();
    v.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect()
}

/// (origin, endpoints in the map frame) per scan of a simulated UTM-30LX flight.
fn scan_stream(n: usize) -> Vec<(Point3f, Vec<Point3f>)> {
    let cfg = SimConfig {
        world: "office".into(),
        seed: 7,
        sensor: SensorModel::Utm30lx,
        duration_s: n as f64 / 40.0 + 0.01,
        ..Default::default()
    };
    let flight = simulate(&cfg).expect("simulated flight");
    let mut out = Vec::with_capacity(n);
    for (scan, (_, map_from_base)) in flight.scans.iter().zip(&flight.ground_truth).take(n) {
        let map_from_laser = map_from_base * flight.base_from_laser;
        let o = map_from_laser.translation.vector;
        let mut pts = Vec::with_capacity(scan.ranges.len());
        for (i, &r) in scan.ranges.iter().enumerate() {
            let r = f64::from(r);
            if !(r.is_finite() && r >= scan.range_min && r < scan.range_max) {
                continue;
            }
            let a = scan.angle_min + i as f64 * scan.angle_increment;
            let d = nalgebra::Point3::new(r * a.cos(), r * a.sin(), 0.0);
            let p = map_from_laser * d;
            pts.push([p.x as f32, p.y as f32, p.z as f32]);
        }
        out.push(([o.x as f32, o.y as f32, o.z as f32], pts));
    }
    out
}

#[cfg(feature = "octomap-reference")]
fn reference_bytes(t: &RefOcTree) -> (f64, f64) {
    let n = t.size();
    let inner = n - t.num_leaf_nodes();
    // glibc's real heap for OctoMap's layout: 32 B per node, 80 B per child array
    // (docs/octomap-compat.md §9.3)
    (
        t.memory_usage() as f64 / n as f64,
        (32 * n + 80 * inner) as f64 / n as f64,
    )
}

fn insert_workload(name: &str, res: f64, scans: &[(Point3f, Vec<Point3f>)]) -> (Row, OcTree) {
    let mut ours = OcTree::new(res).unwrap();
    let opts = InsertOptions::default();
    let (_, ours_s) = time(|| {
        for (o, pts) in scans {
            ours.insert_point_cloud(pts, *o, &opts);
        }
    });
    #[cfg_attr(not(feature = "octomap-reference"), allow(unused_mut))] // filled in with liboctomap
    let mut row = Row {
        name: name.into(),
        ours_s,
        theirs_s: None,
        nodes: ours.size(),
        ours_bytes_per_node: ours.heap_bytes() as f64 / ours.size() as f64,
        theirs_bytes_per_node: None,
    };
    #[cfg(feature = "octomap-reference")]
    if with_reference() {
        let mut theirs = RefOcTree::new(res);
        let (_, t) = time(|| {
            for (o, pts) in scans {
                theirs.insert_point_cloud(pts, *o, -1.0, false, false);
            }
        });
        assert_eq!(theirs.size(), ours.size(), "{name}: node counts differ");
        assert!(
            theirs.write_binary_const() == ours.write_bt_const(),
            "{name}: trees differ"
        );
        row.theirs_s = Some(t);
        row.theirs_bytes_per_node = Some(reference_bytes(&theirs));
    }
    (row, ours)
}

fn random_points(t: &OcTree, n: usize, seed: u64) -> Vec<Point3f> {
    let (lo, hi) = t.metric_bounds();
    let mut r = StdRng::seed_from_u64(seed);
    (0..n)
        .map(|_| std::array::from_fn(|i| r.random_range(lo[i]..hi[i]) as f32))
        .collect()
}

fn query_workloads(label: &str, ours: &OcTree, scans: &[(Point3f, Vec<Point3f>)]) -> Vec<Row> {
    let pts = random_points(ours, 1_000_000, 1);
    let (hits, ours_s) = time(|| {
        pts.iter()
            .filter(|&&p| matches!(ours.search_point(p, 0), Ok(Some(_))))
            .count()
    });
    #[cfg_attr(not(feature = "octomap-reference"), allow(unused_mut))] // filled in with liboctomap
    let mut search = Row {
        name: format!("{label}: 1M random search"),
        ours_s,
        theirs_s: None,
        nodes: hits,
        ours_bytes_per_node: 0.0,
        theirs_bytes_per_node: None,
    };
    let mut r = StdRng::seed_from_u64(2);
    let rays: Vec<(Point3f, Point3f)> = (0..20_000)
        .map(|_| {
            (
                scans[r.random_range(0..scans.len())].0,
                std::array::from_fn(|_| r.random_range(-1.0f32..1.0)),
            )
        })
        .collect();
    let (n_hit, ours_s) = time(|| {
        rays.iter()
            .filter(|(o, d)| ours.cast_ray(*o, *d, true, 30.0).is_ok_and(|c| c.hit))
            .count()
    });
    #[cfg_attr(not(feature = "octomap-reference"), allow(unused_mut))] // filled in with liboctomap
    let mut cast = Row {
        name: format!("{label}: 20k castRay (30 m)"),
        ours_s,
        theirs_s: None,
        nodes: n_hit,
        ours_bytes_per_node: 0.0,
        theirs_bytes_per_node: None,
    };
    #[cfg(feature = "octomap-reference")]
    if with_reference() {
        let theirs = RefOcTree::read_ot(&ours.write_ot()).unwrap();
        let (h, t) = time(|| {
            pts.iter()
                .filter(|&&p| theirs.search_point(p, 0).is_some())
                .count()
        });
        assert_eq!(h, hits);
        search.theirs_s = Some(t);
        let (h, t) = time(|| {
            rays.iter()
                .filter(|(o, d)| theirs.cast_ray(*o, *d, true, 30.0).0)
                .count()
        });
        assert_eq!(h, n_hit);
        cast.theirs_s = Some(t);
    }
    vec![search, cast]
}

fn io_workloads(label: &str, ours: &OcTree) -> Vec<Row> {
    let mut rows = Vec::new();
    let (bt, w_bt) = time(|| ours.write_bt_const());
    let (ot, w_ot) = time(|| ours.write_ot());
    let (_, r_bt) = time(|| OcTree::from_bt(&bt).unwrap());
    let (_, r_ot) = time(|| OcTree::from_ot(&ot).unwrap());
    let n = ours.size();
    for (what, s) in [
        ("write .bt", w_bt),
        ("write .ot", w_ot),
        ("read .bt", r_bt),
        ("read .ot", r_ot),
    ] {
        rows.push(Row {
            name: format!("{label}: {what}"),
            ours_s: s,
            theirs_s: None,
            nodes: n,
            ours_bytes_per_node: 0.0,
            theirs_bytes_per_node: None,
        });
    }
    #[cfg(feature = "octomap-reference")]
    if with_reference() {
        let mut theirs = RefOcTree::read_ot(&ot).unwrap();
        rows[0].theirs_s = Some(time(|| theirs.write_binary_const()).1);
        rows[1].theirs_s = Some(time(|| theirs.write_ot()).1);
        rows[2].theirs_s = Some(time(|| RefOcTree::read_binary(&bt, 0.1).unwrap()).1);
        rows[3].theirs_s = Some(time(|| RefOcTree::read_ot(&ot).unwrap()).1);
        theirs.clear();
    }
    rows
}

/// Time of inserting `scans` with `insert_point_cloud_parallel` on a pool of `threads`.
fn parallel_insert(res: f64, scans: &[(Point3f, Vec<Point3f>)], threads: usize) -> (OcTree, f64) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("rayon pool");
    let mut tree = OcTree::new(res).unwrap();
    let opts = InsertOptions::default();
    let (_, s) = time(|| {
        pool.install(|| {
            for (o, pts) in scans {
                tree.insert_point_cloud_parallel(pts, *o, &opts);
            }
        })
    });
    (tree, s)
}

/// (p): the parallel path on 1 and 2 threads; "ratio" is the 2-thread speedup, and both trees
/// are checked byte-identical to the serial path's.
/// Scans as (sensor origin, endpoints), all in the map frame (m).
type Scans = [(Point3f, Vec<Point3f>)];

fn parallel_workloads(cloud: &Scans, stream: &Scans) {
    let cases: [(&str, f64, &Scans); 2] =
        [("scan.dat", 0.05, cloud), ("UTM-30LX stream", 0.05, stream)];
    println!("    (p) rows: 'ours' = 2 threads, 'OctoMap' column = 1 thread, ratio = speedup");
    for (what, res, scans) in cases {
        let mut serial = OcTree::new(res).unwrap();
        for (o, pts) in scans {
            serial.insert_point_cloud(pts, *o, &InsertOptions::default());
        }
        let (one, t1) = parallel_insert(res, scans, 1);
        let (two, t2) = parallel_insert(res, scans, 2);
        let bytes = serial.write_ot();
        assert!(
            one.write_ot() == bytes && two.write_ot() == bytes,
            "{what}: parallel tree differs"
        );
        print_row(&Row {
            name: format!("(p) {what} @ {res} m: 2 threads vs 1"),
            ours_s: t2,
            theirs_s: Some(t1),
            nodes: two.size(),
            ours_bytes_per_node: 0.0,
            theirs_bytes_per_node: None,
        });
    }
}

/// Keeps the map with the most nodes (the I/O workload's input) and its label.
fn keep_largest(largest: &mut Option<(String, OcTree)>, label: String, tree: OcTree) {
    if largest
        .as_ref()
        .map_or(true, |(_, t)| tree.size() > t.size())
    {
        *largest = Some((label, tree));
    }
}

fn main() {
    if cfg!(not(feature = "octomap-reference")) {
        println!("note: built without --features octomap-reference: no OctoMap column (needs liboctomap-dev)");
    }
    let n_scans: usize = std::env::var("OCTOSLAM_BENCH_SCANS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let quick = std::env::var("OCTOSLAM_BENCH_QUICK").is_ok();
    print_header();
    let cloud = vec![([0.0f32; 3], scan_dat())];
    let mut largest = None;
    if selected("a") {
        for res in [0.2, 0.1, 0.05] {
            let (row, tree) = insert_workload(
                &format!("(a) scan.dat insertPointCloud @ {res} m"),
                res,
                &cloud,
            );
            print_row(&row);
            keep_largest(&mut largest, format!("scan.dat {res} m map"), tree);
        }
    }
    let stream = scan_stream(n_scans);
    let stream_res = if quick { vec![0.05] } else { vec![0.05, 0.025] };
    for &res in stream_res.iter().filter(|_| selected("b")) {
        let (row, tree) = insert_workload(
            &format!("(b) {n_scans} UTM-30LX scans @ {res} m"),
            res,
            &stream,
        );
        print_row(&row);
        println!(
            "    per scan: ours {:.3} ms{}",
            1e3 * row.ours_s / n_scans as f64,
            row.theirs_s.map_or(String::new(), |t| format!(
                ", OctoMap {:.3} ms",
                1e3 * t / n_scans as f64
            ))
        );
        for q in query_workloads(&format!("(c) {res} m map"), &tree, &stream) {
            print_row(&q);
        }
        keep_largest(&mut largest, format!("stream {res} m map"), tree);
    }
    if let Some((label, tree)) = largest {
        for r in io_workloads(&format!("(d) {label}"), &tree) {
            print_row(&r);
        }
    }
    if selected("p") {
        parallel_workloads(&cloud, &stream);
    }
}
