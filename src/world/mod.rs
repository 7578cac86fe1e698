//! The world of the paper's section 2-4: the arena, the two robots' movements and
//! sensors, the predator's 64 states, the prey's fixed behaviour, the control
//! [`program`] a robot follows, one episode and its score (docs/model.md sections 1-7).
//!
//! Nothing here draws a random number except [`episode::Model::draw_start`], which
//! takes the generator as a parameter; nothing here knows of the CGA, which evolves
//! the programs as chromosomes and imports from here, never the other way.

pub mod arena;
pub mod episode;
pub mod fitness;
pub mod geometry;
pub mod movement;
pub mod perception;
pub mod prey;
pub mod prey_perception;
pub mod program;
pub mod sensors;
pub mod zones;
