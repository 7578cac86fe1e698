//! The arms race measured (docs/model.md section 10): the CIAO matrix of a small
//! pinned co-evolution is a golden value; each entry is the capture rate of that
//! generation's predator champion against that generation's prey champion on the
//! trial's fixed positions, as plain episodes give it; the master tournament is its
//! row and column means.

use predator_cga::cga::ciao::Ciao;
use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::trial::fixed_starts;
use predator_cga::world::episode::{run_match, EvolvedPrey};
use predator_cga::{Experiment, Model};

mod common;
use common::{ciao_pinned, CIAO_SEED, GOLDEN_CIAO};

fn matrices() -> Vec<Ciao> {
    let config = ciao_pinned();
    let mut e = Experiment::with_setup(config.clone(), CIAO_SEED, Setup::Coevolution).unwrap();
    while !e.is_done() {
        e.step_generation();
    }
    let model = Model::new(&config);
    e.finished()
        .iter()
        .map(|t| {
            let starts = fixed_starts(&config, t.seed);
            Ciao::of_records(&model, &t.history, &t.prey_history, &starts)
        })
        .collect()
}

#[test]
fn the_pinned_matrix_is_golden_and_is_what_episodes_give() {
    let config = ciao_pinned();
    let model = Model::new(&config);
    let mut e = Experiment::with_setup(config.clone(), CIAO_SEED, Setup::Coevolution).unwrap();
    while !e.is_done() {
        e.step_generation();
    }
    let mut counts = Vec::new();
    for t in e.finished() {
        let starts = fixed_starts(&config, t.seed);
        let ciao = Ciao::of_records(&model, &t.history, &t.prey_history, &starts);
        assert_eq!(ciao.generations, vec![0, 4, 8, 12]);
        let champions = |h: &[predator_cga::cga::record::GenerationRecord]| {
            ciao.generations
                .iter()
                .map(|&g| h[g as usize].best_chromosome)
                .collect::<Vec<_>>()
        };
        let (predators, prey) = (champions(&t.history), champions(&t.prey_history));
        let mut trial = [[0u32; 4]; 4];
        for (i, p) in predators.iter().enumerate() {
            for (j, q) in prey.iter().enumerate() {
                let captures = starts
                    .iter()
                    .filter(|s| {
                        run_match(&model, p, EvolvedPrey(*q), s)
                            .0
                            .captured_at
                            .is_some()
                    })
                    .count() as u32;
                assert_eq!(ciao.capture_rate(i, j), f64::from(captures) / 20.0);
                trial[i][j] = captures;
            }
        }
        counts.push(trial);
    }
    assert_eq!(
        counts, GOLDEN_CIAO,
        "the pinned co-evolution's CIAO matrices"
    );
}

#[test]
fn the_master_tournament_is_the_matrix_row_and_column_means() {
    for ciao in matrices() {
        let n = ciao.len();
        let m = ciao.master();
        for k in 0..n {
            let row: f64 = (0..n).map(|j| ciao.capture_rate(k, j)).sum::<f64>() / n as f64;
            let column: f64 = (0..n).map(|i| ciao.capture_rate(i, k)).sum::<f64>() / n as f64;
            assert!((m.predator[k] - row).abs() < 1e-12);
            assert!((m.prey[k] - (1.0 - column)).abs() < 1e-12);
        }
        let t = ciao.triangles();
        let all: f64 = ciao.capture_rates.iter().sum::<f64>() / (n * n) as f64;
        let parts = (t.later_predators * 6.0 + t.diagonal * 4.0 + t.later_prey * 6.0) / 16.0;
        assert!((all - parts).abs() < 1e-12);
    }
}
