//! The command line beyond the paper (docs/model.md section 10), as a user meets it:
//! `cga replay --prey` prints the episode `trace_match` runs against that prey, step
//! by step; `cga evaluate --prey` reports the prey's escape rate as the core counts it;
//! `cga evolve-prey` and `cga coevolve` write their files (headers, row counts, a
//! run.json whose fingerprint is the printed one, reproduced by the same seed); and
//! every bad argument ends with one `error: …` naming it, exit 2, never a panic.
#![cfg(not(target_arch = "wasm32"))]

use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::evaluation::evaluate_as;
use predator_cga::cga::random::trial_rng;
use predator_cga::cga::side::Side;
use predator_cga::formats::RunFile;
use predator_cga::world::episode::{trace_match, PreyController};
use predator_cga::{Chromosome, Config, Model, Start};
use std::path::Path;

mod common;
use common::FIGURE_4;

/// An evolved-looking prey: Left-Forward, Rotate-Left and Wait in turn.
const PREY: &str = "3513513513513513513513513513513513513513513513513513513513513513";

use common::cli::stdout_of;

#[test]
fn replay_against_a_prey_is_the_core_trace() {
    let model = Model::new(&Config::default());
    let predator = Chromosome::parse(FIGURE_4).unwrap();
    let prey = Chromosome::parse(PREY).unwrap();
    for start in ["60,60,45,200,220,90", "250,40,180,40,250,300"] {
        let out = stdout_of(&[
            "replay",
            "--chromosome",
            FIGURE_4,
            "--prey",
            PREY,
            "--start",
            start,
        ]);
        let mut lines = out.lines();
        let header = lines.next().unwrap();
        assert!(header.ends_with(",captured,prey_state"), "{header}");
        let v: Vec<f64> = start.split(',').map(|x| x.parse().unwrap()).collect();
        let s = Start::from_degrees(v.try_into().unwrap());
        let trace = trace_match(&model, &predator, PreyController::Evolved(prey), &s);
        let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
        assert_eq!(rows.len(), trace.len(), "{start}");
        for (row, r) in rows.iter().zip(&trace) {
            let expected = [
                r.t.to_string(),
                r.predator.position.x.to_string(),
                r.predator.position.y.to_string(),
                r.predator.heading_degrees().to_string(),
            ];
            assert_eq!(row[..4], expected, "{start}, step {}", r.t);
            assert_eq!(row[8], r.prey.position.x.to_string());
            assert_eq!(row[9], r.prey.position.y.to_string());
            assert_eq!(row[12], r.distance.to_string());
            assert_eq!(row[13], r.captured.to_string());
            assert_eq!(row[14], r.prey_state.to_string());
            assert_eq!(prey.action(r.prey_state), r.prey_action);
        }
    }
    // Without --prey the trace is the rule prey's, in the columns it always had.
    let out = stdout_of(&[
        "replay",
        "--chromosome",
        FIGURE_4,
        "--start",
        "60,60,45,200,220,90",
    ]);
    assert!(out.lines().next().unwrap().ends_with(",distance,captured"));
}

#[test]
fn evaluate_against_a_prey_reports_its_escape_rate() {
    let out = stdout_of(&[
        "evaluate",
        "--chromosome",
        FIGURE_4,
        "--prey",
        PREY,
        "--positions",
        "30",
        "--seed",
        "4",
    ]);
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(4);
    let starts: Vec<Start> = (0..30).map(|_| model.draw_start(&mut rng)).collect();
    let predator = Chromosome::parse(FIGURE_4).unwrap();
    let prey = Chromosome::parse(PREY).unwrap();
    let e = evaluate_as(&model, &Side::Prey { against: predator }, &prey, &starts);
    let line = format!(
        "# prey escape rate {:.1}% ({} of 30)",
        100.0 * (1.0 - e.capture_rate()),
        30 - e.captures
    );
    assert!(out.contains(&line), "{line} in {out}");
    assert!(
        out.contains(&format!("# prey fitness {:.3}", e.fitness)),
        "{out}"
    );
    assert!(
        !stdout_of(&["evaluate", "--chromosome", FIGURE_4, "--positions", "3"])
            .contains("prey fitness")
    );
}

fn fingerprint_of(stdout: &str) -> String {
    let line = stdout.lines().find_map(|l| l.strip_prefix("fingerprint "));
    line.expect("a fingerprint line").trim().to_string()
}

fn run_json(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("run.json")).unwrap()).unwrap()
}

const SMALL: [&str; 8] = [
    "--trials",
    "2",
    "--generations",
    "4",
    "--set",
    "population=12",
    "--set",
    "fixed_positions=4",
];

#[test]
fn evolve_prey_writes_its_files_and_a_seed_reproduces_them() {
    let dir = tempfile::tempdir().unwrap();
    let link = format!("http://127.0.0.1:8080/#c={FIGURE_4}&start=2");
    let out_dir = dir.path().join("prey");
    let mut args = vec!["evolve-prey", "--against", &link, "--seed", "5"];
    args.extend(SMALL);
    args.extend(["--out", out_dir.to_str().unwrap()]);
    let stdout = stdout_of(&args);
    let fixed = std::fs::read_to_string(out_dir.join("fixed.csv")).unwrap();
    let mut lines = fixed.lines();
    assert_eq!(
        lines.next(),
        Some("trial,seed,generation,mean,best,escape_rate,best_escape_rate,mean_steps_to_capture")
    );
    assert_eq!(lines.count(), 2 * 2, "generations 0 and 4 of 2 trials");
    let generations = std::fs::read_to_string(out_dir.join("generations.csv")).unwrap();
    assert!(generations.starts_with("trial,generation,mean,best,escape_rate,best_chromosome\n"));
    assert_eq!(generations.lines().count(), 1 + 2 * 5);
    let figure5 = std::fs::read_to_string(out_dir.join("figure5.svg")).unwrap();
    assert!(figure5.contains("ESCAPE RATE (%)") && !figure5.contains("CAPTURE RATE"));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["fingerprint"], fingerprint_of(&stdout));
    assert_eq!(summary["against"], FIGURE_4);
    assert_eq!(summary["command"], "evolve-prey");
    // run.json is the page's run file, and it holds the predator the prey faced.
    let text = std::fs::read_to_string(out_dir.join("run.json")).unwrap();
    let file = RunFile::parse(&text).unwrap_or_else(|e| panic!("run.json does not open: {e}"));
    assert_eq!(file.fingerprint, fingerprint_of(&stdout));
    assert_eq!(file.setup, Setup::prey_against(FIGURE_4.parse().unwrap()));
    assert_eq!(file.trials.len(), 2);
    assert!(file.trials.iter().all(|t| t.prey_history.is_empty()));
    assert_eq!(
        figure5,
        core_figure5(&file),
        "figure5.svg is the core's chart of the run"
    );
    // The same seed and predator, given as digits, reproduce the run.
    let again = dir.path().join("again");
    let mut args = vec!["evolve-prey", "--against", FIGURE_4, "--seed", "5"];
    args.extend(SMALL);
    args.extend(["--out", again.to_str().unwrap()]);
    assert_eq!(fingerprint_of(&stdout_of(&args)), fingerprint_of(&stdout));
}

#[test]
fn coevolve_writes_its_files() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("co");
    let mut args = vec!["coevolve", "--seed", "2", "--set", "fixed_interval=2"];
    args.extend(SMALL);
    args.extend(["--out", out_dir.to_str().unwrap()]);
    let stdout = stdout_of(&args);
    let read = |name: &str| std::fs::read_to_string(out_dir.join(name)).unwrap();
    for (role, rate) in [("predator", "capture_rate"), ("prey", "escape_rate")] {
        let g = read(&format!("{role}_generations.csv"));
        assert!(
            g.starts_with(&format!("trial,generation,mean,best,{rate},")),
            "{g}"
        );
        assert_eq!(g.lines().count(), 1 + 2 * 5);
        assert_eq!(
            read(&format!("{role}_fixed.csv")).lines().count(),
            1 + 2 * 3
        );
    }
    // Champions of generations 0, 2 and 4: 3 × 3 pairs per trial.
    let ciao = read("ciao.csv");
    let mut lines = ciao.lines();
    assert_eq!(
        lines.next(),
        Some("trial,predator_generation,prey_generation,capture_rate")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 2 * 9);
    assert_eq!(rows[5][..3], ["0", "2", "4"]);
    let master = read("master.csv");
    assert!(master.starts_with("trial,generation,predator_capture_rate,prey_escape_rate\n"));
    assert_eq!(master.lines().count(), 1 + 2 * 3);
    assert!(read("ciao.svg").contains("mean of 2 trials"));
    assert_eq!(run_json(&out_dir)["fingerprint"], fingerprint_of(&stdout));
    assert!(stdout.contains("master tournament"), "{stdout}");
    // run.json opens as the page's run file, with both populations' records.
    let file = RunFile::parse(&read("run.json")).unwrap_or_else(|e| panic!("run.json: {e}"));
    assert_eq!(file.setup, Setup::Coevolution);
    assert!(file
        .trials
        .iter()
        .all(|t| t.prey_history.len() == t.history.len() && t.history.len() == 5));
    let summary: serde_json::Value = serde_json::from_str(&read("summary.json")).unwrap();
    assert_eq!(summary["command"], "coevolve");
    // Figure 5 of both populations, drawn by the page's chart code.
    let figure5 = read("figure5.svg");
    for words in [
        "Predators: population mean fitness on the fixed positions",
        "Prey: population mean fitness on the fixed positions",
        "CAPTURE RATE (%)",
        "ESCAPE RATE (%)",
    ] {
        assert!(figure5.contains(words), "figure5.svg lacks {words:?}");
    }
    assert_eq!(
        figure5,
        core_figure5(&file),
        "figure5.svg is the core's chart of the run"
    );
}

/// Figure 5 of `file` as the core draws it (the page's chart): a panel per population,
/// 900 × 560 px each, as `cga` writes figure5.svg.
fn core_figure5(file: &RunFile) -> String {
    use plotters::prelude::{IntoDrawingArea, SVGBackend};
    use predator_cga::figure5::{draw_panels, Figure5Data};
    let panels = Figure5Data::panels(
        &file.setup,
        file.config.generations,
        |role| {
            let prey = file.setup.population_of(role) == Some(1);
            file.trials
                .iter()
                .map(|t| if prey { &t.prey_history } else { &t.history }.as_slice())
                .collect()
        },
        None,
    );
    let mut out = String::new();
    {
        let size = (900, 560 * panels.len() as u32);
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        draw_panels(&root, &panels).unwrap();
    }
    out
}

/// Runs `cga args…` and checks it fails as a usage error: exit 2, one `error: …`
/// naming `needle`, no panic.
fn fails_with(args: &[&str], needle: &str) {
    assert_eq!(common::cli::fails_with(args, needle), Some(2), "{args:?}");
}

#[test]
fn bad_arguments_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let out = out.to_str().unwrap();
    fails_with(&["evolve-prey", "--out", out], "--against");
    fails_with(
        &["evolve-prey", "--against", "123", "--out", out],
        "--against: a chromosome has 64",
    );
    fails_with(
        &["evolve-prey", "--against", "#seed=3&start=1", "--out", out],
        "--against: the link holds no predator",
    );
    fails_with(
        &[
            "evolve-prey",
            "--against",
            FIGURE_4,
            "--trials",
            "0",
            "--out",
            out,
        ],
        "trials: 0 is out of range",
    );
    fails_with(
        &["coevolve", "--set", "population=1", "--out", out],
        "population: 1 is out of range",
    );
    fails_with(
        &["coevolve", "--out", out, "--against", FIGURE_4],
        "--against",
    );
    fails_with(&["coevolve"], "--out");
    fails_with(
        &[
            "replay",
            "--chromosome",
            FIGURE_4,
            "--prey",
            "12",
            "--start",
            "50,50,0,200,200,0",
        ],
        "--prey: a chromosome has 64",
    );
    fails_with(
        &[
            "evaluate",
            "--chromosome",
            FIGURE_4,
            "--prey",
            &PREY.replace('3', "9"),
            "--positions",
            "2",
        ],
        "--prey: character 1 is '9'",
    );
    assert!(
        !Path::new(out).exists(),
        "nothing is written for a bad argument"
    );
}

/// The evolved prey of docs/model.md section 10.
const EVOLVED: &str = "2360271330706422004022270040003776227500302053673330656737675712";

#[test]
fn a_page_link_says_what_evolves_and_the_cli_reads_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = |name: &str| dir.path().join(name).to_str().unwrap().to_string();
    let small = "trials=2&generations=4&population=12&fixed_positions=4";
    // A prey run's link (as the page writes it) reproduces the run of the same flags.
    let link = format!("http://127.0.0.1:8080/#seed=5&mode=prey&against={FIGURE_4}&{small}");
    let by_link = stdout_of(&["evolve-prey", "--link", &link, "--out", &out("a")]);
    let mut args = vec!["evolve-prey", "--against", FIGURE_4, "--seed", "5"];
    args.extend(SMALL);
    let b = out("b");
    args.extend(["--out", &b]);
    assert_eq!(fingerprint_of(&by_link), fingerprint_of(&stdout_of(&args)));
    // The CLI writes the same link for that run.
    let args: Vec<&str> = [
        "link",
        "--seed",
        "5",
        "--mode",
        "prey",
        "--against",
        FIGURE_4,
    ]
    .into_iter()
    .chain(SMALL)
    .collect();
    let printed = stdout_of(&args);
    assert_eq!(
        printed.trim(),
        format!("#seed=5&mode=prey&against={FIGURE_4}&fixed_positions=4&generations=4&population=12&trials=2")
    );
    // A co-evolution's link.
    let co = format!("#seed=2&mode=coevolve&{small}");
    let by_link = stdout_of(&["coevolve", "--link", &co, "--out", &out("c")]);
    let mut args = vec!["coevolve", "--seed", "2"];
    args.extend(SMALL);
    let d = out("d");
    args.extend(["--out", &d]);
    assert_eq!(fingerprint_of(&by_link), fingerprint_of(&stdout_of(&args)));
    assert_eq!(
        stdout_of(&["link", "--seed", "2", "--mode", "coevolve"]).trim(),
        "#seed=2&mode=coevolve"
    );
    // A link for another command is refused, naming the right one; so is a predator twice.
    let e = out("e");
    fails_with(&["experiment", "--link", &co, "--out", &e], "cga coevolve");
    fails_with(
        &["coevolve", "--link", &link, "--out", &e],
        "cga evolve-prey",
    );
    fails_with(&["evolve-prey", "--link", &co, "--out", &e], "cga coevolve");
    fails_with(
        &[
            "evolve-prey",
            "--link",
            &link,
            "--against",
            FIGURE_4,
            "--out",
            &e,
        ],
        "--against and --link both give the predator to evolve against",
    );
    fails_with(&["link", "--mode", "prey"], "--mode prey: give --against");
    fails_with(&["link", "--against", FIGURE_4], "it needs --mode prey");
}

#[test]
fn a_pair_link_replays_the_predator_against_its_prey() {
    let pair = format!("#c={FIGURE_4}&prey={EVOLVED}&start=2");
    let by_link = stdout_of(&["replay", "--link", &pair]);
    let by_flag = stdout_of(&[
        "replay",
        "--link",
        &format!("#c={FIGURE_4}&start=2"),
        "--prey",
        EVOLVED,
    ]);
    assert_eq!(by_link, by_flag);
    assert!(by_link.lines().next().unwrap().ends_with(",prey_state"));
    assert_eq!(
        stdout_of(&[
            "link",
            "--chromosome",
            FIGURE_4,
            "--prey",
            EVOLVED,
            "--start",
            "2"
        ])
        .trim(),
        pair
    );
    fails_with(
        &["replay", "--link", &pair, "--prey", EVOLVED],
        "--prey and --link both give the prey",
    );
}
