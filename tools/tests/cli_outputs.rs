//! The binary's outputs and messages on bad paths and bad input: an output that is an input is
//! refused (under another spelling too) and the input is untouched; output paths are checked
//! before any work; no temporary file is left behind; file-reading errors name the file; a bag
//! whose every scan is unusable reports the skip counts.

#[path = "tools/hostile_bags.rs"]
mod hostile_bags;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn octoslam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_octoslam"))
        .args(args)
        .output()
        .expect("run octoslam")
}

/// Runs, insists on failure, returns stderr.
fn fails(args: &[&str]) -> String {
    let out = octoslam(args);
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        !out.status.success(),
        "octoslam {args:?} succeeded\n{stderr}"
    );
    stderr
}

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("cli_outputs")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// A 2 s simulated flight.
fn sim_bag(dir: &Path) -> PathBuf {
    let bag = dir.join("a.bag");
    let out = octoslam(&[
        "sim",
        "--world",
        "corridor",
        "--duration",
        "2",
        "--out",
        s(&bag),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    bag
}

#[test]
fn run_refuses_to_write_over_its_input_and_checks_outputs_first() {
    let dir = scratch("run");
    let bag = sim_bag(&dir);
    let before = std::fs::read(&bag).unwrap();
    assert_eq!(names(&dir), vec!["a.bag"], "sim leaves no temporary file");
    let spelled = dir.join(".").join("a.bag");
    for out in [&bag, &spelled] {
        let e = fails(&["run", "--bag", s(&bag), "--trajectory", s(out)]);
        assert!(e.contains("refusing to write over an input"), "{e}");
    }
    let e = fails(&["run", "--bag", s(&bag), "--diagnostics", s(&bag)]);
    assert!(e.contains("refusing to write over an input"), "{e}");
    let traj = dir.join("t.tum");
    let e = fails(&[
        "run",
        "--bag",
        s(&bag),
        "--trajectory",
        s(&traj),
        "--map",
        s(&dir.join("m.png")),
    ]);
    assert!(e.contains("expected .bt or .ot"), "{e}");
    let e = fails(&[
        "run",
        "--bag",
        s(&bag),
        "--trajectory",
        s(&dir.join("no/t.tum")),
    ]);
    assert!(e.contains("no such directory"), "{e}");
    let e = fails(&[
        "run",
        "--bag",
        s(&bag),
        "--trajectory",
        s(&dir.join("x.bt")),
        "--map",
        s(&dir.join("x.bt")),
    ]);
    assert!(e.contains("is also output"), "{e}");
    assert_eq!(std::fs::read(&bag).unwrap(), before);
    assert_eq!(
        names(&dir),
        vec!["a.bag"],
        "nothing written before the checks passed"
    );
    let map = dir.join("m.bt");
    let out = octoslam(&[
        "run",
        "--bag",
        s(&bag),
        "--trajectory",
        s(&traj),
        "--map",
        s(&map),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(names(&dir), vec!["a.bag", "m.bt", "t.tum"]);
}

#[test]
fn sim_checks_its_outputs_before_simulating() {
    let dir = scratch("sim");
    let bag = dir.join("b.bag");
    let e = fails(&[
        "sim",
        "--world",
        "corridor",
        "--duration",
        "2",
        "--out",
        s(&bag),
        "--ground-truth-tum",
        s(&dir.join("no/gt.tum")),
    ]);
    assert!(e.contains("no such directory"), "{e}");
    let e = fails(&[
        "sim",
        "--world",
        "corridor",
        "--out",
        s(&bag),
        "--ground-truth-tum",
        s(&bag),
    ]);
    assert!(e.contains("is also output"), "{e}");
    let e = fails(&[
        "sim",
        "--world",
        "corridor",
        "--duration",
        "86400",
        "--sensor",
        "utm30lx",
        "--out",
        s(&bag),
    ]);
    assert!(e.contains("over the memory budget"), "{e}");
    assert!(names(&dir).is_empty());
}

#[test]
fn every_scan_unusable_reports_the_counts() {
    use hostile_bags::*;
    use octoslam_tools::io::msg_defs;
    use octoslam_tools::io::ros_msg::{LaserScanMsg, RosMessage};
    let bad = LaserScanMsg {
        angle_increment: f32::NAN,
        range_max: 10.0,
        ranges: vec![1.0; 4],
        ..Default::default()
    };
    let mut content = connection(0, "/scan", msg_defs::LASER_SCAN);
    for k in 0..4 {
        let t = octoslam_tools::io::RosTime {
            sec: 1 + k,
            nsec: 0,
        };
        content.extend(message(0, t, &bad.encode().unwrap()));
    }
    let dir = scratch("skips");
    let path = dir.join("bad.bag");
    std::fs::write(
        &path,
        bag(&chunk("none", content.len() as u32, &content), &[]),
    )
    .unwrap();
    let e = fails(&["run", "--bag", s(&path)]);
    assert!(
        e.contains("none of the 4 sensor_msgs/LaserScan messages on /scan"),
        "{e}"
    );
    assert!(
        e.contains("skipped 4 messages: LaserScan with non-finite limits"),
        "{e}"
    );
}

#[test]
fn tree_and_graph_errors_name_the_file() {
    let dir = scratch("trees");
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data");
    let bt = dir.join("t.bt");
    std::fs::copy(data.join("tiny.bt"), &bt).unwrap();
    let e = fails(&["convert", s(&bt), s(&bt)]);
    assert!(e.contains("refusing to write over an input"), "{e}");
    let garbage = dir.join("garbage.bt");
    std::fs::write(
        &garbage,
        b"# Octomap OcTree binary file\nres 0.1\ndata\n\xff\xff",
    )
    .unwrap();
    let e = fails(&["convert", s(&garbage), s(&dir.join("o.ot"))]);
    assert!(e.contains(s(&garbage)), "{e}");
    let e = fails(&["convert", s(&dir.join("missing.ot"))]);
    assert!(e.contains("missing.ot"), "{e}");
    let graph = dir.join("g.graph");
    std::fs::write(&graph, [0xffu8; 20]).unwrap();
    let e = fails(&["graph2tree", "-i", s(&graph), "-o", s(&dir.join("g.bt"))]);
    assert!(e.contains(s(&graph)), "{e}");
    let e = fails(&["graph2tree", "-i", s(&graph), "-o", s(&graph)]);
    assert!(e.contains("refusing to write over an input"), "{e}");
    assert_eq!(names(&dir), vec!["g.graph", "garbage.bt", "t.bt"]);
}

#[test]
fn eval_names_the_line_of_a_quaternion_that_does_not_normalise() {
    let dir = scratch("eval");
    let a = dir.join("a.tum");
    std::fs::write(&a, "1 0 0 0 0 0 0 1\n2 0 0 0 1e200 1e200 0 0\n").unwrap();
    let e = fails(&["eval", "--estimate", s(&a), "--ground-truth", s(&a)]);
    assert!(
        e.contains("TUM line 2") && e.contains("does not normalise"),
        "{e}"
    );
}
