//! The hostile inputs that used to exhaust memory, through the real binary, each with its peak
//! resident set (the child's `ru_maxrss` from `wait4`) bounded and within 10 s:
//! - a bag of bz2 chunks that inflate ≈ 400-fold (`run --max-memory 64M` → a budget error);
//! - an lz4 chunk that announces 1000 bytes and inflates to 2 GiB (an error at byte 1001);
//! - a TUM file of 25 000 equal stamps (`eval`: matched without listing 6 × 10⁸ candidates);
//! - `demo --trials 4294967295` (refused before any allocation);
//! - a gzip CARMEN log inflating ≈ 1000-fold (`run --carmen --max-memory 16M` → a budget error);
//! - a ScanGraph whose end points lie 1.5 km away (`graph2tree` → the octree's budget error);
//! - `compare` of a tree whose root is one pruned leaf (2⁴⁸ nodes expanded → refused).

#[path = "tools/hostile_bags.rs"]
mod hostile_bags;

use hostile_bags::*;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// What a finished child did.
struct Run {
    success: bool,
    stdout: String,
    stderr: String,
    max_rss_mb: f64,
    wall: Duration,
}

/// Runs the binary and reaps it with `wait4` to read its peak resident set.
// The child is reaped by `libc::wait4` below (which also reads its peak RSS), not by `wait()`.
#[allow(clippy::zombie_processes)]
fn octoslam(args: &[&str]) -> Run {
    let started = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_octoslam"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run octoslam");
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let mut stderr = String::new();
    let _ = err.read_to_string(&mut stderr);
    let stdout = reader.join().unwrap();
    let (mut status, mut usage) = (0, unsafe { std::mem::zeroed::<libc::rusage>() });
    // SAFETY: the pid is our own unreaped child; status and usage are valid out-pointers.
    let pid = unsafe { libc::wait4(child.id() as i32, &mut status, 0, &mut usage) };
    assert_eq!(pid, child.id() as i32, "wait4");
    Run {
        success: libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0,
        stdout,
        stderr,
        max_rss_mb: usage.ru_maxrss as f64 / 1024.0,
        wall: started.elapsed(),
    }
}

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("memory_budget")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn within(run: &Run, rss_mb: f64, what: &str) {
    println!(
        "{what}: max RSS {:.1} MB, {:.2} s",
        run.max_rss_mb,
        run.wall.as_secs_f64()
    );
    assert!(
        run.max_rss_mb < rss_mb,
        "{what}: max RSS {:.1} MB\n{}",
        run.max_rss_mb,
        run.stderr
    );
    assert!(run.wall < Duration::from_secs(10), "{what}: {:?}", run.wall);
}

#[test]
fn bz2_bomb_stops_at_the_budget() {
    // 100 chunks × 2000 scans × 1000 beams: ≈ 800 MB decoded from ≈ 100 kB.
    let bag = scratch("bz2").join("bomb.bag");
    std::fs::write(&bag, bz2_bomb(100, 2000, 1000)).unwrap();
    let run = octoslam(&["run", "--bag", bag.to_str().unwrap(), "--max-memory", "64M"]);
    assert!(!run.success);
    assert!(
        run.stderr
            .contains("over the memory budget of 67108864 bytes"),
        "{}",
        run.stderr
    );
    assert!(run.stderr.contains("chunk at offset"), "{}", run.stderr);
    within(&run, 160.0, "bz2 bomb, --max-memory 64M");
}

#[test]
fn lz4_chunk_lying_about_its_size_fails_at_the_announcement() {
    let bag = scratch("lz4").join("bomb.bag");
    std::fs::write(&bag, bag_of_chunk("lz4", 1000, &lz4_zeros(2 << 30))).unwrap();
    let run = octoslam(&["run", "--bag", bag.to_str().unwrap()]);
    assert!(!run.success);
    assert!(
        run.stderr.contains("inflates past the 1000 bytes"),
        "{}",
        run.stderr
    );
    within(&run, 64.0, "lz4 chunk of 2 GiB announcing 1000 bytes");
}

fn bag_of_chunk(compression: &str, size: u32, data: &[u8]) -> Vec<u8> {
    bag(&chunk(compression, size, data), &[])
}

#[test]
fn equal_stamps_are_matched_in_bounded_memory() {
    let tum = scratch("eval").join("equal.tum");
    let lines: String = (0..25_000)
        .map(|k| format!("1.0 {k} 0 0 0 0 0 1\n"))
        .collect();
    assert!(lines.len() > 400_000);
    std::fs::write(&tum, lines).unwrap();
    let t = tum.to_str().unwrap();
    let run = octoslam(&["eval", "--estimate", t, "--ground-truth", t]);
    assert!(run.success, "{}", run.stderr);
    assert!(
        run.stdout
            .contains("25000 of 25000 estimated poses matched"),
        "{}",
        run.stdout
    );
    within(&run, 96.0, "eval of 25 000 equal stamps");
}

#[test]
fn huge_trial_counts_are_refused() {
    let out = scratch("demo");
    let run = octoslam(&[
        "demo",
        "--trials",
        "4294967295",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!run.success);
    assert!(
        run.stderr.contains("--trials 4294967295: give 1 to 1000"),
        "{}",
        run.stderr
    );
    let run2 = octoslam(&[
        "demo",
        "--trials",
        "1000",
        "--duration",
        "3600",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        run2.stderr.contains("over the memory budget"),
        "{}",
        run2.stderr
    );
    within(&run, 64.0, "demo --trials 4294967295");
    within(&run2, 64.0, "demo --trials 1000 --duration 3600");
}

#[test]
fn carmen_gzip_bomb_stops_at_the_budget() {
    use std::io::Write;
    let log = scratch("carmen").join("bomb.log.gz");
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    let line = [b"# ".as_slice(), &[b'x'; 4093], b"\n"].concat();
    for _ in 0..(24 << 10) {
        gz.write_all(&line).unwrap(); // 96 MiB of comments
    }
    std::fs::write(&log, gz.finish().unwrap()).unwrap();
    let run = octoslam(&[
        "run",
        "--carmen",
        log.to_str().unwrap(),
        "--max-memory",
        "16M",
    ]);
    assert!(!run.success);
    assert!(
        run.stderr.contains("CARMEN log (decompressed, line")
            && run
                .stderr
                .contains("over the memory budget of 16777216 bytes"),
        "{}",
        run.stderr
    );
    within(&run, 48.0, "CARMEN gzip bomb, --max-memory 16M");
}

/// A ScanGraph of one node: `n` end points on a circle of `radius` (m), identity pose.
fn graph_bytes(n: usize, radius: f32) -> Vec<u8> {
    use octoslam::octree::io::ScanGraph;
    use octoslam::octree::octomath::Pose6D;
    let points = (0..n)
        .map(|i| {
            let a = i as f32 / n as f32 * std::f32::consts::TAU;
            [radius * a.cos(), radius * a.sin(), 1.0]
        })
        .collect();
    let mut g = ScanGraph::new();
    g.add_node(points, Pose6D::IDENTITY);
    g.to_bytes().unwrap()
}

#[test]
fn kilometre_far_scan_graph_is_refused_by_the_octree_budget() {
    let dir = scratch("graph2tree");
    let graph = dir.join("far.graph");
    std::fs::write(&graph, graph_bytes(100_000, 1500.0)).unwrap();
    let out = dir.join("far.bt");
    let (g, o) = (graph.to_str().unwrap(), out.to_str().unwrap());
    let run = octoslam(&["graph2tree", "-i", g, "-o", o, "-res", "0.05"]);
    assert!(!run.success);
    assert!(
        run.stderr.contains("scan 1: ") && run.stderr.contains("max_memory_bytes"),
        "{}",
        run.stderr
    );
    within(&run, 96.0, "graph2tree, 10^5 end points 1.5 km away");
    let simple = octoslam(&[
        "graph2tree",
        "-i",
        g,
        "-o",
        o,
        "-res",
        "0.05",
        "-simple",
        "--max-memory",
        "256M",
    ]);
    assert!(
        !simple.success && simple.stderr.contains("over the memory budget"),
        "{}",
        simple.stderr
    );
    within(&simple, 96.0, "graph2tree -simple, --max-memory 256M");
}

#[test]
fn compare_refuses_to_expand_a_pruned_root() {
    let dir = scratch("compare");
    // A .ot whose root is a leaf: header, then the root's log-odds and an empty child mask.
    let mut ot = b"# Octomap OcTree file\nid OcTree\nsize 1\nres 0.1\ndata\n".to_vec();
    ot.extend_from_slice(&1.0f32.to_le_bytes());
    ot.push(0);
    let tree = dir.join("root.ot");
    std::fs::write(&tree, ot).unwrap();
    let t = tree.to_str().unwrap();
    let run = octoslam(&["compare", t, t]);
    assert!(!run.success);
    assert!(
        run.stderr.contains("would take") && run.stderr.contains("--max-memory"),
        "{}",
        run.stderr
    );
    within(&run, 64.0, "compare of a pruned root");
}
