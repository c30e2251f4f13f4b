//! A 3D view of an octree: every occupied leaf drawn as a cube under an orthographic camera
//! (azimuth and elevation), coloured by the height of its centre (blue low … red high) and
//! shaded per face (top brightest), drawn far to near (painter's algorithm), with trajectories
//! as lines on top.
//!
//! Entry points: [`write_map_view`], [`MapView`], [`Camera`], [`ViewStats`].

use super::font::{ensure_font, plot_error, FAMILY};
use octoslam::octree::OcTree;
use octoslam::{Error, Result};
use plotters::prelude::*;
use std::path::Path;

/// An orthographic camera looking at the map from a direction (degrees).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Direction the camera looks from, about z from +x towards +y (deg).
    pub azimuth_deg: f64,
    /// Height of that direction above the x/y plane (deg, −90 … 90).
    pub elevation_deg: f64,
}

impl Camera {
    /// The isometric view from the (−x, −y, +z) side: the three axes equally foreshortened
    /// (elevation atan(1/√2) ≈ 35.26°).
    pub const ISOMETRIC: Camera = Camera {
        azimuth_deg: 225.0,
        elevation_deg: 35.264_389_682_754_654,
    };

    /// Unit vectors (towards the camera, screen right, screen up) in the map frame.
    fn basis(&self) -> Result<[[f64; 3]; 3]> {
        let (az, el) = (self.azimuth_deg, self.elevation_deg);
        if !(az.is_finite() && el.is_finite() && el.abs() <= 90.0) {
            return Err(Error::invalid(format!(
                "camera azimuth {az}°, elevation {el}° (finite, elevation within ±90°)"
            )));
        }
        let (sa, ca) = az.to_radians().sin_cos();
        let (se, ce) = el.to_radians().sin_cos();
        Ok([
            [ce * ca, ce * sa, se],
            [-sa, ca, 0.0],
            [-se * ca, -se * sa, ce],
        ])
    }
}

/// What to draw.
#[derive(Debug, Clone)]
pub struct MapView<'a> {
    /// Title in the top-left corner ("" for none).
    pub title: String,
    /// The map.
    pub tree: &'a OcTree,
    /// The camera.
    pub camera: Camera,
    /// Trajectories (x, y, z in the map frame, m), drawn as black lines over the voxels.
    pub trajectories: Vec<Vec<[f64; 3]>>,
}

/// What was drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewStats {
    /// Occupied leaves drawn.
    pub voxels: usize,
    /// Height range of their centres (m).
    pub z_range: (f64, f64),
}

/// An occupied leaf: centre (m) and half edge (m).
struct Voxel {
    center: [f64; 3],
    half: f64,
}

fn occupied_voxels(tree: &OcTree) -> Vec<Voxel> {
    let keys = tree.key_space();
    tree.iter_leafs(0)
        .filter(|n| tree.params().is_occupied(n.value))
        .map(|n| Voxel {
            center: n.center(keys),
            half: 0.5 * n.size(keys),
        })
        .collect()
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Height colour: hue from blue (t = 0) to red (t = 1), scaled by a face brightness.
fn height_color(t: f64, brightness: f64) -> RGBColor {
    let hue = (1.0 - t.clamp(0.0, 1.0)) * 240.0;
    let x = 1.0 - ((hue / 60.0) % 2.0 - 1.0).abs();
    let (r, g, b) = match (hue / 60.0) as u32 {
        0 => (1.0, x, 0.0),
        1 => (x, 1.0, 0.0),
        2 => (0.0, 1.0, x),
        3 => (0.0, x, 1.0),
        _ => (x, 0.0, 1.0),
    };
    let c = |v: f64| {
        (255.0 * (0.15 + 0.85 * v) * brightness)
            .round()
            .clamp(0.0, 255.0) as u8
    };
    RGBColor(c(r), c(g), c(b))
}

/// The faces of a cube seen from `towards`: (outward normal, brightness); at most three.
fn visible_faces(towards: [f64; 3]) -> Vec<([f64; 3], f64)> {
    let faces = [
        ([0.0, 0.0, 1.0], 1.0),
        ([0.0, 0.0, -1.0], 0.45),
        ([1.0, 0.0, 0.0], 0.8),
        ([-1.0, 0.0, 0.0], 0.8),
        ([0.0, 1.0, 0.0], 0.65),
        ([0.0, -1.0, 0.0], 0.65),
    ];
    faces
        .into_iter()
        .filter(|(n, _)| dot(*n, towards) > 1e-9)
        .collect()
}

/// The four corners of the face of `v` with outward normal `n`, in order around the face.
fn face_corners(v: &Voxel, n: [f64; 3]) -> [[f64; 3]; 4] {
    let axis = n.iter().position(|c| c.abs() > 0.5).unwrap_or(2);
    let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
    let mut out = [[0.0; 3]; 4];
    for (i, (sa, sb)) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .into_iter()
        .enumerate()
    {
        let mut p = v.center;
        p[axis] += n[axis] * v.half;
        p[a] += sa * v.half;
        p[b] += sb * v.half;
        out[i] = p;
    }
    out
}

/// Map frame → pixels: the screen axes and the scale and offset that fit the scene.
struct Projection {
    right: [f64; 3],
    up: [f64; 3],
    scale: f64,
    origin: (f64, f64),
}

impl Projection {
    /// Fits `(point, half extent)` pairs into `size` pixels less a `margin` on every side.
    fn fit(
        right: [f64; 3],
        up: [f64; 3],
        items: impl Iterator<Item = ([f64; 3], f64)>,
        size: (u32, u32),
        margin: f64,
    ) -> Option<Self> {
        let spread = |axis: [f64; 3]| axis.iter().map(|c| c.abs()).sum::<f64>();
        let (sr, su) = (spread(right), spread(up));
        let mut b = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        for (p, h) in items.filter(|(p, _)| p.iter().all(|c| c.is_finite())) {
            let (x, y) = (dot(p, right), dot(p, up));
            b = [
                b[0].min(x - h * sr),
                b[1].min(y - h * su),
                b[2].max(x + h * sr),
                b[3].max(y + h * su),
            ];
        }
        if !b[0].is_finite() {
            return None;
        }
        let (w, h) = (
            f64::from(size.0) - 2.0 * margin,
            f64::from(size.1) - 2.0 * margin,
        );
        let scale = (w / (b[2] - b[0]).max(1e-6)).min(h / (b[3] - b[1]).max(1e-6));
        let origin = (
            margin + 0.5 * (w - scale * (b[2] - b[0])) - scale * b[0],
            margin + 0.5 * (h - scale * (b[3] - b[1])) + scale * b[3],
        );
        Some(Projection {
            right,
            up,
            scale,
            origin,
        })
    }

    fn pixel(&self, p: [f64; 3]) -> (i32, i32) {
        let x = self.origin.0 + self.scale * dot(p, self.right);
        let y = self.origin.1 - self.scale * dot(p, self.up);
        (x.round() as i32, y.round() as i32)
    }
}

/// The scene's items for fitting: voxel centres with their half edges, trajectory points.
fn scene_items<'a>(
    voxels: &'a [Voxel],
    trajectories: &'a [Vec<[f64; 3]>],
) -> impl Iterator<Item = ([f64; 3], f64)> + 'a {
    let points = trajectories.iter().flatten().map(|p| (*p, 0.0));
    voxels.iter().map(|v| (v.center, v.half)).chain(points)
}

fn z_range(voxels: &[Voxel], trajectories: &[Vec<[f64; 3]>]) -> (f64, f64) {
    let zs: Vec<f64> = if voxels.is_empty() {
        trajectories.iter().flatten().map(|p| p[2]).collect()
    } else {
        voxels.iter().map(|v| v.center[2]).collect()
    };
    let lo = zs.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = zs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lo, hi)
}

type Area<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;

/// Draws the voxels far to near; edges only where a voxel is at least 6 px across.
fn draw_voxels(
    root: &Area<'_>,
    voxels: &mut [Voxel],
    proj: &Projection,
    towards: [f64; 3],
    z: (f64, f64),
) -> Result<()> {
    voxels.sort_by(|a, b| dot(a.center, towards).total_cmp(&dot(b.center, towards)));
    let faces = visible_faces(towards);
    let span = (z.1 - z.0).max(1e-9);
    for v in voxels.iter() {
        let t = (v.center[2] - z.0) / span;
        let edges = 2.0 * v.half * proj.scale >= 6.0;
        for (n, brightness) in &faces {
            let corners = face_corners(v, *n).map(|p| proj.pixel(p));
            let fill = height_color(t, *brightness);
            root.draw(&Polygon::new(corners.to_vec(), fill.filled()))
                .map_err(plot_error)?;
            if edges {
                let mut outline = corners.to_vec();
                outline.push(corners[0]);
                let edge = height_color(t, brightness * 0.6);
                root.draw(&PathElement::new(outline, edge.stroke_width(1)))
                    .map_err(plot_error)?;
            }
        }
    }
    Ok(())
}

/// Draws `view` as a `width × height` PNG at `path`.
///
/// # Errors
/// [`Error::InvalidArgument`] for a non-finite camera or an elevation beyond ±90°, or when
/// there is neither an occupied voxel nor a trajectory point to draw; [`Error::Io`] when
/// drawing or writing fails.
pub fn write_map_view(path: &Path, view: &MapView<'_>, size: (u32, u32)) -> Result<ViewStats> {
    let [towards, right, up] = view.camera.basis()?;
    ensure_font()?;
    let mut voxels = occupied_voxels(view.tree);
    let proj = Projection::fit(
        right,
        up,
        scene_items(&voxels, &view.trajectories),
        size,
        40.0,
    )
    .ok_or_else(|| Error::invalid(format!("map view {:?}: nothing to draw", view.title)))?;
    let z = z_range(&voxels, &view.trajectories);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    draw_voxels(&root, &mut voxels, &proj, towards, z)?;
    for line in &view.trajectories {
        let points: Vec<(i32, i32)> = line.iter().map(|p| proj.pixel(*p)).collect();
        root.draw(&PathElement::new(points, BLACK.stroke_width(2)))
            .map_err(plot_error)?;
    }
    let text = |s: &str, at: (i32, i32)| root.draw(&Text::new(s.to_string(), at, (FAMILY, 16)));
    text(&view.title, (12, 10)).map_err(plot_error)?;
    let legend = format!(
        "{} voxels, z {:.2} … {:.2} m (blue … red); azimuth {}°, elevation {:.1}°",
        voxels.len(),
        z.0,
        z.1,
        view.camera.azimuth_deg,
        view.camera.elevation_deg
    );
    text(&legend, (12, size.1 as i32 - 26)).map_err(plot_error)?;
    root.present().map_err(plot_error)?;
    Ok(ViewStats {
        voxels: voxels.len(),
        z_range: z,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camera_basis_is_right_handed_and_orthonormal() {
        for (az, el) in [(225.0, 35.264), (0.0, 0.0), (-90.0, 90.0), (30.0, -45.0)] {
            let camera = Camera {
                azimuth_deg: az,
                elevation_deg: el,
            };
            let [c, r, u] = camera.basis().unwrap();
            for (a, b, want) in [
                (c, c, 1.0),
                (r, r, 1.0),
                (u, u, 1.0),
                (c, r, 0.0),
                (r, u, 0.0),
            ] {
                assert!((dot(a, b) - want).abs() < 1e-12, "{az} {el}");
            }
            // right × up = towards the camera
            let cross = [
                r[1] * u[2] - r[2] * u[1],
                r[2] * u[0] - r[0] * u[2],
                r[0] * u[1] - r[1] * u[0],
            ];
            assert!((dot(cross, c) - 1.0).abs() < 1e-12, "{az} {el}");
        }
        let bad = Camera {
            azimuth_deg: 0.0,
            elevation_deg: 91.0,
        };
        assert!(bad.basis().is_err());
    }

    #[test]
    fn three_faces_face_an_isometric_camera() {
        let [towards, _, _] = Camera::ISOMETRIC.basis().unwrap();
        let faces = visible_faces(towards);
        let normals: Vec<[f64; 3]> = faces.iter().map(|f| f.0).collect();
        assert_eq!(
            normals,
            vec![[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]
        );
        let v = Voxel {
            center: [1.0, 2.0, 3.0],
            half: 0.5,
        };
        let top = face_corners(&v, [0.0, 0.0, 1.0]);
        assert!(top.iter().all(|p| p[2] == 3.5));
        assert_eq!(height_color(0.0, 1.0), RGBColor(38, 38, 255));
        assert_eq!(height_color(1.0, 1.0), RGBColor(255, 38, 38));
    }
}
