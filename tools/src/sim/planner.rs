//! Exploration waypoints for a simulated pilot: each next waypoint is the most novel of a few
//! dozen random candidates (far from where the vehicle has been, not too sharp a turn) whose
//! straight connection keeps a clearance from all geometry.
//!
//! Entry points: [`Explorer`], [`segment_is_clear`].

use super::World;
use octoslam::math::Vec3;
use octoslam::{Error, Result};
use rand::Rng;
use rand_distr::StandardNormal;
use std::f64::consts::PI;

/// Candidates drawn per round.
const CANDIDATES: usize = 40;
/// Smallest sphere-tracing step (m).
const MIN_STEP: f64 = 0.005;
/// Novelty is capped at this distance (m).
const NOVELTY_CAP: f64 = 8.0;

/// Clearances and ranges the waypoints must respect.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PlannerLimits {
    /// Minimum distance of a waypoint from geometry (m).
    pub waypoint_clearance: f64,
    /// Minimum distance of every point of a segment between waypoints from geometry (m).
    pub segment_clearance: f64,
    /// Range of the horizontal step between waypoints (m).
    pub step: (f64, f64),
    /// Range of waypoint heights (m).
    pub z: (f64, f64),
    /// Largest height change between consecutive waypoints (m).
    pub climb: f64,
}

/// Whether every point of the segment `a → b` is at least `clearance` (m) from the geometry,
/// checked by sphere tracing with the world's 1-Lipschitz distance (to within [`MIN_STEP`]).
pub(crate) fn segment_is_clear(world: &World, a: &Vec3, b: &Vec3, clearance: f64) -> bool {
    let len = (b - a).norm();
    let dir = if len > 0.0 {
        (b - a) / len
    } else {
        Vec3::zeros()
    };
    let mut s = 0.0;
    loop {
        let d = world.clearance(&(a + dir * s), clearance + 1.0);
        if d < clearance {
            return false;
        }
        if s >= len {
            return true;
        }
        s = (s + (d - clearance).max(MIN_STEP)).min(len);
    }
}

/// Draws waypoints one at a time; remembers where it has been.
#[derive(Debug)]
pub(crate) struct Explorer<'w> {
    world: &'w World,
    limits: PlannerLimits,
    visited: Vec<Vec3>,
    heading: f64,
}

impl<'w> Explorer<'w> {
    /// An explorer starting at a random point of the world's start area with clearance.
    ///
    /// # Errors
    /// [`Error::Config`] if no such point is found.
    pub(crate) fn new(world: &'w World, limits: PlannerLimits, rng: &mut impl Rng) -> Result<Self> {
        let area = world.start();
        for _ in 0..500 {
            let mut p = Vec3::from_fn(|k, _| rng.random_range(area.min[k]..=area.max[k]));
            p.z = p.z.clamp(limits.z.0, limits.z.1);
            if world.clearance(&p, limits.waypoint_clearance) >= limits.waypoint_clearance {
                let heading = rng.random_range(-PI..PI);
                return Ok(Explorer {
                    world,
                    limits,
                    visited: vec![p],
                    heading,
                });
            }
        }
        Err(Error::Config(format!(
            "world {}: no free start point with clearance",
            world.name()
        )))
    }

    /// The current (last) waypoint.
    pub(crate) fn current(&self) -> Vec3 {
        *self
            .visited
            .last()
            .expect("an explorer always holds its start")
    }

    /// The next waypoint: the best candidate of the first round that has one (round 0: around
    /// the current heading; 1: any direction; 2: short steps), else back to the previous one.
    pub(crate) fn next(&mut self, rng: &mut impl Rng) -> Vec3 {
        let from = self.current();
        for round in 0..3 {
            let mut best: Option<(f64, Vec3)> = None;
            for _ in 0..CANDIDATES {
                let Some(p) = self.candidate(&from, round, rng) else {
                    continue;
                };
                let score = self.score(&from, &p);
                if best.map_or(true, |(s, _)| score > s) {
                    best = Some((score, p));
                }
            }
            if let Some((_, p)) = best {
                return self.go_to(from, p);
            }
        }
        let back = self
            .visited
            .len()
            .checked_sub(2)
            .map_or(from, |k| self.visited[k]);
        self.go_to(from, back)
    }

    fn go_to(&mut self, from: Vec3, p: Vec3) -> Vec3 {
        let d = p - from;
        if d.x.hypot(d.y) > 1e-6 {
            self.heading = d.y.atan2(d.x);
        }
        self.visited.push(p);
        p
    }

    /// One random candidate for `round`, if it is in the flight region and clear.
    fn candidate(&self, from: &Vec3, round: usize, rng: &mut impl Rng) -> Option<Vec3> {
        let heading = match round {
            0 => self.heading + 0.9 * rng.sample::<f64, _>(StandardNormal),
            _ => rng.random_range(-PI..PI),
        };
        let (lo, hi) = self.limits.step;
        let len = if round == 2 {
            rng.random_range(0.5 * lo..lo)
        } else {
            rng.random_range(lo..hi)
        };
        let climb = self.limits.climb;
        let z = reflect_into(from.z + rng.random_range(-climb..climb), self.limits.z);
        let p = Vec3::new(
            from.x + len * heading.cos(),
            from.y + len * heading.sin(),
            z,
        );
        let b = self.world.bounds();
        let inside = (0..2).all(|k| p[k] >= b.min[k] && p[k] <= b.max[k]);
        let c = self.limits.waypoint_clearance;
        let clear = inside && self.world.clearance(&p, c) >= c;
        (clear && segment_is_clear(self.world, from, &p, self.limits.segment_clearance))
            .then_some(p)
    }

    /// Novelty (distance to the nearest visited waypoint, capped) plus a preference for
    /// holding the heading.
    fn score(&self, from: &Vec3, p: &Vec3) -> f64 {
        let novelty = self
            .visited
            .iter()
            .map(|v| (p - v).xy().norm())
            .fold(NOVELTY_CAP, f64::min);
        let d = p - from;
        let turn = d.y.atan2(d.x) - self.heading;
        novelty + 0.5 * turn.cos()
    }
}

/// `z` folded back into `range` at its ends (so that heights do not pile up at the limits).
fn reflect_into(z: f64, range: (f64, f64)) -> f64 {
    let (lo, hi) = range;
    let z = if z < lo {
        2.0 * lo - z
    } else if z > hi {
        2.0 * hi - z
    } else {
        z
    };
    z.clamp(lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn waypoints_are_clear_and_explore() {
        let world = World::by_name("corridor").unwrap();
        let limits = PlannerLimits {
            waypoint_clearance: 0.7,
            segment_clearance: 0.5,
            step: (1.5, 6.0),
            z: (0.6, 2.4),
            climb: 1.0,
        };
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut ex = Explorer::new(&world, limits, &mut rng).unwrap();
        let mut prev = ex.current();
        let mut max_x = prev.x;
        for _ in 0..12 {
            let p = ex.next(&mut rng);
            assert!(world.distance(&p) >= 0.7 - 1e-9);
            assert!(segment_is_clear(&world, &prev, &p, 0.5));
            assert!((0.6..=2.4).contains(&p.z));
            max_x = max_x.max(p.x);
            prev = p;
        }
        assert!(max_x > 12.0, "explores down the corridor: {max_x}");
    }

    #[test]
    fn segment_check_sees_thin_obstacles() {
        let world = World::by_name("corridor").unwrap();
        // Along the corridor at 1.5 m, 0.1 m from the right-hand downpipes (x = 6 and 14).
        let (a, b) = (Vec3::new(2.0, -1.04, 1.5), Vec3::new(20.0, -1.04, 1.5));
        assert!(!segment_is_clear(&world, &a, &b, 0.12));
        let (a, b) = (Vec3::new(2.0, 0.0, 1.5), Vec3::new(20.0, 0.0, 1.5));
        assert!(segment_is_clear(&world, &a, &b, 0.8));
        assert!(!segment_is_clear(&world, &a, &b, 1.0));
    }
}
