//! Start positions as text: one start as six comma-separated numbers (`cga replay
//! --start px,py,ph,qx,qy,qh`), or a CSV file of them with that header (`cga evaluate
//! --starts`). Headings are in degrees, the order [`Start::from_degrees`] takes; both
//! robots' centres must lie inside the arena by their radius (docs/model.md sections 1
//! and 6), and their centres be at least `start_min_sep` apart, as a drawn start is
//! (no episode starts as a capture). A file holds at most [`MAX_STARTS`] starts (as many
//! as `fixed_positions` may be) in at most [`MAX_STARTS_BYTES`]. Messages name the
//! field, the robot and, in a file, the 1-based line.

use crate::quote::{number, quoted, shown_within};
use crate::world::episode::{Model, Start};
use std::fmt;

/// The header a starts file must begin with: predator x, y, heading, prey x, y, heading.
pub const STARTS_HEADER: &str = "px,py,ph,qx,qy,qh";
const FIELDS: [&str; 6] = ["px", "py", "ph", "qx", "qy", "qh"];

/// The most starts a starts file may hold: as many as `fixed_positions` (and `cga
/// evaluate --positions`) may be.
pub const MAX_STARTS: usize = 10_000;

/// The most bytes a starts file may have: [`MAX_STARTS`] lines of six numbers of up to
/// 24 characters each, and room to spare. A reader stops there rather than read a
/// larger file (or `/dev/zero`) into memory.
pub const MAX_STARTS_BYTES: u64 = 2 * 1024 * 1024;

/// Which robot a start puts outside the arena.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Robot {
    Predator,
    Prey,
}

/// Why six numbers are not a start.
#[derive(Clone, Debug, PartialEq)]
pub enum StartError {
    /// Not six comma-separated fields.
    Count { found: usize },
    /// A field that is not a finite number.
    NotANumber { field: &'static str, text: String },
    /// A robot's centre outside the arena (x and y must lie within `lo` to `hi`).
    Outside {
        robot: Robot,
        x: f64,
        y: f64,
        lo: f64,
        hi: f64,
    },
    /// The two centres closer than `start_min_sep` (`min`).
    TooClose { distance: f64, min: f64 },
}

impl fmt::Display for StartError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StartError::Count { found } => {
                write!(f, "expected 6 numbers ({STARTS_HEADER}), found {found}")
            }
            StartError::NotANumber { field, text } => {
                write!(
                    f,
                    "{field} is {}, which is not a finite number",
                    quoted(text)
                )
            }
            StartError::Outside {
                robot,
                x,
                y,
                lo,
                hi,
            } => {
                let who = match robot {
                    Robot::Predator => "the predator's",
                    Robot::Prey => "the prey's",
                };
                write!(
                    f,
                    "{who} centre ({}, {}) is outside the arena (x and y must be within {lo} to {hi})",
                    number(*x),
                    number(*y)
                )
            }
            StartError::TooClose { distance, min } => write!(
                f,
                "the centres are {} apart, closer than start_min_sep = {} (no episode may \
                 start as a capture)",
                number(*distance),
                number(*min)
            ),
        }
    }
}

impl std::error::Error for StartError {}

/// Why a starts file was refused; `file` is the name it is reported under.
#[derive(Clone, Debug, PartialEq)]
pub struct StartsFileError {
    pub file: String,
    pub problem: StartsFileProblem,
}

/// What is wrong with a starts file.
#[derive(Clone, Debug, PartialEq)]
pub enum StartsFileProblem {
    /// The first line is not [`STARTS_HEADER`].
    Header { found: String },
    /// A line (1-based) that is not a start.
    Line { line: usize, error: StartError },
    /// Nothing after the header.
    Empty,
    /// More than [`MAX_STARTS`] starts (the first line past them is named).
    TooMany { line: usize },
    /// More than [`MAX_STARTS_BYTES`] bytes.
    TooBig,
}

impl fmt::Display for StartsFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let file = shown_within(&self.file, 200);
        match &self.problem {
            StartsFileProblem::Header { found } => write!(
                f,
                "{file} line 1: the header must be exactly {STARTS_HEADER}, found {}",
                quoted(found)
            ),
            StartsFileProblem::Line { line, error } => write!(f, "{file} line {line}: {error}"),
            StartsFileProblem::Empty => {
                write!(f, "{file} holds no start positions after its header")
            }
            StartsFileProblem::TooMany { line } => write!(
                f,
                "{file} line {line}: more than {MAX_STARTS} start positions, the most a starts file may hold"
            ),
            StartsFileProblem::TooBig => write!(
                f,
                "{file} is larger than {MAX_STARTS_BYTES} bytes, the most a starts file of \
                 {MAX_STARTS} start positions needs"
            ),
        }
    }
}

impl std::error::Error for StartsFileError {}

/// Reads `px,py,ph,qx,qy,qh` into a start that is legal in `model`'s arena.
pub fn parse_start(model: &Model, text: &str) -> Result<Start, StartError> {
    let fields: Vec<&str> = text.split(',').collect();
    if fields.len() != 6 {
        return Err(StartError::Count {
            found: fields.len(),
        });
    }
    let mut v = [0.0; 6];
    for ((slot, text), field) in v.iter_mut().zip(&fields).zip(FIELDS) {
        let text = text.trim();
        *slot = text
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| StartError::NotANumber {
                field,
                text: text.to_string(),
            })?;
    }
    let start = Start::from_degrees(v);
    if model.start_is_legal(&start) {
        let distance = start.predator.position.distance(start.prey.position);
        if distance < model.start_min_sep {
            return Err(StartError::TooClose {
                distance,
                min: model.start_min_sep,
            });
        }
        return Ok(start);
    }
    let (lo, hi) = (model.radius, model.arena.size - model.radius);
    let (robot, x, y) = if model.arena.contains(start.predator.position, model.radius) {
        (Robot::Prey, v[3], v[4])
    } else {
        (Robot::Predator, v[0], v[1])
    };
    Err(StartError::Outside {
        robot,
        x,
        y,
        lo,
        hi,
    })
}

/// Reads a starts file's text: the header [`STARTS_HEADER`] (a byte-order mark before
/// it is ignored), then one start per line; blank lines are skipped.
pub fn parse_starts(model: &Model, text: &str, file: &str) -> Result<Vec<Start>, StartsFileError> {
    let refuse = |problem| StartsFileError {
        file: file.to_string(),
        problem,
    };
    if text.len() as u64 > MAX_STARTS_BYTES {
        return Err(refuse(StartsFileProblem::TooBig));
    }
    let mut lines = text.lines().enumerate();
    let header = lines
        .next()
        .map(|(_, l)| l.trim_start_matches('\u{feff}').trim())
        .unwrap_or("");
    if header != STARTS_HEADER {
        return Err(refuse(StartsFileProblem::Header {
            found: header.to_string(),
        }));
    }
    let mut starts = Vec::new();
    for (i, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        if starts.len() == MAX_STARTS {
            return Err(refuse(StartsFileProblem::TooMany { line: i + 1 }));
        }
        let start = parse_start(model, line)
            .map_err(|error| refuse(StartsFileProblem::Line { line: i + 1, error }))?;
        starts.push(start);
    }
    if starts.is_empty() {
        return Err(refuse(StartsFileProblem::Empty));
    }
    Ok(starts)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;

    fn model() -> Model {
        Model::new(&Config::default())
    }

    fn message(text: &str) -> String {
        parse_starts(&model(), text, "f").unwrap_err().to_string()
    }

    #[test]
    fn starts_parse_and_report_lines() {
        let ok = parse_starts(&model(), "px,py,ph,qx,qy,qh\n10,20,90,200,200,0\n\n", "f").unwrap();
        assert_eq!(ok.len(), 1);
        assert_eq!(ok[0].to_degrees()[0], 10.0);

        let e = message("x,y\n1,2");
        assert!(e.contains("line 1") && e.contains("header"), "{e}");
        let e = message("px,py,ph,qx,qy,qh\n10,20,90,200,200,0\n1,2,3\n");
        assert!(e.contains("f line 3") && e.contains("found 3"), "{e}");
        let e = message("px,py,ph,qx,qy,qh\n10,20,90,abc,200,0\n");
        assert!(e.contains("qx is 'abc'"), "{e}");
        let e = message("px,py,ph,qx,qy,qh\n10,20,90,200,NaN,0\n");
        assert!(e.contains("qy"), "{e}");
        let e = message("px,py,ph,qx,qy,qh\n2,20,90,200,200,0\n");
        assert!(e.contains("predator's centre"), "{e}");
        let e = message("px,py,ph,qx,qy,qh\n");
        assert!(e.contains("no start positions"), "{e}");
        let e = message("");
        assert!(e.contains("header"), "{e}");
        let e = message("\u{feff}px,py,ph,qx,qy,qh\n10,20,90,200,299,0\n");
        assert!(e.contains("line 2: the prey's centre"), "{e}");
        let e = message("px,py,ph,qx,qy,qh\n10,20,90,200,200,0\n\n100,100,0,100,100,0\n");
        assert!(e.contains("f line 4: the centres are 0 apart"), "{e}");
        let e = message("px,py,ph,qx,qy,qh\n1e308,20,90,200,200,0\n");
        assert!(e.contains("(1e308, 20)") && e.len() < 150, "{e}");
        let row = "50,50,0,250,250,0\n";
        let e = message(&format!(
            "px,py,ph,qx,qy,qh\n{}",
            row.repeat(MAX_STARTS + 1)
        ));
        assert!(e.contains("f line 10002: more than 10000"), "{e}");
        let ok = format!("px,py,ph,qx,qy,qh\n{}", row.repeat(MAX_STARTS));
        assert_eq!(parse_starts(&model(), &ok, "f").unwrap().len(), MAX_STARTS);
        let e = message(&format!("px,py,ph,qx,qy,qh\n{}", "\n".repeat(3 << 20)));
        assert!(e.contains("larger than"), "{e}");
    }

    #[test]
    fn one_start_from_six_numbers() {
        let s = parse_start(&model(), "50, 50, 45, 200, 220, 90").unwrap();
        assert_eq!(s.to_degrees()[5], 90.0);
        let e = parse_start(&model(), "1,2,3").unwrap_err();
        assert_eq!(e, StartError::Count { found: 3 });
    }
}
