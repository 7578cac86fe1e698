//! What the page's controls are written from, read once at start-up: the model's names
//! and the formats' limits, each taken from its one place in the core, so the page
//! restates none of them.

use crate::cga::coevolution::Mode;
use crate::cga::experiment::PAPER_GENERATIONS;
use crate::formats::batch::{RESULT_FIELDS, START_FIELDS};
use crate::formats::link::MAX_WORKERS;
use crate::formats::run_size::MAX_RUN_FILE_BYTES;
use crate::world::movement::{PREDATOR_ACTIONS, PREY_ACTIONS};
use crate::world::perception::SITUATION_PLAIN;
use crate::world::prey_perception::{BAND_NAMES, SECTOR_NAMES};
use serde::Serialize;

/// The page's fixed names and limits.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Constants {
    /// What a run can evolve (`predator`, `prey`, `coevolve`), in the order offered.
    pub modes: [&'static str; 3],
    /// The generations whose best individuals the paper's section 5 describes.
    pub paper_generations: [u32; 4],
    /// The most Web Workers the page evaluates with (a link's `workers=` too).
    pub max_workers: u32,
    /// The most bytes a run file may have: the page refuses a larger file unread.
    pub max_run_file_bytes: u64,
    /// Numbers per start in a worker's batch, and per individual in its results.
    pub start_fields: usize,
    pub result_fields: usize,
    /// The eight situations in plain words ("near, on the right"), by index.
    pub situations: [&'static str; 8],
    /// The predator's and the prey's movement names (Table 1), by code.
    pub predator_actions: [&'static str; 8],
    pub prey_actions: [&'static str; 8],
    /// The prey's sectors and distance bands: the rows and columns of its policy table.
    pub prey_sectors: [&'static str; 8],
    pub prey_bands: [&'static str; 8],
}

impl Default for Constants {
    fn default() -> Constants {
        Constants {
            modes: Mode::names(),
            paper_generations: PAPER_GENERATIONS,
            max_workers: MAX_WORKERS,
            max_run_file_bytes: MAX_RUN_FILE_BYTES,
            start_fields: START_FIELDS,
            result_fields: RESULT_FIELDS,
            situations: SITUATION_PLAIN,
            predator_actions: PREDATOR_ACTIONS,
            prey_actions: PREY_ACTIONS,
            prey_sectors: SECTOR_NAMES,
            prey_bands: BAND_NAMES,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_page_reads_every_name_and_limit_as_a_plain_object() {
        let json = serde_json::to_value(Constants::default()).expect("serializes");
        assert_eq!(json["modes"][2], "coevolve");
        assert_eq!(json["paper_generations"][3], 270);
        assert_eq!(json["max_workers"], 16);
        assert_eq!(json["max_run_file_bytes"], 50 * 1024 * 1024);
        assert_eq!(json["start_fields"], 8);
        assert_eq!(json["result_fields"], 4);
        assert_eq!(json["predator_actions"].as_array().map(Vec::len), Some(8));
        assert_eq!(json["prey_bands"].as_array().map(Vec::len), Some(8));
        assert!(json["situations"][0]
            .as_str()
            .is_some_and(|s| !s.is_empty()));
    }
}
