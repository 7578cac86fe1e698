//! Evaluating individuals: every individual runs one episode from each start, and its
//! fitness is the mean of the episode scores (docs/model.md sections 7 and 8, the
//! paper's "evaluated by the average distance that they approached the prey").
//!
//! [`evaluate`] runs one controller plainly. An [`Evaluator`] evaluates a whole
//! population start by start, with remembered episodes ([`EpisodeMemo`]) and, natively,
//! on all cores; both give the same bits, because the outcomes are summed in start order.
//! A trial and a [`BatchEvaluator`](crate::cga::batch::BatchEvaluator) both evaluate
//! through `Evaluators`, the one place that says which memo serves which starts.
//!
//! Either side can be evaluated ([`Side`], docs/model.md section 10): predators against
//! a prey, or prey against a predator, each scored for its own side.

use crate::cga::chromosome::Chromosome;
use crate::cga::memo::EpisodeMemo;
use crate::cga::side::Side;
use crate::world::episode::{EpisodeOutcome, Model, Start};
use serde::{Deserialize, Serialize};

/// One individual's results over a set of starts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// The mean episode score: the individual's fitness.
    pub fitness: f64,
    /// Episodes that ended in a capture.
    pub captures: u32,
    /// The sum of the capture steps over those episodes.
    pub capture_steps: u64,
    /// Episodes run.
    pub episodes: u32,
}

impl Evaluation {
    /// Sums episode outcomes in order (the order fixes the floating-point sum).
    pub fn of(outcomes: impl IntoIterator<Item = EpisodeOutcome>) -> Evaluation {
        let mut e = Evaluation::default();
        let mut total = 0.0;
        for o in outcomes {
            total += o.score;
            e.episodes += 1;
            if let Some(t) = o.captured_at {
                e.captures += 1;
                e.capture_steps += u64::from(t);
            }
        }
        if e.episodes > 0 {
            e.fitness = total / f64::from(e.episodes);
        }
        e
    }

    pub fn capture_rate(&self) -> f64 {
        if self.episodes == 0 {
            0.0
        } else {
            f64::from(self.captures) / f64::from(self.episodes)
        }
    }

    /// The mean step of capture, over capturing episodes only.
    pub fn mean_steps_to_capture(&self) -> Option<f64> {
        (self.captures > 0).then(|| self.capture_steps as f64 / f64::from(self.captures))
    }

    /// The evaluation as the page reports it.
    pub fn score(&self) -> Score {
        Score {
            fitness: self.fitness,
            captures: self.captures,
            episodes: self.episodes,
            capture_rate: self.capture_rate(),
            mean_steps_to_capture: self.mean_steps_to_capture(),
        }
    }
}

/// An evaluation as a person reads it: the fitness, captures of episodes, the capture
/// rate (0..1) and the mean capture step (`None` without captures).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Score {
    pub fitness: f64,
    pub captures: u32,
    pub episodes: u32,
    pub capture_rate: f64,
    pub mean_steps_to_capture: Option<f64>,
}

/// Runs `controller` from every start, against the rule prey.
pub fn evaluate(model: &Model, controller: &Chromosome, starts: &[Start]) -> Evaluation {
    evaluate_as(model, &Side::default(), controller, starts)
}

/// Runs `individual` on `side` from every start, scored for that side.
pub fn evaluate_as(
    model: &Model,
    side: &Side,
    individual: &Chromosome,
    starts: &[Start],
) -> Evaluation {
    Evaluation::of(starts.iter().map(|s| side.run(model, individual, s).0))
}

/// Evaluates a population start by start, remembering episodes ([`EpisodeMemo`]); its
/// buffers are kept and reused, so evaluating allocates nothing once they have grown.
#[derive(Clone, Debug, Default)]
pub struct Evaluator {
    memos: Vec<EpisodeMemo>,
    /// Outcomes, one row per start.
    outcomes: Vec<EpisodeOutcome>,
    /// Stay on the calling thread even where the `parallel` feature is on.
    single_threaded: bool,
}

impl Evaluator {
    /// An evaluator that never uses other cores (for benchmarks of one core).
    pub fn single_threaded() -> Self {
        Evaluator {
            single_threaded: true,
            ..Evaluator::default()
        }
    }

    /// Forgets remembered episodes: the next evaluation is from new start positions.
    pub fn forget(&mut self, starts: usize) {
        self.memos
            .resize_with(starts.max(self.memos.len()), EpisodeMemo::default);
        self.memos.iter_mut().for_each(EpisodeMemo::clear);
    }

    /// Episodes answered from memory instead of run, over this evaluator's life (see
    /// [`EpisodeMemo::hits`]).
    pub fn memo_hits(&self) -> u64 {
        self.memos.iter().map(EpisodeMemo::hits).sum()
    }

    /// Evaluates `population` on `starts` into `out` (same length). Calls with the same
    /// starts may share remembered episodes; call [`Evaluator::forget`] before other
    /// starts. Natively (feature `parallel`) the starts run on all cores; each
    /// individual's outcomes are then summed in start order, as [`evaluate`] does, so
    /// the result is the same bit for bit.
    pub fn evaluate(
        &mut self,
        model: &Model,
        population: &[Chromosome],
        starts: &[Start],
        out: &mut [Evaluation],
    ) {
        self.evaluate_as(model, &Side::default(), population, starts, out);
    }

    /// [`Evaluator::evaluate`] for a population on `side` (scored for that side, as
    /// [`evaluate_as`] does). Calls that share remembered episodes must share the side
    /// as well as the starts: call [`Evaluator::forget`] before another opponent.
    pub fn evaluate_as(
        &mut self,
        model: &Model,
        side: &Side,
        population: &[Chromosome],
        starts: &[Start],
        out: &mut [Evaluation],
    ) {
        let n = population.len();
        if self.memos.len() < starts.len() {
            self.memos.resize_with(starts.len(), EpisodeMemo::default);
        }
        self.outcomes.clear();
        self.outcomes
            .resize(n * starts.len(), EpisodeOutcome::default());
        let run_start =
            |(row, (memo, start)): (&mut [EpisodeOutcome], (&mut EpisodeMemo, &Start))| {
                for (o, c) in row.iter_mut().zip(population) {
                    *o = memo.run_as(model, side, c, start);
                }
            };
        #[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
        if !self.single_threaded {
            use rayon::prelude::*;
            self.outcomes
                .par_chunks_mut(n.max(1))
                .zip(self.memos.par_iter_mut().zip(starts.par_iter()))
                .for_each(run_start);
        }
        if cfg!(not(all(feature = "parallel", not(target_arch = "wasm32")))) || self.single_threaded
        {
            self.outcomes
                .chunks_mut(n.max(1))
                .zip(self.memos.iter_mut().zip(starts.iter()))
                .for_each(run_start);
        }
        let outcomes = &self.outcomes;
        for (i, e) in out.iter_mut().enumerate() {
            *e = Evaluation::of((0..starts.len()).map(|j| outcomes[j * n + i]));
        }
    }
}

/// The evaluators of a generation's evaluations: for each side's population (a
/// co-evolution has two), one for its own starts and one for the trial's fixed
/// positions. Each remembers the starts and the opponent its memo was built on and
/// forgets only when they change: so episodes from a generation's own starts are
/// shared across its parts, and those from the fixed positions, which never change in a
/// trial, across generations while the opponent stays. What they remember changes the
/// speed, never a result.
#[derive(Clone, Debug, Default)]
pub(crate) struct Evaluators {
    /// Indexed by [`Role::index`](crate::cga::side::Role), then `usize::from(fixed)`.
    memos: [[MemoOfStarts; 2]; 2],
    out: Vec<Evaluation>,
}

/// An evaluator and the starts and side its memo is for.
#[derive(Clone, Debug, Default)]
struct MemoOfStarts {
    starts: Vec<Start>,
    side: Option<Side>,
    evaluator: Evaluator,
}

impl Evaluators {
    /// Evaluates `individuals` on `side` from `starts`, the fixed positions or a
    /// generation's own starts (`fixed`), one result per individual.
    pub(crate) fn evaluate(
        &mut self,
        model: &Model,
        side: &Side,
        fixed: bool,
        individuals: &[Chromosome],
        starts: &[Start],
    ) -> &[Evaluation] {
        let memo = &mut self.memos[side.role().index()][usize::from(fixed)];
        if memo.starts != starts || memo.side.as_ref() != Some(side) {
            memo.starts.clear();
            memo.starts.extend_from_slice(starts);
            memo.side = Some(*side);
            memo.evaluator.forget(starts.len());
        }
        self.out.clear();
        self.out.resize(individuals.len(), Evaluation::default());
        memo.evaluator
            .evaluate_as(model, side, individuals, starts, &mut self.out);
        &self.out
    }
}
