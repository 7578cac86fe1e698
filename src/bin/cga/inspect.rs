//! `cga evaluate` and `cga replay`: look at one controller instead of evolving many.
//!
//! `evaluate` runs a chromosome from a set of starts and prints one CSV line per
//! start plus a summary (as `#` comment lines, so the output still loads as CSV);
//! `replay` prints one episode step by step, in the paper's own vocabulary: the
//! situation names of Table 2 and the movement names of Table 1, and with `--svg` also
//! draws the arena at its end as the page does. Either faces the rule prey of section
//! 5 or an evolved one (docs/model.md section 10).

use crate::error::CliError;
use predator_cga::cga::evaluation::evaluate_as;
use predator_cga::cga::side::Side;
use predator_cga::formats::trace::{trace_header, trace_line};
use predator_cga::scene::arena::{scene, Options};
use predator_cga::scene::svg::to_svg;
use predator_cga::world::episode::replay::{Recording, Steps};
use predator_cga::world::episode::{run_match, PreyController};
use predator_cga::{Chromosome, Model, Start};
use std::io::Write;
use std::path::Path;

/// Runs `controller` against `prey` from every start; writes
/// `start,captured,steps,score` lines and the summary (fitness, capture rate, mean
/// steps to capture; against an evolved prey also the prey's fitness and escape rate).
pub fn evaluate_starts(
    out: &mut impl Write,
    model: &Model,
    controller: &Chromosome,
    prey: PreyController,
    starts: &[Start],
) -> Result<(), CliError> {
    writeln!(out, "start,captured,steps,score").map_err(CliError::stdout)?;
    for (i, s) in starts.iter().enumerate() {
        let o = run_match(model, controller, prey, s).0;
        let steps = o.captured_at.unwrap_or(model.steps);
        writeln!(out, "{i},{},{steps},{}", o.captured_at.is_some(), o.score)
            .map_err(CliError::stdout)?;
    }
    // The core's own aggregation, so these numbers match what the CGA would see.
    let e = evaluate_as(model, &Side::Predator { against: prey }, controller, starts);
    let steps = e
        .mean_steps_to_capture()
        .map_or_else(|| "none (no capture)".to_string(), |s| format!("{s:.2}"));
    writeln!(
        out,
        "# fitness {:.3}\n# capture rate {:.1}% ({} of {})\n# mean steps to capture {steps}",
        e.fitness,
        100.0 * e.capture_rate(),
        e.captures,
        e.episodes
    )
    .map_err(CliError::stdout)?;
    if let PreyController::Evolved(program) = prey {
        let p = evaluate_as(
            model,
            &Side::Prey {
                against: *controller,
            },
            &program,
            starts,
        );
        writeln!(
            out,
            "# prey fitness {:.3}\n# prey escape rate {:.1}% ({} of {})",
            p.fitness,
            100.0 * (1.0 - p.capture_rate()),
            p.episodes - p.captures,
            p.episodes
        )
        .map_err(CliError::stdout)?;
    }
    Ok(())
}

/// Prints the episode against `prey` from `start` one step per line. Each line pairs
/// what the predator sensed at the start of the step (its situations, state and the
/// action they chose) with both poses after the step's move; against an evolved prey
/// it ends with the prey state its action came from.
pub fn replay(
    out: &mut impl Write,
    model: &Model,
    controller: &Chromosome,
    prey: PreyController,
    start: &Start,
) -> Result<(), CliError> {
    writeln!(out, "{}", trace_header(prey)).map_err(CliError::stdout)?;
    for r in Steps::new(model, controller, prey, start) {
        writeln!(out, "{}", trace_line(&r, prey)).map_err(CliError::stdout)?;
    }
    Ok(())
}

/// Writes the arena at the end of the episode against `prey` from `start` to `path`
/// as SVG: the page's view of its last frame, with both trails and both robots' sensors.
pub fn replay_svg(
    path: &Path,
    model: &Model,
    controller: &Chromosome,
    prey: PreyController,
    start: &Start,
) -> Result<(), CliError> {
    let recording = Recording::new(model, controller, prey, start);
    let last = recording.frames() - 1;
    let svg = to_svg(&scene(model, &recording, last, &Options::default()));
    std::fs::write(path, svg).map_err(|e| CliError::write(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;
    use predator_cga::world::episode::trace_episode;
    use predator_cga::Config;

    #[test]
    fn replay_matches_the_trace() {
        let model = Model::new(&Config::default());
        let c = Chromosome::uniform(0);
        let start = Start::from_degrees([50.0, 50.0, 45.0, 250.0, 250.0, 0.0]);
        let mut out = Vec::new();
        replay(&mut out, &model, &c, PreyController::Rule, &start).unwrap();
        let text = String::from_utf8(out).unwrap();
        let trace = trace_episode(&model, &c, &start);
        assert_eq!(text.lines().count(), trace.len() + 1);
        let last = text.lines().last().unwrap();
        assert!(last.ends_with(&format!(
            ",{},{}",
            trace.last().unwrap().distance,
            trace.last().unwrap().captured
        )));
    }
}
