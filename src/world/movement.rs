//! The eight movements of the paper's Table 1, applied to a pose.
//!
//! A movement is measured on the real robots as a distance along the initial heading,
//! a perpendicular distance and a change of heading (paper section 3). Here each one is
//! prepared once into a unit turn vector, so a step is a few multiplications.

use crate::config::Movement;
use crate::world::arena::Arena;
use crate::world::geometry::{Pose, Vec2};

/// The predator's movement names by 3-bit code (Table 1, right column).
pub const PREDATOR_ACTIONS: [&str; 8] = [
    "Forwards",
    "Backwards",
    "Right-Forward",
    "Left-Forward",
    "Rotate-Right",
    "Rotate-Left",
    "Backup-Right",
    "Backup-Left",
];

/// The prey's code for Wait.
pub const WAIT: u8 = 1;

/// The prey's movement names by 3-bit code (Table 1, left column): the predator's,
/// but Wait where the predator has Backwards.
pub const PREY_ACTIONS: [&str; 8] = {
    let mut names = PREDATOR_ACTIONS;
    names[WAIT as usize] = "Wait";
    names
};

/// A [`Movement`] prepared for stepping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Move {
    pub forward: f64,
    pub left: f64,
    /// Unit vector of the heading change.
    pub turn: Vec2,
    /// No displacement and no turn (the prey's Wait): the move leaves the pose as it is.
    pub still: bool,
}

impl Move {
    pub fn new(m: &Movement) -> Self {
        let turn = Vec2::from_degrees(m.turn);
        Move {
            forward: m.forward,
            left: m.left,
            turn,
            still: m.forward == 0.0 && m.left == 0.0 && turn == Vec2::new(1.0, 0.0),
        }
    }

    /// The pose after this move, without the movement check.
    #[inline]
    pub fn apply(&self, p: &Pose) -> Pose {
        let h = p.heading;
        Pose {
            position: p.position + h.scale(self.forward) + h.left().scale(self.left),
            heading: h.rotate(self.turn),
        }
    }

    /// The pose after this move, or the pose unchanged when the movement check fails.
    #[inline]
    pub fn apply_checked(&self, p: &Pose, arena: &Arena, radius: f64) -> Pose {
        // A still move gives the pose back bit for bit, so it is not computed: each
        // coordinate gains a product with zero (±0, which leaves a positive centre
        // coordinate as it is), and a heading rotated by (1, 0) keeps its bits unless
        // a component is ±0, which the full computation handles.
        if self.still && p.heading.x != 0.0 && p.heading.y != 0.0 {
            return *p;
        }
        let next = self.apply(p);
        if arena.contains(next.position, radius) {
            next
        } else {
            *p
        }
    }
}

/// A robot's eight prepared moves, indexed by code.
pub fn prepare(table: &[Movement; 8]) -> [Move; 8] {
    std::array::from_fn(|i| Move::new(&table[i]))
}
