//! The CGA chromosome: 64 blocks of 3 bits, block i the movement for state i (paper
//! section 4, Figure 4).
//!
//! The bit string is 192 bits long; bit 3i is the most significant bit of block i, so
//! Table 1's `001` (Backwards) is block value 1. The text form is 64 octal digits,
//! digit i = block i, which reads like the paper's Figure 4 (`1 5 7 3 1 4 6 …`).
//! Blocks are stored as bytes, which is also the controller's lookup table.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Blocks in a chromosome: one per predator state.
pub const BLOCKS: usize = 64;
/// Bits in a chromosome.
pub const BITS: usize = 3 * BLOCKS;

/// A predator control program: the movement code for each of the 64 states.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Chromosome {
    blocks: [u8; BLOCKS],
}

/// Why a text is not a chromosome.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ChromosomeError {
    /// The text has the wrong number of digits.
    Length { found: usize },
    /// A character other than an octal digit, at this 1-based position.
    Character { position: usize, found: char },
    /// A block value above 7.
    Block { index: usize, value: u8 },
}

impl fmt::Display for ChromosomeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ChromosomeError::Length { found } => write!(
                f,
                "a chromosome has {BLOCKS} octal digits (one per state), this one has {found}"
            ),
            ChromosomeError::Character { position, found } => write!(
                f,
                "character {position} is {found:?}, but a chromosome holds only the octal digits 0-7"
            ),
            ChromosomeError::Block { index, value } => {
                write!(f, "block {index} is {value}, but a movement code is 0-7")
            }
        }
    }
}

impl std::error::Error for ChromosomeError {}

impl Chromosome {
    /// A chromosome from its 64 movement codes.
    pub fn from_blocks(blocks: [u8; BLOCKS]) -> Result<Self, ChromosomeError> {
        match blocks.iter().position(|&b| b > 7) {
            Some(index) => Err(ChromosomeError::Block {
                index,
                value: blocks[index],
            }),
            None => Ok(Chromosome { blocks }),
        }
    }

    /// Every block set to `code` (0-7).
    pub fn uniform(code: u8) -> Self {
        Chromosome {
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

    /// Bit `j` of the 192-bit string (bit 3i is block i's most significant bit).
    #[inline]
    pub fn bit(&self, j: usize) -> bool {
        (self.blocks[j / 3] >> (2 - j % 3)) & 1 == 1
    }

    /// Inverts bit `j`.
    #[inline]
    pub fn flip(&mut self, j: usize) {
        self.blocks[j / 3] ^= 1 << (2 - j % 3);
    }

    /// The blocks as three 64-bit planes: bit i of plane k is bit k of block i. Two
    /// chromosomes choose the same movement in every state of a set S (a 64-bit mask)
    /// exactly when `(a[k] ^ b[k]) & S == 0` for each plane k.
    #[inline]
    pub fn planes(&self) -> [u64; 3] {
        let mut p = [0u64; 3];
        for (i, &b) in self.blocks.iter().enumerate() {
            for (k, plane) in p.iter_mut().enumerate() {
                *plane |= u64::from((b >> k) & 1) << i;
            }
        }
        p
    }

    /// The bit string as '0'/'1' characters.
    pub fn to_bit_string(&self) -> String {
        (0..BITS)
            .map(|j| if self.bit(j) { '1' } else { '0' })
            .collect()
    }

    /// Parses 64 octal digits. Spaces, tabs and line breaks are ignored, so the
    /// paper's spaced form reads too.
    pub fn parse(text: &str) -> Result<Self, ChromosomeError> {
        let mut blocks = [0u8; BLOCKS];
        let mut n = 0;
        for (i, c) in text.chars().enumerate() {
            if c.is_whitespace() {
                continue;
            }
            let d = match c {
                '0'..='7' => c as u8 - b'0',
                _ => {
                    return Err(ChromosomeError::Character {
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
            return Err(ChromosomeError::Length { found: n });
        }
        Ok(Chromosome { blocks })
    }
}

impl std::str::FromStr for Chromosome {
    type Err = ChromosomeError;
    fn from_str(s: &str) -> Result<Self, ChromosomeError> {
        Chromosome::parse(s)
    }
}

impl fmt::Display for Chromosome {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for &b in &self.blocks {
            write!(f, "{}", char::from(b'0' + b))?;
        }
        Ok(())
    }
}

impl fmt::Debug for Chromosome {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Chromosome({self})")
    }
}

impl TryFrom<String> for Chromosome {
    type Error = ChromosomeError;
    fn try_from(s: String) -> Result<Self, ChromosomeError> {
        Chromosome::parse(&s)
    }
}

impl From<Chromosome> for String {
    fn from(c: Chromosome) -> String {
        c.to_string()
    }
}
