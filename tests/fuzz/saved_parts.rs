//! The `saved_parts` target: a run saved in parts as the page keeps it in IndexedDB
//! (`www/run-store.js`, `src/run_view/saved.rs`): a header, the records parts each
//! save appended, and the trial in progress. A store is untrusted (another tab, an
//! extension or a person can change it), so it is restored only if its parts fit
//! together and could have come from a run of its header.

use super::{
    below, chance, experiment_plot, experiments, json_text, mutate_json, pick, plot,
    resume_one_generation, show_text, Clock, Gen, Target, Tree,
};
use predator_cga::run_view::RunView;

/// One stored run: its texts, in the store's order.
#[derive(Clone, Debug)]
pub struct Store {
    pub header: String,
    pub records: Vec<String>,
    pub current: Option<String>,
}

/// A valid store, as JSON trees to mutate.
struct StoreTrees {
    header: Tree,
    records: Vec<Tree>,
    current: Option<Tree>,
}

fn tree(text: &str) -> Tree {
    Tree::new(serde_json::from_str(text).expect("a saved part is JSON"))
}

pub struct SavedPartsTarget {
    corpus: Vec<StoreTrees>,
}

impl SavedPartsTarget {
    /// Stores of the harness's small experiments, each saved twice: once part way, then
    /// what a second save appended after more evaluation, so a store has several
    /// records parts.
    pub fn new() -> Self {
        let corpus = experiments()
            .into_iter()
            .map(|e| {
                let mut view = RunView::live(e);
                let header = view.save_header().expect("a live run saves");
                let first = view.save_delta(None).expect("a first save");
                if let Ok(e) = view.experiment_mut() {
                    e.advance(30);
                }
                let second = view.save_delta(Some(&first.mark)).expect("a second save");
                StoreTrees {
                    header: tree(&header),
                    records: first
                        .records
                        .iter()
                        .chain(&second.records)
                        .map(|t| tree(t))
                        .collect(),
                    current: second.current.as_deref().map(tree),
                }
            })
            .collect();
        SavedPartsTarget { corpus }
    }
}

impl Target for SavedPartsTarget {
    type Input = Store;
    type Accepted = (Store, RunView);
    fn name(&self) -> &'static str {
        "saved_parts"
    }
    fn generate(&self, g: &mut Gen) -> Store {
        let s = pick(g, &self.corpus);
        let text = |g: &mut Gen, t: &Tree, mutate: bool| {
            let mut v = t.value.clone();
            if mutate {
                mutate_json(g, &mut v, &t.paths);
            }
            json_text(g, &v)
        };
        // Which part is changed: the header, a records part, the trial in progress, or
        // the parts themselves (one dropped, repeated, moved, or from another store).
        let which = below(g, 5);
        let change_header = which == 0 && chance(g, 95);
        let header = text(g, &s.header, change_header);
        let target = below(g, s.records.len().max(1));
        let mut records: Vec<String> = (0..s.records.len())
            .map(|k| text(g, &s.records[k], which == 1 && k == target))
            .collect();
        let change_current = which == 2 && chance(g, 95);
        let mut current = s.current.as_ref().map(|t| text(g, t, change_current));
        if which == 3 && !records.is_empty() {
            let k = below(g, records.len());
            match below(g, 4) {
                0 => {
                    records.remove(k);
                }
                1 => {
                    let again = records[k].clone();
                    records.insert(k, again);
                }
                2 => {
                    let j = below(g, records.len());
                    records.swap(k, j);
                }
                _ => current = None,
            }
        }
        if which == 4 {
            let other = pick(g, &self.corpus);
            current = other.current.as_ref().map(|t| text(g, t, false));
        }
        Store {
            header,
            records,
            current,
        }
    }
    fn show(&self, input: &Store) -> String {
        show_text(&format!(
            "header {} | records [{}] | current {}",
            input.header,
            input.records.join(", "),
            input.current.as_deref().unwrap_or("none")
        ))
    }
    fn parse(&self, input: &Store) -> Option<(Store, RunView)> {
        let view =
            RunView::restore_parts(&input.header, &input.records, input.current.as_deref()).ok()?;
        Some((input.clone(), view))
    }
    fn next(&self, (store, mut view): (Store, RunView), clock: &mut Clock) -> Result<(), String> {
        // Resume until a generation completes, one individual a call, as the page does;
        // then the next save appends to the store, and the store restores to this run.
        let mark = view.save_mark().map_err(|e| e.to_string())?;
        let e = view.experiment_mut().map_err(|e| e.to_string())?;
        resume_one_generation(e, clock)?;
        let e = view.experiment().ok_or("a restored run is live")?;
        clock.time(|| plot(&experiment_plot(e)))?;
        let delta = clock
            .time(|| view.save_delta(Some(&mark)))
            .map_err(|e| format!("its next save is refused: {e}"))?;
        let records: Vec<String> = store
            .records
            .iter()
            .chain(&delta.records)
            .cloned()
            .collect();
        let back = RunView::restore_parts(&store.header, &records, delta.current.as_deref())
            .map_err(|e| format!("the store after its next save is refused: {e}"))?;
        if back.fingerprint() != view.fingerprint() {
            return Err("the store after its next save restores to another run".into());
        }
        Ok(())
    }
}
