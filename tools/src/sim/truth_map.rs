//! A world's true surfaces as an OctoMap tree: the prior map a localization run is given
//! (`octoslam sim --truth-map`, docs/design.md §19).
//!
//! Entry point: [`truth_octree`].
//!
//! Every voxel a surface passes through is occupied at the clamping maximum: the surfaces are
//! sampled at half the resolution ([`Primitive::sample_surface`]), so that no voxel a face
//! crosses is skipped. Free space is left unknown, not marked free: which free voxels a flight
//! observes depends on the flight. The matcher reads an unknown cell as 0.5 (docs/design.md
//! §5.1), so a wall's gradient is that of occupied against unknown instead of against free.
//!
//! [`Primitive::sample_surface`]: super::geometry::Primitive::sample_surface

use octoslam::config::MapConfig;
use octoslam::math::Vec3;
use octoslam::octree::OcTree;
use octoslam::{Error, Result};

use super::World;

/// The occupied voxels of `world`'s surfaces at `resolution` (m), with `map`'s sensor model
/// (its clamping maximum is the voxels' log-odds), pruned.
///
/// # Errors
/// [`Error::InvalidArgument`] for a resolution the octree refuses or a surface outside the
/// octree's key space (±`resolution`·2¹⁵ m).
pub fn truth_octree(world: &World, resolution: f64, map: &MapConfig) -> Result<OcTree> {
    let mut tree = OcTree::new(resolution)?;
    let params = tree.params_mut();
    params.set_clamping_thres_min(map.clamping_thres_min)?;
    params.set_clamping_thres_max(map.clamping_thres_max)?;
    params.set_occupancy_thres(map.occupancy_thres)?;
    params.set_prob_hit(map.prob_hit)?;
    params.set_prob_miss(map.prob_miss)?;
    let occupied = tree.params().clamping_thres_max;
    let spacing = resolution / 2.0;
    let mut samples: Vec<Vec3> = Vec::new();
    for primitive in world.primitives() {
        samples.clear();
        primitive.sample_surface(spacing, &mut samples);
        for p in &samples {
            let point = [p.x as f32, p.y as f32, p.z as f32];
            let key = tree.key_space().point_to_key_checked(point).map_err(|e| {
                Error::invalid(format!("world {}: surface at {p:?}: {e}", world.name()))
            })?;
            tree.set_node_value(key, occupied, true)?;
        }
    }
    tree.update_inner_occupancy();
    tree.prune();
    Ok(tree)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::{Primitive, Rect};
    use octoslam::math::Vec2;

    #[test]
    fn every_voxel_a_wall_crosses_is_occupied_and_nothing_else() {
        let wall: Primitive =
            Rect::vertical(Vec2::new(1.01, 0.0), Vec2::new(1.01, 2.0), 0.0, 3.0).into();
        let floor: Primitive = Rect::horizontal((0.0, 4.0), (0.0, 2.0), 0.0).into();
        let world = World::from_primitives("wall", vec![wall, floor]).unwrap();
        let tree = truth_octree(&world, 0.05, &MapConfig::default()).unwrap();
        let occupied = |x: f64, y: f64, z: f64| {
            let key = tree
                .key_space()
                .point_to_key([x as f32, y as f32, z as f32]);
            tree.is_occupied(key) == Some(true)
        };
        for k in 0..40 {
            let y = 0.025 + 0.05 * f64::from(k);
            assert!(occupied(1.025, y, 1.5), "wall voxel at y = {y}");
            assert!(occupied(2.5, y, 0.025), "floor voxel at y = {y}");
            assert!(!occupied(2.5, y, 0.075), "above the floor");
            assert!(
                !occupied(1.075, y, 1.5) && !occupied(0.975, y, 1.5),
                "beside the wall"
            );
        }
    }
}
