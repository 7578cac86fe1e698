//! The colony space: a walled square with no other obstacles (paper section 3).
//!
//! Walls are measured the way the paper's simulation does: along a sensor's axis,
//! from the robot's centre to the wall that the axis ray hits. The movement check
//! keeps a robot's disc inside the walls.

use crate::world::geometry::{min, min_positive, Vec2};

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
        min(tx, ty)
    }

    /// [`Arena::ray_to_wall`] when that distance is at most `range`, else infinity.
    /// Each wall is first tested with a multiplication, so a short sensor far from
    /// every wall costs no division; the slack keeps the result identical to dividing.
    /// Natively, the wall each axis heads for, and the ray's speed towards it, are
    /// chosen by selects rather than branches: the signs of a sensor's axis change from
    /// step to step, and branching on them mispredicted about 80,000 times a generation
    /// (docs/model.md section 6). |d| is -d, bit for bit, for a negative d. In
    /// WebAssembly the branches stay: V8 compiles a select on a float comparison into a
    /// compare and a branch anyway, so the selects only add instructions there (one
    /// generation 67.0 M → 77.8 M in V8, `scripts/wasm-instructions.sh`). Both forms
    /// give the same bits.
    #[inline]
    pub fn ray_to_wall_within(&self, origin: Vec2, dir: Vec2, range: f64) -> f64 {
        const SLACK: f64 = 1.0 + 1e-12;
        let reach = range * SLACK;
        // `o` the origin's coordinate, `d` the direction's. A zero or NaN `d` reaches
        // no wall along that axis, as in `ray_to_wall`.
        #[cfg(not(target_arch = "wasm32"))]
        let along = |o: f64, d: f64| {
            let gap = if d > 0.0 { self.size - o } else { o };
            let speed = d.abs();
            if speed > 0.0 && gap <= reach * speed {
                gap / speed
            } else {
                f64::INFINITY
            }
        };
        #[cfg(target_arch = "wasm32")]
        let along = |o: f64, d: f64| {
            let within = |gap: f64, d: f64| {
                if gap <= reach * d {
                    gap / d
                } else {
                    f64::INFINITY
                }
            };
            if d > 0.0 {
                within(self.size - o, d)
            } else if d < 0.0 {
                within(o, -d)
            } else {
                f64::INFINITY
            }
        };
        let t = min_positive(along(origin.x, dir.x), along(origin.y, dir.y));
        if t <= range {
            t
        } else {
            f64::INFINITY
        }
    }

    /// The distance from `p` to the nearest wall, perpendicular.
    #[inline]
    pub fn clearance(&self, p: Vec2) -> f64 {
        min_positive(
            min_positive(p.x, self.size - p.x),
            min_positive(p.y, self.size - p.y),
        )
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
    fn bounded_rays_agree_with_plain_rays() {
        let a = Arena::new(300.0);
        let mut k = 0u64;
        for i in 0..2000 {
            // A cheap deterministic spread of origins, directions and ranges.
            k = k
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let f = |s: u32| ((k >> s) & 0xffff) as f64 / 65535.0;
            let p = Vec2::new(6.0 + 288.0 * f(0), 6.0 + 288.0 * f(16));
            let d = Vec2::from_degrees(360.0 * f(32) + i as f64);
            let range = [9.5, 10.0, 40.0, 50.0, 150.0][i % 5];
            let w = a.ray_to_wall(p, d);
            let expect = if w <= range { w } else { f64::INFINITY };
            assert_eq!(a.ray_to_wall_within(p, d, range), expect);
            // A range exactly equal to the wall distance is inside (inclusive edge).
            assert_eq!(a.ray_to_wall_within(p, d, w), w);
        }
        assert_eq!(a.clearance(Vec2::new(20.0, 290.0)), 10.0);
    }

    /// A ray along an axis (a zero component, of either sign) meets only the wall it
    /// heads for, as the plain ray does; so do rays whose signs change at every call.
    #[test]
    fn axis_parallel_and_sign_changing_rays_agree_with_plain_rays() {
        let a = Arena::new(300.0);
        let p = Vec2::new(40.0, 120.0);
        for (dir, wall) in [
            (Vec2::new(1.0, 0.0), 260.0),
            (Vec2::new(-1.0, 0.0), 40.0),
            (Vec2::new(1.0, -0.0), 260.0),
            (Vec2::new(-1.0, -0.0), 40.0),
            (Vec2::new(0.0, 1.0), 180.0),
            (Vec2::new(-0.0, 1.0), 180.0),
            (Vec2::new(0.0, -1.0), 120.0),
            (Vec2::new(-0.0, -1.0), 120.0),
        ] {
            assert_eq!(a.ray_to_wall(p, dir), wall, "{dir:?}");
            for range in [39.0, 40.0, 120.0, 150.0, 260.0, 300.0] {
                let expect = if wall <= range { wall } else { f64::INFINITY };
                assert_eq!(
                    a.ray_to_wall_within(p, dir, range),
                    expect,
                    "{dir:?} {range}"
                );
            }
        }
        for i in 0..720 {
            let d = Vec2::from_degrees(f64::from(i) * 0.5 + 0.25);
            let q = Vec2::new(6.0 + f64::from(i % 289), 294.0 - f64::from((i * 7) % 289));
            let w = a.ray_to_wall(q, d);
            for range in [9.5, 50.0, 150.0] {
                let expect = if w <= range { w } else { f64::INFINITY };
                assert_eq!(
                    a.ray_to_wall_within(q, d, range).to_bits(),
                    expect.to_bits()
                );
            }
        }
    }

    #[test]
    fn touching_a_wall_is_inside() {
        let a = Arena::new(300.0);
        assert!(a.contains(Vec2::new(6.0, 294.0), 6.0));
        assert!(!a.contains(Vec2::new(5.999, 100.0), 6.0));
        assert!(!a.contains(Vec2::new(100.0, 294.001), 6.0));
    }
}
