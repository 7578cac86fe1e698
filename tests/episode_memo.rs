//! Remembered episodes (`memo::EpisodeMemo`, through `evaluation::Evaluator`) change no
//! result, and are really used: an individual that agrees with an earlier one on every
//! state that earlier episode visited gets exactly the outcome that simulating it would
//! give, including once the memory is full and old episodes give way, and across
//! evaluations that share starts; and in a population of near-copies, or a second pass
//! over the same population, the memo does answer (docs/model.md section 6, "Remembered
//! episodes").

use predator_cga::cga::evaluation::{evaluate, Evaluation, Evaluator};
use predator_cga::cga::operators::{mutate, random_chromosome};
use predator_cga::cga::random::trial_rng;
use predator_cga::{Chromosome, Config, Model, Start};

/// A population of near-copies of a few parents, as selection makes: many episodes
/// are shared, many are not.
fn related_population(n: usize, seed: u64) -> Vec<Chromosome> {
    let mut rng = trial_rng(seed);
    let parents: Vec<Chromosome> = (0..4).map(|_| random_chromosome(&mut rng)).collect();
    (0..n)
        .map(|i| {
            let mut c = parents[i % parents.len()];
            mutate(&mut c, 0.02, &mut rng);
            c
        })
        .collect()
}

/// Evaluates `population` with `ev` and checks every result against plain
/// simulation, bit for bit; returns how many episodes the memo answered.
fn check(model: &Model, population: &[Chromosome], starts: &[Start], ev: &mut Evaluator) -> u64 {
    let plain: Vec<Evaluation> = population
        .iter()
        .map(|c| evaluate(model, c, starts))
        .collect();
    let mut out = vec![Evaluation::default(); population.len()];
    let before = ev.memo_hits();
    ev.evaluate(model, population, starts, &mut out);
    for (i, (a, b)) in plain.iter().zip(&out).enumerate() {
        assert_eq!(a, b, "individual {i}");
        assert_eq!(a.fitness.to_bits(), b.fitness.to_bits(), "individual {i}");
    }
    ev.memo_hits() - before
}

#[test]
fn remembered_outcomes_equal_simulated_ones() {
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(5);
    let starts: Vec<Start> = (0..4).map(|_| model.draw_start(&mut rng)).collect();
    for seed in 0..3 {
        let pop = related_population(200, seed);
        // Single- and multi-threaded, fresh and with episodes kept from the last call.
        for ev in [&mut Evaluator::single_threaded(), &mut Evaluator::default()] {
            ev.forget(starts.len());
            let hits = check(&model, &pop, &starts, ev);
            // 50 near-copies of each parent share most of their episodes.
            let episodes = (pop.len() * starts.len()) as u64;
            assert!(
                hits >= episodes / 2,
                "seed {seed}: {hits} of {episodes} remembered"
            );
            check(&model, &related_population(150, seed + 10), &starts, ev);
        }
    }
}

#[test]
fn a_second_pass_is_answered_from_memory() {
    // Fewer individuals than a bucket holds, so nothing gives way: every episode of the
    // second pass was remembered by the first.
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(11);
    let starts: Vec<Start> = (0..3).map(|_| model.draw_start(&mut rng)).collect();
    let pop: Vec<Chromosome> = (0..100).map(|_| random_chromosome(&mut rng)).collect();
    for ev in [&mut Evaluator::single_threaded(), &mut Evaluator::default()] {
        ev.forget(starts.len());
        let first = check(&model, &pop, &starts, ev);
        assert!(first < 300);
        assert_eq!(check(&model, &pop, &starts, ev), 300);
        // Forgetting starts over: the first pass is run again as it was.
        ev.forget(starts.len());
        assert_eq!(check(&model, &pop, &starts, ev), first);
    }
}

#[test]
fn a_full_memory_still_gives_exact_outcomes() {
    // More distinct episodes than one start remembers (1024), in pieces, as the
    // browser evaluates them.
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(9);
    let starts = vec![model.draw_start(&mut rng)];
    let pop: Vec<Chromosome> = (0..2500).map(|_| random_chromosome(&mut rng)).collect();
    let mut ev = Evaluator::single_threaded();
    ev.forget(1);
    for chunk in pop.chunks(300) {
        check(&model, chunk, &starts, &mut ev);
    }
    // The first chunk again: some of its episodes were replaced, some are remembered.
    let hits = check(&model, &pop[..300], &starts, &mut ev);
    assert!(0 < hits && hits < 300, "{hits} of 300 remembered");
}
