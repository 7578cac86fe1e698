//! Beyond the paper in WebAssembly (docs/model.md section 11), in headless Chromium
//! (`cargo test --target wasm32-unknown-unknown --test web_coevolution`): the pinned
//! prey experiment and co-evolution of tests/evolve_prey.rs and tests/coevolution.rs,
//! and the CIAO matrices of tests/ciao.rs, give the same bits as natively. The
//! golden values are the native suites'; change them together.
#![cfg(target_arch = "wasm32")]

use predator_cga::cga::ciao::Ciao;
use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::fingerprint::hex;
use predator_cga::cga::trial::fixed_starts;
use predator_cga::{Chromosome, Config, Experiment, Model};
use wasm_bindgen_test::*;

mod common;
use common::{small, FIGURE_4};

wasm_bindgen_test_configure!(run_in_browser);

/// tests/evolve_prey.rs, `GOLDEN_PREY`.
const GOLDEN_PREY: &str = "cacc44284553621c";
/// tests/coevolution.rs, `GOLDEN_COEVOLUTION`.
const GOLDEN_COEVOLUTION: &str = "913a641afe183ac9";
/// tests/ciao.rs, `GOLDEN`: captures out of 20 per pair of champions, per trial.
const GOLDEN_CIAO: [[[u32; 4]; 4]; 2] = [
    [[0, 0, 0, 0], [1, 1, 0, 0], [2, 2, 1, 1], [2, 1, 0, 0]],
    [[1, 3, 2, 2], [0, 1, 0, 0], [4, 4, 3, 4], [0, 4, 3, 2]],
];

fn finish(config: Config, seed: u64, setup: Setup) -> Experiment {
    let mut e = Experiment::with_setup(config, seed, setup).expect("a valid experiment");
    while !e.is_done() {
        e.advance(50);
    }
    e
}

#[wasm_bindgen_test]
fn prey_and_coevolution_runs_match_the_native_fingerprints() {
    let predator = Chromosome::parse(FIGURE_4).expect("64 digits");
    let prey = finish(small(), 3, Setup::prey_against(predator));
    assert_eq!(hex(prey.fingerprint()), GOLDEN_PREY);
    let co = finish(small(), 3, Setup::Coevolution);
    assert_eq!(hex(co.fingerprint()), GOLDEN_COEVOLUTION);
}

#[wasm_bindgen_test]
fn ciao_matrices_match_the_native_ones() {
    let config = Config {
        population: 24,
        generations: 12,
        starts_per_generation: 5,
        fixed_positions: 20,
        fixed_interval: 4,
        trials: 2,
        ..Config::default()
    };
    let e = finish(config.clone(), 21, Setup::Coevolution);
    let model = Model::new(&config);
    for (t, golden) in e.finished().iter().zip(GOLDEN_CIAO) {
        let starts = fixed_starts(&config, t.seed);
        let ciao = Ciao::of_records(&model, &t.history, &t.prey_history, &starts);
        for (i, row) in golden.iter().enumerate() {
            for (j, &captures) in row.iter().enumerate() {
                assert_eq!(ciao.capture_rate(i, j), f64::from(captures) / 20.0);
            }
        }
    }
}
