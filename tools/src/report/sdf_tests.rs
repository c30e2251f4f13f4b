//! The signed-distance pictures: a field read from a fused map, its zero crossing where the
//! surface is, the diverging colours, and both PNGs written at the requested size.

use super::*;
use octoslam::math::Vec3;
use octoslam::sdf::{SdfConfig, SdfMap2, SdfMap3};
use octoslam::slam::SdfMapRef;

fn out_dir() -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("octoslam-report-sdf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A fan of beams from (0.013, 0.017, z) onto a circle of radius 1.5 m.
fn fan(z: f64) -> (Vec3, Vec<Vec3>) {
    let o = Vec3::new(0.013, 0.017, z);
    let points = (0..360)
        .map(|k| {
            let a = (k as f64).to_radians();
            Vec3::new(o.x + 1.5 * a.cos(), o.y + 1.5 * a.sin(), z)
        })
        .collect();
    (o, points)
}

fn config() -> SdfConfig {
    SdfConfig {
        levels: 1,
        grid_size: 128,
        ..SdfConfig::default()
    }
}

#[test]
fn the_zero_crossing_lies_on_the_surface() {
    let (o, points) = fan(0.0);
    let mut map = SdfMap2::new(&config()).unwrap();
    map.fuse_scan(&o, &points).unwrap();
    let field = DistanceField::from_sdf(SdfMapRef::TwoD(&map), 0.0).unwrap();
    assert!(field.known() > 500);
    let segments = field.zero_crossing();
    assert!(segments.len() > 100, "{} segments", segments.len());
    for p in segments.iter().flatten() {
        let r = (p.0 - o.x).hypot(p.1 - o.y);
        assert!((r - 1.5).abs() < 0.02, "zero crossing at r = {r}");
    }
}

#[test]
fn a_3d_layer_and_the_refusals() {
    let (o, points) = fan(1.02);
    let mut map = SdfMap3::new(&config()).unwrap();
    map.fuse_scan(&o, &points).unwrap();
    let field = DistanceField::from_sdf(SdfMapRef::ThreeD(&map), 1.02).unwrap();
    assert!(field.known() > 500 && !field.zero_crossing().is_empty());
    assert!(DistanceField::from_sdf(SdfMapRef::ThreeD(&map), 3.0).is_err());
    assert!(DistanceField::from_sdf(SdfMapRef::ThreeD(&map), f64::NAN).is_err());
    let empty = SdfMap2::new(&config()).unwrap();
    assert!(DistanceField::from_sdf(SdfMapRef::TwoD(&empty), 0.0).is_err());
}

#[test]
fn colours_diverge_around_white() {
    let tau = 0.1;
    assert_eq!(distance_color(0.0, tau), distance_color(-0.0, tau));
    let (neg, pos) = (distance_color(-0.2, tau), distance_color(0.2, tau));
    assert!(neg.2 > neg.0 && pos.0 > pos.2, "{neg:?} {pos:?}");
    assert_eq!(distance_color(0.1, tau), distance_color(5.0, tau));
}

#[test]
fn slice_and_height_field_pngs() {
    let (o, points) = fan(0.0);
    let mut map = SdfMap2::new(&config()).unwrap();
    map.fuse_scan(&o, &points).unwrap();
    let field = DistanceField::from_sdf(SdfMapRef::TwoD(&map), 0.0).unwrap();
    let dir = out_dir();
    let (slice, height) = (dir.join("slice.png"), dir.join("height.png"));
    let segments = write_sdf_slice(&slice, "circle", &field, (640, 560)).unwrap();
    assert_eq!(segments, field.zero_crossing().len());
    assert!(write_sdf_height_field(&height, "circle", &field, (640, 560)).unwrap() > 100);
    for path in [&slice, &height] {
        let bytes = std::fs::read(path).unwrap();
        assert_eq!(check_png(&bytes).unwrap(), (640, 560));
    }
}
