//! How much of a trial evolved elsewhere is done, for the page's progress bar: a worker
//! that evolves a whole trial (`TrialRunner`) says which generation it is on, and the run
//! counts that work before it takes the trial's state in ([`crate::summary::Work`]'s
//! rule, applied to one trial).

use super::Run;
use crate::summary;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
impl Run {
    /// The episodes (the unit of `status().work_done`) of one trial of this run whose
    /// generations before `generation` are complete; the whole trial's when `done`.
    pub fn trial_work(&self, generation: u32, done: bool) -> f64 {
        let config = self.config();
        if done {
            summary::trial_episodes(config) as f64
        } else {
            summary::episodes_before(config, generation) as f64
        }
    }
}
