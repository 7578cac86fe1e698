//! One trial's world for watching a chromosome: its model and fixed start positions, in
//! which any predator (evolved or edited by hand) is replayed from a fixed or a random
//! start, evaluated, and counted state by state, against the rule prey or an evolved one.
//!
//! A trial's fixed positions are the first draws of its seed's generator (see
//! [`crate::cga::trial::fixed_starts`]), so a world can be rebuilt from a configuration
//! and a seed alone: an exported run file or a shared link finds the same starts again.

use super::{RunView, RunViewError};
use crate::cga::chromosome::Chromosome;
use crate::cga::ciao::GrowingCiao;
use crate::cga::coevolution::Setup;
use crate::cga::evaluation::{evaluate_as, Score};
use crate::cga::random::trial_rng;
use crate::cga::side::{Role, Side};
use crate::cga::trial::fixed_starts;
use crate::config::Config;
use crate::world::episode::replay::{state_visits, Recording};
use crate::world::episode::{
    fixed_start, fixed_to_evaluate, FixedStartError, Model, PreyController, Start,
};

/// A trial's model and fixed start positions.
#[derive(Clone, Debug)]
pub struct TrialWorld {
    model: Model,
    fixed: Vec<Start>,
}

impl TrialWorld {
    /// The world of the trial of `config` with `seed`; `fixed` when the caller already
    /// has the trial's fixed starts, else they are drawn again from the seed.
    pub fn new(config: &Config, seed: u64, fixed: Option<&[Start]>) -> TrialWorld {
        let fixed = fixed.map_or_else(|| fixed_starts(config, seed), <[Start]>::to_vec);
        let model = Model::new(config);
        TrialWorld { model, fixed }
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The trial's fixed start positions.
    pub fn fixed_starts(&self) -> &[Start] {
        &self.fixed
    }

    /// Fixed start `k` (1-based).
    pub fn fixed_start(&self, k: usize) -> Result<&Start, FixedStartError> {
        fixed_start(&self.fixed, k)
    }

    /// A random start, drawn from its own generator seeded with `draw` (so the same
    /// number gives the same start again).
    pub fn random_start(&self, draw: u32) -> Start {
        self.model.draw_start(&mut trial_rng(u64::from(draw)))
    }

    /// The episode of `predator` against `prey` from `start`, step by step.
    pub fn record(&self, predator: &Chromosome, prey: PreyController, start: &Start) -> Recording {
        Recording::new(&self.model, predator, prey, start)
    }

    /// `predator`'s fitness and captures against `prey` over the fixed start positions.
    pub fn evaluate(
        &self,
        predator: &Chromosome,
        prey: PreyController,
    ) -> Result<Score, FixedStartError> {
        let fixed = fixed_to_evaluate(&self.fixed)?;
        let side = Side::Predator { against: prey };
        Ok(evaluate_as(&self.model, &side, predator, fixed).score())
    }

    /// How often `predator` (`of_prey` false) or the prey it faces (true) is in each of
    /// the 64 states over all fixed starts, counting the states acted in.
    pub fn fixed_visits(
        &self,
        predator: &Chromosome,
        prey: PreyController,
        of_prey: bool,
    ) -> [u32; 64] {
        state_visits(&self.model, predator, prey, &self.fixed, of_prey)
    }
}

impl RunView {
    /// The world of `trial` (0-based), with the fixed starts of the trial in progress
    /// when it is the one asked for.
    pub fn world(&self, trial: u32) -> Result<TrialWorld, RunViewError> {
        let (fixed, seed) = (self.trial_starts(trial)?, self.trial_seed(trial));
        Ok(TrialWorld::new(self.config(), seed, fixed))
    }

    /// The CIAO matrix of `trial` (0-based) of a co-evolution, on its fixed starts,
    /// nothing computed yet (docs/model.md section 10).
    pub fn ciao(&self, trial: u32) -> Result<GrowingCiao, RunViewError> {
        if self.setup() != Setup::Coevolution {
            return Err(RunViewError::NotCoevolution);
        }
        let world = self.world(trial)?;
        Ok(GrowingCiao::new(world.model, world.fixed))
    }

    /// Takes into `grid` the champions `trial` (0-based) has recorded since; returns
    /// how many there are now.
    pub fn sync_ciao(&self, grid: &mut GrowingCiao, trial: u32) -> usize {
        let k = trial as usize;
        let (p, q) = (
            self.histories_of(Role::Predator),
            self.histories_of(Role::Prey),
        );
        if let (Some(p), Some(q)) = (p.get(k), q.get(k)) {
            grid.sync(p, q);
        }
        grid.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cga::experiment::Experiment;

    fn small() -> Config {
        Config {
            population: 8,
            generations: 2,
            starts_per_generation: 2,
            steps: 30,
            fixed_positions: 4,
            trials: 2,
            ..Config::default()
        }
    }

    #[test]
    fn a_trials_world_is_found_again_from_its_seed_alone() {
        let run = RunView::live(Experiment::new(small(), 5).unwrap());
        let live = run.world(0).unwrap();
        let again = TrialWorld::new(&small(), run.trial_seed(0), None);
        assert_eq!(live.fixed_starts(), again.fixed_starts());
        assert_eq!(live.fixed_starts().len(), 4);
        assert_ne!(run.world(1).unwrap().fixed_starts(), live.fixed_starts());
        assert!(matches!(run.world(2), Err(RunViewError::NoTrial { .. })));
        assert!(live.fixed_start(0).is_err() && live.fixed_start(5).is_err());
        assert_eq!(live.fixed_start(1).unwrap(), &live.fixed_starts()[0]);
        assert_eq!(live.random_start(9), again.random_start(9));
        assert_ne!(live.random_start(9), live.random_start(10));
    }

    #[test]
    fn a_predator_is_replayed_evaluated_and_counted_against_either_prey() {
        let world = TrialWorld::new(&small(), 3, None);
        let forwards = Chromosome::uniform(0);
        let evolved = PreyController::Evolved(Chromosome::uniform(1));
        for prey in [PreyController::Rule, evolved] {
            let score = world.evaluate(&forwards, prey).unwrap();
            assert_eq!(score.episodes, 4);
            let visits = world.fixed_visits(&forwards, prey, false);
            let steps: u32 = world
                .fixed_starts()
                .iter()
                .map(|s| world.record(&forwards, prey, s).frames() - 1)
                .sum();
            assert_eq!(visits.iter().sum::<u32>(), steps, "one visit a step taken");
        }
        let empty = TrialWorld::new(
            &Config {
                fixed_positions: 0,
                ..small()
            },
            3,
            None,
        );
        assert!(empty.evaluate(&forwards, PreyController::Rule).is_err());
    }

    #[test]
    fn only_a_coevolution_grows_a_ciao_matrix_of_its_recorded_champions() {
        let paper = RunView::live(Experiment::new(small(), 5).unwrap());
        assert_eq!(paper.ciao(0).err(), Some(RunViewError::NotCoevolution));
        let config = Config {
            fixed_interval: 1,
            ..small()
        };
        let exp = Experiment::with_setup(config, 5, Setup::Coevolution).unwrap();
        let mut run = RunView::live(exp);
        let mut grid = run.ciao(0).unwrap();
        assert_eq!(run.sync_ciao(&mut grid, 0), 0);
        run.experiment_mut().unwrap().step_generation();
        assert_eq!(run.sync_ciao(&mut grid, 0), 1, "generation 0's champions");
        assert_eq!(
            run.sync_ciao(&mut grid, 1),
            1,
            "no trial 2 yet: nothing taken"
        );
        assert!(run.ciao(2).is_err());
    }
}
