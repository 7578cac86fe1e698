//! Sweeps: many settings × many seeds of one command, run anywhere, then medians with
//! bootstrap bands and Mann–Whitney tests between settings (docs/sweeps.md).
//!
//! - [`plan`]: the plan's TOML, its settings and runs (`cga sweep plan`);
//! - [`record`]: the small record beside each finished run, and the check that it
//!   still describes the files there (so a sweep resumes where it stopped);
//! - [`stats`]: median, bootstrap band, Mann–Whitney U, Vargha–Delaney A, Holm;
//! - [`runs`]: a plan's finished runs read back, a Figure 5 curve each, by setting;
//! - [`criteria`]: a setting against the paper's Figure 5 (five criteria);
//! - [`report`]: `DIR/report/`'s bands.csv, bands.json, bands.svg, tests.csv and
//!   summary.txt, the same bytes whatever order the runs finished in;
//! - [`bands`]: the bands file as the page reads it (also in the browser build), and
//!   [`bands_binary`] the compact bytes the reading worker hands the page;
//! - [`scheduler`]: the Slurm job array and the Kubernetes Indexed Job.
//!
//! The runs are independent, each identified by its index, so any scheduler that tells
//! a task its index (Slurm's `SLURM_ARRAY_TASK_ID`, Kubernetes' `JOB_COMPLETION_INDEX`,
//! GNU parallel's `{}`) runs a sweep with the same command line.

pub mod bands;
pub mod bands_binary;
#[cfg(not(target_arch = "wasm32"))]
pub mod criteria;
#[cfg(not(target_arch = "wasm32"))]
mod names;
#[cfg(not(target_arch = "wasm32"))]
pub mod plan;
#[cfg(not(target_arch = "wasm32"))]
pub mod record;
#[cfg(not(target_arch = "wasm32"))]
pub mod report;
#[cfg(not(target_arch = "wasm32"))]
pub mod runs;
#[cfg(not(target_arch = "wasm32"))]
pub mod scheduler;
pub mod stats;

/// The sweep's one parameter of its own [chosen]: the factor on the forward and sideways
/// components of all eight of the predator's moves (`predator_moves.K.forward` and
/// `.left`), its turns unchanged (docs/model.md section 11). A plan's runs give the
/// scaled components as `--set`s, so each is a plain `cga experiment` command line.
pub const MOVE_SCALE: &str = "predator_move_scale";
