//! The CGA chromosome: 64 blocks of 3 bits, block i the movement for state i (paper
//! section 4, Figure 4).
//!
//! The bit string is 192 bits long; bit 3i is the most significant bit of block i, so
//! Table 1's `001` (Backwards) is block value 1. The blocks are stored as the bytes of
//! the control program they decode to ([`Program`], the world's movement table), so a
//! chromosome *is* its program: this module adds only the view the genetic operators
//! take, bit by bit. Its text form is the program's, 64 octal digits.

pub use crate::world::program::{Program, ProgramError, BLOCKS};

/// A predator's (or an evolving prey's) chromosome: its control program, read as bits.
pub type Chromosome = Program;

/// Why a text is not a chromosome.
pub type ChromosomeError = ProgramError;

/// Bits in a chromosome.
pub const BITS: usize = 3 * BLOCKS;

impl Chromosome {
    /// Bit `j` of the 192-bit string (bit 3i is block i's most significant bit).
    #[inline]
    pub fn bit(&self, j: usize) -> bool {
        (self.action(j / 3) >> (2 - j % 3)) & 1 == 1
    }

    /// Inverts bit `j`.
    #[inline]
    pub fn flip(&mut self, j: usize) {
        let state = j / 3;
        self.set_action(state, self.action(state) ^ (1 << (2 - j % 3)));
    }

    /// The blocks as three 64-bit planes: bit i of plane k is bit k of block i. Two
    /// chromosomes choose the same movement in every state of a set S (a 64-bit mask)
    /// exactly when `(a[k] ^ b[k]) & S == 0` for each plane k.
    #[inline]
    pub fn planes(&self) -> [u64; 3] {
        let mut p = [0u64; 3];
        for (i, &b) in self.blocks().iter().enumerate() {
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
}
