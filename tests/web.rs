//! The browser binding, tested in headless Chromium (`cargo test --target
//! wasm32-unknown-unknown --test web`): the facade steps generations, exports and
//! imports chromosomes and runs, refuses bad input with a readable error instead of a
//! panic, restores a saved run to the same fingerprint, and gives the same fingerprint
//! as the native code for a pinned seed and configuration. The formats themselves
//! (links, parameters as text, run files) are the core's and tested natively
//! (tests/link_parsing.rs, tests/params_text.rs, tests/run_file_tampering.rs, …); here
//! only that the binding delegates to them and turns their errors into JS errors.
#![cfg(target_arch = "wasm32")]

use predator_cga::wasm::{
    draw_figure5, figure5_numbers, figure5_svg, file_bytes, predator_link, random_seed, run_link,
    BatchEvaluator, FileBuilder, Link, Params, Policy, Run, World,
};
use wasm_bindgen::convert::TryFromJsValue;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// The fingerprint of `Experiment::new(cfg, 42)` run to its end, with population 24,
/// 6 generations, 4 starts per generation, 8 fixed positions every 3rd generation and
/// 2 trials (the rest default). The native suite pins the same value in
/// tests/determinism.rs (`golden_fingerprint_small_config`); change both together.
const GOLDEN_SMALL: &str = "eb2b0abb4499c314";

fn small_params() -> Params {
    let mut p = Params::new();
    for (k, v) in [
        ("population", "24"),
        ("generations", "6"),
        ("starts_per_generation", "4"),
        ("fixed_positions", "8"),
        ("fixed_interval", "3"),
        ("trials", "2"),
        ("seed", "42"),
    ] {
        p.set(k, v).expect("a valid setting");
    }
    p
}

/// The text of a JavaScript error.
fn message(e: JsValue) -> String {
    e.dyn_into::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .unwrap_or_else(|v| format!("{v:?}"))
}

fn run_to_end(run: &mut Run) -> u32 {
    let mut generations = 0;
    while !is_done(&run) {
        generations += run.advance(5.0, u32::MAX);
    }
    generations
}

#[wasm_bindgen_test]
fn pinned_run_matches_the_native_fingerprint() {
    let mut run = Run::new(&small_params(), None, None).expect("a run");
    let generations = run_to_end(&mut run);
    assert_eq!(generations, 2 * 7, "two trials of generations 0..=6");
    assert_eq!(fingerprint(&run), GOLDEN_SMALL);
}

/// What the page's Web Worker does: batches posted as typed arrays, evaluated by a
/// separate `BatchEvaluator` (another wasm instance in the page), results handed back.
#[wasm_bindgen_test]
fn a_run_evaluated_in_batches_elsewhere_matches_the_native_fingerprint() {
    let mut run = Run::new(&small_params(), None, None).expect("a run");
    let mut worker = BatchEvaluator::new(&run.config_json()).expect("an evaluator");
    let mut generations = 0;
    let mut batches = 0;
    while let Some(batch) = run.next_batch(7) {
        let key = batch.key().expect("a key");
        let fixed = field(&key, "fixed").as_bool().expect("fixed");
        let results = worker
            .evaluate(fixed, &batch.chromosomes(), &batch.starts(), None, None)
            .expect("a batch evaluates");
        assert_eq!(
            results.len() as f64,
            4.0 * field(&key, "len").as_f64().expect("len")
        );
        generations += run
            .complete_batch(key, &results)
            .expect("the results are due");
        batches += 1;
    }
    assert!(is_done(&run));
    assert_eq!(generations, 2 * 7);
    assert!(
        batches > 2 * 7 * 4,
        "batches of at most 7 of 24 individuals"
    );
    assert_eq!(fingerprint(&run), GOLDEN_SMALL);
}

#[wasm_bindgen_test]
fn bad_batches_and_stale_results_are_refused_with_a_reason() {
    assert!(message(BatchEvaluator::new("{").unwrap_err().into()).contains("cannot start"));
    let mut run = Run::new(&small_params(), None, None).expect("a run");
    let mut worker = BatchEvaluator::new(&run.config_json()).expect("an evaluator");
    let batch = run.next_batch(24).expect("a batch");
    let (c, s) = (batch.chromosomes(), batch.starts());
    for (chromosomes, starts) in [
        (&c[..63], &s[..]),
        (&c[..], &s[..7]),
        (&[9u8; 64][..], &s[..]),
        (&c[..], &[f64::NAN; 8][..]),
    ] {
        let e = message(
            worker
                .evaluate(false, chromosomes, starts, None, None)
                .unwrap_err()
                .into(),
        );
        assert!(e.contains("cannot be evaluated"), "{e}");
    }
    let results = worker
        .evaluate(false, &c, &s, None, None)
        .expect("evaluates");
    let before = fingerprint(&run);
    let key = batch.key().expect("a key");
    let stale = js_sys::Object::assign(&js_sys::Object::new(), key.unchecked_ref());
    js_sys::Reflect::set(&stale, &"generation".into(), &1.into()).expect("set");
    let stale = run.complete_batch(stale.into(), &results).unwrap_err();
    assert!(message(stale.into()).contains("not taken"));
    let torn = run.complete_batch(key.clone(), &results[..5]).unwrap_err();
    assert!(message(torn.into()).contains("Unreadable results"));
    let keyless = run
        .complete_batch(JsValue::from_str("{}"), &results)
        .unwrap_err();
    assert!(message(keyless.into()).contains("Unreadable batch key"));
    assert_eq!(fingerprint(&run), before);
    assert_eq!(run.complete_batch(key, &results).expect("due"), 0);
    assert!(
        latest_generation(&run) == Some(0),
        "generation 0 is recorded"
    );
}

#[wasm_bindgen_test]
fn the_time_budget_does_not_change_the_results() {
    let mut stepped = Run::new(&small_params(), None, None).expect("a run");
    while !is_done(&stepped) {
        assert_eq!(stepped.step_generation(), 1);
    }
    let mut paced = Run::new(&small_params(), None, None).expect("a run");
    while !is_done(&paced) {
        paced.advance(0.05, 1);
    }
    assert_eq!(fingerprint(&stepped), fingerprint(&paced));
}

#[wasm_bindgen_test]
fn stepping_records_generations_and_their_best() {
    let mut run = Run::new(&small_params(), None, None).expect("a run");
    assert!(latest_generation(&run).is_none());
    assert_eq!(status(&run, "has_progress").as_bool(), Some(false));
    assert_eq!(run.step_generation(), 1);
    assert_eq!(latest_generation(&run), Some(0));
    assert_eq!(run.step_generation(), 1);
    assert_eq!(latest_generation(&run), Some(1));
    assert_eq!(run.history_len(0), 2);
    assert_eq!(status(&run, "has_progress").as_bool(), Some(true));
    let status = run.status().expect("a status");
    let number = |name: &str| {
        js_sys::Reflect::get(&status, &name.into())
            .ok()
            .and_then(|v| v.as_f64())
            .expect("a number")
    };
    let (best, mean) = (number("best"), number("mean"));
    assert!(best >= mean && mean > 0.0);
    assert_eq!(run.replay_generations(0), vec![1, 0]);
    let policy = run.best_policy(0, 1).expect("generation 1 exists");
    assert_eq!(policy.text().len(), 64);
    assert!(run.best_policy(0, 5).is_err());
    assert!(run.best_policy(3, 0).is_err());
    assert_eq!(fingerprint(&run).len(), 16);
}

#[wasm_bindgen_test]
fn a_saved_run_resumes_with_the_same_results() {
    let mut whole = Run::new(&small_params(), None, None).expect("a run");
    run_to_end(&mut whole);

    let mut first = Run::new(&small_params(), None, None).expect("a run");
    for _ in 0..4 {
        first.step_generation();
    }
    first.advance(0.05, 1); // stop somewhere inside a generation too
    let saved = first.state_json().expect("a state");
    let mut resumed = Run::restore(&saved).expect("restores");
    assert_eq!(fingerprint(&resumed), fingerprint(&first));
    run_to_end(&mut resumed);
    assert_eq!(fingerprint(&resumed), fingerprint(&whole));
    assert_eq!(fingerprint(&resumed), GOLDEN_SMALL);

    let e = Run::restore("{\"config\": 3}").err().expect("refused");
    assert!(message(e.into()).contains("saved run"));
}

#[wasm_bindgen_test]
fn chromosomes_export_and_import() {
    let text = "1573146".repeat(9) + "1";
    let mut p = Policy::parse(&text).expect("64 octal digits");
    assert_eq!(p.text(), text);
    assert_eq!(p.blocks()[0], 1);
    assert_eq!(p.action(1).expect("state 1"), 5);
    p.set_action(0, 7).expect("a code");
    assert_eq!(p.cycle(0, 1).expect("state 0"), 0);
    assert_eq!(p.cycle(0, -1).expect("state 0"), 7);
    let spaced = Policy::parse(&format!(" 1 5 7 {}", &text[3..])).expect("spaces are allowed");
    assert_eq!(spaced.text(), text);
}

#[wasm_bindgen_test]
fn malformed_chromosomes_are_refused_with_a_reason() {
    let short = message(Policy::parse("1573").err().expect("too short").into());
    assert!(
        short.contains("64 octal digits") && short.contains("4"),
        "{short}"
    );
    let bad = "8".repeat(64);
    let digit = message(Policy::parse(&bad).err().expect("not octal").into());
    assert!(digit.contains("character 1"), "{digit}");
    let mut p = Policy::parse(&"0".repeat(64)).expect("a policy");
    assert!(p.set_action(64, 1).is_err());
    assert!(p.set_action(0, 8).is_err());
}

#[wasm_bindgen_test]
fn refused_parameters_are_js_errors_naming_the_field_and_change_nothing() {
    let mut p = Params::new();
    let before = p.duplicate();
    let e = message(p.set("population", "0").err().expect("out of range").into());
    assert_eq!(e, "population: 0 is out of range (allowed 2 to 10000)");
    assert!(p.set("seed", "-1").is_err());
    assert!(p.equals(&before), "refused values change nothing");
    assert_eq!(p.get("mutation_rate").expect("exists"), "1/300");
    p.set("mutation_rate", "1/150").expect("a fraction");
    assert_eq!(p.get("mutation_rate").expect("exists"), "1/150");
    assert!(p.set_movement_tables("{\"predator_moves\": []}").is_err());
    let tables = p.movement_tables();
    p.set_movement_tables(&tables).expect("round trip");
    assert!(p.clone().equals(&p));
}

#[wasm_bindgen_test]
fn links_delegate_to_the_core_and_refusals_list_their_problems() {
    let p = small_params();
    let link = run_link(&p, None, None).expect("a link");
    assert!(link.starts_with("#seed=42&"), "{link}");
    let view = |hash: &str| Link::parse(hash).expect("parses").view().expect("a view");
    let back = Link::parse(&link).expect("parses");
    assert_eq!(field(&back.view().expect("a view"), "names_run"), true);
    assert!(back.params().equals(&p));

    let policy = Policy::parse(&"3".repeat(64)).expect("a policy");
    let link = predator_link(&policy, &Params::new(), Some(5), None, None, None).expect("a link");
    assert_eq!(link, format!("#c={}&start=5", "3".repeat(64)));
    let back = view(&link);
    assert_eq!(field(&back, "predator"), "3".repeat(64).as_str());
    assert_eq!(field(&back, "start"), 5);
    assert_eq!(field(&back, "random_start"), false);
    assert_eq!(field(&back, "present"), false);
    let random = predator_link(&policy, &Params::new(), None, None, None, None).expect("a link");
    let random = view(&random);
    assert_eq!(field(&random, "random_start"), true);
    assert!(field(&random, "start").is_undefined());
    assert!(field(&view(""), "workers").is_undefined());
    let shown = view(&format!("{link}&present"));
    assert_eq!(
        field(&shown, "present"),
        true,
        "`&present` asks for presentation mode"
    );
    assert_eq!(field(&shown, "start"), 5);

    // The worker count is a page setting: it is read, but is no parameter of the run.
    let back = Link::parse("#seed=42&workers=4").expect("parses");
    assert_eq!(field(&back.view().expect("a view"), "workers"), 4);
    assert!(!run_link(&back.params(), None, None)
        .expect("a link")
        .contains("workers"));
    assert_eq!(field(&view("#workers=16"), "names_run"), false);

    let e = message(Link::parse("#population=0").err().expect("refused").into());
    assert_eq!(
        e,
        "This link was not used (1 problem): parameter population: 0 is out of range (allowed 2 to 10000)."
    );
    let e = message(
        Link::parse("#seed=1&seed=2&colour=red")
            .err()
            .expect("refused")
            .into(),
    );
    assert!(
        e.starts_with("This link was not used (2 problems): "),
        "{e}"
    );
}

/// A run file opened as the page opens one: parsed in its worker (`run_file_bytes`),
/// taken in by the page a chunk at a time.
fn open(json: &str) -> Result<Run, JsValue> {
    let bytes = file_bytes(json)?;
    let mut builder = FileBuilder::new();
    for chunk in bytes.chunks(1000) {
        builder.push(chunk)?;
    }
    let opened = builder.finish()?;
    Ok(Run::try_from_js_value(opened).expect("a run file opens as a run"))
}

#[wasm_bindgen_test]
fn run_files_export_and_open_and_refusals_say_why() {
    let mut run = Run::new(&small_params(), None, None).expect("a run");
    for _ in 0..3 {
        run.step_generation();
    }
    let json = run.export_json();
    let opened = open(&json).expect("opens");
    assert!(status(&opened, "loaded").as_bool() == Some(true) && is_done(&opened));
    assert_eq!(fingerprint(&opened), fingerprint(&run));
    assert_eq!(opened.history_len(0), 3);
    assert_eq!(
        opened.best_policy(0, 2).expect("exists").text(),
        run.best_policy(0, 2).expect("exists").text()
    );
    assert_eq!(opened.export_json(), json);
    let csv = run.export_csv();
    assert_eq!(csv.lines().count(), 1 + 3);
    assert!(csv.starts_with("trial,seed,generation,best,mean"));

    let tampered = json.replacen("\"seed\": 42", "\"seed\": 43", 1);
    let e = message(open(&tampered).err().expect("refused"));
    assert!(
        e.starts_with("This file cannot be opened: ") && e.contains("seed"),
        "{e}"
    );
    let e = message(open("not json").err().expect("refused"));
    assert!(e.contains("not valid JSON"), "{e}");
}

#[wasm_bindgen_test]
fn replays_and_evaluations_of_any_predator() {
    let p = small_params();
    let world = World::new(&p);
    assert_eq!(world.fixed_count(), 8);
    let policy = Policy::parse(&"0".repeat(64)).expect("always forwards");
    let replay = world.replay(&policy, 1, None).expect("start 1");
    assert!(replay.frames() >= 2 && replay.frames() <= 101);
    assert_eq!(
        replay.visits(false).iter().sum::<u32>(),
        replay.frames() - 1
    );
    let frame = replay.frame(0).expect("frame 0");
    let poses = |frame: &JsValue| -> Vec<f64> {
        let a: js_sys::Array = field(frame, "poses").dyn_into().expect("an array");
        a.iter().map(|v| v.as_f64().expect("a number")).collect()
    };
    let still = world.still(1).expect("start 1");
    assert_eq!(poses(&frame), poses(&still.frame(0).expect("frame 0")));
    assert_eq!(still.frames(), 1, "the robots standing at the start");
    assert!(field(&frame, "state").as_f64().expect("a state") < 64.0);
    assert_eq!(field(&frame, "action").as_f64(), Some(0.0));
    assert_eq!(field(&frame, "score").as_f64(), Some(0.0));
    assert!(world.replay(&policy, 0, None).is_err());
    assert!(world.replay(&policy, 9, None).is_err());
    assert!(world.replay(&policy, 1, Some("9".repeat(64))).is_err());
    let random = world.replay_random(&policy, 7, None).expect("a replay");
    let again = world.replay_random(&policy, 7, None).expect("a replay");
    assert_eq!(
        poses(&random.frame(0).expect("frame 0")),
        poses(&again.frame(0).expect("frame 0"))
    );
    let score = world.evaluate(&policy, None).expect("evaluates");
    assert_eq!(field(&score, "episodes"), 8);
    assert!(field(&score, "fitness").as_f64().expect("a number") > 0.0);
    let against = world
        .evaluate(&policy, Some("0".repeat(64)))
        .expect("evaluates");
    assert_eq!(field(&against, "episodes"), 8);
    let visits = world.fixed_visits(&policy, None, false).expect("visits");
    assert_eq!(visits.len(), 64);
    let of_prey = world
        .fixed_visits(&policy, Some("0".repeat(64)), true)
        .expect("visits");
    assert_eq!(of_prey.len(), 64);

    // The world of a live run's trial has the same starts as one rebuilt from its seed.
    let run = Run::new(&p, None, None).expect("a run");
    let live = run.world(0).expect("trial 1");
    let start3 = |w: &World| poses(&w.still(3).expect("start 3").frame(0).expect("frame 0"));
    assert_eq!(start3(&live), start3(&world));
    assert!(run.world(5).is_err());
}

fn canvas() -> web_sys::HtmlCanvasElement {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .expect("a document");
    let c = document.create_element("canvas").expect("a canvas");
    document
        .body()
        .expect("a body")
        .append_child(&c)
        .expect("attached");
    c.dyn_into().expect("a canvas element")
}

// What the arena draws is checked natively, shape by shape (tests/arena_scene.rs).
#[wasm_bindgen_test]
fn the_plot_draws() {
    let p = small_params();
    let mut run = Run::new(&p, None, None).expect("a run");
    for _ in 0..4 {
        run.step_generation();
    }
    draw_figure5(canvas(), &run, 600, 360, 2.0, 1.0).expect("plots");
}

/// A field of a plain JavaScript object (as `Run.status()` gives them).
fn field(o: &JsValue, name: &str) -> JsValue {
    js_sys::Reflect::get(o, &JsValue::from_str(name)).expect("an object")
}

/// A field of `run.status()`, as the page reads it.
fn status(run: &Run, name: &str) -> JsValue {
    field(&run.status().expect("a status"), name)
}

fn is_done(run: &Run) -> bool {
    status(run, "done").as_bool().expect("a boolean")
}

fn fingerprint(run: &Run) -> String {
    status(run, "fingerprint").as_string().expect("a string")
}

/// The latest evaluated generation (`undefined` before the first).
fn latest_generation(run: &Run) -> Option<u32> {
    status(run, "latest_generation").as_f64().map(|g| g as u32)
}

#[wasm_bindgen_test]
fn the_status_summary_and_figure_come_as_plain_objects() {
    let mut run = Run::new(&small_params(), None, None).expect("a run");
    let st = run.status().expect("a status");
    assert!(
        field(&st, "latest_generation").is_undefined(),
        "nothing evaluated yet"
    );
    assert_eq!(field(&st, "work_done").as_f64(), Some(0.0));
    let total = field(&st, "work_total").as_f64().expect("a number");
    run_to_end(&mut run);
    let st = run.status().expect("a status");
    assert_eq!(field(&st, "done").as_bool(), Some(true));
    assert_eq!(
        field(&st, "work_done").as_f64(),
        Some(total),
        "all the work is done"
    );
    assert_eq!(field(&st, "trials_finished").as_f64(), Some(2.0));
    assert_eq!(
        field(&st, "fingerprint").as_string().as_deref(),
        Some(GOLDEN_SMALL)
    );

    let s = run.summary(vec![], true).expect("a summary");
    let best = field(&s, "best");
    assert_eq!(
        field(&best, "chromosome").as_string().map(|c| c.len()),
        Some(64)
    );
    assert!(field(&field(&s, "start"), "mean").as_f64().is_some());

    let numbers = figure5_numbers(&run).expect("numbers");
    let panels: js_sys::Array = field(&numbers, "panels").into();
    assert_eq!(panels.length(), 1, "one panel: the predators'");
    assert_eq!(
        field(&panels.get(0), "rate_name").as_string().as_deref(),
        Some("capture rate")
    );
    let trials: js_sys::Array = field(&panels.get(0), "trials").into();
    assert_eq!(trials.length(), 2, "a series per trial");
    let svg = figure5_svg(&run, 900, 560).expect("an SVG");
    assert!(
        svg.starts_with("<svg") && svg.contains("trial 2"),
        "{}",
        &svg[..80]
    );

    let (a, b) = (
        random_seed().expect("a seed"),
        random_seed().expect("a seed"),
    );
    assert!(a.parse::<u64>().is_ok() && a != b, "{a} {b}");
}
