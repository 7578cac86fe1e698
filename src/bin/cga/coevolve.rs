//! `cga coevolve`: predators and prey evolved together (docs/model.md section 10),
//! written to a directory, with the arms race measured.
//!
//! Each population gets the files `cga experiment` writes for one
//! (`predator_generations.csv`, `predator_fixed.csv`, `prey_generations.csv`,
//! `prey_fixed.csv`; a prey's rates are escape rates). As each trial ends, its CIAO
//! matrix (every 10th generation's predator champion against every 10th generation's
//! prey champion on the trial's fixed positions) goes to `ciao.csv` and its master
//! tournament (the matrix's row and column means) to `master.csv`; `ciao.svg` draws
//! the matrices, their mean first; `figure5.svg` is the page's Figure 5 of the run
//! (the predators' panel above the prey's, drawn by the same chart code, `figure5`);
//! `run.json` is the page's run file (both
//! populations' records: the page's Open shows the run and its CIAO matrix) and
//! `summary.json` holds the configuration, seeds, fingerprint, final champions and the
//! matrices' summaries.

use crate::args::ExperimentArgs;
use crate::csv::{Csv, PopulationCsv};
use crate::driver::run_to_end;
use crate::error::CliError;
use crate::run::{create_dir, draw_figure5, run_json, trial_json, write_json};
use plotters::prelude::{IntoDrawingArea, SVGBackend};
use predator_cga::cga::ciao::{Ciao, CiaoSummary, MasterTournament};
use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::experiment::trial_seed;
use predator_cga::cga::fingerprint::hex;
use predator_cga::cga::side::Role;
use predator_cga::cga::trial::fixed_starts;
use predator_cga::formats::run_size::start_run;
use predator_cga::formats::RunFile;
use predator_cga::{ciao_chart, Experiment, Model};
use serde_json::json;
use std::path::Path;

/// The CIAO file's header.
pub const CIAO_HEADER: &str = "trial,predator_generation,prey_generation,capture_rate";
/// The master tournament file's header.
pub const MASTER_HEADER: &str = "trial,generation,predator_capture_rate,prey_escape_rate";

/// Runs the co-evolution and writes its files; returns the summary for standard
/// output.
pub fn run(a: &ExperimentArgs) -> Result<String, CliError> {
    let setup = crate::setup::Setup::new(&a.flags())?;
    setup.check_mode("cga coevolve", Some(Setup::Coevolution))?;
    let params = setup.params;
    let (config, seed, out) = (params.config, params.seed, a.out.as_path());
    let mut exp = start_run(config.clone(), seed, Setup::Coevolution)?;
    create_dir(out)?;
    let mut populations = [files(out, Role::Predator)?, files(out, Role::Prey)?];
    let mut ciao_csv = Csv::create(out.join("ciao.csv"), CIAO_HEADER)?;
    let mut master_csv = Csv::create(out.join("master.csv"), MASTER_HEADER)?;
    let model = Model::new(&config);
    let mut matrices: Vec<Ciao> = Vec::new();
    let elapsed = run_to_end(
        &mut exp,
        a.threads(),
        |exp| {
            for p in &mut populations {
                p.catch_up(exp)?;
            }
            // Each trial's matrix as soon as it ends, so an interrupted run keeps it.
            while let Some(t) = exp.finished().get(matrices.len()) {
                let starts = fixed_starts(exp.config(), t.seed);
                let ciao = Ciao::of_records(&model, &t.history, &t.prey_history, &starts);
                write_matrix(&mut ciao_csv, &mut master_csv, t.trial, &ciao)?;
                matrices.push(ciao);
            }
            Ok(())
        },
        progress_message,
    )?;
    for p in &mut populations {
        p.flush()?;
    }
    ciao_csv.flush()?;
    master_csv.flush()?;

    let mean = mean_matrix(&matrices);
    draw(&out.join("ciao.svg"), mean.as_ref(), &matrices)?;
    draw_figure5(&out.join("figure5.svg"), &exp)?;
    let fingerprint = hex(exp.fingerprint());
    let trials = exp.finished();
    let summary = |c: &CiaoSummary| {
        json!({
            "later_predators": c.later_predators,
            "diagonal": c.diagonal,
            "later_prey": c.later_prey,
        })
    };
    let run = run_json(
        seed,
        &fingerprint,
        &config,
        json!({
            "command": "coevolve",
            "trials": trials.iter().zip(&matrices).map(|(t, c)| trial_json(t, json!({
                "final_predator_champion": t.history.last().map(|r| r.best_chromosome.to_string()),
                "final_prey_champion": t.prey_history.last().map(|r| r.best_chromosome.to_string()),
                "ciao": summary(&c.triangles()),
            }))).collect::<Vec<_>>(),
            "summary": {
                "ciao_mean_over_trials": mean.as_ref().map(|c| summary(&c.triangles())),
                "elapsed_seconds": elapsed.as_secs_f64(),
            },
            "files": [
                "predator_generations.csv", "predator_fixed.csv", "prey_generations.csv",
                "prey_fixed.csv", "figure5.svg", "ciao.csv", "ciao.svg", "master.csv", "run.json",
                "summary.json",
            ],
        }),
    );
    write_json(&out.join("summary.json"), &run)?;
    // run.json is the page's run file: its Open shows this run and replays its pairs.
    let run_path = out.join("run.json");
    std::fs::write(&run_path, RunFile::of(&exp).to_json() + "\n")
        .map_err(|e| CliError::write(&run_path, e))?;
    Ok(report(
        &exp,
        &fingerprint,
        &matrices,
        mean.as_ref(),
        out,
        elapsed,
    ))
}

/// The files of the population of `role`: `{role}_generations.csv` and
/// `{role}_fixed.csv`.
fn files(out: &Path, role: Role) -> Result<PopulationCsv, CliError> {
    let name = role.name();
    PopulationCsv::create(
        role,
        out.join(format!("{name}_generations.csv")),
        Some(out.join(format!("{name}_fixed.csv"))),
    )
}

/// The progress bar's text: the trial and both populations' last best fitness.
fn progress_message(exp: &Experiment) -> Option<String> {
    let t = exp.current()?;
    let best = |role| t.history_of(role)?.last().map(|r| r.stats.best);
    Some(format!(
        "· trial {}/{} gen {}: predators' best {:.1}, prey's best {:.1}",
        exp.trial_index() + 1,
        exp.config().trials,
        t.generation(),
        best(Role::Predator)?,
        best(Role::Prey).unwrap_or(f64::NAN)
    ))
}

/// One trial's matrix, row by row, and its master tournament.
fn write_matrix(
    ciao_csv: &mut Csv,
    master_csv: &mut Csv,
    trial: u32,
    ciao: &Ciao,
) -> Result<(), CliError> {
    let g = &ciao.generations;
    for (i, gi) in g.iter().enumerate() {
        for (j, gj) in g.iter().enumerate() {
            let rate = ciao.capture_rate(i, j);
            ciao_csv.row(format_args!("{trial},{gi},{gj},{rate}"))?;
        }
    }
    let MasterTournament {
        generations,
        predator,
        prey,
    } = ciao.master();
    for ((g, p), q) in generations.iter().zip(&predator).zip(&prey) {
        master_csv.row(format_args!("{trial},{g},{p},{q}"))?;
    }
    Ok(())
}

/// The cell-by-cell mean of the trials' matrices (which share their generations).
fn mean_matrix(matrices: &[Ciao]) -> Option<Ciao> {
    let first = matrices.first()?;
    let n = matrices.len() as f64;
    let capture_rates = (0..first.capture_rates.len())
        .map(|k| matrices.iter().map(|c| c.capture_rates[k]).sum::<f64>() / n)
        .collect();
    Some(Ciao {
        generations: first.generations.clone(),
        capture_rates,
    })
}

/// Draws the mean matrix and each trial's into an SVG file.
fn draw(path: &Path, mean: Option<&Ciao>, matrices: &[Ciao]) -> Result<(), CliError> {
    let mut panels: Vec<(String, &Ciao)> = Vec::new();
    if let Some(m) = mean.filter(|_| matrices.len() > 1) {
        panels.push((format!("mean of {} trials", matrices.len()), m));
    }
    for (k, c) in matrices.iter().enumerate() {
        panels.push((format!("trial {}", k + 1), c));
    }
    let rows = panels.len().div_ceil(3).max(1) as u32;
    let columns = panels.len().clamp(1, 3) as u32;
    let size = (400 * columns, 380 * rows + 56);
    let root = SVGBackend::new(path, size).into_drawing_area();
    ciao_chart::draw(&root, &panels)
        .map(|_| ())
        .map_err(|e| CliError::io(format!("{}: {e}", path.display())))
}

/// The lines printed at the end: the fingerprint first (scripts read it), then each
/// matrix's parts and the mean master tournament at every 50th generation.
fn report(
    exp: &Experiment,
    fingerprint: &str,
    matrices: &[Ciao],
    mean: Option<&Ciao>,
    out: &Path,
    elapsed: std::time::Duration,
) -> String {
    let config = exp.config();
    let mut s = format!("fingerprint {fingerprint}\n");
    s += &format!(
        "co-evolution: {} trial(s) × {} generations, two populations of {}, seeds {}..={}, {:.1} s\n",
        config.trials,
        config.generations,
        config.population,
        exp.seed(),
        trial_seed(exp.seed(), config.trials - 1),
        elapsed.as_secs_f64()
    );
    s += "CIAO matrix, mean capture rate: later predator vs earlier prey | same generation | earlier predator vs later prey\n";
    let line = |name: &str, c: &Ciao| {
        let t = c.triangles();
        format!(
            " {name:>8}  {:>5.1}% | {:>5.1}% | {:>5.1}%\n",
            100.0 * t.later_predators,
            100.0 * t.diagonal,
            100.0 * t.later_prey
        )
    };
    for (k, c) in matrices.iter().enumerate() {
        s += &line(&format!("trial {}", k + 1), c);
    }
    if let Some(m) = mean {
        s += &line("mean", m);
        let master = m.master();
        s += "master tournament (mean over trials): generation, predator's capture rate, prey's escape rate\n";
        let last = master.generations.last().copied();
        for ((g, p), q) in master
            .generations
            .iter()
            .zip(&master.predator)
            .zip(&master.prey)
        {
            if g % 50 == 0 || Some(*g) == last {
                s += &format!(" {g:>10}  {:>6.1}%  {:>6.1}%\n", 100.0 * p, 100.0 * q);
            }
        }
    }
    s += &format!(
        "wrote {}/{{predator,prey}}_{{generations,fixed}}.csv, figure5.svg, ciao.csv, ciao.svg, master.csv, run.json, summary.json\n",
        out.display()
    );
    s
}
