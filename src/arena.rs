//! The colony space: a walled square with no other obstacles (paper section 3).
//!
//! Walls are measured the way the paper's simulation does: along a sensor's axis,
//! from the robot's centre to the wall that the axis ray hits. The movement check
//! keeps a robot's disc inside the walls.

use crate::geometry::Vec2;

/// A square arena `[0, size]²` with the origin at the bottom-left corner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arena {
    pub size: f64,
}

impl Arena {
    pub const fn new(size: f64) -> Self {
        Arena { size }
    }

    /// The distance from `origin` (inside the arena) along unit vector `dir` to the
    /// first wall it hits.
    #[inline]
    pub fn ray_to_wall(&self, origin: Vec2, dir: Vec2) -> f64 {
        let tx = if dir.x > 0.0 {
            (self.size - origin.x) / dir.x
        } else if dir.x < 0.0 {
            -origin.x / dir.x
        } else {
            f64::INFINITY
        };
        let ty = if dir.y > 0.0 {
            (self.size - origin.y) / dir.y
        } else if dir.y < 0.0 {
            -origin.y / dir.y
        } else {
            f64::INFINITY
        };
        tx.min(ty)
    }

    /// The movement check: a disc of `radius` centred at `p` lies inside the walls
    /// (touching a wall is allowed).
    #[inline]
    pub fn contains(&self, p: Vec2, radius: f64) -> bool {
        p.x >= radius && p.x <= self.size - radius && p.y >= radius && p.y <= self.size - radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rays_hit_the_nearest_wall() {
        let a = Arena::new(300.0);
        let p = Vec2::new(100.0, 50.0);
        assert_eq!(a.ray_to_wall(p, Vec2::new(1.0, 0.0)), 200.0);
        assert_eq!(a.ray_to_wall(p, Vec2::new(-1.0, 0.0)), 100.0);
        assert_eq!(a.ray_to_wall(p, Vec2::new(0.0, -1.0)), 50.0);
        assert_eq!(a.ray_to_wall(p, Vec2::new(0.0, 1.0)), 250.0);
        let d = Vec2::from_degrees(225.0);
        assert!((a.ray_to_wall(p, d) - 50.0 * 2f64.sqrt()).abs() < 1e-9);
    }

    #[test]
    fn touching_a_wall_is_inside() {
        let a = Arena::new(300.0);
        assert!(a.contains(Vec2::new(6.0, 294.0), 6.0));
        assert!(!a.contains(Vec2::new(5.999, 100.0), 6.0));
        assert!(!a.contains(Vec2::new(100.0, 294.001), 6.0));
    }
}
