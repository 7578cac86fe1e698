//! Measuring an arms race (docs/model.md section 10): Cliff & Miller's CIAO matrix
//! ("current individual vs ancestral opponents") and Floreano & Nolfi's master
//! tournament, over the champions a co-evolution recorded.
//!
//! For generations g and h among those with a fixed evaluation (0, 10, …, and the
//! last), the matrix holds the capture rate of the predator champion of g against the
//! prey champion of h on the trial's fixed positions. A champion is its population's
//! best on its generation's own starts, the opponent the other population faced next.
//! The master tournament reads the matrix's row means (each predator champion's capture
//! rate against every prey champion) and column means (each prey champion's escape
//! rate against every predator champion). An arms race that progresses shows later
//! predators beating earlier prey (the matrix darkens to the lower left, below its
//! diagonal) and rising tournament scores on both sides; one that cycles shows bands,
//! later champions losing to much earlier opponents.
//!
//! Computing a matrix draws nothing and changes no run; it evaluates each predator
//! champion's row as a population of prey champions against it, with the episode memo
//! (neighbouring champions share most blocks) and, natively, on all cores.
//!
//! While a co-evolution runs, [`GrowingCiao`] grows its matrix one cell at a time, as
//! the page shows it: each time both populations have a new champion with a fixed
//! evaluation, the matrix gains a row (the new predator champion against every prey
//! champion so far) and a column (every predator champion so far against the new prey
//! champion), with the cell values [`Ciao::of_records`] computes.

use crate::cga::chromosome::Chromosome;
use crate::cga::evaluation::{Evaluation, Evaluator};
use crate::cga::record::GenerationRecord;
use crate::cga::side::Side;
use crate::world::episode::{Model, Start};
use serde::{Deserialize, Serialize};

/// A CIAO matrix: predator champions (rows) against prey champions (columns).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ciao {
    /// The champions' generations, for rows and columns alike, ascending.
    pub generations: Vec<u32>,
    /// Row-major: `capture_rates[i * n + j]` is the capture rate of the predator
    /// champion of `generations[i]` against the prey champion of `generations[j]`.
    pub capture_rates: Vec<f64>,
}

/// Every champion's score against every opposing champion: the CIAO matrix's row and
/// column means.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MasterTournament {
    /// The champions' generations, as in the matrix.
    pub generations: Vec<u32>,
    /// Per generation, its predator champion's mean capture rate against every prey
    /// champion.
    pub predator: Vec<f64>,
    /// Per generation, its prey champion's mean escape rate against every predator
    /// champion.
    pub prey: Vec<f64>,
}

impl Ciao {
    /// The matrix of `predators[i]` against `prey[j]` (the champions of
    /// `generations[i]` and `generations[j]`) on `starts`.
    pub fn compute(
        model: &Model,
        generations: Vec<u32>,
        predators: &[Chromosome],
        prey: &[Chromosome],
        starts: &[Start],
    ) -> Ciao {
        assert!(
            predators.len() == generations.len() && prey.len() == generations.len(),
            "one champion of each side per generation"
        );
        let mut evaluator = Evaluator::default();
        let mut out = vec![Evaluation::default(); prey.len()];
        let mut capture_rates = Vec::with_capacity(predators.len() * prey.len());
        for predator in predators {
            Ciao::row(model, predator, prey, starts, &mut evaluator, &mut out);
            capture_rates.extend(out.iter().map(Evaluation::capture_rate));
        }
        Ciao {
            generations,
            capture_rates,
        }
    }

    /// One row: every prey of `prey` against `predator` on `starts`, into `out`
    /// (scored for the prey; [`Evaluation::capture_rate`] is the row's entry).
    pub fn row(
        model: &Model,
        predator: &Chromosome,
        prey: &[Chromosome],
        starts: &[Start],
        evaluator: &mut Evaluator,
        out: &mut [Evaluation],
    ) {
        // A new opponent: what the memo remembers is of no use.
        evaluator.forget(starts.len());
        let side = Side::Prey { against: *predator };
        evaluator.evaluate_as(model, &side, prey, starts, out);
    }

    /// The matrix of a co-evolution's records (its predators' and its prey's, one
    /// record per generation): the champions of every generation that both
    /// populations evaluated on the fixed positions, on those positions (`starts`).
    pub fn of_records(
        model: &Model,
        predators: &[GenerationRecord],
        prey: &[GenerationRecord],
        starts: &[Start],
    ) -> Ciao {
        let (mut generations, mut rows, mut columns) = (Vec::new(), Vec::new(), Vec::new());
        for (p, q) in predators.iter().zip(prey) {
            if p.fixed.is_some() && q.fixed.is_some() && p.generation == q.generation {
                generations.push(p.generation);
                rows.push(p.best_chromosome);
                columns.push(q.best_chromosome);
            }
        }
        Ciao::compute(model, generations, &rows, &columns, starts)
    }

    /// The number of champions per side.
    pub fn len(&self) -> usize {
        self.generations.len()
    }

    pub fn is_empty(&self) -> bool {
        self.generations.is_empty()
    }

    /// The capture rate of predator champion `i` against prey champion `j` (indices
    /// into `generations`).
    pub fn capture_rate(&self, i: usize, j: usize) -> f64 {
        self.capture_rates[i * self.len() + j]
    }

    /// The master tournament: the matrix's row means (predators) and one minus its
    /// column means (prey).
    pub fn master(&self) -> MasterTournament {
        let n = self.len();
        let mean = |f: &dyn Fn(usize) -> f64| (0..n).map(f).sum::<f64>() / n as f64;
        MasterTournament {
            generations: self.generations.clone(),
            predator: (0..n).map(|i| mean(&|j| self.capture_rate(i, j))).collect(),
            prey: (0..n)
                .map(|j| 1.0 - mean(&|i| self.capture_rate(i, j)))
                .collect(),
        }
    }

    /// Summary numbers of the matrix: the mean capture rate below the diagonal (later
    /// predators against earlier prey), on it (contemporaries) and above it (earlier
    /// predators against later prey). A race that progresses has below > above.
    pub fn triangles(&self) -> CiaoSummary {
        let n = self.len();
        let mut sums = [(0.0, 0u32); 3];
        for i in 0..n {
            for j in 0..n {
                let k = match i.cmp(&j) {
                    std::cmp::Ordering::Greater => 0,
                    std::cmp::Ordering::Equal => 1,
                    std::cmp::Ordering::Less => 2,
                };
                sums[k].0 += self.capture_rate(i, j);
                sums[k].1 += 1;
            }
        }
        let mean = |(s, c): (f64, u32)| if c == 0 { 0.0 } else { s / f64::from(c) };
        CiaoSummary {
            later_predators: mean(sums[0]),
            diagonal: mean(sums[1]),
            later_prey: mean(sums[2]),
        }
    }
}

/// One trial's CIAO matrix, grown cell by cell as its co-evolution records champions
/// ([`GrowingCiao::sync`], then [`GrowingCiao::compute_cell`] until none is left).
#[derive(Clone, Debug)]
pub struct GrowingCiao {
    model: Model,
    starts: Vec<Start>,
    generations: Vec<u32>,
    predators: Vec<Chromosome>,
    prey: Vec<Chromosome>,
    /// Row-major over `generations`: None until computed.
    rates: Vec<Option<f64>>,
    /// The size of the square of computed cells in the upper left (rows and columns
    /// 0..done).
    done: usize,
    evaluator: Evaluator,
}

impl GrowingCiao {
    /// The matrix of a trial whose fixed positions are `starts`, in the world of
    /// `model`; no champion yet.
    pub fn new(model: Model, starts: Vec<Start>) -> GrowingCiao {
        GrowingCiao {
            model,
            starts,
            generations: Vec::new(),
            predators: Vec::new(),
            prey: Vec::new(),
            rates: Vec::new(),
            done: 0,
            evaluator: Evaluator::default(),
        }
    }

    /// Takes the champions of the trial's records (its predators' and its prey's) not
    /// taken yet: those of every generation both populations evaluated on the fixed
    /// positions. Returns how many champions there are now.
    pub fn sync(&mut self, predators: &[GenerationRecord], prey: &[GenerationRecord]) -> usize {
        let mut added = Vec::new();
        for (a, b) in predators.iter().zip(prey) {
            let fixed = a.fixed.is_some() && b.fixed.is_some() && a.generation == b.generation;
            if fixed && !self.generations.contains(&a.generation) {
                added.push((a.generation, a.best_chromosome, b.best_chromosome));
            }
        }
        if !added.is_empty() {
            self.regrow(self.len() + added.len());
            for (g, a, b) in added {
                self.generations.push(g);
                self.predators.push(a);
                self.prey.push(b);
            }
        }
        self.len()
    }

    /// Regrows the row-major matrix to `n` champions, keeping the computed cells.
    fn regrow(&mut self, n: usize) {
        let old = self.len();
        let mut rates = vec![None; n * n];
        for i in 0..old {
            for j in 0..old {
                rates[i * n + j] = self.rates[i * old + j];
            }
        }
        self.rates = rates;
    }

    /// The next cell to compute: the next champion's row, then its column.
    fn next_cell(&self) -> Option<(usize, usize)> {
        let (n, k) = (self.len(), self.done);
        if k >= n {
            return None;
        }
        (0..=k)
            .map(|j| (k, j))
            .chain((0..k).map(|i| (i, k)))
            .find(|&(i, j)| self.rates[i * n + j].is_none())
    }

    /// Computes the next cell; false when every cell is computed.
    pub fn compute_cell(&mut self) -> bool {
        let Some((i, j)) = self.next_cell() else {
            return false;
        };
        let mut out = [Evaluation::default()];
        Ciao::row(
            &self.model,
            &self.predators[i],
            &self.prey[j..=j],
            &self.starts,
            &mut self.evaluator,
            &mut out,
        );
        let n = self.len();
        self.rates[i * n + j] = Some(out[0].capture_rate());
        while self.done_row() {
            self.done += 1;
        }
        true
    }

    /// Whether the row and column of champion `done` are all computed.
    fn done_row(&self) -> bool {
        let (n, k) = (self.len(), self.done);
        k < n
            && (0..=k).all(|j| self.rates[k * n + j].is_some())
            && (0..k).all(|i| self.rates[i * n + k].is_some())
    }

    /// Champions per side so far.
    pub fn len(&self) -> usize {
        self.generations.len()
    }

    pub fn is_empty(&self) -> bool {
        self.generations.is_empty()
    }

    /// The size of the square computed so far (the matrix to draw).
    pub fn computed(&self) -> usize {
        self.done
    }

    /// Whether every champion's row and column are computed.
    pub fn is_complete(&self) -> bool {
        self.done == self.len()
    }

    /// The champions' generations, ascending.
    pub fn generations(&self) -> &[u32] {
        &self.generations
    }

    /// The capture rate of predator champion `i` against prey champion `j`, if computed.
    pub fn capture_rate(&self, i: usize, j: usize) -> Option<f64> {
        let n = self.len();
        if i < n && j < n {
            self.rates[i * n + j]
        } else {
            None
        }
    }

    /// The predator champion of row `i`.
    pub fn predator(&self, i: usize) -> Option<Chromosome> {
        self.predators.get(i).copied()
    }

    /// The prey champion of column `j`.
    pub fn prey(&self, j: usize) -> Option<Chromosome> {
        self.prey.get(j).copied()
    }

    /// The computed square as the page shows it: the champions' generations, its
    /// capture rates and their means below, on and above the diagonal.
    pub fn view(&self) -> CiaoView {
        let square = self.square();
        let summary = square.triangles();
        CiaoView { square, summary }
    }

    /// The computed square as a [`Ciao`].
    pub fn square(&self) -> Ciao {
        let (n, k) = (self.len(), self.done);
        let mut capture_rates = Vec::with_capacity(k * k);
        for i in 0..k {
            for j in 0..k {
                capture_rates.push(self.rates[i * n + j].unwrap_or(0.0));
            }
        }
        Ciao {
            generations: self.generations[..k].to_vec(),
            capture_rates,
        }
    }
}

/// The computed square of a growing CIAO matrix and its summary, as one plain object.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CiaoView {
    /// The square computed so far: `square.generations` has its size.
    pub square: Ciao,
    pub summary: CiaoSummary,
}

/// The CIAO matrix's mean capture rate in its three parts ([`Ciao::triangles`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CiaoSummary {
    /// Predator champion of a later generation than the prey champion (below the
    /// diagonal).
    pub later_predators: f64,
    /// Champions of the same generation.
    pub diagonal: f64,
    /// Prey champion of a later generation than the predator champion.
    pub later_prey: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn master_and_triangles_read_the_matrix() {
        let c = Ciao {
            generations: vec![0, 10],
            capture_rates: vec![0.5, 0.1, 0.9, 0.3],
        };
        assert_eq!(c.capture_rate(1, 0), 0.9);
        let m = c.master();
        assert!((m.predator[0] - 0.3).abs() < 1e-12 && (m.predator[1] - 0.6).abs() < 1e-12);
        assert!((m.prey[0] - 0.3).abs() < 1e-12 && (m.prey[1] - 0.8).abs() < 1e-12);
        let t = c.triangles();
        assert_eq!((t.later_predators, t.later_prey), (0.9, 0.1));
        assert!((t.diagonal - 0.4).abs() < 1e-12);
    }

    /// Grown cell by cell while champions come in twos, the matrix is the one computed
    /// at once from the records; the square computed so far only ever grows.
    #[test]
    fn a_matrix_grown_cell_by_cell_is_the_one_computed_at_once() {
        use crate::cga::coevolution::Setup;
        use crate::cga::experiment::Experiment;
        use crate::cga::side::Role;
        let config = crate::Config {
            population: 8,
            generations: 6,
            starts_per_generation: 2,
            steps: 30,
            fixed_positions: 4,
            fixed_interval: 2,
            trials: 1,
            ..crate::Config::default()
        };
        let mut exp = Experiment::with_setup(config.clone(), 5, Setup::Coevolution).unwrap();
        let trial = exp.current().unwrap();
        let model = Model::new(&config);
        let mut grid = GrowingCiao::new(model.clone(), trial.fixed_starts().to_vec());
        assert!(!grid.compute_cell() && grid.is_complete() && grid.is_empty());
        let mut last_square = 0;
        while let Some(t) = exp.current() {
            let (p, q) = (
                t.history_of(Role::Predator).unwrap(),
                t.history_of(Role::Prey).unwrap(),
            );
            grid.sync(p, q);
            // One cell per generation, so the matrix is seen half grown.
            grid.compute_cell();
            assert!(grid.computed() >= last_square);
            last_square = grid.computed();
            exp.step_generation();
        }
        let t = &exp.finished()[0];
        let starts = crate::cga::trial::fixed_starts(&config, exp.seed());
        assert_eq!(
            grid.sync(&t.history, &t.prey_history),
            4,
            "generations 0, 2, 4, 6"
        );
        assert!(!grid.is_complete());
        while grid.compute_cell() {}
        let whole = Ciao::of_records(&model, &t.history, &t.prey_history, &starts);
        assert_eq!(grid.square(), whole);
        let view = grid.view();
        assert_eq!((&view.square, view.summary), (&whole, whole.triangles()));
        assert_eq!(grid.capture_rate(3, 1), Some(whole.capture_rate(3, 1)));
        assert_eq!(grid.capture_rate(4, 0), None);
        assert_eq!(grid.predator(2), Some(t.history[4].best_chromosome));
        assert_eq!(grid.prey(9), None);
    }
}
