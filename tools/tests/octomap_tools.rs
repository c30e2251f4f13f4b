//! `octoslam graph2tree` / `convert` against Debian's `graph2tree` / `convert_octree` (package
//! octomap-tools): same arguments → the same files, byte for byte, and the same statistics.
//! Skips (with a note) when the tools are missing, unless `OCTOSLAM_REQUIRE_REFERENCE=1`.

use std::path::{Path, PathBuf};
use std::process::Command;

use octoslam::octree::io::ScanGraph;
use octoslam::octree::octomath::{Pose6D, Quaternion};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

fn have_tool(name: &str) -> bool {
    let found = Command::new("sh")
        .arg("-c")
        .arg(format!("command -v {name}"))
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        assert!(
            std::env::var("OCTOSLAM_REQUIRE_REFERENCE").is_err(),
            "{name} (octomap-tools) is required but missing"
        );
        eprintln!("skipping: {name} not installed (apt-get install octomap-tools)");
    }
    found
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("octoslam-tools-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn run(cmd: &mut Command) -> String {
    let out = cmd.output().expect("run");
    assert!(
        out.status.success(),
        "{cmd:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The printed statistics without the timing lines.
fn stats(stdout: &str) -> Vec<String> {
    stdout
        .lines()
        .filter(|l| {
            l.starts_with("Tree size")
                || l.starts_with("Memory")
                || l.starts_with("Full grid")
                || l.starts_with("Size")
        })
        .map(str::to_string)
        .collect()
}

fn graph2tree_both(graph: &Path, args: &[String], tag: &str) {
    let theirs = tmp(&format!("{tag}_theirs.bt"));
    let ours = tmp(&format!("{tag}_ours.bt"));
    let out_t = run(Command::new("graph2tree")
        .arg("-i")
        .arg(graph)
        .arg("-o")
        .arg(&theirs)
        .args(args));
    let out_o = run(Command::new(env!("CARGO_BIN_EXE_octoslam"))
        .arg("graph2tree")
        .arg("-i")
        .arg(graph)
        .arg("-o")
        .arg(&ours)
        .args(args));
    for suffix in ["", ".ot", "_ml.ot"] {
        let a = std::fs::read(format!("{}{suffix}", theirs.display())).unwrap();
        let b = std::fs::read(format!("{}{suffix}", ours.display())).unwrap();
        assert!(
            a == b,
            "{tag} {args:?}: output{suffix} differs ({} vs {} bytes)",
            a.len(),
            b.len()
        );
    }
    assert_eq!(
        stats(&out_t),
        stats(&out_o),
        "{tag} {args:?}: printed statistics"
    );
}

fn random_graph(r: &mut StdRng, path: &Path) {
    let mut g = ScanGraph::new();
    for _ in 0..r.random_range(1..4) {
        let n = r.random_range(50..400);
        let points = (0..n)
            .map(|_| std::array::from_fn(|_| r.random_range(-4.0f32..4.0)))
            .collect();
        let trans = std::array::from_fn(|_| r.random_range(-1.0f32..1.0));
        let rot = Quaternion::from_rpy(
            r.random_range(-0.5..0.5),
            r.random_range(-0.5..0.5),
            r.random_range(-3.0..3.0),
        );
        g.add_node(points, Pose6D::new(trans, rot));
    }
    g.connect_previous();
    std::fs::write(path, g.to_bytes().unwrap()).unwrap();
}

fn random_args(r: &mut StdRng) -> Vec<String> {
    let mut a = vec![
        "-res".to_string(),
        ["0.1", "0.05", "0.2", "0.08", "0.03333"][r.random_range(0..5)].to_string(),
    ];
    let mut flag = |on: bool, f: &[&str]| {
        if on {
            a.extend(f.iter().map(|s| s.to_string()));
        }
    };
    flag(r.random_bool(0.3), &["-m", "2.5"]);
    flag(r.random_bool(0.3), &["-discretize"]);
    flag(r.random_bool(0.2), &["-simple"]);
    flag(r.random_bool(0.2), &["-compressML"]);
    flag(r.random_bool(0.2), &["-g"]);
    flag(r.random_bool(0.2), &["-n", "2"]);
    flag(r.random_bool(0.15), &["-clamping", "0.2", "0.9"]);
    flag(r.random_bool(0.15), &["-sensor", "0.35", "0.8"]);
    a
}

#[test]
fn graph2tree_matches_debian_on_the_sample_and_random_graphs() {
    if !have_tool("graph2tree") {
        return;
    }
    let sample = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/data/spherical_scan.graph"
    ));
    for (i, args) in [
        &["-res", "0.1"][..],
        &["-res", "0.05", "-m", "3.0"],
        &["-res", "0.05", "-discretize"],
        &["-res", "0.1", "-simple"],
    ]
    .iter()
    .enumerate()
    {
        let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        graph2tree_both(&sample, &args, &format!("sample{i}"));
    }
    let mut r = StdRng::seed_from_u64(42);
    let n = 25;
    for i in 0..n {
        let g = tmp(&format!("random{i}.graph"));
        random_graph(&mut r, &g);
        graph2tree_both(&g, &random_args(&mut r), &format!("random{i}"));
    }
    println!("graph2tree: 4 sample runs + {n} random graphs identical to Debian's graph2tree");
}

#[test]
fn graph2tree_reproduces_the_golden_files() {
    let sample = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/data/spherical_scan.graph"
    );
    for res in ["0.1", "0.05"] {
        let out = tmp(&format!("golden{res}.bt"));
        run(Command::new(env!("CARGO_BIN_EXE_octoslam"))
            .args(["graph2tree", "-i", sample, "-o"])
            .arg(&out)
            .args(["-res", res]));
        for suffix in ["", ".ot", "_ml.ot"] {
            let golden = std::fs::read(format!(
                "{}/../tests/data/spherical_scan_res{res}.bt{suffix}",
                env!("CARGO_MANIFEST_DIR")
            ))
            .unwrap();
            let ours = std::fs::read(format!("{}{suffix}", out.display())).unwrap();
            assert!(
                golden == ours,
                "res {res}: {suffix} differs from the golden file"
            );
        }
    }
}

#[test]
fn convert_matches_convert_octree() {
    if !have_tool("convert_octree") {
        return;
    }
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data");
    for (input, out_ext) in [
        ("geb079.bt", "ot"),
        ("geb079.bt", "bt"),
        ("insertscan.ot", "bt"),
        ("insertscan.ot", "ot"),
        ("tiny.ot", "bt"),
    ] {
        let src = format!("{data}/{input}");
        let theirs = tmp(&format!("conv_theirs_{input}.{out_ext}"));
        let ours = tmp(&format!("conv_ours_{input}.{out_ext}"));
        run(Command::new("convert_octree").arg(&src).arg(&theirs));
        run(Command::new(env!("CARGO_BIN_EXE_octoslam"))
            .arg("convert")
            .arg(&src)
            .arg(&ours));
        assert!(
            std::fs::read(&theirs).unwrap() == std::fs::read(&ours).unwrap(),
            "convert {input} -> .{out_ext}"
        );
    }
}

#[test]
fn compare_prints_the_same_kld_as_compare_octrees() {
    if !have_tool("compare_octrees") {
        return;
    }
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data");
    for (a, b) in [
        (
            "spherical_scan_res0.1.bt.ot",
            "spherical_scan_res0.1.bt_ml.ot",
        ),
        (
            "spherical_scan_res0.05.bt.ot",
            "spherical_scan_res0.05.bt_ml.ot",
        ),
    ] {
        let (a, b) = (format!("{data}/{a}"), format!("{data}/{b}"));
        let theirs = run(Command::new("compare_octrees").arg(&a).arg(&b));
        let ours = run(Command::new(env!("CARGO_BIN_EXE_octoslam"))
            .arg("compare")
            .arg(&a)
            .arg(&b));
        let kld = |s: &str| {
            s.lines()
                .find(|l| l.starts_with("KLD: "))
                .map(str::to_string)
        };
        assert!(
            kld(&theirs).is_some(),
            "compare_octrees printed no KLD: {theirs}"
        );
        assert_eq!(kld(&ours), kld(&theirs), "{a} vs {b}");
        let leafs = |s: &str| {
            s.lines()
                .find(|l| l.starts_with("Expanded num. leafs"))
                .map(str::to_string)
        };
        assert_eq!(leafs(&ours), leafs(&theirs));
    }
}

#[test]
fn info_prints_the_statistics() {
    let geb = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/geb079.bt");
    let out = run(Command::new(env!("CARGO_BIN_EXE_octoslam")).args(["info", geb]));
    for needle in [
        "nodes: 532566 (428144 leafs, 104422 inner)",
        "leafs: 143729 occupied, 284415 free",
        "depth 13",
        "depth 16 (0.08 m): 381096",
        "memoryUsage (OctoMap formula): 15204384 byte",
        "octoslam real memory:",
    ] {
        assert!(out.contains(needle), "missing {needle:?} in:\n{out}");
    }
}
