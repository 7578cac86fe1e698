//! A file given to the page's Open run file…: a run file or a sweep's bands file. The
//! worker that reads it has it parsed and checked here ([`to_bytes`]) and hands the page
//! compact bytes ([`crate::formats::run_binary`] or [`crate::sweep::bands_binary`]),
//! which the page takes in a chunk at a time ([`Builder`]) and which are checked again
//! as a whole, so the page never parses the file's JSON, whichever kind it is.

use crate::formats::run_binary::{self, RunBuilder};
use crate::formats::RunFile;
use crate::sweep::bands::Bands;
use crate::sweep::bands_binary::{self, BandsBuilder};

/// What a file opened as.
pub enum Opened {
    Run(Box<RunFile>),
    Bands(Bands),
}

/// Why a run file cannot be opened, as the page says it.
fn run_refused(e: impl std::fmt::Display) -> String {
    format!("This file cannot be opened: {e}.")
}

/// Why a bands file cannot be opened, as the page says it.
fn bands_refused(e: impl std::fmt::Display) -> String {
    format!("This bands file cannot be opened: {e}.")
}

/// A file's text, parsed and checked, as the bytes a [`Builder`] takes in; the error
/// is the sentence the page shows.
pub fn to_bytes(text: &str) -> Result<Vec<u8>, String> {
    if Bands::is_bands(text) {
        let bands = Bands::from_json(text).map_err(bands_refused)?;
        Ok(bands_binary::to_binary(&bands))
    } else {
        let run = RunFile::parse(text).map_err(run_refused)?;
        Ok(run_binary::to_binary(&run))
    }
}

/// Takes in the bytes of [`to_bytes`] a chunk at a time (cut anywhere), the first
/// bytes telling a run from bands, then gives what they hold, checked.
#[derive(Default)]
pub struct Builder {
    /// The first bytes, until they tell which kind.
    first: Vec<u8>,
    kind: Option<Kind>,
}

enum Kind {
    Run(Box<RunBuilder>),
    Bands(BandsBuilder),
}

impl Builder {
    pub fn new() -> Builder {
        Builder::default()
    }

    /// Takes in the next `bytes`; the error is the sentence the page shows.
    pub fn push(&mut self, bytes: &[u8]) -> Result<(), String> {
        let Some(kind) = &mut self.kind else {
            let n = (run_binary::MAGIC.len() - self.first.len()).min(bytes.len());
            self.first.extend_from_slice(&bytes[..n]);
            if self.first.len() < run_binary::MAGIC.len() {
                return Ok(());
            }
            let first = std::mem::take(&mut self.first);
            self.kind = Some(if first == bands_binary::MAGIC {
                Kind::Bands(BandsBuilder::new())
            } else {
                Kind::Run(Box::default())
            });
            self.push(&first)?;
            return self.push(&bytes[n..]);
        };
        match kind {
            Kind::Run(b) => b.push(bytes).map_err(run_refused),
            Kind::Bands(b) => b.push(bytes).map_err(bands_refused),
        }
    }

    /// The run or the bands, checked as an opened file is.
    pub fn finish(self) -> Result<Opened, String> {
        match self.kind {
            Some(Kind::Bands(b)) => b.finish().map(Opened::Bands).map_err(bands_refused),
            Some(Kind::Run(b)) => b
                .finish()
                .map(|f| Opened::Run(Box::new(f)))
                .map_err(run_refused),
            None => {
                let mut run = RunBuilder::new();
                run.push(&self.first)
                    .and_then(|()| run.finish())
                    .map(|f| Opened::Run(Box::new(f)))
                    .map_err(run_refused)
            }
        }
    }
}
