//! The CGA's operators as properties (docs/model.md section 8): two distinct ordered
//! cut points in 1..=191; two-point crossover takes A[..c1] B[c1..c2] A[c2..] bit for
//! bit and keeps 64 blocks; mutation flips each bit with probability 1/300; the
//! roulette wheel picks slot i with probability f_i / Σf, never a zero-fitness slot,
//! and uniformly when every fitness is zero. Statistical checks run on seeded
//! generators, so they are deterministic; their bounds are 4 to 4.5 standard
//! deviations.
#![cfg(not(target_arch = "wasm32"))]

use predator_cga::cga::chromosome::{Chromosome, BITS, BLOCKS};
use predator_cga::cga::operators::{
    breed, crossover, draw_cuts, mutate, random_chromosome, Roulette,
};
use predator_cga::cga::random::{trial_rng, unit};
use proptest::prelude::*;
use rand::RngCore;

fn chromosome(blocks: &[u8]) -> Chromosome {
    let arr: [u8; BLOCKS] = blocks.try_into().expect("64 blocks");
    Chromosome::from_blocks(arr).expect("codes 0-7")
}

fn blocks() -> impl Strategy<Value = Chromosome> {
    prop::collection::vec(0u8..8, BLOCKS).prop_map(|v| chromosome(&v))
}

fn cuts() -> impl Strategy<Value = (usize, usize)> {
    (1usize..BITS - 1).prop_flat_map(|c1| (Just(c1), c1 + 1..BITS))
}

/// |observed − expected| ≤ k·σ for a binomial count.
#[track_caller]
fn assert_binomial(observed: u64, n: u64, p: f64, k: f64, what: &str) {
    let mean = n as f64 * p;
    let sigma = (n as f64 * p * (1.0 - p)).sqrt();
    let dev = (observed as f64 - mean).abs();
    assert!(
        dev <= k * sigma,
        "{what}: {observed} of {n}, expected {mean:.1} ± {:.1} ({k}σ)",
        k * sigma
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn cuts_are_distinct_ordered_and_inside_the_string(seed in any::<u64>()) {
        let mut rng = trial_rng(seed);
        for _ in 0..50 {
            let (c1, c2) = draw_cuts(&mut rng);
            prop_assert!(1 <= c1 && c1 < c2 && c2 <= 191, "({c1}, {c2})");
        }
    }

    #[test]
    fn crossover_takes_a_then_b_then_a_bit_for_bit(a in blocks(), b in blocks(), (c1, c2) in cuts()) {
        let child = crossover(&a, &b, c1, c2);
        prop_assert_eq!(child.blocks().len(), 64);
        prop_assert!(child.blocks().iter().all(|&x| x <= 7));
        for j in 0..BITS {
            let want = if (c1..c2).contains(&j) { b.bit(j) } else { a.bit(j) };
            prop_assert_eq!(child.bit(j), want, "bit {} with cuts ({}, {})", j, c1, c2);
        }
        // The text form agrees: the bit string is the spliced parents' bit strings.
        let (sa, sb) = (a.to_bit_string(), b.to_bit_string());
        let spliced = format!("{}{}{}", &sa[..c1], &sb[c1..c2], &sa[c2..]);
        prop_assert_eq!(child.to_bit_string(), spliced);
    }

    #[test]
    fn roulette_never_picks_a_zero_fitness_slot(
        fitness in prop::collection::vec(prop_oneof![Just(0.0), 0.001f64..1000.0], 1..20),
        seed in any::<u64>(),
    ) {
        let mut wheel = Roulette::default();
        wheel.rebuild(&fitness);
        let mut rng = trial_rng(seed);
        let all_zero = fitness.iter().all(|&f| f == 0.0);
        for _ in 0..200 {
            let i = wheel.spin(&mut rng);
            prop_assert!(i < fitness.len());
            prop_assert!(all_zero || fitness[i] > 0.0, "picked slot {} of {:?}", i, fitness);
        }
    }
}

#[test]
fn cuts_cover_1_to_191_uniformly() {
    // A uniform pair of distinct points in 1..=191 contains each point with probability
    // 2/191; the gap c2 − c1 averages (191 + 1)/3 = 64.
    let mut rng = trial_rng(2024);
    let n = 200_000u64;
    let mut hits = [0u64; BITS + 1];
    let mut gap = 0u64;
    for _ in 0..n {
        let (c1, c2) = draw_cuts(&mut rng);
        hits[c1] += 1;
        hits[c2] += 1;
        gap += (c2 - c1) as u64;
    }
    assert_eq!(hits[0], 0);
    assert_eq!(hits[BITS], 0);
    for (k, &h) in hits.iter().enumerate().take(BITS).skip(1) {
        assert_binomial(h, n, 2.0 / 191.0, 4.5, &format!("cut point {k}"));
    }
    let mean_gap = gap as f64 / n as f64;
    // σ of the gap is about 45, so the mean of 200 000 has σ ≈ 0.1.
    assert!((mean_gap - 64.0).abs() < 0.5, "mean gap {mean_gap}");
}

#[test]
fn crossover_by_hand() {
    let a = Chromosome::uniform(0);
    let b = Chromosome::uniform(7);
    // Bits 1, 2, 3 from B: block 0 = 0b011 = 3, block 1 = 0b100 = 4.
    let child = crossover(&a, &b, 1, 4);
    assert_eq!(child.to_string(), format!("34{}", "0".repeat(62)));
    // Bits 3..6 are exactly block 1.
    let child = crossover(&a, &b, 3, 6);
    assert_eq!(child.to_string(), format!("07{}", "0".repeat(62)));
    // Bit 190 is the middle bit of block 63.
    let child = crossover(&a, &b, 190, 191);
    assert_eq!(child.to_string(), format!("{}2", "0".repeat(63)));
    // The other way round.
    let child = crossover(&b, &a, 1, 191);
    assert_eq!(child.to_string(), format!("4{}1", "0".repeat(62)));
}

#[test]
fn mutation_flips_one_bit_in_300() {
    let mut rng = trial_rng(12345);
    let children = 5_209u64; // 5 209 × 192 = 1 000 128 bits
    let n = children * BITS as u64;
    let (mut flipped, mut reported, mut first_half) = (0u64, 0u64, 0u64);
    for _ in 0..children {
        let before = random_chromosome(&mut rng);
        let mut c = before;
        reported += u64::from(mutate(&mut c, 1.0 / 300.0, &mut rng));
        for j in 0..BITS {
            if c.bit(j) != before.bit(j) {
                flipped += 1;
                if j < BITS / 2 {
                    first_half += 1;
                }
            }
        }
    }
    assert_eq!(flipped, reported, "mutate returns the number of flips");
    assert_binomial(flipped, n, 1.0 / 300.0, 4.0, "flips");
    // Every position mutates alike: the first 96 bits get half of the flips.
    assert_binomial(first_half, flipped, 0.5, 4.0, "flips in bits 0..96");
}

#[test]
fn mutation_rates_0_and_1_and_its_draws() {
    let c = random_chromosome(&mut trial_rng(1));
    let mut same = c;
    let mut rng = trial_rng(9);
    assert_eq!(mutate(&mut same, 0.0, &mut rng), 0);
    assert_eq!(same, c);
    let mut all = c;
    assert_eq!(mutate(&mut all, 1.0, &mut rng), BITS as u32);
    for j in 0..BITS {
        assert_ne!(all.bit(j), c.bit(j), "bit {j}");
    }
    // One draw per bit, in bit order: after a mutation the generator has advanced
    // exactly 192 numbers, and bit j flips when draw j is below the rate.
    let mut a = trial_rng(77);
    let mut b = trial_rng(77);
    let mut m = c;
    mutate(&mut m, 0.25, &mut a);
    for j in 0..BITS {
        let flip = unit(&mut b) < 0.25;
        assert_eq!(m.bit(j) != c.bit(j), flip, "bit {j}");
    }
    assert_eq!(a.next_u64(), b.next_u64());
}

#[test]
fn roulette_spins_in_proportion_to_fitness() {
    let fitness = [1.0, 2.0, 3.0, 0.0, 4.0];
    let total: f64 = fitness.iter().sum();
    let mut wheel = Roulette::default();
    wheel.rebuild(&fitness);
    let mut rng = trial_rng(31);
    let n = 100_000u64;
    let mut counts = [0u64; 5];
    for _ in 0..n {
        counts[wheel.spin(&mut rng)] += 1;
    }
    assert_eq!(counts[3], 0, "a zero-fitness slot is never chosen");
    let mut chi2 = 0.0;
    for (i, &f) in fitness.iter().enumerate() {
        assert_binomial(counts[i], n, f / total, 4.0, &format!("slot {i}"));
        if f > 0.0 {
            let e = n as f64 * f / total;
            chi2 += (counts[i] as f64 - e).powi(2) / e;
        }
    }
    // 3 degrees of freedom: P(χ² > 21.1) ≈ 1e-4.
    assert!(chi2 < 21.1, "χ² = {chi2}");
}

#[test]
fn roulette_with_all_zero_fitness_is_uniform() {
    let mut wheel = Roulette::default();
    wheel.rebuild(&[0.0; 8]);
    let mut rng = trial_rng(5);
    let n = 80_000u64;
    let mut counts = [0u64; 8];
    for _ in 0..n {
        counts[wheel.spin(&mut rng)] += 1;
    }
    for (i, &c) in counts.iter().enumerate() {
        assert_binomial(c, n, 1.0 / 8.0, 4.0, &format!("slot {i}"));
    }
}

#[test]
fn roulette_edges() {
    let mut wheel = Roulette::default();
    let mut rng = trial_rng(3);
    // Zero-width slots at both ends.
    wheel.rebuild(&[0.0, 5.0, 0.0]);
    assert!((0..1000).all(|_| wheel.spin(&mut rng) == 1));
    wheel.rebuild(&[2.5]);
    assert!((0..100).all(|_| wheel.spin(&mut rng) == 0));
    // Rebuilding reuses the wheel: the old slots are gone.
    wheel.rebuild(&[0.0, 0.0, 1.0]);
    assert!((0..1000).all(|_| wheel.spin(&mut rng) == 2));
}

#[test]
fn breeding_draws_spin_spin_cuts_then_mutation() {
    // The order per child of docs/model.md section 8 ("Randomness and
    // reproducibility"): parent A's spin, parent B's spin, the cuts, the 192 mutation
    // draws.
    let mut rng = trial_rng(8);
    let population: Vec<Chromosome> = (0..6).map(|_| random_chromosome(&mut rng)).collect();
    let mut wheel = Roulette::default();
    wheel.rebuild(&[1.0, 0.0, 3.0, 2.0, 0.5, 4.0]);
    let mut a = trial_rng(99);
    let mut b = trial_rng(99);
    for _ in 0..20 {
        let child = breed(&population, &wheel, 1.0 / 300.0, &mut a);
        let pa = wheel.spin(&mut b);
        let pb = wheel.spin(&mut b);
        let (c1, c2) = draw_cuts(&mut b);
        let mut want = crossover(&population[pa], &population[pb], c1, c2);
        mutate(&mut want, 1.0 / 300.0, &mut b);
        assert_eq!(child, want);
    }
    assert_eq!(a.next_u64(), b.next_u64());
}
