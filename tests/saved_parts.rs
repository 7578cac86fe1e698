//! A run saved in parts (what the page keeps in IndexedDB, www/run-store.js): its
//! header once, each save's records appended, the trial in progress replaced. A run
//! saved that way at any point (inside selection, inside a fixed evaluation, between
//! trials), restored, and saved on into the same store, ends with the fingerprint of an
//! uninterrupted run (the golden ones for the prey run and the co-evolution), in each
//! mode; a save adds only the records since the last one, and the part it replaces
//! does not grow; parts out of place or tampered with are refused with one line.

use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::fingerprint::hex;
use predator_cga::formats::RunFile;
use predator_cga::run_view::RunView;
use predator_cga::{Chromosome, Config, Experiment};
use serde_json::Value;

mod common;
use common::{small, FIGURE_4};

/// The golden fingerprints of tests/evolve_prey.rs and tests/coevolution.rs (seed 3, `small()`).
const GOLDEN_PREY: &str = "cacc44284553621c";
const GOLDEN_COEVOLUTION: &str = "913a641afe183ac9";

/// A store as the page's: the header, the records parts in the order appended, the
/// trial in progress (replaced by each save) and the mark of the last save.
#[derive(Clone, Default)]
struct Store {
    header: Option<String>,
    records: Vec<String>,
    current: Option<String>,
    mark: Option<String>,
}

impl Store {
    /// Saves `run` into the store; returns the number of records the save appended.
    fn save(&mut self, run: &RunView) -> usize {
        if self.header.is_none() {
            self.header = Some(run.save_header().unwrap());
        }
        let d = run.save_delta(self.mark.as_deref()).unwrap();
        let added = d.records.iter().map(|t| records_in(t)).sum();
        self.records.extend(d.records);
        self.current = d.current;
        self.mark = Some(d.mark);
        added
    }

    fn restore(&self) -> Result<RunView, String> {
        RunView::restore_parts(
            self.header.as_deref().unwrap(),
            &self.records,
            self.current.as_deref(),
        )
        .map_err(|e| e.to_string())
    }
}

/// The records a records part holds, over its populations.
fn records_in(part: &str) -> usize {
    let v: Value = serde_json::from_str(part).unwrap();
    v["records"]
        .as_array()
        .unwrap()
        .iter()
        .map(|h| h.as_array().unwrap().len())
        .sum()
}

fn setups() -> [(&'static str, Setup, u64); 3] {
    [
        ("paper", Setup::default(), 5),
        (
            "prey",
            Setup::prey_against(Chromosome::parse(FIGURE_4).unwrap()),
            3,
        ),
        ("coevolution", Setup::Coevolution, 3),
    ]
}

fn live(config: Config, seed: u64, setup: Setup) -> RunView {
    RunView::live(Experiment::with_setup(config, seed, setup).unwrap())
}

fn finish(mut run: RunView) -> RunView {
    let e = run.experiment_mut().unwrap();
    while !e.is_done() {
        e.advance(50);
    }
    run
}

#[test]
fn a_run_saved_in_parts_and_restored_anywhere_ends_as_an_uninterrupted_run() {
    for (mode, setup, seed) in setups() {
        let reference = finish(live(small(), seed, setup));
        match mode {
            "prey" => assert_eq!(reference.fingerprint(), GOLDEN_PREY),
            "coevolution" => assert_eq!(reference.fingerprint(), GOLDEN_COEVOLUTION),
            _ => {}
        }
        // Budgets that stop inside each phase and between trials; every third save the
        // run is restored from the store (a reload) and goes on from there.
        for budget in [23, 41, 130] {
            let mut store = Store::default();
            let mut run = live(small(), seed, setup);
            let mut saves = 0;
            while !run.is_done() {
                run.experiment_mut().unwrap().advance(budget);
                store.save(&run);
                saves += 1;
                if saves % 3 == 0 {
                    let back = store.restore().unwrap();
                    assert_eq!(
                        back.fingerprint(),
                        run.fingerprint(),
                        "{mode}, save {saves}"
                    );
                    assert_eq!(back.save_mark().unwrap(), *store.mark.as_ref().unwrap());
                    assert_eq!(back.state_json().unwrap(), run.state_json().unwrap());
                    run = back;
                }
            }
            assert_eq!(
                run.fingerprint(),
                reference.fingerprint(),
                "{mode}, budget {budget}"
            );
            let done = store.restore().unwrap();
            assert!(done.is_done() && store.current.is_none());
            assert_eq!(
                done.fingerprint(),
                reference.fingerprint(),
                "{mode}, restored at its end"
            );
            assert_eq!(
                RunFile::of(done.experiment().unwrap()).to_json(),
                RunFile::of(reference.experiment().unwrap()).to_json(),
                "{mode}: the same run file"
            );
            // Every record was appended once.
            let populations = setup.roles().len();
            let c = small();
            assert_eq!(
                store.records.iter().map(|t| records_in(t)).sum::<usize>(),
                c.trials as usize * (c.generations as usize + 1) * populations,
                "{mode}"
            );
        }
        assert_eq!(
            hex(reference.experiment().unwrap().fingerprint()),
            reference.fingerprint()
        );
    }
}

#[test]
fn a_save_adds_only_what_settled_since_the_last_and_replaces_a_part_that_does_not_grow() {
    let config = Config {
        generations: 12,
        trials: 3,
        ..small()
    };
    for (mode, setup, seed) in setups() {
        let populations = setup.roles().len();
        let mut store = Store::default();
        let mut run = live(config.clone(), seed, setup);
        let mut sizes = Vec::new();
        let mut appended = 0;
        while !run.is_done() {
            let e = run.experiment_mut().unwrap();
            e.step_generation();
            let added = store.save(&run);
            appended += added;
            // After the first generation, a generation's save appends that generation's
            // records of each population (the last one waits for the next save).
            let st = run.status();
            let recorded = (st.trials_finished as usize * (config.generations as usize + 1)
                + st.current_generation as usize * usize::from(!st.done))
                * populations;
            let waiting = if st.done {
                0
            } else {
                populations * usize::from(st.current_generation > 0)
            };
            assert_eq!(
                appended + waiting,
                recorded,
                "{mode}: every settled record, once"
            );
            assert!(
                added <= 2 * populations,
                "{mode}: a save appends a generation's records ({added})"
            );
            if let Some(c) = &store.current {
                sizes.push((st.trials_finished, st.current_generation, c.len()));
            }
        }
        // The largest part of each half of each trial, against the first half of the first.
        let largest = |k: u32, later: bool| {
            sizes
                .iter()
                .filter(|&&(t, g, _)| t == k && (g > config.generations / 2) == later)
                .map(|&(_, _, n)| n)
                .max()
                .unwrap()
        };
        let first = largest(0, false);
        for k in 0..config.trials {
            for later in [false, true] {
                let n = largest(k, later);
                assert!(
                    n * 10 <= first * 11,
                    "{mode}: the trial in progress is saved in {n} bytes in trial {}, {first} early in trial 1",
                    k + 1
                );
            }
        }
    }
}

#[test]
fn parts_out_of_place_or_tampered_with_are_refused_in_one_line() {
    let mut store = Store::default();
    let mut run = live(small(), 3, Setup::Coevolution);
    while run.trials_finished() == 0 || run.status().current_generation < 3 {
        run.experiment_mut().unwrap().step_generation();
        store.save(&run);
    }
    assert!(store.records.len() >= 6);
    let refused = |s: &Store| {
        let e = s.restore().expect_err("refused");
        assert!(!e.contains('\n') && e.len() < 300, "one line: {e}");
        e
    };
    let mut gap = store.clone();
    gap.records.remove(2);
    assert!(refused(&gap).contains("begin at record"), "a part missing");
    let mut twice = store.clone();
    twice.records.insert(3, store.records[2].clone());
    assert!(refused(&twice).contains("begin at record"), "a part twice");
    let mut early = store.clone();
    early.records.truncate(4);
    assert!(
        refused(&early).contains("trial in progress"),
        "the last parts missing"
    );
    let mut swapped = store.clone();
    swapped.records.swap(1, 2);
    refused(&swapped);
    let mut garbled = store.clone();
    garbled.records[1] = "{\"trial\": 0".into();
    assert!(refused(&garbled).starts_with("The saved run cannot be read: records part 2:"));
    // A record changed into one no evaluation gives.
    let mut forged = store.clone();
    let mut part: Value = serde_json::from_str(&forged.records[0]).unwrap();
    part["records"][0][0]["stats"]["best"] = Value::from(1e9);
    forged.records[0] = part.to_string();
    refused(&forged);
    // Another run's trial in progress.
    let mut other = store.clone();
    let mut stranger = Store::default();
    stranger.save(&finish_one_generation(live(small(), 4, Setup::Coevolution)));
    other.current = stranger.current;
    refused(&other);

    // A save from a mark the run has not reached; a file is not saved.
    let ahead = r#"{"trial":1,"records":[40,40]}"#;
    let e = run.save_delta(Some(ahead)).unwrap_err().to_string();
    assert!(e.starts_with("The run cannot be saved:"), "{e}");
    let file = RunView::loaded(RunFile::parse(&finish(run).export().to_json()).unwrap());
    assert!(file.save_delta(None).is_err() && file.save_header().is_err());
}

fn finish_one_generation(mut run: RunView) -> RunView {
    run.experiment_mut().unwrap().step_generation();
    run
}
