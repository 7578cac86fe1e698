//! The Cyclic Genetic Algorithm of the paper's sections 3 and 5 (docs/model.md
//! section 8), one concept per module:
//! - [`chromosome`], its [`operators`] and the trial's one generator ([`random`]);
//! - [`evaluation`] of a population over a set of starts, with remembered episodes
//!   ([`memo`], stepping its [`player`]s, whose loop is compiled for the processor's
//!   instructions: [`cpu`]), and what a generation leaves behind ([`record`]), averaged
//!   over trials ([`over_trials`]);
//! - a [`trial`] of the CGA from one seed, [`batch`]es of its evaluation handed out to
//!   be evaluated elsewhere, and the [`experiment`] of several trials;
//! - the [`fingerprint`] that proves a run reproduces, and the [`bounds`] every
//!   number read back from outside (a worker's results, a saved run) must lie in;
//! - beyond the paper (docs/model.md section 10): the [`side`] a population evolves
//!   on, the [`coevolution`] of predators and prey, and its arms race measured
//!   ([`ciao`]);
//! - the [`named`] sets (the modes, the roles, the processor's levels), read by name.

pub mod batch;
pub mod bounds;
pub mod chromosome;
pub mod ciao;
pub mod coevolution;
pub mod consistency;
pub mod cpu;
pub mod evaluation;
pub mod experiment;
pub mod fingerprint;
pub mod memo;
pub mod named;
pub mod operators;
pub mod over_trials;
pub mod player;
pub mod random;
pub mod record;
pub mod side;
pub mod trial;
