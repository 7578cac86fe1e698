//! The one random number generator of a trial and the few draws made from it.
//!
//! docs/model.md section 8, "Randomness and reproducibility": one seed fixes a whole
//! trial, with a named portable generator, so the same seed gives the same run natively
//! and in the browser. The generator is PCG-64 MCG (`rand_pcg::Pcg64Mcg`), whose output
//! is specified by its algorithm, not by a library version. The seed is spread over its
//! 128-bit state with SplitMix64 (so nearby seeds give unrelated streams), and every
//! draw below is written out here rather than taken from `rand`'s distributions, whose
//! algorithms may change between versions.

use rand::RngCore;
use rand_pcg::Pcg64Mcg;
use serde::{de::Error as _, Deserialize, Deserializer, Serialize, Serializer};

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

/// The two uniform draws, shared with the world's start positions.
pub use crate::draw::{uniform, unit};

/// At most this many of [`below`]'s draws are rejected before it takes the last one
/// as it is. A draw is rejected with probability (2^64 mod n) / 2^64 < n / 2^64, so
/// for the n the CGA uses (191 cut points, a population of at most 10,000, so n < 2^14)
/// reaching the bound has a probability below 2^-50·16 = 2^-800: no generator state a
/// run can reach meets it in the life of the universe, and the bound changes no result.
/// It exists for a generator that is not one: a constant source (a state of 0) would
/// otherwise be rejected forever.
pub const BELOW_RETRIES: u32 = 16;

/// A uniform integer in [0, n) without bias (Lemire's multiply-and-reject). `n > 0`.
/// Bounded: see [`BELOW_RETRIES`].
#[inline]
pub fn below(rng: &mut impl RngCore, n: u64) -> u64 {
    debug_assert!(n > 0);
    let threshold = n.wrapping_neg() % n;
    let mut m = u128::from(rng.next_u64()) * u128::from(n);
    for _ in 0..BELOW_RETRIES {
        if (m as u64) >= threshold {
            break;
        }
        m = u128::from(rng.next_u64()) * u128::from(n);
    }
    (m >> 64) as u64
}

/// True with probability `p`.
#[inline]
pub fn chance(rng: &mut impl RngCore, p: f64) -> bool {
    unit(rng) < p
}

/// A generator's 128-bit state as a saved run holds it: a decimal string, so that it
/// survives JavaScript's `JSON.parse` and `serde_json::Value` (both lose integers past
/// 2^53) as well as plain serde_json text. Anything but decimal digits is refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GeneratorState(u128);

/// rand_pcg's own serde form of a [`Pcg64Mcg`]: its one field, the 128-bit state.
#[derive(Serialize, Deserialize)]
struct PcgFields {
    state: u128,
}

impl GeneratorState {
    /// The state of `rng`, read through rand_pcg's serde form (the field is private).
    pub fn of(rng: &TrialRng) -> Self {
        let json = serde_json::to_string(rng).expect("a generator always serialises");
        let fields: PcgFields = serde_json::from_str(&json)
            .expect("rand_pcg serialises its state as {\"state\": u128}");
        GeneratorState(fields.state)
    }

    /// The generator in this state, built through rand_pcg's serde form, so that it
    /// continues exactly where the saved one stopped.
    pub fn generator(self) -> TrialRng {
        use serde::de::value::{Error, MapDeserializer};
        let fields = MapDeserializer::<_, Error>::new(std::iter::once(("state", self.0)));
        TrialRng::deserialize(fields).expect("rand_pcg reads its state back from {state: u128}")
    }
}

impl Serialize for GeneratorState {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(&self.0)
    }
}

impl<'de> Deserialize<'de> for GeneratorState {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        // `u128::from_str` would also take a leading '+'.
        if text.is_empty() || !text.bytes().all(|b| b.is_ascii_digit()) {
            return Err(D::Error::custom(
                "the generator state is not a decimal number",
            ));
        }
        let state: u128 = text
            .parse()
            .map_err(|_| D::Error::custom("the generator state does not fit in 128 bits"))?;
        // A multiplicative generator keeps the state's factors of 2: an even state
        // never becomes odd, and a state of 0 or 2^127 stays where it is, so every draw
        // is the same. `Pcg64Mcg::new` sets the low bit, so no generator is ever even.
        if state % 2 == 0 {
            return Err(D::Error::custom(
                "the generator state is even, which PCG-64 MCG never is (its state is always odd)",
            ));
        }
        Ok(GeneratorState(state))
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
            rng: GeneratorState,
        }
        let mut rng = trial_rng(3);
        rng.next_u64();
        let saved = Holder {
            rng: GeneratorState::of(&rng),
        };
        let text = serde_json::to_string(&saved).unwrap();
        let value: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert!(value["rng"].is_string(), "{text}");
        let back: Holder = serde_json::from_value(value).unwrap();
        assert_eq!(back.rng, saved.rng);
        assert_eq!(back.rng.generator().next_u64(), rng.next_u64());
        // The state is past 2^64, so no JSON number would have carried it.
        assert!(saved.rng.0 > u128::from(u64::MAX), "{text}");
        for bad in [r#""12x""#, r#""""#, r#""+12""#, r#""-1""#, "12", r#""1e3""#] {
            let json = format!(r#"{{"rng":{bad}}}"#);
            assert!(serde_json::from_str::<Holder>(&json).is_err(), "{json}");
        }
        let too_big = format!(r#"{{"rng":"{}0"}}"#, u128::MAX);
        assert!(serde_json::from_str::<Holder>(&too_big).is_err());
    }

    /// States the generator cannot be in are refused: 0 and 2^127 make it constant
    /// (0 forever, or 2^31 forever), and no even state is ever reached.
    #[test]
    fn unreachable_generator_states_are_refused() {
        let two_127 = (1u128 << 127).to_string();
        for bad in [
            "0",
            "2",
            two_127.as_str(),
            "340282366920938463463374607431768211454",
        ] {
            let json = format!("\"{bad}\"");
            let e = serde_json::from_str::<GeneratorState>(&json).unwrap_err();
            assert!(e.to_string().contains("even"), "{bad}: {e}");
        }
        // The constant streams those states would give.
        let mut zero = GeneratorState(0).generator();
        assert_eq!((zero.next_u64(), zero.next_u64()), (0, 0));
        let mut top = GeneratorState(1 << 127).generator();
        assert_eq!(top.next_u64(), top.next_u64());
        for good in ["1", "3", &u128::MAX.to_string()] {
            let json = format!("\"{good}\"");
            assert!(
                serde_json::from_str::<GeneratorState>(&json).is_ok(),
                "{good}"
            );
        }
    }

    #[test]
    fn saved_text_reads_back_as_the_decimal_digits_of_the_state() {
        // The format of every run saved so far: the state's decimal digits as a string.
        let rng = trial_rng(1);
        let text = serde_json::to_string(&GeneratorState::of(&rng)).unwrap();
        let digits: String = serde_json::to_string(&rng)
            .unwrap()
            .chars()
            .filter(char::is_ascii_digit)
            .collect();
        assert_eq!(text, format!("\"{digits}\""));
        let back: GeneratorState = serde_json::from_str(&text).unwrap();
        assert_eq!(back.generator(), rng);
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
