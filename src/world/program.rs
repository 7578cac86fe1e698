//! A robot's control program: the movement code (Table 1) for each of its 64 states
//! (paper section 4), the table an episode looks its next movement up in.
//!
//! The CGA's chromosome ([`crate::cga::chromosome`]) is this table read as a string of
//! 192 bits, 3 per state, so a chromosome decodes to a program without a step. The
//! text form is 64 octal digits, digit i = the code for state i, which reads like the
//! paper's Figure 4 (`1 5 7 3 1 4 6 …`).

use serde::{Deserialize, Serialize};
use std::fmt;

/// Movement codes in a program: one per state.
pub const BLOCKS: usize = 64;

/// A control program: the movement code for each of the 64 states.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Program {
    blocks: [u8; BLOCKS],
}

/// Why a text is not a program (a chromosome's text).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ProgramError {
    /// The text has the wrong number of digits.
    Length { found: usize },
    /// A character other than an octal digit, at this 1-based position.
    Character { position: usize, found: char },
    /// A block value above 7.
    Block { index: usize, value: u8 },
    /// A hand edit named a state past the last (63).
    NoState { state: usize },
    /// A hand edit gave a movement code above 7.
    NotAMove { code: u8 },
}

impl fmt::Display for ProgramError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProgramError::Length { found } => write!(
                f,
                "a chromosome has {BLOCKS} octal digits (one per state), this one has {found}"
            ),
            ProgramError::Character { position, found } => write!(
                f,
                "character {position} is {found:?}, but a chromosome holds only the octal digits 0-7"
            ),
            ProgramError::Block { index, value } => {
                write!(f, "block {index} is {value}, but a movement code is 0-7")
            }
            ProgramError::NoState { state } => write!(
                f,
                "state {state} does not exist: the states are numbered 0 to {}",
                BLOCKS - 1
            ),
            ProgramError::NotAMove { code } => write!(f, "{code} is not a movement code (0-7)"),
        }
    }
}

impl std::error::Error for ProgramError {}

/// `code` if it is a movement code (0-7), else why not: the one guard of a code given
/// by hand ([`Program::edit`], [`Program::checked_uniform`]).
fn checked_code(code: u8) -> Result<u8, ProgramError> {
    if code > 7 {
        return Err(ProgramError::NotAMove { code });
    }
    Ok(code)
}

impl Program {
    /// A program from its 64 movement codes.
    pub fn from_blocks(blocks: [u8; BLOCKS]) -> Result<Self, ProgramError> {
        match blocks.iter().position(|&b| b > 7) {
            Some(index) => Err(ProgramError::Block {
                index,
                value: blocks[index],
            }),
            None => Ok(Program { blocks }),
        }
    }

    /// Every block set to `code` (0-7).
    pub fn uniform(code: u8) -> Self {
        Program {
            blocks: [code & 7; BLOCKS],
        }
    }

    /// The movement codes, indexed by state.
    #[inline]
    pub fn blocks(&self) -> &[u8; BLOCKS] {
        &self.blocks
    }

    /// The movement code for `state`.
    #[inline]
    pub fn action(&self, state: usize) -> u8 {
        self.blocks[state]
    }

    /// Sets the movement for `state` (a hand edit in the policy table).
    pub fn set_action(&mut self, state: usize, code: u8) {
        self.blocks[state] = code & 7;
    }

    /// The movement for `state`, or why there is none (a state past 63).
    pub fn checked_action(&self, state: usize) -> Result<u8, ProgramError> {
        self.blocks
            .get(state)
            .copied()
            .ok_or(ProgramError::NoState { state })
    }

    /// Sets the movement for `state` to `code`, as the policy table edits it: a state
    /// past 63 or a code above 7 is refused, and nothing changes.
    pub fn edit(&mut self, state: usize, code: u8) -> Result<(), ProgramError> {
        self.checked_action(state)?;
        self.blocks[state] = checked_code(code)?;
        Ok(())
    }

    /// Moves the movement for `state` `step` codes on, round from 7 to 0 (the table's
    /// click and Shift-click); returns the new code.
    pub fn cycle(&mut self, state: usize, step: i32) -> Result<u8, ProgramError> {
        let code = (i32::from(self.checked_action(state)?) + step).rem_euclid(8) as u8;
        self.blocks[state] = code;
        Ok(code)
    }

    /// Every block set to `code`, which must be a movement code (0-7).
    pub fn checked_uniform(code: u8) -> Result<Self, ProgramError> {
        checked_code(code).map(Program::uniform)
    }

    /// Parses 64 octal digits. Spaces, tabs and line breaks are ignored, so the
    /// paper's spaced form reads too.
    pub fn parse(text: &str) -> Result<Self, ProgramError> {
        let mut blocks = [0u8; BLOCKS];
        let mut n = 0;
        for (i, c) in text.chars().enumerate() {
            if c.is_whitespace() {
                continue;
            }
            let d = match c {
                '0'..='7' => c as u8 - b'0',
                _ => {
                    return Err(ProgramError::Character {
                        position: i + 1,
                        found: c,
                    })
                }
            };
            if n < BLOCKS {
                blocks[n] = d;
            }
            n += 1;
        }
        if n != BLOCKS {
            return Err(ProgramError::Length { found: n });
        }
        Ok(Program { blocks })
    }
}

impl std::str::FromStr for Program {
    type Err = ProgramError;
    fn from_str(s: &str) -> Result<Self, ProgramError> {
        Program::parse(s)
    }
}

impl fmt::Display for Program {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for &b in &self.blocks {
            write!(f, "{}", char::from(b'0' + b))?;
        }
        Ok(())
    }
}

impl fmt::Debug for Program {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Program({self})")
    }
}

impl TryFrom<String> for Program {
    type Error = ProgramError;
    fn try_from(s: String) -> Result<Self, ProgramError> {
        Program::parse(&s)
    }
}

impl From<Program> for String {
    fn from(c: Program) -> String {
        c.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The policy table's hand edits: in range they change one state; out of range
    /// they are refused with one sentence, and nothing changes.
    #[test]
    fn hand_edits_change_one_state_or_are_refused() {
        let mut p = Program::uniform(0);
        p.edit(9, 5).unwrap();
        assert_eq!((p.action(9), p.action(8), p.action(10)), (5, 0, 0));
        assert_eq!(p.cycle(9, 3).unwrap(), 0, "5 + 3 wraps to 0");
        assert_eq!(p.cycle(9, -1).unwrap(), 7, "0 - 1 wraps to 7");
        assert_eq!(p.checked_action(63), Ok(0));
        let before = p;
        let no_state = p.edit(64, 1).unwrap_err();
        assert_eq!(
            no_state.to_string(),
            "state 64 does not exist: the states are numbered 0 to 63"
        );
        assert_eq!(p.cycle(70, 1), Err(ProgramError::NoState { state: 70 }));
        let not_a_move = p.edit(3, 8).unwrap_err();
        assert_eq!(not_a_move.to_string(), "8 is not a movement code (0-7)");
        assert_eq!(p, before);
        assert_eq!(Program::checked_uniform(7), Ok(Program::uniform(7)));
        assert_eq!(
            Program::checked_uniform(9).unwrap_err().to_string(),
            "9 is not a movement code (0-7)",
            "a uniform program is refused as a hand edit is"
        );
    }
}
