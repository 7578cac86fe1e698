//! Plane geometry for the arena: points, unit headings and poses.
//!
//! The paper describes a pose as x, y and a heading in degrees in [0, 360) with (0, 0)
//! at the bottom-left corner. Inside the simulation a heading is kept as a unit vector
//! so that a step needs no trigonometry: turning is a rotation by a precomputed unit
//! vector. Degrees appear only at the edges (start positions, traces, the user
//! interface), converted with `libm` so native and WebAssembly builds agree bit for bit.

use serde::{Deserialize, Serialize};

/// A point or a displacement in arena units (1 unit ~ 1 inch).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Vec2 {
    pub x: f64,
    pub y: f64,
}

impl Vec2 {
    pub const fn new(x: f64, y: f64) -> Self {
        Vec2 { x, y }
    }

    /// The unit vector at `degrees` counter-clockwise from +x.
    pub fn from_degrees(degrees: f64) -> Self {
        let r = degrees.to_radians();
        Vec2::new(libm::cos(r), libm::sin(r))
    }

    /// The direction of this vector in degrees, normalised to [0, 360).
    pub fn degrees(self) -> f64 {
        normalize_degrees(libm::atan2(self.y, self.x).to_degrees())
    }

    pub fn dot(self, o: Vec2) -> f64 {
        self.x * o.x + self.y * o.y
    }

    /// The z component of the 3-D cross product: positive when `o` lies to the left.
    pub fn cross(self, o: Vec2) -> f64 {
        self.x * o.y - self.y * o.x
    }

    /// IEEE 754 requires a correctly rounded square root, so `f64::sqrt` (one
    /// instruction natively and in WebAssembly) gives the same bits everywhere.
    pub fn length(self) -> f64 {
        self.dot(self).sqrt()
    }

    pub fn scale(self, k: f64) -> Vec2 {
        Vec2::new(self.x * k, self.y * k)
    }

    /// Rotates by the angle whose unit vector is `u` (complex multiplication).
    pub fn rotate(self, u: Vec2) -> Vec2 {
        Vec2::new(self.x * u.x - self.y * u.y, self.x * u.y + self.y * u.x)
    }

    /// This vector turned 90° to the left.
    pub fn left(self) -> Vec2 {
        Vec2::new(-self.y, self.x)
    }

    pub fn distance(self, o: Vec2) -> f64 {
        (o - self).length()
    }
}

impl std::ops::Add for Vec2 {
    type Output = Vec2;
    fn add(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x + o.x, self.y + o.y)
    }
}

impl std::ops::Sub for Vec2 {
    type Output = Vec2;
    fn sub(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x - o.x, self.y - o.y)
    }
}

/// The smaller of two numbers that are not NaN. `f64::min` also handles NaN, which
/// costs a library call per use in WebAssembly; the simulation never produces NaN.
#[inline(always)]
pub fn min(a: f64, b: f64) -> f64 {
    if b < a {
        b
    } else {
        a
    }
}

/// The smaller of two numbers that are both positive or +0 (or +∞): the same as
/// [`min`], bit for bit. In WebAssembly it compares their bit patterns, which order like
/// the numbers themselves for such floats: an integer select, which V8 compiles to a
/// conditional move where a float select becomes a branch (2–3% of a generation, for
/// the wall distances, clearances and ranges of every step). Natively a float compare
/// is the faster one, so it stays. Debug builds check the sign.
#[inline(always)]
pub fn min_positive(a: f64, b: f64) -> f64 {
    debug_assert!(
        a.is_sign_positive() && b.is_sign_positive() && !a.is_nan() && !b.is_nan(),
        "min_positive({a}, {b})"
    );
    if cfg!(target_arch = "wasm32") {
        min_by_bits(a, b)
    } else {
        min(a, b)
    }
}

/// [`min`] of two positive floats through their bit patterns (see [`min_positive`]).
#[inline(always)]
fn min_by_bits(a: f64, b: f64) -> f64 {
    f64::from_bits(a.to_bits().min(b.to_bits()))
}

/// The larger of two numbers that are not NaN (see [`min`]).
#[inline(always)]
pub fn max(a: f64, b: f64) -> f64 {
    if b > a {
        b
    } else {
        a
    }
}

/// Normalises an angle in degrees to [0, 360).
pub fn normalize_degrees(d: f64) -> f64 {
    let r = d % 360.0;
    let r = if r < 0.0 { r + 360.0 } else { r };
    // -1e-17 % 360 + 360 rounds to 360.0 itself.
    if r >= 360.0 {
        0.0
    } else {
        r
    }
}

/// Normalises a relative bearing in degrees to [-180, 180), positive to the left.
pub fn normalize_bearing(d: f64) -> f64 {
    let r = normalize_degrees(d);
    if r >= 180.0 {
        r - 360.0
    } else {
        r
    }
}

/// Where a robot is and which way it faces.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    pub position: Vec2,
    /// Unit vector along the heading.
    pub heading: Vec2,
}

impl Pose {
    /// A pose from the paper's form: centre and heading in degrees.
    pub fn from_degrees(x: f64, y: f64, heading_degrees: f64) -> Self {
        Pose {
            position: Vec2::new(x, y),
            heading: Vec2::from_degrees(heading_degrees),
        }
    }

    /// Whether the two poses are the same in every bit (`==` also takes +0 for −0).
    #[inline(always)]
    pub fn same_bits(&self, o: &Pose) -> bool {
        self.position.x.to_bits() == o.position.x.to_bits()
            && self.position.y.to_bits() == o.position.y.to_bits()
            && self.heading.x.to_bits() == o.heading.x.to_bits()
            && self.heading.y.to_bits() == o.heading.y.to_bits()
    }

    /// The heading in degrees, in [0, 360).
    pub fn heading_degrees(&self) -> f64 {
        self.heading.degrees()
    }

    /// The bearing of `point` relative to the heading, in [-180, 180), positive left.
    pub fn bearing_to(&self, point: Vec2) -> f64 {
        let d = point - self.position;
        normalize_bearing(libm::atan2(self.heading.cross(d), self.heading.dot(d)).to_degrees())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_by_bits_is_min_for_positive_floats() {
        let special = [
            0.0,
            f64::MIN_POSITIVE,
            f64::MIN_POSITIVE / 4.0, // subnormal
            1e-300,
            0.5,
            1.0,
            1.0 + f64::EPSILON,
            299.99999999999994,
            300.0,
            1e300,
            f64::MAX,
            f64::INFINITY,
        ];
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut values = special.to_vec();
        for _ in 0..2000 {
            // SplitMix64 steps: any finite positive bit pattern.
            x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = x;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            let v = f64::from_bits((z ^ (z >> 31)) >> 1);
            if v.is_finite() {
                values.push(v);
                values.push(v % 400.0);
            }
        }
        for &a in &values {
            for &b in special.iter().chain(&values[..50]) {
                assert_eq!(min_by_bits(a, b).to_bits(), min(a, b).to_bits(), "{a} {b}");
                assert_eq!(min_positive(a, b).to_bits(), min(a, b).to_bits(), "{a} {b}");
            }
        }
    }

    #[test]
    fn degrees_round_trip_and_normalise() {
        for d in [0.0, 45.0, 90.0, 217.0, 359.5] {
            assert!((Vec2::from_degrees(d).degrees() - d).abs() < 1e-9, "{d}");
        }
        assert_eq!(normalize_degrees(-90.0), 270.0);
        assert_eq!(normalize_degrees(720.0), 0.0);
        assert_eq!(normalize_degrees(-1e-17), 0.0);
        assert_eq!(normalize_bearing(180.0), -180.0);
        assert_eq!(normalize_bearing(190.0), -170.0);
        assert_eq!(normalize_bearing(-30.0), -30.0);
    }

    #[test]
    fn rotation_is_counter_clockwise() {
        let v = Vec2::new(1.0, 0.0).rotate(Vec2::from_degrees(90.0));
        assert!((v.x).abs() < 1e-15 && (v.y - 1.0).abs() < 1e-15);
        assert_eq!(Vec2::new(1.0, 0.0).left(), Vec2::new(-0.0, 1.0));
    }

    #[test]
    fn bearing_is_positive_to_the_left() {
        let p = Pose::from_degrees(100.0, 100.0, 90.0);
        assert!((p.bearing_to(Vec2::new(50.0, 100.0)) - 90.0).abs() < 1e-9);
        assert!((p.bearing_to(Vec2::new(150.0, 100.0)) + 90.0).abs() < 1e-9);
        assert!((p.bearing_to(Vec2::new(100.0, 50.0)) + 180.0).abs() < 1e-9);
    }
}
