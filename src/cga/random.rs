//! The one random number generator of a trial and the few draws made from it.
//!
//! SPEC section 9: one seed fixes a whole trial, with a named portable generator, so
//! the same seed gives the same run natively and in the browser. The generator is
//! PCG-64 MCG (`rand_pcg::Pcg64Mcg`), whose output is specified by its algorithm, not
//! by a library version. The seed is spread over its 128-bit state with SplitMix64 (so
//! nearby seeds give unrelated streams), and every draw below is written out here
//! rather than taken from `rand`'s distributions, whose algorithms may change between
//! versions.

use rand::RngCore;
use rand_pcg::Pcg64Mcg;

/// The generator every trial uses.
pub type TrialRng = Pcg64Mcg;

fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The generator for `seed`. Distinct seeds give distinct states.
pub fn trial_rng(seed: u64) -> TrialRng {
    let mut s = seed;
    let hi = splitmix64(&mut s);
    let lo = splitmix64(&mut s);
    // The MCG forces the low bit to 1; the high word alone already differs per seed.
    Pcg64Mcg::new((u128::from(hi) << 64) | u128::from(lo))
}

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

/// A uniform integer in [0, n) without bias (Lemire's multiply-and-reject). `n > 0`.
#[inline]
pub fn below(rng: &mut impl RngCore, n: u64) -> u64 {
    debug_assert!(n > 0);
    let threshold = n.wrapping_neg() % n;
    loop {
        let m = u128::from(rng.next_u64()) * u128::from(n);
        if (m as u64) >= threshold {
            return (m >> 64) as u64;
        }
    }
}

/// True with probability `p`.
#[inline]
pub fn chance(rng: &mut impl RngCore, p: f64) -> bool {
    unit(rng) < p
}

/// Serialises a generator's 128-bit state as a decimal string, so that a saved run
/// survives JavaScript's `JSON.parse` and `serde_json::Value` (both lose integers past
/// 2^53) as well as plain serde_json text.
pub mod state_as_text {
    use super::TrialRng;
    use serde::{de::Error, Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(rng: &TrialRng, s: S) -> Result<S::Ok, S::Error> {
        // rand_pcg serialises the generator as {"state": <u128>}.
        let json = serde_json::to_string(rng).map_err(serde::ser::Error::custom)?;
        let digits: String = json.chars().filter(char::is_ascii_digit).collect();
        s.serialize_str(&digits)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<TrialRng, D::Error> {
        let text = String::deserialize(d)?;
        if text.is_empty() || !text.chars().all(|c| c.is_ascii_digit()) {
            return Err(D::Error::custom(
                "the generator state is not a decimal number",
            ));
        }
        serde_json::from_str(&format!("{{\"state\":{text}}}")).map_err(D::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_give_distinct_reproducible_streams() {
        let a: Vec<u64> = (0..4).map(|_| trial_rng(1).next_u64()).collect();
        assert!(a.windows(2).all(|w| w[0] == w[1]));
        let mut r0 = trial_rng(0);
        let mut r1 = trial_rng(1);
        assert_ne!(r0.next_u64(), r1.next_u64());
    }

    #[test]
    fn generator_state_survives_text_and_json_values() {
        #[derive(serde::Serialize, serde::Deserialize)]
        struct Holder {
            #[serde(with = "state_as_text")]
            rng: TrialRng,
        }
        let mut rng = trial_rng(3);
        rng.next_u64();
        let text = serde_json::to_string(&Holder { rng: rng.clone() }).unwrap();
        let value: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert!(value["rng"].is_string(), "{text}");
        let mut back: Holder = serde_json::from_value(value).unwrap();
        assert_eq!(back.rng.next_u64(), rng.next_u64());
        assert!(serde_json::from_str::<Holder>(r#"{"rng":"12x"}"#).is_err());
    }

    #[test]
    fn draws_stay_in_range() {
        let mut r = trial_rng(7);
        for _ in 0..10_000 {
            let u = unit(&mut r);
            assert!((0.0..1.0).contains(&u));
            assert!(below(&mut r, 191) < 191);
            let v = uniform(&mut r, 6.0, 294.0);
            assert!((6.0..294.0).contains(&v));
        }
    }
}
