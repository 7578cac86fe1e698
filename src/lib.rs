//! # predator-cga
//!
//! A reproduction of Parker & Gulcu, *Evolving Predator Control Programs for a Hexapod
//! Robot Pursuing a Prey*: a Cyclic Genetic Algorithm evolves the 64-state control
//! program of a hexapod predator that hunts a fleeing prey in a 300×300 arena.
//!
//! The core (everything but `wasm`) is pure Rust that knows nothing of a browser:
//! - [`world`]: geometry, arena, movement, sensors, perception, the prey, one episode
//!   and its fitness;
//! - [`cga`]: the chromosome, its operators, the trial's generator, trials, the
//!   experiment and its fingerprint;
//! - every tunable value: [`config`]; Figure 5's data and drawing: [`figure5`]; the run
//!   as a whole (progress over every trial, a finished trial's or run's summary):
//!   [`summary`]; the paper's predators for the page's gallery: [`gallery`];
//! - the text and file formats the page and the command line share: [`formats`]
//!   (links, parameters as text, the run file, start positions), and how their
//!   errors [`quote`] the untrusted text they repeat;
//! - a co-evolution's CIAO matrix drawn as a heatmap: [`ciao_chart`]; the arena at one
//!   frame of an episode as shapes, for the page's canvas and for SVG: [`scene`];
//! - a run as the page shows it, live or opened from its file: [`run_view`]; a file
//!   given to Open run file… (a run or a sweep's bands) as compact bytes: [`opened`];
//! - sweeps of many settings × seeds, their statistics and report: [`sweep`].
//!
//! The same seed gives the same run, bit for bit, natively and in WebAssembly:
//! trigonometry goes through `libm`, the generator is PCG-64 MCG, and no platform
//! hasher or float formatting enters a result.

pub mod cga;
pub mod ciao_chart;
pub mod config;
pub mod draw;
pub mod figure5;
pub mod formats;
pub mod gallery;
pub mod opened;
pub mod quote;
pub mod run_view;
pub mod scene;
pub mod summary;
pub mod sweep;
#[cfg(target_arch = "wasm32")]
pub mod wasm;
pub mod world;

pub use cga::chromosome::{Chromosome, ChromosomeError};
pub use cga::experiment::Experiment;
pub use cga::trial::Trial;
pub use config::{Config, ConfigError, FitnessVariant};
pub use world::episode::{Model, Start};
