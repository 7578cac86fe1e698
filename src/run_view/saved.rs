//! A live run saved in parts, as text for a store that appends (the page keeps them
//! in IndexedDB, www/run-store.js): the header once, each save's records parts added,
//! the trial in progress replaced (see `cga/experiment/parts.rs`). The store keeps
//! every text as it was given and hands them back in order; what a save adds depends
//! only on the mark of the last save, so a save costs the same at the end of a run as
//! at its start.

use super::{RunView, RunViewError};
use crate::cga::experiment::{CurrentPart, Experiment, ExperimentSpec, RecordsPart, SaveMark};
use crate::quote::shown_within;
use serde::de::DeserializeOwned;

/// What a save adds to a store, as JSON texts: the records parts to append, the trial
/// in progress to replace the stored one (None: remove it, every trial has finished),
/// and the mark of the store afterwards (the next save's `since`).
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct SavedParts {
    pub records: Vec<String>,
    pub current: Option<String>,
    pub mark: String,
}

/// `text` read as a `T`; an error names `what` and quotes the parser briefly.
fn parse<T: DeserializeOwned>(what: &str, text: &str) -> Result<T, RunViewError> {
    serde_json::from_str(text).map_err(|e| {
        RunViewError::SavedUnreadable(format!("{what}: {}", shown_within(&e.to_string(), 200)))
    })
}

fn json(value: &impl serde::Serialize) -> String {
    serde_json::to_string(value).expect("a saved part always serialises")
}

impl RunView {
    fn saving(&self) -> Result<&Experiment, RunViewError> {
        self.experiment().ok_or(RunViewError::NotSaved)
    }

    /// What fixes the run (configuration, seed, setup): a store's header, written once.
    pub fn save_header(&self) -> Result<String, RunViewError> {
        Ok(json(&self.saving()?.spec()))
    }

    /// The mark of a store that holds the run as it is (after restoring it, say).
    pub fn save_mark(&self) -> Result<String, RunViewError> {
        Ok(json(&self.saving()?.save_mark()))
    }

    /// What a save adds to a store at the mark `since` (the last save's; None for an
    /// empty store).
    pub fn save_delta(&self, since: Option<&str>) -> Result<SavedParts, RunViewError> {
        let e = self.saving()?;
        let since: SaveMark = match since {
            Some(text) => parse("the mark of the last save", text)?,
            None => SaveMark::default(),
        };
        let delta = e
            .save_delta(&since)
            .map_err(|e| RunViewError::NotSaving(e.to_string()))?;
        Ok(SavedParts {
            records: delta.records.iter().map(json).collect(),
            current: delta.current.as_ref().map(json),
            mark: json(&delta.mark),
        })
    }

    /// A live run saved in parts (the header, every records part in the order saved,
    /// the trial in progress if one was), continuing exactly where it stopped.
    pub fn restore_parts(
        header: &str,
        records: &[String],
        current: Option<&str>,
    ) -> Result<RunView, RunViewError> {
        let spec: ExperimentSpec = parse("its header", header)?;
        let records = records
            .iter()
            .enumerate()
            .map(|(i, text)| parse::<RecordsPart>(&format!("records part {}", i + 1), text))
            .collect::<Result<Vec<_>, _>>()?;
        let current = current
            .map(|text| parse::<CurrentPart>("its trial in progress", text))
            .transpose()?;
        Experiment::from_parts(spec, records, current)
            .map(RunView::live)
            .map_err(|e| RunViewError::SavedRefused(e.to_string()))
    }
}
