//! An episode as text, one step per line: what `cga replay` prints and the page's
//! replay gives (`Replay.trace_csv`), so the two can be compared step for step.
//!
//! Each line pairs what the predator sensed at the start of the step (its situations,
//! state and the action they chose) with both poses after the step's move; against an
//! evolved prey (docs/model.md section 10) it ends with the prey state its action came
//! from. Numbers are written as Rust prints an `f64` (the shortest text that reads
//! back to the same bits).

use crate::world::episode::{PreyController, StepRecord};
use crate::world::movement::{PREDATOR_ACTIONS, PREY_ACTIONS};
use std::fmt::Write;

/// The header line, without its line break.
pub fn trace_header(prey: PreyController) -> &'static str {
    match prey {
        PreyController::Rule => {
            "t,px,py,ph,obstacle,target,state,action,qx,qy,qh,prey_action,distance,captured"
        }
        PreyController::Evolved(_) => {
            "t,px,py,ph,obstacle,target,state,action,qx,qy,qh,prey_action,distance,captured,prey_state"
        }
    }
}

/// One step's line, without its line break.
pub fn trace_line(r: &StepRecord, prey: PreyController) -> String {
    let mut line = format!(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        r.t,
        r.predator.position.x,
        r.predator.position.y,
        r.predator.heading_degrees(),
        r.percept.obstacle.name(),
        r.percept.target.name(),
        r.percept.state(),
        PREDATOR_ACTIONS[usize::from(r.predator_action)],
        r.prey.position.x,
        r.prey.position.y,
        r.prey.heading_degrees(),
        PREY_ACTIONS[usize::from(r.prey_action)],
        r.distance,
        r.captured
    );
    if let PreyController::Evolved(_) = prey {
        let _ = write!(line, ",{}", r.prey_state);
    }
    line
}

/// The header and every step's line, each ending with a line break.
pub fn trace_csv(records: &[StepRecord], prey: PreyController) -> String {
    let mut out = String::with_capacity(100 * (records.len() + 1));
    out.push_str(trace_header(prey));
    out.push('\n');
    for r in records {
        out.push_str(&trace_line(r, prey));
        out.push('\n');
    }
    out
}
