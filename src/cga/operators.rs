//! The genetic operators of the CGA (paper section 4): fitness-proportionate
//! (roulette-wheel) selection, two-point crossover on the 192-bit string, and per-bit
//! mutation.
//!
//! Every operator takes the trial's generator as `&mut impl RngCore` and draws from it
//! in a documented order; none allocates. Properties (cut points ordered and in range,
//! length kept, selection and mutation frequencies) are tested in
//! `tests/ga_operators.rs`.

use crate::cga::chromosome::{Chromosome, BITS};
use crate::cga::random::{below, chance, unit};
use rand::RngCore;

/// A roulette wheel over non-negative fitness values, built once per generation.
#[derive(Clone, Debug, Default)]
pub struct Roulette {
    cumulative: Vec<f64>,
}

impl Roulette {
    /// Rebuilds the wheel in place for `fitness` (reusing its buffer).
    pub fn rebuild(&mut self, fitness: &[f64]) {
        self.rebuild_with(fitness.iter().copied());
    }

    /// Rebuilds the wheel in place from any sequence of fitness values.
    pub fn rebuild_with(&mut self, fitness: impl IntoIterator<Item = f64>) {
        self.cumulative.clear();
        let mut sum = 0.0;
        for f in fitness {
            sum += f.max(0.0);
            self.cumulative.push(sum);
        }
    }

    /// One spin: index i with probability fitness_i / Σ fitness (uniform when every
    /// fitness is zero). Draws one number.
    pub fn spin(&self, rng: &mut impl RngCore) -> usize {
        let n = self.cumulative.len();
        let total = self.cumulative.last().copied().unwrap_or(0.0);
        if total <= 0.0 {
            return below(rng, n as u64) as usize;
        }
        let x = unit(rng) * total;
        // The first slot whose upper edge is past x; a zero-width slot is never hit.
        self.cumulative.partition_point(|&c| c <= x).min(n - 1)
    }
}

/// At most this many second cuts are drawn. Each equals the first with probability
/// 1/191, so a generation of 256 children reaches the bound with a probability below
/// 256 · 191^-64 < 2^-477: it changes no result of any run. It is there for a source
/// that is not random (a constant one would redraw forever).
pub const CUT_DRAWS: u32 = 64;

/// Draws two distinct cut points in 1..BITS, ordered `c1 < c2`: the second is redrawn
/// while it equals the first, at most [`CUT_DRAWS`] times in all, after which the one
/// after the first is taken.
pub fn draw_cuts(rng: &mut impl RngCore) -> (usize, usize) {
    let a = 1 + below(rng, (BITS - 1) as u64) as usize;
    for _ in 0..CUT_DRAWS {
        let b = 1 + below(rng, (BITS - 1) as u64) as usize;
        if b != a {
            return (a.min(b), a.max(b));
        }
    }
    let b = a % (BITS - 1) + 1;
    (a.min(b), a.max(b))
}

/// Two-point crossover: `a[..c1] + b[c1..c2] + a[c2..]` on the bit string.
pub fn crossover(a: &Chromosome, b: &Chromosome, c1: usize, c2: usize) -> Chromosome {
    let mut child = *a;
    for j in c1..c2 {
        if a.bit(j) != b.bit(j) {
            child.flip(j);
        }
    }
    child
}

/// Flips each bit with probability `rate`, in bit order; draws `BITS` numbers.
/// Returns how many bits flipped.
pub fn mutate(c: &mut Chromosome, rate: f64, rng: &mut impl RngCore) -> u32 {
    let mut flips = 0;
    for j in 0..BITS {
        if chance(rng, rate) {
            c.flip(j);
            flips += 1;
        }
    }
    flips
}

/// A random chromosome: each block's three bits from the top of one 64-bit draw.
pub fn random_chromosome(rng: &mut impl RngCore) -> Chromosome {
    let blocks = std::array::from_fn(|_| (rng.next_u64() >> 61) as u8);
    Chromosome::from_blocks(blocks).expect("three bits are a movement code")
}

/// Breeds one child: spin parent A, spin parent B, draw the cuts, cross, mutate.
pub fn breed(
    population: &[Chromosome],
    wheel: &Roulette,
    mutation_rate: f64,
    rng: &mut impl RngCore,
) -> Chromosome {
    let a = wheel.spin(rng);
    let b = wheel.spin(rng);
    let (c1, c2) = draw_cuts(rng);
    let mut child = crossover(&population[a], &population[b], c1, c2);
    mutate(&mut child, mutation_rate, rng);
    child
}
