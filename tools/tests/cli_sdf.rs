//! The signed-distance maps on the command line: `run --map-kind sdf` writes the map, its zero
//! crossing and both pictures (and refuses those outputs without `--map-kind sdf`);
//! `sdf-view` draws a saved map again; `eval --map M.sdf --world W` scores it; `demo --maps
//! occupancy,sdf` adds the SDF rows and pictures.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use octoslam_tools::report::check_png;

fn octoslam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_octoslam"))
        .args(args)
        .output()
        .expect("run octoslam")
}

/// Runs, insists on success, returns stdout.
fn ok(args: &[&str]) -> String {
    let out = octoslam(args);
    assert!(
        out.status.success(),
        "octoslam {args:?} failed\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("cli_sdf")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn assert_png(path: &Path) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    check_png(&bytes).unwrap();
}

#[test]
fn run_view_and_eval_a_signed_distance_map() {
    let dir = scratch("run");
    let bag = dir.join("a.bag");
    ok(&[
        "sim",
        "--world",
        "corridor",
        "--duration",
        "3",
        "--out",
        s(&bag),
    ]);
    let gt = dir.join("gt.tum");
    for mode in ["3d", "2d"] {
        let (sdf, bt) = (
            dir.join(format!("{mode}.sdf")),
            dir.join(format!("{mode}.bt")),
        );
        let (png, height) = (
            dir.join(format!("{mode}.png")),
            dir.join(format!("{mode}_h.png")),
        );
        let traj = dir.join(format!("{mode}.tum"));
        let stdout = ok(&[
            "run",
            "--bag",
            s(&bag),
            "--mode",
            mode,
            "--map-kind",
            "sdf",
            "--trajectory",
            s(&traj),
            "--sdf-map",
            s(&sdf),
            "--sdf-bt",
            s(&bt),
            "--sdf-png",
            s(&png),
            "--sdf-height-png",
            s(&height),
        ]);
        assert!(stdout.contains("zero-crossing segments"), "{stdout}");
        assert!(octoslam::sdf::load_sdf(&sdf).is_ok());
        assert!(octoslam::octree::OcTree::from_bt(&std::fs::read(&bt).unwrap()).is_ok());
        assert_png(&png);
        assert_png(&height);
        let view = dir.join(format!("{mode}_view.png"));
        let stdout = ok(&["sdf-view", s(&sdf), "--png", s(&view)]);
        assert!(stdout.contains("known cells"), "{stdout}");
        assert_png(&view);
        if !gt.exists() {
            std::fs::copy(&traj, &gt).unwrap();
        }
        let stdout = ok(&[
            "eval",
            "--estimate",
            s(&traj),
            "--ground-truth",
            s(&gt),
            "--map",
            s(&sdf),
            "--world",
            "corridor",
        ]);
        assert!(
            stdout.contains("zero crossing") && stdout.contains("precision"),
            "{stdout}"
        );
    }
    let out = octoslam(&["run", "--bag", s(&bag), "--sdf-png", s(&dir.join("x.png"))]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--map-kind sdf"));
    assert!(!dir.join("x.png").exists());
}

#[test]
fn demo_with_signed_distance_rows() {
    let dir = scratch("demo");
    let out = dir.join("report");
    let stdout = ok(&[
        "demo",
        "--trials",
        "1",
        "--duration",
        "3",
        "--worlds",
        "tilted_wall",
        "--maps",
        "occupancy,sdf",
        "--out",
        s(&out),
    ]);
    for row in ["2D map", "3D map", "2D SDF", "3D SDF", "SDF/occupancy"] {
        assert!(stdout.contains(row), "no {row:?} in\n{stdout}");
    }
    for name in [
        "plots/sdf_slice_tilted_wall_3d_constant_sdf.png",
        "plots/sdf_slice_tilted_wall_2d_constant_sdf.png",
        "plots/sdf_height_tilted_wall_2d_constant_sdf.png",
    ] {
        assert_png(&out.join(name));
    }
    assert!(out
        .join("maps/tilted_wall_seed1_3d_constant_sdf_surface.bt")
        .exists());
    let csv = std::fs::read_to_string(out.join("trials.csv")).unwrap();
    assert!(
        csv.contains(",3d_sdf,") && csv.contains(",2d_sdf,"),
        "{csv}"
    );
}
