//! The matchers under test, as closures over their map: the 2D grid pyramid (the Hector
//! baseline) and the octree through [`OctreeMap`] (OctoSLAM), with the levels and iteration
//! counts of the ±0.3 m / ±15° recovery tests.
//!
//! Entry points: [`matcher_2d`], [`matcher_3d`], [`register`], [`lv`], [`mc`], [`MAX_RANGE`].

use crate::scans::{scan, View};
use octoslam::grid2d::GridPyramid;
use octoslam::matching::octree_map::OctreeMap;
use octoslam::matching::{match_scan, MatchResult, MatcherConfig, StabilizedScan};
use octoslam::octree::OcTree;
use octoslam::scan::PlanarPose;
use octoslam_tools::sim::World;

/// The laser's range in the 3D rooms and corridors (m).
pub const MAX_RANGE: f64 = 8.0;

/// A matcher: the result of registering a scan from a start pose.
pub type Matcher<'m> = Box<dyn Fn(&StabilizedScan<'_>, &PlanarPose) -> MatchResult + 'm>;

/// The Gauss–Newton matcher on the 2D grid pyramid.
pub fn matcher_2d<'m>(grid: &'m GridPyramid, config: MatcherConfig) -> Matcher<'m> {
    Box::new(move |s, start| match_scan(grid, s, start, &config).expect("match"))
}

/// The Gauss–Newton matcher on the octree with `levels` levels.
pub fn matcher_3d<'m>(tree: &'m OcTree, levels: usize, config: MatcherConfig) -> Matcher<'m> {
    Box::new(move |s, start| {
        let map = OctreeMap::new(tree, levels).expect("levels");
        match_scan(&map, s, start, &config).expect("match")
    })
}

/// Matches the perfect scan from `truth` (up to [`MAX_RANGE`]) starting from `start`.
pub fn register(m: &Matcher<'_>, world: &World, truth: &View, start: &PlanarPose) -> MatchResult {
    let points = scan(world, truth, MAX_RANGE);
    let s = StabilizedScan {
        points_in_stabilized: &points,
        z: truth.z,
    };
    m(&s, start)
}

/// Levels for the ±0.3 m / ±15° recovery. At the defaults (L = 3, 20 cm coarsest cells, 6/4
/// iterations) the combined 0.3 m + 15° starts end 0.17–0.38 m off (box room, tilted walls)
/// and the 2D corridor slides 2.2 m along x from 0.3 m across; 12/12 iterations at L = 3 do
/// not fix it. L = 4 (40 cm) with 10 fine / 10 coarse iterations recovers every start.
pub fn lv() -> usize {
    4
}

/// 10 fine / 10 coarse Gauss–Newton steps (hector: 6 / 4; at L = 4 with 6 / 4 one combined
/// start in the 2D corridor stops 0.175 m along x).
pub fn mc() -> MatcherConfig {
    MatcherConfig {
        fine_iterations: 10,
        coarse_iterations: 10,
        ..MatcherConfig::hector()
    }
}
