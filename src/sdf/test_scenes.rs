//! Test-only scenes made of rectangles, ray-cast by hand: a room with a pillar, a leaning wall
//! and a shelf, perfect or noisy scans from chosen poses, and maps fused from them.

use super::{SdfConfig, SdfLevel, SdfPyramid};
use crate::math::{iso3_from_xyz_rpy, Vec3};
use crate::scan::PlanarPose;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

/// A rectangle `p0 + a·u + b·v`, a, b ∈ [0, 1] (map frame, m).
pub(crate) struct Quad {
    pub(crate) p0: Vec3,
    pub(crate) u: Vec3,
    pub(crate) v: Vec3,
}

impl Quad {
    /// A vertical wall from (a) to (b) between heights 0 and `h`, leaning by `lean` m per m.
    pub(crate) fn wall(a: (f64, f64), b: (f64, f64), h: f64, lean: f64) -> Self {
        let (a, b) = (Vec3::new(a.0, a.1, 0.0), Vec3::new(b.0, b.1, 0.0));
        let u = b - a;
        let left = Vec3::new(-u.y, u.x, 0.0).normalize();
        Self {
            p0: a,
            u,
            v: Vec3::new(0.0, 0.0, h) + left * (lean * h),
        }
    }

    /// Ray parameter t > 0 of the hit of `o + t·dir`, if any.
    fn hit(&self, o: &Vec3, dir: &Vec3) -> Option<f64> {
        let n = self.u.cross(&self.v);
        let denom = n.dot(dir);
        if denom.abs() < 1e-12 {
            return None;
        }
        let t = n.dot(&(self.p0 - o)) / denom;
        let q = o + dir * t - self.p0;
        let (a, b) = (
            q.dot(&self.u) / self.u.norm_squared(),
            q.dot(&self.v) / self.v.norm_squared(),
        );
        (t > 1e-9 && (0.0..=1.0).contains(&a) && (0.0..=1.0).contains(&b)).then_some(t)
    }
}

/// Rectangles to cast against.
pub(crate) struct Scene {
    pub(crate) quads: Vec<Quad>,
}

/// Walls are moved off the 5 cm lattice, as real walls are.
const OFF: (f64, f64) = (0.013, 0.021);

impl Scene {
    /// A 9 m × 7 m room, 3 m high, one wall leaning by `lean` (m per m), a pillar and a shelf.
    pub(crate) fn room(lean: f64) -> Self {
        let c = |x: f64, y: f64| (x + OFF.0, y + OFF.1);
        let mut quads = vec![
            Quad::wall(c(-4.0, -3.0), c(5.0, -3.0), 3.0, 0.0),
            Quad::wall(c(5.0, -3.0), c(5.0, 4.0), 3.0, lean),
            Quad::wall(c(5.0, 4.0), c(-4.0, 4.0), 3.0, 0.0),
            Quad::wall(c(-4.0, 4.0), c(-4.0, -3.0), 3.0, 0.0),
        ];
        let p = [c(1.0, 0.8), c(1.6, 0.8), c(1.6, 1.3), c(1.0, 1.3)];
        quads.extend((0..4).map(|i| Quad::wall(p[i], p[(i + 1) % 4], 3.0, 0.0)));
        // A shelf 2 m long against the lower wall, 0.5 m deep, from 0 to 1.2 m high.
        let s = [c(-2.5, -3.0), c(-2.5, -2.5), c(-0.5, -2.5), c(-0.5, -3.0)];
        quads.extend((0..3).map(|i| Quad::wall(s[i], s[i + 1], 1.2, 0.0)));
        Self { quads }
    }

    /// Distance along `dir` (unit) from `o` to the nearest rectangle within `max_range`.
    pub(crate) fn cast(&self, o: &Vec3, dir: &Vec3, max_range: f64) -> Option<f64> {
        self.quads
            .iter()
            .filter_map(|q| q.hit(o, dir))
            .filter(|&t| t <= max_range)
            .min_by(f64::total_cmp)
    }

    /// A 270° scan of `beams` beams from the base at `pose`, height `z`, tilted by `roll`,
    /// `pitch`, with range noise σ = `sigma` (seeded): endpoints in the stabilized frame.
    pub(crate) fn scan(&self, shot: &Shot, beams: usize, sigma: f64, seed: u64) -> Vec<Vec3> {
        let tilt = iso3_from_xyz_rpy(0.0, 0.0, 0.0, shot.roll, shot.pitch, 0.0);
        let map_from_stab =
            iso3_from_xyz_rpy(shot.pose.x, shot.pose.y, shot.z, 0.0, 0.0, shot.pose.yaw);
        let o = Vec3::new(shot.pose.x, shot.pose.y, shot.z);
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        let noise = Normal::new(0.0, sigma.max(1e-300)).unwrap();
        let fov = 1.5 * std::f64::consts::PI;
        (0..beams)
            .filter_map(|i| {
                let a = -0.5 * fov + fov * i as f64 / (beams - 1) as f64;
                let in_stab = tilt.rotation * Vec3::new(a.cos(), a.sin(), 0.0);
                let dir = map_from_stab.rotation * in_stab;
                let r = self.cast(&o, &dir, 30.0)?;
                let r = if sigma > 0.0 {
                    r + noise.sample(&mut rng)
                } else {
                    r
                };
                Some(in_stab * r)
            })
            .collect()
    }
}

/// Where a scan is taken from.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Shot {
    pub(crate) pose: PlanarPose,
    pub(crate) z: f64,
    pub(crate) roll: f64,
    pub(crate) pitch: f64,
}

impl Shot {
    /// A level scan.
    pub(crate) fn level(x: f64, y: f64, yaw: f64, z: f64) -> Self {
        Self {
            pose: PlanarPose::new(x, y, yaw),
            z,
            roll: 0.0,
            pitch: 0.0,
        }
    }
}

/// A map of `scene` fused from perfect scans at `shots`.
pub(crate) fn fused_map<L: SdfLevel>(
    scene: &Scene,
    shots: &[Shot],
    config: &SdfConfig,
) -> SdfPyramid<L> {
    let mut map = SdfPyramid::<L>::new(config).unwrap();
    for (k, shot) in shots.iter().enumerate() {
        let pts = scene.scan(shot, 1081, 0.0, k as u64);
        let t = shot.pose.with_trig();
        let in_map: Vec<Vec3> = pts.iter().map(|d| t.apply(d, shot.z)).collect();
        let origin = Vec3::new(shot.pose.x, shot.pose.y, shot.z);
        map.fuse_scan(&origin, &in_map).unwrap();
    }
    map
}
