//! No loop over random draws is unbounded (docs/model.md section 8): `below`'s
//! rejection, `draw_cuts`' redraw of an equal second cut and `draw_start`'s redraw of
//! centres too close all end after a bounded number of draws, even on a source that
//! gives one number forever (what a generator state of 0 or 2^127 would be), with a
//! result that is still legal. For a real generator the bounds are never met (each
//! function's doc gives the odds), so no result changes: the golden fingerprint of
//! `tests/determinism.rs` is the same, and so are the streams checked here.

use predator_cga::cga::chromosome::{Chromosome, BITS};
use predator_cga::cga::operators::{breed, draw_cuts, Roulette};
use predator_cga::cga::random::{below, trial_rng};
use predator_cga::config::ARENA_SIZE;
use predator_cga::{Config, Model};
use rand::RngCore;

/// A source that always gives the same number.
struct Constant(u64);

impl RngCore for Constant {
    fn next_u32(&mut self) -> u32 {
        self.0 as u32
    }
    fn next_u64(&mut self) -> u64 {
        self.0
    }
    fn fill_bytes(&mut self, dest: &mut [u8]) {
        dest.fill(self.0 as u8);
    }
}

const SOURCES: [u64; 5] = [0, 1, 1 << 31, u64::MAX, 0x8000_0000_0000_0000];

/// `below` ends even on a constant source, which its rejection loop would reject
/// forever (0 is below the threshold of every n that does not divide 2^64).
#[test]
fn below_ends_on_a_constant_source() {
    for n in [191, 10_000, 3, u64::MAX] {
        assert!(below(&mut Constant(0), n) < n);
        assert!(below(&mut Constant(u64::MAX), n) < n);
    }
}

#[test]
fn every_draw_ends_on_a_constant_source() {
    // The strictest separation the configuration allows, and a large robot.
    let config = Config {
        robot_radius: 50.0,
        start_min_sep: ARENA_SIZE - 100.0,
        ..Config::default()
    };
    config.validate().unwrap();
    let model = Model::new(&config);
    let population = vec![Chromosome::uniform(0), Chromosome::uniform(7)];
    let mut wheel = Roulette::default();
    wheel.rebuild(&[0.0, 0.0]);
    for value in SOURCES {
        let mut rng = Constant(value);
        assert!(below(&mut rng, 191) < 191);
        let (c1, c2) = draw_cuts(&mut rng);
        assert!(1 <= c1 && c1 < c2 && c2 < BITS, "{c1}, {c2}");
        let s = model.draw_start(&mut rng);
        assert!(model.start_is_legal(&s), "{value}: {s:?}");
        let d = s.predator.position.distance(s.prey.position);
        assert!(d >= config.start_min_sep, "{value}: {d}");
        // Returning at all is the test: with an unbounded loop this constant source
        // never ends.
        breed(&population, &wheel, 1.0 / 300.0, &mut rng);
    }
}

#[test]
fn a_real_generator_never_meets_the_bounds() {
    // The strictest separation: a draw is accepted about 2.5% of the time, so the
    // 10,000 allowed are far more than a start ever needs.
    let config = Config {
        start_min_sep: ARENA_SIZE - 12.0,
        ..Config::default()
    };
    let model = Model::new(&config);
    let mut rng = trial_rng(3);
    let mut most = 0u64;
    for _ in 0..200 {
        let before = rng.clone();
        let s = model.draw_start(&mut rng);
        assert!(s.predator.position.distance(s.prey.position) >= config.start_min_sep);
        // Count the draws this start took: 6 numbers an attempt.
        let mut probe = before;
        let mut n = 0u64;
        while probe != rng {
            probe.next_u64();
            n += 1;
        }
        most = most.max(n / 6);
    }
    assert!(
        most < u64::from(Model::START_DRAWS) / 10,
        "the most attempts a start took: {most}"
    );
}
