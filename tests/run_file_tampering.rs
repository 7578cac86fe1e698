//! The run file is tamper-evident: a file the page or `cga experiment` wrote opens with
//! the same fingerprint and records, and a file changed by hand is refused with a
//! sentence naming what is wrong. A changed statistic, best chromosome or fixed
//! evaluation breaks its trial's records digest (and the message names the trial); a
//! changed seed or trial fingerprint breaks the run fingerprint; files of version 1,
//! which had no digest, and other JSON are refused plainly.

use predator_cga::cga::fingerprint::hex;
use predator_cga::formats::{RunFile, RunFileError};
use predator_cga::Experiment;
use serde_json::Value;

mod common;

/// Trial 1 finished (generations 0..=5), trial 2 at generation 2.
fn run() -> Experiment {
    let mut exp = Experiment::new(common::small(), 42).expect("a valid configuration");
    for _ in 0..9 {
        exp.step_generation();
    }
    exp
}

fn exported() -> Value {
    serde_json::from_str(&RunFile::of(&run()).to_json()).expect("JSON")
}

fn open(v: &Value) -> Result<RunFile, RunFileError> {
    RunFile::parse(&serde_json::to_string_pretty(v).expect("JSON"))
}

fn refused(v: &Value) -> String {
    open(v).expect_err("refused").to_string()
}

#[test]
fn an_exported_run_opens_with_its_fingerprint_and_records() {
    let exp = run();
    let file = RunFile::of(&exp);
    let opened = RunFile::parse(&file.to_json()).expect("opens");
    assert_eq!(opened, file);
    assert_eq!(opened.fingerprint, hex(exp.fingerprint()));
    assert_eq!(opened.trials.len(), 2);
    assert_eq!(opened.trials[0].history, exp.finished()[0].history);
    assert!(!opened.complete && opened.trials[0].complete && !opened.trials[1].complete);
    let csv = opened.csv();
    assert_eq!(csv.lines().count(), 1 + 6 + 3);
    assert!(csv.starts_with("trial,seed,generation,best,mean"));
}

#[test]
fn a_changed_mean_is_refused_naming_its_trial() {
    let mut v = exported();
    let mean = &mut v["trials"][1]["history"][2]["stats"]["mean"];
    *mean = Value::from(mean.as_f64().expect("a number") + 1.0);
    let e = open(&v).unwrap_err();
    assert!(
        matches!(e, RunFileError::RecordsChanged { trial: 2, .. }),
        "{e}"
    );
    let e = e.to_string();
    assert!(
        e.contains("records of trial 2") && e.contains("changed after export"),
        "{e}"
    );
}

#[test]
fn a_changed_best_chromosome_is_refused() {
    let mut v = exported();
    let best = &mut v["trials"][0]["history"][4]["best_chromosome"];
    let text = best.as_str().expect("digits").to_string();
    let flipped = if text.starts_with('7') { "0" } else { "7" };
    *best = Value::from(format!("{flipped}{}", &text[1..]));
    assert!(refused(&v).contains("records of trial 1"));
}

#[test]
fn a_changed_fixed_evaluation_or_capture_rate_is_refused() {
    let mut v = exported();
    v["trials"][0]["history"][0]["fixed"]["best"] = Value::from(1.5);
    assert!(refused(&v).contains("records of trial 1"));

    let mut v = exported();
    v["trials"][0]["history"][3]["stats"]["capture_rate"] = Value::from(0.5);
    assert!(refused(&v).contains("records of trial 1"));
}

#[test]
fn a_changed_seed_or_fingerprint_is_refused() {
    let mut v = exported();
    v["seed"] = Value::from(43);
    let e = refused(&v);
    assert!(e.contains("seed"), "{e}");

    let mut v = exported();
    v["trials"][0]["fingerprint"] = Value::from("0123456789abcdef");
    let e = refused(&v);
    // The digest covers the trial fingerprint, so the records no longer match either.
    assert!(e.contains("records of trial 1"), "{e}");

    let mut v = exported();
    v["fingerprint"] = Value::from("0123456789abcdef");
    let e = refused(&v);
    assert!(e.contains("does not match its contents"), "{e}");
}

#[test]
fn older_versions_and_other_json_are_refused_plainly() {
    let mut v = exported();
    v["version"] = Value::from(1);
    let e = refused(&v);
    assert!(e.contains("version 1") && e.contains("version 2"), "{e}");
    v["version"] = Value::from(3);
    assert!(refused(&v).contains("its version is 3"));

    let e = RunFile::parse("{\"hello\": 1}").unwrap_err().to_string();
    assert!(e.contains("not a predator-cga run"), "{e}");
    let e = RunFile::parse("not json").unwrap_err().to_string();
    assert!(e.contains("not valid JSON"), "{e}");

    let mut v = exported();
    v["trials"][0]["colour"] = Value::from("red");
    assert!(refused(&v).contains("colour"));
    let mut v = exported();
    v["config"]["population"] = Value::from(1);
    let e = refused(&v);
    assert!(e.contains("population: 1 is out of range"), "{e}");
}

/// The records digest is no seal: anyone can recompute it. A file whose numbers no run
/// could give is refused even with its digest made to match, naming the trial and the
/// number: a fixed mean of 1.75e308 once opened, and Figure 5 never returned.
#[test]
fn numbers_no_run_can_give_are_refused_even_with_a_matching_digest() {
    use predator_cga::formats::records_digest::records_digest;
    use predator_cga::formats::TrialFile;
    let forge = |edit: &dyn Fn(&mut Value)| {
        let mut v = exported();
        edit(&mut v);
        // Recompute every trial's digest, as a forger would.
        let file: predator_cga::formats::RunFile =
            serde_json::from_value(v.clone()).expect("still a run file's shape");
        for (k, t) in file.trials.iter().enumerate() {
            let TrialFile {
                seed,
                fingerprint,
                history,
                ..
            } = t;
            v["trials"][k]["records_digest"] =
                Value::from(records_digest(&file.config, *seed, fingerprint, history));
        }
        refused(&v)
    };
    let e = forge(&|v| v["trials"][0]["history"][0]["fixed"]["mean"] = Value::from(1.75e308));
    assert!(
        e.contains("trial 1") && e.contains("generation 0") && e.contains("mean fitness"),
        "{e}"
    );
    let e = forge(&|v| v["trials"][1]["history"][1]["stats"]["best"] = Value::from(-1.0));
    assert!(e.contains("trial 2") && e.contains("best fitness"), "{e}");
    let e = forge(&|v| v["trials"][0]["history"][2]["stats"]["capture_rate"] = Value::from(7.0));
    assert!(e.contains("capture rate"), "{e}");
    let e = forge(&|v| {
        v["trials"][0]["history"][3]["stats"]["mean_steps_to_capture"] = Value::from(1e9)
    });
    assert!(e.contains("capture step"), "{e}");
    // A fixed evaluation where none is due (generation 1 of a run evaluated every 5th).
    let e = forge(&|v| {
        v["trials"][0]["history"][1]["fixed"] = v["trials"][0]["history"][0]["fixed"].clone()
    });
    assert!(e.contains("generation 1 has a fixed evaluation"), "{e}");
    // And one missing where it is due, in a finished trial.
    let e = forge(&|v| v["trials"][0]["history"][5]["fixed"] = Value::Null);
    assert!(e.contains("lacks its fixed evaluation"), "{e}");
}

/// A finished small co-evolution (docs/model.md section 10), exported.
fn coevolution() -> Value {
    use predator_cga::cga::coevolution::Setup;
    let mut e = Experiment::with_setup(common::small(), 3, Setup::Coevolution).unwrap();
    while !e.is_done() {
        e.advance(500);
    }
    serde_json::from_str(&RunFile::of(&e).to_json()).unwrap()
}

#[test]
fn a_coevolution_run_file_opens_with_both_populations_and_refuses_changes_to_either() {
    use predator_cga::cga::coevolution::Setup;
    let v = coevolution();
    let file = open(&v).expect("an exported co-evolution opens");
    assert_eq!(file.setup, Setup::Coevolution);
    assert_eq!(
        file.fingerprint, "913a641afe183ac9",
        "tests/coevolution.rs GOLDEN_COEVOLUTION"
    );
    assert!(file
        .trials
        .iter()
        .all(|t| t.prey_history.len() == t.history.len()));
    // A prey statistic changed by hand: the prey digest no longer matches.
    let mut w = v.clone();
    let best = &mut w["trials"][1]["prey_history"][2]["stats"]["best"];
    *best = Value::from(best.as_f64().unwrap() + 1.0);
    assert!(refused(&w).contains("trial 2"), "{}", refused(&w));
    // The prey records taken away, or swapped for the predators'.
    let mut w = v.clone();
    w["trials"][0]
        .as_object_mut()
        .unwrap()
        .remove("prey_history");
    assert!(refused(&w).contains("prey records"), "{}", refused(&w));
    let mut w = v.clone();
    let predators = w["trials"][0]["history"].clone();
    w["trials"][0]["history"] = w["trials"][0]["prey_history"].clone();
    w["trials"][0]["prey_history"] = predators;
    assert!(open(&w).is_err(), "swapped populations are refused");
    // The same records said to be a predator run.
    let mut w = v;
    w.as_object_mut().unwrap().remove("setup");
    // Refused by the records' own consistency (a fixed_best only prey runs and
    // co-evolutions record), before the prey records are looked at.
    let why = refused(&w);
    assert!(
        why.contains("the file says it is the paper's experiment") || why.contains("prey records"),
        "{why}"
    );
}
