//! Remembered episodes: the evaluation shortcut of docs/model.md section 6 ("Shortcuts
//! that cannot change a result").
//!
//! An episode depends on the chromosome only through the blocks of the states it
//! visits: each step's pose pair fixes the state, the state's block fixes the move. So
//! two individuals run the same steps from a start up to the first state in which their
//! blocks differ, and an individual that agrees with an earlier one on every state that
//! earlier episode visited runs it step for step to the same outcome.
//!
//! An [`EpisodeMemo`] keeps the episodes from one start as a tree: a node is where an
//! episode first meets a state (the poses just before that step), with one branch per
//! movement an individual may have in that state; a branch leads to the node of the
//! next new state, or to the episode's outcome. An individual walks down by its own
//! blocks; where a branch is missing it resumes the episode from that node's poses,
//! simulating only the steps after the point where it parts from every earlier
//! individual, and adds what it ran to the tree. In an evolving population many
//! individuals share a long start (evolved generations simulate about a third of their
//! steps, a random one three quarters), and every outcome is exactly what running the
//! whole episode gives, bit for bit.
//!
//! The same holds for an evolving prey (docs/model.md section 10) through its own
//! states: a memo serves one [`Side`], which says whose states the tree branches on.

use crate::cga::chromosome::Chromosome;
#[cfg(target_arch = "x86_64")]
use crate::cga::cpu::Level;
use crate::cga::player::{Player, PredatorPlayer, PreyPlayer};
use crate::cga::side::{for_prey, Side};
use crate::world::episode::{
    EpisodeOutcome, EvolvedPrey, Model, PreyController, RulePrey, Simulation, Snapshot, Start,
};

/// A branch that leads nowhere yet. The root is never a branch's target, so index 0
/// is free to mean none.
const NONE: u16 = 0;
/// A branch whose target is an outcome (`leaves`), not a node.
const LEAF: u16 = 1 << 15;

/// Remembers the episodes already run from one start position, as a tree.
#[derive(Clone, Debug, Default)]
pub struct EpisodeMemo {
    /// The root (the start, node 0) and every point where an episode met a state for the
    /// first time on its path.
    nodes: Vec<Node>,
    /// The outcomes at the ends of the branches, scored for the memo's side.
    leaves: Vec<EpisodeOutcome>,
    /// Episodes answered from memory rather than run, since the memo was made.
    hits: u64,
    /// Steps simulated, since the memo was made.
    steps: u64,
}

#[derive(Clone, Copy, Debug)]
struct Node {
    /// The episode just before the step that acts in `state`.
    at: Snapshot,
    /// The states whose blocks the path to this node fixed (not `state`).
    known: u64,
    state: u8,
    /// By the individual's movement in `state`: the next node, a leaf (`LEAF | i`), or
    /// `NONE`.
    next: [u16; 8],
}

impl EpisodeMemo {
    /// At most about this many nodes are kept (one episode may add up to 64 past it);
    /// when a new episode finds that many, the tree is forgotten and grown again. It
    /// bounds the memory (120 bytes a node, and a leaf of 32 bytes for each of at most
    /// eight branches a node) and keeps the tree to the episodes of the recent
    /// population: one generation of 256 adds about 700 nodes to a start. Every branch
    /// is set once, so the leaves are fewer than eight times the nodes, and both fit
    /// the 15 bits of a branch.
    pub const NODE_CAPACITY: usize = 1024;

    /// Forgets every episode (for a new start position); [`EpisodeMemo::hits`] and
    /// [`EpisodeMemo::steps`] keep counting.
    pub fn clear(&mut self) {
        self.nodes.clear();
        self.leaves.clear();
    }

    /// How many episodes this memo has answered from memory instead of running them,
    /// since it was made: what it saved, for tests and measurements.
    pub fn hits(&self) -> u64 {
        self.hits
    }

    /// How many nodes the tree holds now: the start and every point where a
    /// remembered episode met a state first on its path.
    pub fn nodes(&self) -> usize {
        self.nodes.len()
    }

    /// How many steps this memo has simulated since it was made (episodes resumed
    /// part-way count only the steps run), for tests and measurements.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The outcome of `controller` from `start` against the rule prey, run or
    /// remembered. A memo serves one start until it is cleared.
    #[inline]
    pub fn run(&mut self, model: &Model, controller: &Chromosome, start: &Start) -> EpisodeOutcome {
        self.run_as(model, &Side::default(), controller, start)
    }

    /// The outcome of `individual` on `side` from `start`, scored for that side
    /// ([`Side::run`]), run or remembered. A memo serves one start and one side until
    /// it is cleared.
    #[inline]
    pub fn run_as(
        &mut self,
        model: &Model,
        side: &Side,
        individual: &Chromosome,
        start: &Start,
    ) -> EpisodeOutcome {
        match side {
            // The paper's case first, compiled on its own (see `PreyPolicy`).
            Side::Predator {
                against: PreyController::Rule,
            } => self.run_player(model, PredatorPlayer(RulePrey), individual, start),
            Side::Predator {
                against: PreyController::Evolved(prey),
            } => self.run_player(model, PredatorPlayer(EvolvedPrey(*prey)), individual, start),
            Side::Prey { against } => {
                let o = self.run_player(model, PreyPlayer(*against), individual, start);
                for_prey(model, o)
            }
        }
    }

    /// The episode of `individual` as `player` from `start` (unscored for the prey), by
    /// the copy of the loop that suits the processor ([`crate::cga::cpu`]): the one for
    /// x86-64-v3, or the one inlined here, for any processor.
    #[inline(never)]
    fn run_player<L: Player>(
        &mut self,
        model: &Model,
        player: L,
        individual: &Chromosome,
        start: &Start,
    ) -> EpisodeOutcome {
        #[cfg(target_arch = "x86_64")]
        if crate::cga::cpu::level() == Level::X86_64V3 {
            // SAFETY: `level` is at most what the processor has, so it has every feature
            // the copy is compiled for.
            return unsafe { self.run_player_x86_64_v3(model, player, individual, start) };
        }
        self.grow(model, player, individual, start)
    }

    /// [`EpisodeMemo::grow`] compiled for x86-64-v3 (`cpu::Level::X86_64V3`).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx,avx2,bmi1,bmi2,f16c,fma,lzcnt,movbe")]
    #[inline(never)]
    unsafe fn run_player_x86_64_v3<L: Player>(
        &mut self,
        model: &Model,
        player: L,
        individual: &Chromosome,
        start: &Start,
    ) -> EpisodeOutcome {
        self.grow(model, player, individual, start)
    }

    /// The walk down the tree and the episode's rest where it parts from it: the body of
    /// [`EpisodeMemo::run_player`], inlined into each copy of it with every step.
    #[inline(always)]
    fn grow<L: Player>(
        &mut self,
        model: &Model,
        player: L,
        individual: &Chromosome,
        start: &Start,
    ) -> EpisodeOutcome {
        if self.nodes.len() >= Self::NODE_CAPACITY {
            self.clear();
        }
        if self.nodes.is_empty() {
            let mut sim = Simulation::against(model, start, player.prey_policy());
            if sim.finished(model) {
                return sim.outcome();
            }
            let (state, _) = player.sense(model, &mut sim);
            self.nodes.push(Node {
                at: sim.snapshot(),
                known: 0,
                state: state as u8,
                next: [NONE; 8],
            });
        }
        // Down the tree by the individual's own blocks.
        let mut n = 0;
        let action = loop {
            let node = &self.nodes[n];
            let action = individual.action(usize::from(node.state));
            match node.next[usize::from(action)] {
                NONE => break action,
                b if b & LEAF != 0 => {
                    self.hits += 1;
                    return self.leaves[usize::from(b & !LEAF)];
                }
                b => n = usize::from(b),
            }
        };
        // Where it parts from every earlier individual: resume the episode there.
        let node = self.nodes[n];
        let mut sim = Simulation::resume(model, &node.at, player.prey_policy());
        let mut known = node.known | 1 << node.state;
        // The branch the next node or the outcome hangs from.
        let mut link = (n, action);
        let t0 = sim.t;
        // The poses the step before the last started from (none before the second step):
        // back at them, the episode repeats its last two steps forever.
        let mut earlier = None;
        loop {
            // The node's own state is known, so the first step adds no node.
            let (state, sensed) = player.sense(model, &mut sim);
            if known & (1 << state) == 0 {
                let id = self.nodes.len() as u16;
                self.nodes.push(Node {
                    at: sim.snapshot(),
                    known,
                    state: state as u8,
                    next: [NONE; 8],
                });
                self.nodes[link.0].next[usize::from(link.1)] = id;
                link = (id as usize, individual.action(state));
                known |= 1 << state;
            }
            let before = (sim.predator, sim.prey);
            player.step(model, &mut sim, individual, state, sensed);
            if sim.finished(model)
                || sim.froze(before)
                || (L::CYCLES && earlier.is_some_and(|e| sim.returned_to(&e)))
                || sim.settled(model)
            {
                break;
            }
            if L::CYCLES {
                earlier = Some(before);
            }
        }
        self.steps += u64::from(sim.t - t0);
        let outcome = sim.outcome();
        self.nodes[link.0].next[usize::from(link.1)] = LEAF | self.leaves.len() as u16;
        self.leaves.push(outcome);
        outcome
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_node_is_as_small_as_its_capacity_says() {
        assert!(std::mem::size_of::<Node>() <= 120);
        // Every node and leaf index fits a branch's 15 bits.
        let most = EpisodeMemo::NODE_CAPACITY + 64;
        assert!(8 * most < usize::from(LEAF));
    }
}
