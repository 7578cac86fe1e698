//! The text and file formats that cross the boundary of the program: shareable links,
//! parameters as text, the run file, start positions and the worker's arrays. They are pure Rust, shared by
//! the page's binding (`src/wasm/`, a thin mirror of these types) and the `cga` command
//! line, so both read the same text the same way and native tests reach every rule.
//!
//! Every input is untrusted: it is parsed into typed values or refused with a typed
//! error per format, whose `Display` is a sentence naming the parameter, field, trial or
//! line at fault.
//! - [`params`]: a configuration and a seed, one named field at a time (`1/300` too);
//! - [`link`]: the `#seed=…` and `#c=…` links of `docs/url-format.md`;
//! - [`run_file`]: an exported run, tamper-evident: each trial's
//!   [`records_digest`] and the run fingerprint are recomputed on open; [`run_csv`]: its
//!   statistics as CSV; [`run_size`]: the one bound on a run's size, so every run's file opens;
//!   [`run_binary`]: a checked run as compact bytes, which a Web Worker that read the file
//!   hands the page, taken in a chunk at a time and checked again, in the [`framed`] form
//!   a sweep's bands take too;
//! - [`starts`]: start positions as `px,py,ph,qx,qy,qh`, one or a CSV file of them;
//! - [`batch`]: a batch of evaluation and its results as the flat arrays a Web Worker
//!   is sent and sends back;
//! - [`trace`]: an episode one step per line, as `cga replay` prints it.

pub mod batch;
pub mod framed;
pub mod link;
mod link_required;
pub mod params;
pub mod records_digest;
pub mod run_binary;
mod run_checks;
pub mod run_csv;
pub mod run_file;
mod run_head;
pub mod run_size;
pub mod starts;
pub mod trace;

pub use link::{
    comparison_link, pair_link, predator_link, run_link, run_link_of, with_origin, Link, LinkError,
    LinkProblem, LinkView, Origin, StartChoice,
};
pub use params::{Params, ParamsError, DEFAULT_SEED};
pub use run_file::{RunFile, RunFileError, TrialFile};
pub use starts::{parse_start, parse_starts, StartError, StartsFileError, STARTS_HEADER};
