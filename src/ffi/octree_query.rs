//! Reading an octree: [`octoslam_octree_occupancy`] (OctoMap `search` + `getOccupancy`) and
//! [`octoslam_octree_cast_ray`] (OctoMap `castRay`), with their structs.

use super::boundary::{arg_ref, status_boundary, Out};
use super::octree::{octoslam_octree, tree_ref};
use super::point::octoslam_point3f;
use super::status::octoslam_status;
use crate::octree::{probability, RayStop};
use crate::Error;

/// The state of the node covering a point.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct octoslam_occupancy {
    /// Occupancy probability (0.5 when unknown).
    pub probability: f64,
    /// Log-odds of the node (0 when unknown).
    pub log_odds: f32,
    /// Depth of the node: 16 at leaf resolution, less for a pruned node (0 when unknown).
    pub depth: u8,
    /// Whether the point lies in known (mapped) space.
    pub known: bool,
    /// Known and log-odds ≥ the occupancy threshold (OctoMap `isNodeOccupied`).
    pub occupied: bool,
}

/// Looks up the node covering `point` (m, map frame) and stores its state in `*out`; unknown
/// space is a success with `known == false`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_NON_FINITE` / `OCTOSLAM_STATUS_OUT_OF_BOUNDS`
/// for a bad point; `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`. On failure
/// `*out` is left unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_octree *` may run concurrently on the same tree; none may overlap a call taking `octoslam_octree *` on it.
///
/// # Safety
/// `tree` must be NULL or a live tree; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_occupancy(
    tree: *const octoslam_octree,
    point: octoslam_point3f,
    out: *mut octoslam_occupancy,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let t = unsafe { tree_ref(tree) }?;
        let found = t.search_point(point.into(), 0)?;
        let occ = found.map_or(
            octoslam_occupancy {
                probability: 0.5,
                ..Default::default()
            },
            |n| octoslam_occupancy {
                probability: probability(f64::from(n.value)),
                log_odds: n.value,
                depth: n.depth,
                known: true,
                occupied: t.params().is_occupied(n.value),
            },
        );
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(occ) };
        Ok(())
    })
}

/// A ray to cast.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct octoslam_ray {
    /// Start (m, map frame).
    pub origin: octoslam_point3f,
    /// Direction (map frame; any length > 0).
    pub direction: octoslam_point3f,
    /// Stop after this distance (m); ≤ 0 = unlimited. NaN is rejected.
    pub max_range: f64,
    /// Walk through unknown cells instead of stopping at the first one.
    pub ignore_unknown: bool,
}

/// Why a cast ray stopped.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum octoslam_ray_stop {
    /// An occupied cell was reached (`hit` is true).
    Occupied = 0,
    /// An unknown cell was reached and `ignore_unknown` was false.
    Unknown = 1,
    /// The next cell lies beyond `max_range`.
    MaxRange = 2,
    /// The ray left the addressable map.
    MapBorder = 3,
}

/// The result of `octoslam_octree_cast_ray()`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct octoslam_ray_hit {
    /// Center of the cell where the ray stopped (m, map frame; OctoMap's `end`).
    pub end: octoslam_point3f,
    /// OctoMap's return value: true iff an occupied cell was reached.
    pub hit: bool,
    /// Why the ray stopped.
    pub stop: octoslam_ray_stop,
}

/// Casts a ray cell by cell from `ray->origin` along `ray->direction` until an occupied cell,
/// unknown space (unless `ray->ignore_unknown`), `ray->max_range` or the map border (OctoMap
/// `castRay`), and stores where and why it stopped in `*out`. Missing the map is a success
/// with `hit == false`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_NON_FINITE` (NaN/inf origin or direction,
/// NaN max range); `OCTOSLAM_STATUS_OUT_OF_BOUNDS` (origin outside the map);
/// `OCTOSLAM_STATUS_INVALID_ARGUMENT` (zero direction); `OCTOSLAM_STATUS_NULL_ARGUMENT`;
/// `OCTOSLAM_STATUS_POISONED`. On failure `*out` is left unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_octree *` may run concurrently on the same tree; none may overlap a call taking `octoslam_octree *` on it.
///
/// # Safety
/// `tree` must be NULL or a live tree; `ray` NULL or valid; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_cast_ray(
    tree: *const octoslam_octree,
    ray: *const octoslam_ray,
    out: *mut octoslam_ray_hit,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
        let (t, ray) = (unsafe { tree_ref(tree) }?, unsafe { arg_ref(ray, "ray") }?);
        if ray.max_range.is_nan() {
            return Err(Error::NonFinite("ray->max_range is NaN".into()).into());
        }
        let r = t.cast_ray(
            ray.origin.into(),
            ray.direction.into(),
            ray.ignore_unknown,
            ray.max_range,
        )?;
        let stop = match r.stop {
            RayStop::Occupied => octoslam_ray_stop::Occupied,
            RayStop::Unknown => octoslam_ray_stop::Unknown,
            RayStop::MaxRange => octoslam_ray_stop::MaxRange,
            RayStop::MapBorder => octoslam_ray_stop::MapBorder,
        };
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe {
            out.write(octoslam_ray_hit {
                end: r.end.into(),
                hit: r.hit,
                stop,
            })
        };
        Ok(())
    })
}
