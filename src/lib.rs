//! # predator-cga
//!
//! A reproduction of Parker & Gulcu, *Evolving Predator Control Programs for a Hexapod
//! Robot Pursuing a Prey*: a Cyclic Genetic Algorithm evolves the 64-state control
//! program of a hexapod predator that hunts a fleeing prey in a 300×300 arena.
//!
//! The core (everything but `wasm`) is pure Rust that knows nothing of a browser:
//! - the world: [`geometry`], [`arena`], [`movement`], [`sensors`], [`perception`],
//!   [`prey`], [`episode`], [`fitness`];
//! - the CGA: [`chromosome`], [`ga`], [`random`], [`experiment`], [`fingerprint`];
//! - every tunable value: [`config`].
//!
//! The same seed gives the same run, bit for bit, natively and in WebAssembly:
//! trigonometry goes through `libm`, the generator is PCG-64 MCG, and no platform
//! hasher or float formatting enters a result.

pub mod arena;
pub mod chromosome;
pub mod config;
pub mod episode;
pub mod experiment;
pub mod figure5;
pub mod fingerprint;
pub mod fitness;
pub mod ga;
pub mod geometry;
pub mod movement;
pub mod perception;
pub mod prey;
pub mod random;
pub mod sensors;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use chromosome::{Chromosome, ChromosomeError};
pub use config::{Config, ConfigError, FitnessVariant};
pub use episode::{Model, Start};
pub use experiment::{Experiment, Trial};
