//! Beyond the paper in WebAssembly (docs/model.md section 10), in headless Chromium
//! (`cargo test --target wasm32-unknown-unknown --test web_coevolution`): the pinned
//! prey experiment and co-evolution of tests/evolve_prey.rs and tests/coevolution.rs,
//! and the CIAO matrices of tests/ciao.rs, give the same bits as natively. The
//! golden values are the native suites'; change them together.
#![cfg(target_arch = "wasm32")]

use predator_cga::cga::ciao::Ciao;
use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::fingerprint::hex;
use predator_cga::cga::trial::fixed_starts;
use predator_cga::wasm::{figure5_numbers, BatchEvaluator, CiaoGrid, Params, Run};
use predator_cga::{Chromosome, Config, Experiment, Model};
use wasm_bindgen_test::*;

mod common;
use common::{ciao_pinned, small, CIAO_SEED, FIGURE_4, GOLDEN_CIAO};

wasm_bindgen_test_configure!(run_in_browser);

/// tests/evolve_prey.rs, `GOLDEN_PREY`.
const GOLDEN_PREY: &str = "cacc44284553621c";
/// tests/coevolution.rs, `GOLDEN_COEVOLUTION`.
const GOLDEN_COEVOLUTION: &str = "913a641afe183ac9";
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
    let config = ciao_pinned();
    let e = finish(config.clone(), CIAO_SEED, Setup::Coevolution);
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

/// The page's way: the wasm `Run` of each mode hands out batches, a separate
/// `BatchEvaluator` (the page's Web Worker) evaluates them against the opponent each
/// names, and the results go back with their population's role.
fn run_in_batches(mut run: Run) -> Run {
    let mut worker = BatchEvaluator::new(&run.config_json()).expect("an evaluator");
    let mut roles = std::collections::BTreeSet::new();
    while let Some(batch) = run.next_batch(5) {
        let key = batch.key().expect("a key");
        let get = |name: &str| js_sys::Reflect::get(&key, &name.into()).expect("an object");
        let role = get("role").as_string().expect("a role");
        roles.insert(role.clone());
        let fixed = get("fixed").as_bool().expect("fixed");
        let results = worker
            .evaluate(
                fixed,
                &batch.chromosomes(),
                &batch.starts(),
                Some(role),
                Some(batch.opponent()),
            )
            .expect("a batch evaluates");
        run.complete_batch(key, &results)
            .expect("the results are due");
    }
    let status = run.status().expect("a status");
    let field = |name: &str| js_sys::Reflect::get(&status, &name.into()).expect("an object");
    assert_eq!(field("done").as_bool(), Some(true));
    let expected: &[&str] = match field("mode").as_string().expect("a mode").as_str() {
        "coevolve" => &["predator", "prey"],
        _ => &["prey"],
    };
    assert_eq!(
        roles.iter().map(String::as_str).collect::<Vec<_>>(),
        expected
    );
    run
}

/// A field of a plain JavaScript object.
fn field(o: &wasm_bindgen::JsValue, name: &str) -> wasm_bindgen::JsValue {
    js_sys::Reflect::get(o, &wasm_bindgen::JsValue::from_str(name)).expect("an object")
}

/// The populations of Figure 5's panels for `run`, in order.
fn panel_roles(run: &Run) -> Vec<String> {
    let numbers = figure5_numbers(run).expect("Figure 5's numbers");
    js_sys::Array::from(&field(&numbers, "panels"))
        .iter()
        .map(|p| field(&p, "role").as_string().expect("a role"))
        .collect()
}

fn small_params() -> Params {
    let mut p = Params::new();
    for (k, v) in [
        ("population", "16"),
        ("generations", "5"),
        ("starts_per_generation", "3"),
        ("fixed_positions", "5"),
        ("trials", "2"),
        ("seed", "3"),
    ] {
        p.set(k, v).expect("a valid parameter");
    }
    p
}

/// The run's fingerprint, as the page reads it from `status()`.
fn fingerprint(run: &Run) -> String {
    let status = run.status().expect("a status");
    let fingerprint = js_sys::Reflect::get(&status, &"fingerprint".into()).expect("an object");
    fingerprint.as_string().expect("a string")
}

#[wasm_bindgen_test]
fn the_pages_prey_run_and_coevolution_in_batches_match_the_native_fingerprints() {
    let prey = run_in_batches(
        Run::new(&small_params(), Some("prey".into()), Some(FIGURE_4.into())).expect("a prey run"),
    );
    assert_eq!(fingerprint(&prey), GOLDEN_PREY);
    let status = prey.status().expect("a status");
    let against = js_sys::Reflect::get(&status, &"against".into()).expect("an object");
    assert_eq!(against.as_string().as_deref(), Some(FIGURE_4));
    assert_eq!(
        panel_roles(&prey),
        ["prey"],
        "Figure 5 of a prey run is the prey's"
    );
    let co = run_in_batches(
        Run::new(&small_params(), Some("coevolve".into()), None).expect("a co-evolution"),
    );
    assert_eq!(fingerprint(&co), GOLDEN_COEVOLUTION);
    assert_eq!(
        panel_roles(&co),
        ["predator", "prey"],
        "Figure 5 of both populations"
    );
    // Its live CIAO matrix, cell by cell, is the core's.
    let mut grid = CiaoGrid::new(&co, 1).expect("a co-evolution's matrix");
    assert_eq!(grid.sync(&co), 2, "generations 0 and 5");
    while !grid.is_complete() {
        grid.advance(1.0);
    }
    let e = finish(small(), 3, Setup::Coevolution);
    // Figure 5's prey panel: every trial's fixed evaluations of the prey, their rate the
    // escape rate.
    let numbers = figure5_numbers(&co).expect("Figure 5's numbers");
    let prey_panel = js_sys::Array::from(&field(&numbers, "panels")).get(1);
    assert_eq!(
        field(&prey_panel, "rate_name").as_string().as_deref(),
        Some("escape rate")
    );
    let trials = js_sys::Array::from(&field(&prey_panel, "trials"));
    for (k, t) in e.finished().iter().enumerate() {
        let points = js_sys::Array::from(&trials.get(k as u32));
        let fixed: Vec<_> = t
            .prey_history
            .iter()
            .filter_map(|r| r.fixed.map(|f| (r.generation, f)))
            .collect();
        assert_eq!(points.length() as usize, fixed.len(), "trial {k}");
        for (p, (g, f)) in points.iter().zip(&fixed) {
            assert_eq!(field(&p, "generation").as_f64(), Some(f64::from(*g)));
            assert_eq!(field(&p, "mean").as_f64(), Some(f.mean));
            assert_eq!(field(&p, "rate").as_f64(), Some(f.escape_rate()));
        }
    }
    let t = &e.finished()[1];
    let starts = fixed_starts(&small(), t.seed);
    let ciao = Ciao::of_records(&Model::new(&small()), &t.history, &t.prey_history, &starts);
    // The page reads the computed square as one plain object: the core's, as it is.
    let view = grid.view().expect("a view");
    let square = field(&view, "square");
    let numbers = |name: &str| -> Vec<f64> {
        let a = js_sys::Array::from(&field(&square, name));
        a.iter().map(|v| v.as_f64().expect("a number")).collect()
    };
    let generations: Vec<f64> = ciao.generations.iter().map(|&g| f64::from(g)).collect();
    assert_eq!(numbers("generations"), generations);
    assert_eq!(numbers("capture_rates"), ciao.capture_rates);
    let summary = field(&view, "summary");
    assert_eq!(
        field(&summary, "later_predators").as_f64(),
        Some(ciao.triangles().later_predators)
    );
}
