//! The uniform draws a number is made from, below both the world (which draws start
//! positions: [`crate::world::start`]) and the CGA (whose generator and operators are
//! in [`crate::cga::random`]), so each takes them from here and neither imports the
//! other for them.
//!
//! They are written out rather than taken from `rand`'s distributions, whose algorithms
//! may change between versions (docs/model.md section 8); the generator is always a
//! parameter.

use rand::RngCore;

/// A uniform draw in [0, 1) with 53 random bits.
#[inline]
pub fn unit(rng: &mut impl RngCore) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A uniform draw in [lo, hi).
#[inline]
pub fn uniform(rng: &mut impl RngCore, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * unit(rng)
}
