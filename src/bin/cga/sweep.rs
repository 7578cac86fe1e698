//! `cga sweep plan|run|report|slurm|k8s`: the command line of a sweep (docs/sweeps.md).
//! The plan, the records, the statistics and the report are the core's
//! ([`predator_cga::sweep`]); this file reads the arguments, runs each run as the `cga`
//! command line its plan gives (in this process), and writes the files.

use crate::error::CliError;
use clap::{Args, Subcommand};
use predator_cga::sweep::plan::{Plan, Run};
use predator_cga::sweep::record::{digests, RunRecord, KIND, RECORD_FILE};
use predator_cga::sweep::{report, scheduler};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

#[derive(Args)]
pub struct SweepArgs {
    #[command(subcommand)]
    command: SweepCommand,
}

#[derive(Subcommand)]
enum SweepCommand {
    /// Print the plan's runs, one a line: its index (from 0), a tab, its setting and seed.
    Plan(PlanArgs),
    /// Run run N of the plan (--index, or the scheduler's variable: SLURM_ARRAY_TASK_ID,
    /// JOB_COMPLETION_INDEX, PBS_ARRAY_INDEX, AWS_BATCH_JOB_ARRAY_INDEX, CGA_SWEEP_INDEX)
    /// into DIR/runs/N/, or with --all every run not finished yet, --jobs at a time. A run
    /// whose record is there and checks out is not run again.
    Run(RunArgs),
    /// Read every finished run and write DIR/report/: bands.csv, bands.json, bands.svg,
    /// tests.csv and summary.txt (the same bytes whatever order the runs finished in).
    Report(OutArgs),
    /// Print a Slurm job-array script (run it with bash: it submits the array, then the
    /// report with --dependency=afterok).
    Slurm(SlurmArgs),
    /// Print a Kubernetes Indexed Job (JSON, which kubectl apply -f takes) running the plan.
    K8s(K8sArgs),
}

#[derive(Args)]
struct PlanArgs {
    /// The plan: a TOML file (docs/sweeps.md).
    plan: PathBuf,
    /// Allow a plan of more than 100,000 runs.
    #[arg(long)]
    force: bool,
}

#[derive(Args)]
struct OutArgs {
    #[command(flatten)]
    plan: PlanArgs,
    /// The sweep's directory: runs go into DIR/runs/N/, the report into DIR/report/.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

#[derive(Args)]
#[command(group(clap::ArgGroup::new("which").args(["index", "all"])))]
struct RunArgs {
    #[command(flatten)]
    sweep: OutArgs,
    /// The run to run (from 0) [default: the scheduler's variable].
    #[arg(long, value_name = "N")]
    index: Option<u64>,
    /// Run every run not finished yet, on this machine.
    #[arg(long)]
    all: bool,
    /// With --all: runs at a time, each on one thread [default: 1].
    #[arg(long, value_name = "J", requires = "all", value_parser = clap::value_parser!(u16).range(1..=1024))]
    jobs: Option<u16>,
    /// With --index: threads for the run [default: 1; the files are the same with any].
    #[arg(long, value_name = "N", conflicts_with = "all", value_parser = clap::value_parser!(u16).range(1..=1024))]
    threads: Option<u16>,
}

#[derive(Args)]
struct SlurmArgs {
    #[command(flatten)]
    sweep: OutArgs,
    /// The job's name.
    #[arg(long, default_value = "cga-sweep")]
    job_name: String,
}

#[derive(Args)]
struct K8sArgs {
    #[command(flatten)]
    sweep: OutArgs,
    /// The container image that has `cga` on its PATH.
    #[arg(long, default_value = "predator-cga:latest")]
    image: String,
    /// The persistent volume claim that holds the sweep's directory.
    #[arg(long, default_value = "cga-sweep")]
    claim: String,
    /// Pods at a time.
    #[arg(long, default_value_t = 8)]
    parallelism: u64,
    /// The job's name.
    #[arg(long, default_value = "cga-sweep")]
    job_name: String,
}

fn read_plan(a: &PlanArgs) -> Result<(Plan, String), CliError> {
    let shown = predator_cga::quote::shown_within(&a.plan.display().to_string(), 200);
    let text = std::fs::read_to_string(&a.plan)
        .map_err(|e| CliError::io(format!("cannot read plan {shown}: {e}")))?;
    let plan = Plan::parse(&text, a.force).map_err(|e| CliError::usage(format!("{shown}: {e}")))?;
    Ok((plan, text))
}

fn out(text: &str) -> Result<(), CliError> {
    let mut o = std::io::stdout().lock();
    o.write_all(text.as_bytes())
        .and_then(|()| o.flush())
        .map_err(CliError::stdout)
}

/// An absolute form of `path`, for a script that runs elsewhere.
fn absolute(path: &Path) -> Result<String, CliError> {
    std::path::absolute(path)
        .map(|p| p.display().to_string())
        .map_err(|e| CliError::io(format!("{}: {e}", path.display())))
}

/// Runs one run's command line (`args` after `cga`) and returns what it printed: the
/// CLI's own `cga experiment|evolve-prey|coevolve`, given by the caller.
pub type RunLine = fn(&[String]) -> Result<String, CliError>;

/// `cga sweep …`; each run's command line goes through `run_line`.
pub fn run(a: &SweepArgs, run_line: RunLine) -> Result<(), CliError> {
    match &a.command {
        SweepCommand::Plan(p) => {
            let (plan, _) = read_plan(p)?;
            let mut text = String::new();
            for i in 0..plan.run_count() {
                let r = plan.run(i).expect("within the plan");
                text += &format!("{i}\t{}\n", r.label());
            }
            out(&text)
        }
        SweepCommand::Run(r) => run_runs(r, run_line),
        SweepCommand::Report(o) => {
            let (plan, _) = read_plan(&o.plan)?;
            let rep = report::build(&plan, &o.out).map_err(CliError::usage)?;
            let dir = o.out.join("report");
            std::fs::create_dir_all(&dir).map_err(|e| CliError::write(&dir, e))?;
            for (name, bytes) in &rep.files {
                std::fs::write(dir.join(name), bytes)
                    .map_err(|e| CliError::write(&dir.join(name), e))?;
            }
            if !rep.missing.is_empty() {
                let list: Vec<String> = rep
                    .missing
                    .iter()
                    .take(10)
                    .map(|m| m.0.to_string())
                    .collect();
                eprintln!(
                    "warning: {} of {} runs are missing (runs {}{}); the report is of the others",
                    rep.missing.len(),
                    plan.run_count(),
                    list.join(", "),
                    if rep.missing.len() > 10 { ", …" } else { "" }
                );
            }
            out(&format!(
                "{} of {} runs; wrote {}/{{bands.csv,bands.json,bands.svg,tests.csv,summary.txt}}\n",
                rep.found,
                plan.run_count(),
                dir.display()
            ))
        }
        SweepCommand::Slurm(s) => {
            let (plan, _) = read_plan(&s.sweep.plan)?;
            let cga = std::env::current_exe()
                .map_err(|e| CliError::io(format!("cannot find this program: {e}")))?;
            let paths = [
                cga.display().to_string(),
                absolute(&s.sweep.plan.plan)?,
                absolute(&s.sweep.out)?,
            ];
            for p in &paths {
                scheduler::slurm_path(p).map_err(CliError::usage)?;
            }
            let job = &s.job_name;
            if job.is_empty()
                || !job
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
            {
                return Err(CliError::usage("--job-name: letters, digits, - and _ only"));
            }
            out(&scheduler::slurm(
                &paths[0],
                &paths[1],
                &paths[2],
                plan.run_count(),
                job,
            ))
        }
        SweepCommand::K8s(k) => {
            let (plan, text) = read_plan(&k.sweep.plan)?;
            let dir = absolute(&k.sweep.out)?;
            out(&scheduler::kubernetes(
                &k.job_name,
                &text,
                &dir,
                plan.run_count(),
                &k.image,
                &k.claim,
                k.parallelism,
            ))
        }
    }
}

/// The run's index from a scheduler's variable.
fn index_from_environment() -> Result<u64, CliError> {
    for name in scheduler::INDEX_VARIABLES {
        if let Ok(v) = std::env::var(name) {
            return v.trim().parse().map_err(|_| {
                CliError::usage(format!(
                    "{name}={}: not a run's index (0, 1, …)",
                    predator_cga::quote::shown(&v)
                ))
            });
        }
    }
    Err(CliError::usage(format!(
        "give --index N or --all, or run it as a scheduler's task ({} is not set)",
        scheduler::INDEX_VARIABLES.join(", ")
    )))
}

fn run_runs(r: &RunArgs, run_line: RunLine) -> Result<(), CliError> {
    let (plan, _) = read_plan(&r.sweep.plan)?;
    let dir = &r.sweep.out;
    if !r.all {
        let index = match r.index {
            Some(i) => i,
            None => index_from_environment()?,
        };
        let run = plan.run(index).ok_or_else(|| {
            CliError::usage(format!(
                "--index {index}: the plan has runs 0 to {}",
                plan.run_count() - 1
            ))
        })?;
        let threads = r.threads.map_or(1, usize::from);
        return out(&one(&plan, &run, dir, threads, run_line)?);
    }
    let pending: Vec<Run> = (0..plan.run_count())
        .filter_map(|i| plan.run(i))
        .filter(|run| check(&plan, run, dir).is_err())
        .collect();
    out(&format!(
        "{} of {} runs finished already; running {}\n",
        plan.run_count() - pending.len() as u64,
        plan.run_count(),
        pending.len()
    ))?;
    let jobs = r.jobs.map_or(1, usize::from).min(pending.len().max(1));
    let next = AtomicUsize::new(0);
    let failed: Mutex<Option<CliError>> = Mutex::new(None);
    std::thread::scope(|scope| {
        for _ in 0..jobs {
            scope.spawn(|| loop {
                if failed.lock().map_or(true, |f| f.is_some()) {
                    return;
                }
                let Some(run) = pending.get(next.fetch_add(1, Ordering::SeqCst)) else {
                    return;
                };
                match one(&plan, run, dir, 1, run_line).and_then(|line| out(&line)) {
                    Ok(()) => {}
                    Err(e) => {
                        if let Ok(mut f) = failed.lock() {
                            f.get_or_insert(CliError {
                                message: format!("run {}: {}", run.index, e.message),
                                code: e.code,
                            });
                        }
                        return;
                    }
                }
            });
        }
    });
    match failed.into_inner() {
        Ok(Some(e)) => Err(e),
        _ => Ok(()),
    }
}

/// The run's directory, and its record if it is finished.
fn check(plan: &Plan, run: &Run, dir: &Path) -> Result<RunRecord, String> {
    let arguments = plan.arguments(run)?;
    RunRecord::check(&run_dir(dir, run), run.index, &arguments)
}

fn run_dir(dir: &Path, run: &Run) -> PathBuf {
    dir.join("runs").join(run.index.to_string())
}

/// Runs `run` into its directory unless it is finished, and writes its record; returns
/// the line to print.
fn one(
    plan: &Plan,
    run: &Run,
    dir: &Path,
    threads: usize,
    run_line: RunLine,
) -> Result<String, CliError> {
    if let Ok(record) = check(plan, run, dir) {
        return Ok(format!(
            "run {}: finished already ({}), fingerprint {}\n",
            run.index,
            run.label(),
            record.fingerprint
        ));
    }
    let arguments = plan.arguments(run).map_err(CliError::usage)?;
    let here = run_dir(dir, run);
    // A record left from an earlier, other run goes first: the files are about to change.
    match std::fs::remove_file(here.join(RECORD_FILE)) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            return Err(CliError::write(&here.join(RECORD_FILE), e))
        }
        _ => {}
    }
    let mut line = arguments.clone();
    line.extend([
        "--out".into(),
        here.display().to_string(),
        "--threads".into(),
        threads.to_string(),
    ]);
    let started = std::time::Instant::now();
    let printed = run_line(&line)?;
    let wall_seconds = started.elapsed().as_secs_f64();
    let fingerprint = printed
        .lines()
        .next()
        .and_then(|l| l.strip_prefix("fingerprint "))
        .ok_or_else(|| CliError::io("the run printed no fingerprint"))?
        .trim()
        .to_string();
    let record = RunRecord {
        kind: KIND.into(),
        index: run.index,
        setting: predator_cga::sweep::plan::setting_label(&run.values),
        seed: run.seed,
        arguments,
        fingerprint: fingerprint.clone(),
        wall_seconds: (wall_seconds * 1000.0).round() / 1000.0,
        program: format!("cga {}", env!("CARGO_PKG_VERSION")),
        files: digests(&here).map_err(CliError::io)?,
    };
    record.write(&here).map_err(CliError::io)?;
    // What was written is what is checked later: a run whose files do not check out
    // (its run.json's fingerprint is not the one printed) is an error now, not a rerun.
    check(plan, run, dir).map_err(|e| CliError::io(format!("run {}: {e}", run.index)))?;
    Ok(format!(
        "run {}: {} fingerprint {fingerprint} ({wall_seconds:.1} s)\n",
        run.index,
        run.label()
    ))
}
