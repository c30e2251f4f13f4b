//! How well an occupancy octree matches the true surfaces of a simulated world (the paper's
//! second claim: the 3D map itself is better; beside the trajectory metrics of docs/design.md
//! §16). With `d` = half a voxel diagonal
//! (`resolution · √3 / 2`, 0.043 m at 5 cm), every occupied leaf expanded to voxels of the
//! finest resolution, and the true surface given by a distance function and sample points on
//! it:
//!
//! - **precision**: the fraction of occupied voxels whose centre lies within `d` of a true
//!   surface (a voxel the surface passes through has its centre that close);
//! - **recall**: over the true-surface samples the sensor *observed* — those with the endpoint
//!   of some simulated beam (measured range, true pose) within `d` — the fraction with an
//!   occupied voxel centre within `d`;
//! - **mean distance**: the mean distance of the occupied voxel centres to the nearest true
//!   surface (m).
//!
//! Entry points: [`SurfaceReference::new`] (the observed samples of one flight),
//! [`map_quality`] → [`MapQuality`], [`voxel_tolerance`].

use super::point_grid::PointGrid;
use octoslam::math::Vec3;
use octoslam::octree::OcTree;
use octoslam::{Error, Result};

/// Half the diagonal of a voxel of edge `resolution` (m): the tolerance `d` of the module docs.
pub fn voxel_tolerance(resolution: f64) -> f64 {
    resolution * 3f64.sqrt() / 2.0
}

/// The true-surface samples a flight's sensor observed, at a given tolerance.
#[derive(Debug, Clone)]
pub struct SurfaceReference {
    /// Tolerance `d` (m).
    pub tolerance: f64,
    /// Samples with a beam endpoint within `tolerance`.
    pub observed: Vec<Vec3>,
    /// All samples offered.
    pub samples: usize,
}

impl SurfaceReference {
    /// Keeps the `samples` (points on the true surface) that have a point of `endpoints` (the
    /// flight's beam endpoints) within `tolerance` (m).
    pub fn new(samples: &[Vec3], endpoints: &[Vec3], tolerance: f64) -> SurfaceReference {
        let grid = PointGrid::new(endpoints, tolerance);
        let (lo, hi) = bounds(endpoints, tolerance);
        let observed = samples
            .iter()
            .filter(|s| (0..3).all(|k| s[k] >= lo[k] && s[k] <= hi[k]))
            .filter(|s| grid.any_within(s, tolerance))
            .copied()
            .collect();
        SurfaceReference {
            tolerance,
            observed,
            samples: samples.len(),
        }
    }
}

/// Map quality against the true surface (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapQuality {
    /// Fraction of occupied voxels within the tolerance of a true surface (0 for an empty map).
    pub precision: f64,
    /// Fraction of observed surface samples with an occupied voxel within the tolerance.
    pub recall: f64,
    /// Mean distance of the occupied voxel centres to the nearest true surface (m; 0 for an
    /// empty map).
    pub mean_distance: f64,
    /// Occupied voxels at the finest resolution.
    pub occupied: usize,
    /// Observed surface samples.
    pub observed: usize,
}

/// Scores `tree` against the true surface: `distance(p)` is the distance (m) from `p` to the
/// nearest true surface, `reference` the observed samples at the tolerance the precision uses.
///
/// # Errors
/// [`Error::InvalidArgument`] when the reference has no observed sample (nothing to recall).
pub fn map_quality(
    tree: &OcTree,
    reference: &SurfaceReference,
    distance: &(dyn Fn(&Vec3) -> f64 + Sync),
) -> Result<MapQuality> {
    if reference.observed.is_empty() {
        return Err(Error::invalid("map quality: no observed surface sample"));
    }
    let d = reference.tolerance;
    let centres = occupied_centres(tree);
    let distances: Vec<f64> = centres.iter().map(distance).collect();
    let near = distances.iter().filter(|&&x| x <= d).count();
    let grid = PointGrid::new(&centres, d);
    let recalled = reference
        .observed
        .iter()
        .filter(|s| grid.any_within(s, d))
        .count();
    let n = centres.len().max(1) as f64;
    Ok(MapQuality {
        precision: near as f64 / n,
        recall: recalled as f64 / reference.observed.len() as f64,
        mean_distance: distances.iter().sum::<f64>() / n,
        occupied: centres.len(),
        observed: reference.observed.len(),
    })
}

/// Centres (m) of the occupied voxels at the finest depth, pruned leaves expanded.
pub fn occupied_centres(tree: &OcTree) -> Vec<Vec3> {
    let keys = tree.key_space();
    let mut out = Vec::new();
    for leaf in tree.iter_leafs(0) {
        if !tree.params().is_occupied(leaf.value) {
            continue;
        }
        let base = leaf.index_key().0;
        let span = 1u32 << (16 - u32::from(leaf.depth));
        for dz in 0..span {
            for dy in 0..span {
                for dx in 0..span {
                    let key = [
                        u32::from(base[0]) + dx,
                        u32::from(base[1]) + dy,
                        u32::from(base[2]) + dz,
                    ];
                    // Keys of one leaf stay below 2^16: the leaf lies inside the key space.
                    let c = key.map(|v| keys.key_to_coord(v as u16));
                    out.push(Vec3::new(c[0], c[1], c[2]));
                }
            }
        }
    }
    out
}

/// The box around `points` grown by `margin` (m); empty (inverted) for no points.
fn bounds(points: &[Vec3], margin: f64) -> (Vec3, Vec3) {
    let mut lo = Vec3::repeat(f64::INFINITY);
    let mut hi = Vec3::repeat(f64::NEG_INFINITY);
    for p in points.iter().filter(|p| p.iter().all(|v| v.is_finite())) {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    (lo - Vec3::repeat(margin), hi + Vec3::repeat(margin))
}

#[cfg(test)]
mod tests {
    use super::*;
    use octoslam::octree::InsertOptions;

    /// A wall at x = 1.025 (true surface) through voxel centres, samples on it at the voxel
    /// centres y, z = 0.025 + 0.05 k, k < 8.
    fn wall_samples() -> Vec<Vec3> {
        let mut out = Vec::new();
        for j in 0..8 {
            for k in 0..8 {
                out.push(Vec3::new(
                    1.025,
                    0.025 + 0.05 * j as f64,
                    0.025 + 0.05 * k as f64,
                ));
            }
        }
        out
    }

    fn tree_with(points: &[Vec3]) -> OcTree {
        let mut tree = OcTree::new(0.05).unwrap();
        let cloud: Vec<[f32; 3]> = points
            .iter()
            .map(|p| [p.x as f32, p.y as f32, p.z as f32])
            .collect();
        tree.insert_point_cloud(&cloud, [0.0, 0.2, 0.2], &InsertOptions::default());
        tree
    }

    #[test]
    fn a_perfect_map_and_a_shifted_one() {
        let samples = wall_samples();
        let d = voxel_tolerance(0.05);
        // Observed: the lower half of the wall (the next row up is 0.05 m > d away).
        let endpoints: Vec<Vec3> = samples.iter().filter(|p| p.z < 0.2).copied().collect();
        let reference = SurfaceReference::new(&samples, &endpoints, d);
        assert_eq!((reference.observed.len(), reference.samples), (32, 64));
        let wall = |p: &Vec3| (p.x - 1.025).abs();
        let good = map_quality(&tree_with(&endpoints), &reference, &wall).unwrap();
        assert_eq!((good.precision, good.recall, good.occupied), (1.0, 1.0, 32));
        assert!(good.mean_distance < 1e-9, "{good:?}");
        // The same points 0.2 m off the wall: nothing near the surface, nothing recalled.
        let off: Vec<Vec3> = endpoints
            .iter()
            .map(|p| p + Vec3::new(0.2, 0.0, 0.0))
            .collect();
        let bad = map_quality(&tree_with(&off), &reference, &wall).unwrap();
        assert_eq!((bad.precision, bad.recall), (0.0, 0.0));
        assert!((bad.mean_distance - 0.2).abs() < 1e-6, "{bad:?}");
        let none = SurfaceReference::new(&samples, &[], d);
        assert!(map_quality(&tree_with(&endpoints), &none, &wall).is_err());
    }

    #[test]
    fn pruned_leaves_are_expanded() {
        // A solid 0.1 m cube of endpoints: eight voxels that prune into one leaf.
        let mut points = Vec::new();
        for i in 0..2 {
            for j in 0..2 {
                for k in 0..2 {
                    points.push(Vec3::new(
                        0.025 + 0.05 * i as f64,
                        0.025 + 0.05 * j as f64,
                        0.025 + 0.05 * k as f64,
                    ));
                }
            }
        }
        let mut tree = tree_with(&points);
        tree.prune();
        let occupied = |n: &octoslam::octree::NodeInfo| tree.params().is_occupied(n.value);
        assert!(tree.iter_leafs(0).any(|n| n.depth == 15 && occupied(&n)));
        assert_eq!(occupied_centres(&tree).len(), 8);
    }
}
