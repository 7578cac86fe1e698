//! The checks of an opened run file that concern a trial's prey records
//! (`run_file.rs` holds the rest of [`RunFile::parse`]'s checks).

use super::run_file::{prey_records_digest, RunFile, RunFileError, TrialFile};
use crate::cga::bounds::check_history;
use crate::cga::coevolution::Setup;
use crate::cga::consistency::check_records;
use crate::cga::side::Role;

impl RunFile {
    /// Whose records `history` holds: the one population's, or a co-evolution's
    /// predators'.
    pub(super) fn first_role(&self) -> Role {
        match self.setup {
            Setup::One(side) => side.role(),
            Setup::Coevolution => Role::Predator,
        }
    }

    /// A trial's prey records: in a co-evolution one per predator record, numbered
    /// alike, with their digest, and possible; in any other run none.
    pub(super) fn check_prey(&self, trial: usize, t: &TrialFile) -> Result<(), RunFileError> {
        use RunFileError as E;
        let c = &self.config;
        if self.setup != Setup::Coevolution {
            return if t.prey_history.is_empty() && t.prey_records_digest.is_none() {
                Ok(())
            } else {
                Err(E::PreyRecords { trial })
            };
        }
        let Some(stored) = &t.prey_records_digest else {
            return Err(E::PreyRecords { trial });
        };
        // The prey are evaluated after the predators: an unfinished trial's last
        // generation may have the predators' record and not yet the prey's.
        let (n, m) = (t.history.len(), t.prey_history.len());
        if !(m == n || (!t.complete && m + 1 == n))
            || t.prey_history
                .iter()
                .zip(&t.history)
                .any(|(q, p)| q.generation != p.generation)
        {
            return Err(E::PreyRecords { trial });
        }
        let computed = prey_records_digest(c, t.seed, &t.fingerprint, &t.prey_history);
        if &computed != stored {
            return Err(E::RecordsChanged {
                trial,
                stored: stored.clone(),
                computed,
            });
        }
        check_history(&t.prey_history, c, !t.complete)
            .and_then(|()| check_records(&t.prey_history, c, Role::Prey, &self.setup))
            .map_err(|reason| E::ImpossibleRecords { trial, reason })
    }
}
