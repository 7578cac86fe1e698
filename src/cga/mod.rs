//! The Cyclic Genetic Algorithm of the paper's sections 3 and 5 (docs/model.md
//! section 8): the chromosome, its operators, the trial's one generator, evaluation of
//! a population (with the episode memo), trials, batches handed out for evaluation
//! elsewhere, the experiment of several trials, and the fingerprint that proves a run
//! reproduces.

pub mod chromosome;
pub mod experiment;
pub mod fingerprint;
pub mod operators;
pub mod random;
