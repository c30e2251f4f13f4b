//! A simulated world: its geometry, the region a vehicle may fly in, and where it starts.
//!
//! Entry points: [`World::by_name`] (the built-in worlds, [`World::NAMES`]), [`World::new`],
//! [`World::cast`] (nearest ray hit), [`World::distance`] / [`World::clearance`], and the true
//! surface that maps are judged against: [`World::distance_to_surface`],
//! [`World::surface_samples`].

use super::geometry::{Aabb, Hit, Primitive, Ray};
use super::index::PrimitiveIndex;
use super::worlds;
use octoslam::math::Vec3;
use octoslam::{Error, Result};

/// Edge of the horizontal grid cells that index the primitives (m).
const INDEX_CELL: f64 = 1.0;

/// Geometry (a list of primitives, map frame, z up, floor usually at z = 0) plus the flight
/// region `bounds` (trajectory waypoints are drawn inside it) and the `start` area.
#[derive(Debug, Clone)]
pub struct World {
    name: String,
    primitives: Vec<Primitive>,
    bounds: Aabb,
    start: Aabb,
    index: PrimitiveIndex,
}

impl World {
    /// Names accepted by [`World::by_name`].
    pub const NAMES: [&'static str; 7] = [
        "corridor",
        "tilted_wall",
        "office",
        "atrium",
        "warehouse",
        "long_hall",
        "mezzanine",
    ];

    /// A world from its primitives, flight region and start area.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] / [`Error::NonFinite`] for a malformed primitive or box, no
    /// primitives, or a start area not inside the flight region.
    pub fn new(
        name: impl Into<String>,
        primitives: Vec<Primitive>,
        bounds: Aabb,
        start: Aabb,
    ) -> Result<World> {
        let name = name.into();
        if primitives.is_empty() {
            return Err(Error::invalid(format!("world {name} has no geometry")));
        }
        for (k, p) in primitives.iter().enumerate() {
            p.validate()
                .map_err(|e| Error::invalid(format!("world {name}, primitive {k}: {e}")))?;
        }
        bounds.validate()?;
        start.validate()?;
        if !bounds.contains(&start.min) || !bounds.contains(&start.max) {
            return Err(Error::invalid(format!(
                "world {name}: start area not inside the flight region"
            )));
        }
        let index = PrimitiveIndex::build(&primitives, INDEX_CELL);
        Ok(World {
            name,
            primitives,
            bounds,
            start,
            index,
        })
    }

    /// A world of `primitives` alone, for ray casting: its flight region and start area are both
    /// the primitives' bounding box (a world to take scans in, not to plan a flight through).
    ///
    /// # Errors
    /// As [`World::new`]; also [`Error::InvalidArgument`] when the bounding box is flat.
    pub fn from_primitives(name: impl Into<String>, primitives: Vec<Primitive>) -> Result<World> {
        let name = name.into();
        let bounds = primitives
            .iter()
            .map(Primitive::bounding_box)
            .reduce(|a, b| a.union(&b))
            .ok_or_else(|| Error::invalid(format!("world {name} has no geometry")))?;
        World::new(name, primitives, bounds, bounds)
    }

    /// One of the built-in worlds ([`World::NAMES`]).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for an unknown name.
    pub fn by_name(name: &str) -> Result<World> {
        match name {
            "corridor" => worlds::corridor(),
            "tilted_wall" => worlds::tilted_wall(),
            "office" => worlds::office(),
            "atrium" => worlds::atrium(),
            "warehouse" => worlds::warehouse(),
            "long_hall" => worlds::long_hall(),
            "mezzanine" => worlds::mezzanine(),
            _ => Err(Error::invalid(format!(
                "unknown world {name:?} (known: {})",
                World::NAMES.join(", ")
            ))),
        }
    }

    /// The world's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// All primitives.
    pub fn primitives(&self) -> &[Primitive] {
        &self.primitives
    }

    /// The region the vehicle may fly in (m).
    pub fn bounds(&self) -> &Aabb {
        &self.bounds
    }

    /// The area the flight starts in (m), inside [`World::bounds`].
    pub fn start(&self) -> &Aabb {
        &self.start
    }

    /// The nearest surface hit by `ray` within `(0, t_max]` (m), if any.
    pub fn cast(&self, ray: &Ray, t_max: f64) -> Option<Hit> {
        self.index.cast(&self.primitives, ray, t_max)
    }

    /// Exact distance from `p` to the nearest geometry (m).
    pub fn distance(&self, p: &Vec3) -> f64 {
        self.primitives
            .iter()
            .map(|q| q.distance(p))
            .fold(f64::INFINITY, f64::min)
    }

    /// `min(distance(p), cap)` (m): cheaper than [`World::distance`] for a small `cap`, and like
    /// it 1-Lipschitz in `p`.
    pub fn clearance(&self, p: &Vec3, cap: f64) -> f64 {
        self.index.distance_capped(&self.primitives, p, cap)
    }

    /// Exact distance from `p` to the true surface (m): the union of the primitives'
    /// boundaries (faces of solids, flat patches), measured from outside or inside a solid.
    /// Faces hidden inside another solid count as surface too; no beam ever reaches them.
    pub fn distance_to_surface(&self, p: &Vec3) -> f64 {
        // Within 1 m the grid index finds the nearest boundary; beyond, look at everything.
        let near = self.distance_to_surface_capped(p, 1.0);
        if near < 1.0 {
            return near;
        }
        self.primitives
            .iter()
            .map(|q| q.surface_distance(p))
            .fold(f64::INFINITY, f64::min)
    }

    /// `min(distance_to_surface(p), cap)` (m), cheaper for a small `cap`.
    pub fn distance_to_surface_capped(&self, p: &Vec3, cap: f64) -> f64 {
        self.index.surface_distance_capped(&self.primitives, p, cap)
    }

    /// Points spread over the true surface about `spacing` (m) apart
    /// ([`Primitive::sample_surface`] of every primitive, in primitive order).
    pub fn surface_samples(&self, spacing: f64) -> Vec<Vec3> {
        let mut out = Vec::new();
        for p in &self.primitives {
            p.sample_surface(spacing, &mut out);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::Rect;
    use octoslam::math::Vec2;

    #[test]
    fn by_name_knows_all_worlds_and_rejects_others() {
        for name in World::NAMES {
            let w = World::by_name(name).unwrap();
            assert_eq!(w.name(), name);
            assert!(!w.primitives().is_empty());
            assert!(w.bounds().contains(&w.start().center()));
        }
        assert!(World::by_name("moon").is_err());
    }

    #[test]
    fn new_validates() {
        let floor: Primitive = Rect::horizontal((0.0, 4.0), (0.0, 4.0), 0.0).into();
        let region = Aabb::from_ranges((0.5, 3.5), (0.5, 3.5), (0.5, 2.0));
        let start = Aabb::from_ranges((1.0, 2.0), (1.0, 2.0), (1.0, 1.5));
        let w = World::new("pad", vec![floor.clone()], region, start).unwrap();
        let down = Ray::new(Vec3::new(2.0, 2.0, 1.0), -Vec3::z()).unwrap();
        assert!((w.cast(&down, 5.0).unwrap().t - 1.0).abs() < 1e-12);
        assert!((w.distance(&Vec3::new(2.0, 2.0, 1.5)) - 1.5).abs() < 1e-12);
        assert_eq!(w.clearance(&Vec3::new(2.0, 2.0, 1.5), 1.0), 1.0);
        assert!((w.distance_to_surface(&Vec3::new(2.0, 2.0, 1.5)) - 1.5).abs() < 1e-12);
        assert!((w.distance_to_surface(&Vec3::new(2.0, 2.0, 0.02)) - 0.02).abs() < 1e-12);
        assert_eq!(w.surface_samples(0.5).len(), 64);
        assert!(World::new("empty", vec![], region, start).is_err());
        let outside = Aabb::from_ranges((5.0, 6.0), (1.0, 2.0), (1.0, 1.5));
        assert!(World::new("pad", vec![floor], region, outside).is_err());
    }

    #[test]
    fn from_primitives_bounds_the_geometry() {
        let wall: Primitive =
            Rect::vertical(Vec2::new(1.0, 0.0), Vec2::new(1.0, 2.0), 0.0, 3.0).into();
        let floor: Primitive = Rect::horizontal((0.0, 4.0), (0.0, 2.0), 0.0).into();
        let w = World::from_primitives("wall", vec![wall.clone(), floor]).unwrap();
        assert_eq!(w.bounds().min, Vec3::new(0.0, 0.0, 0.0));
        assert_eq!(w.bounds().max, Vec3::new(4.0, 2.0, 3.0));
        let east = Ray::new(Vec3::new(0.0, 1.0, 1.5), Vec3::x()).unwrap();
        assert!((w.cast(&east, 5.0).unwrap().t - 1.0).abs() < 1e-12);
        assert!(World::from_primitives("flat", vec![wall]).is_err());
        assert!(World::from_primitives("none", vec![]).is_err());
    }
}
