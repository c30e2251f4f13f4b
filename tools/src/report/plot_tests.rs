//! The plots are written and are valid PNGs of the requested size.

use super::*;
use crate::eval::TrialSummary;
use octoslam::octree::{InsertOptions, OcTree};
use std::path::PathBuf;

fn out_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("octoslam-report-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn assert_png(path: &std::path::Path, size: (u32, u32)) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(check_png(&bytes).unwrap(), size, "{}", path.display());
}

#[test]
fn box_plot_in_fig2_style() {
    let dir = out_dir("box");
    let entry = |label: &str, v: &[f64]| BoxEntry {
        label: label.into(),
        summary: TrialSummary::new(v).unwrap(),
    };
    let group = |label: &str, a: &[f64], b: &[f64]| BoxGroup {
        label: label.into(),
        entries: vec![entry("2D map", a), entry("3D map", b)],
    };
    let plot = BoxPlot {
        title: "tilted wall world".into(),
        y_label: "position RMSE (m)".into(),
        groups: vec![
            group(
                "(A) threshold mapping",
                &[0.12, 0.15, 0.11, 0.2],
                &[0.03, 0.028, 0.035, 0.031],
            ),
            group("(B) constant mapping", &[0.09], &[0.02, 0.025]),
        ],
        log_y: false,
    };
    let path = dir.join("box.png");
    write_box_plot(&path, &plot, (800, 600)).unwrap();
    assert_png(&path, (800, 600));
    assert!(!plot.spans_decades());
    let log = BoxPlot {
        log_y: true,
        ..plot.clone()
    };
    write_box_plot(&dir.join("log.png"), &log, (800, 600)).unwrap();
    assert_png(&dir.join("log.png"), (800, 600));
    let empty = BoxPlot {
        groups: vec![],
        ..plot
    };
    assert!(write_box_plot(&dir.join("empty.png"), &empty, (800, 600)).is_err());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn trajectories_and_errors_over_time() {
    let dir = out_dir("lines");
    let circle = |r: f64| {
        (0..100)
            .map(|k| {
                (
                    (k as f64 * 0.07).cos() * r,
                    (k as f64 * 0.07).sin() * r * 0.5,
                )
            })
            .collect()
    };
    let plot = LinePlot {
        title: "corridor, seed 1".into(),
        x_label: "x (m)".into(),
        y_label: "y (m)".into(),
        series: vec![
            Series {
                label: "ground truth".into(),
                points: circle(5.0),
            },
            Series {
                label: "2D map".into(),
                points: circle(5.2),
            },
            Series {
                label: "3D map".into(),
                points: vec![(0.0, f64::NAN), (1.0, 1.0), (2.0, 1.5)],
            },
        ],
        equal_aspect: true,
    };
    let path = dir.join("traj.png");
    write_line_plot(&path, &plot, (900, 500)).unwrap();
    assert_png(&path, (900, 500));
    let errors = LinePlot {
        equal_aspect: false,
        ..plot.clone()
    };
    write_line_plot(&dir.join("err.png"), &errors, (640, 480)).unwrap();
    assert_png(&dir.join("err.png"), (640, 480));
    let nothing = LinePlot {
        series: vec![Series {
            label: "x".into(),
            points: vec![(f64::NAN, 0.0)],
        }],
        ..plot
    };
    assert!(write_line_plot(&dir.join("none.png"), &nothing, (640, 480)).is_err());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn map_slice_draws_the_band_only() {
    let dir = out_dir("slice");
    let mut tree = OcTree::new(0.1).unwrap();
    // A wall at x = 2 from z = 0 to 2, and a shelf at z = 3 (outside the band).
    let mut wall: Vec<[f32; 3]> = Vec::new();
    for i in 0..20 {
        for k in 0..20 {
            wall.push([2.05, -0.95 + i as f32 * 0.1, 0.05 + k as f32 * 0.1]);
        }
        wall.push([0.55 + i as f32 * 0.1, 1.05, 3.05]);
    }
    tree.insert_point_cloud(&wall, [0.0, 0.0, 1.0], &InsertOptions::default());
    let slice = MapSlice {
        title: "occupied voxels, z 0.92–1.08 m".into(),
        tree: &tree,
        z_band: (0.92, 1.08),
        overlay: vec![Series {
            label: "path".into(),
            points: vec![(0.0, 0.0), (1.0, 0.5)],
        }],
    };
    let path = dir.join("slice.png");
    let drawn = write_map_slice(&path, &slice, (700, 700)).unwrap();
    assert_eq!(
        drawn, 40,
        "two voxel layers of the 20-voxel-wide wall, no shelf"
    );
    assert_png(&path, (700, 700));
    let bad = MapSlice {
        z_band: (1.0, 1.0),
        ..slice
    };
    assert!(write_map_slice(&path, &bad, (700, 700)).is_err());
    std::fs::remove_dir_all(dir).unwrap();
}
