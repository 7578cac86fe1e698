//! `cga evolve-prey`: the paper's next step (docs/model.md section 10), the prey
//! evolved by the same CGA against a fixed predator, written to a directory.
//!
//! The files are those of `cga experiment`, for the prey: `fixed.csv` (the prey's
//! fitness and escape rate on the fixed positions every `fixed_interval`th
//! generation), `generations.csv`, `figure5.svg` (Figure 5's chart of the prey's
//! fitness, the page's chart: its dashed line is the prey's escape rate, right axis),
//! `run.json` (the page's run file, which holds the predator too: the page's Open
//! replays its prey against it) and `summary.json` (configuration, predator, seeds,
//! fingerprint, final champions, the fixed evaluations' means).

use crate::args::ExperimentArgs;
use crate::error::CliError;
use crate::run::{run_json, run_one_population, trial_json, write_json, Finished};
use crate::setup::Setup as Flagged;
use clap::Args;
use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::experiment::trial_seed;
use predator_cga::cga::record::GenerationRecord;
use predator_cga::cga::side::Role;
use predator_cga::formats::run_size::start_run;
use predator_cga::formats::RunFile;
use serde_json::json;

#[derive(Args)]
pub struct EvolvePreyArgs {
    /// The fixed predator: 64 octal digits (digit i its movement in predator state i),
    /// or a page link that holds one (…#c=DIGITS…). A --link of a prey run
    /// (mode=prey&against=…) gives it instead.
    #[arg(long, value_name = "DIGITS|LINK", required_unless_present = "link")]
    against: Option<String>,
    #[command(flatten)]
    run: ExperimentArgs,
}

/// Runs the prey's experiment and writes its files; returns the summary for standard
/// output.
pub fn run(a: &EvolvePreyArgs) -> Result<String, CliError> {
    let setup = Flagged::new(&a.run.flags())?;
    setup.check_mode("cga evolve-prey", None)?;
    let predator = setup.against(a.against.as_deref())?;
    let params = setup.params;
    let (config, seed, out) = (params.config, params.seed, &a.run.out);
    let mut exp = start_run(config.clone(), seed, Setup::prey_against(predator))?;
    let Finished {
        elapsed,
        fingerprint,
        summary,
    } = run_one_population(&mut exp, Role::Prey, out, a.run.threads())?;
    let trials = exp.finished();
    let last = summary.last();
    let champion = |h: &[GenerationRecord], fixed: bool| {
        let r = h.iter().rev().find(|r| !fixed || r.fixed_best.is_some())?;
        Some(
            if fixed {
                r.fixed_best?
            } else {
                r.best_chromosome
            }
            .to_string(),
        )
    };
    let run = run_json(
        seed,
        &fingerprint,
        &config,
        json!({
            "command": "evolve-prey",
            "against": predator.to_string(),
            "trials": trials.iter().map(|t| trial_json(t, json!({
                "final_best_chromosome": champion(&t.history, false),
                "final_fixed_best_chromosome": champion(&t.history, true),
            }))).collect::<Vec<_>>(),
            "summary": {
                "fixed_mean_over_trials": summary.iter().map(|s| json!({
                    "generation": s.generation,
                    "mean": s.mean,
                    "escape_rate": 1.0 - s.capture_rate,
                    "best_escape_rate": 1.0 - s.best_capture_rate,
                    "trials": s.trials,
                })).collect::<Vec<_>>(),
                "last_generation": last.map(|s| s.generation),
                "last_best_escape_rate": last.map(|s| 1.0 - s.best_capture_rate),
                "elapsed_seconds": elapsed.as_secs_f64(),
            },
            "files": ["fixed.csv", "generations.csv", "figure5.svg", "run.json", "summary.json"],
        }),
    );
    write_json(&out.join("summary.json"), &run)?;
    // run.json is the page's run file: its Open shows this run and replays its pairs.
    let run_path = out.join("run.json");
    std::fs::write(&run_path, RunFile::of(&exp).to_json() + "\n")
        .map_err(|e| CliError::write(&run_path, e))?;

    let mut s = format!("fingerprint {fingerprint}\n");
    s += &format!(
        "prey evolved against {predator}: {} trial(s) × {} generations, population {}, seeds {seed}..={}, {:.1} s\n",
        config.trials,
        config.generations,
        config.population,
        trial_seed(seed, config.trials - 1),
        elapsed.as_secs_f64()
    );
    if !summary.is_empty() {
        s += &format!(
            "on the {} fixed positions, mean over trials:\n generation  mean fitness  escape rate  best's escape rate\n",
            config.fixed_positions
        );
        for f in &summary {
            s += &format!(
                " {:>10}  {:>12.1}  {:>10.1}%  {:>17.1}%\n",
                f.generation,
                f.mean,
                100.0 * (1.0 - f.capture_rate),
                100.0 * (1.0 - f.best_capture_rate)
            );
        }
    }
    s += &format!(
        "wrote {}/{{fixed.csv,generations.csv,figure5.svg,run.json,summary.json}}\n",
        out.display()
    );
    Ok(s)
}
