//! The mutations of the compact bytes a reading worker hands the page, shared by the
//! `run_bytes` and `bands_bytes` targets: both are framed as `formats::framed` says
//! (magic, the header's length, the header's JSON, then items of a fixed size).

use super::{below, chance, mutate_text, pick, Gen};
use predator_cga::formats::framed::{Framing, PREFIX};
use rand::RngCore;

/// Where in an item its 8-byte numbers lie: from byte `at`, `count` of them.
pub struct Numbers {
    pub at: usize,
    pub count: usize,
}

/// Bytes pushed in chunks of `chunk`, as a failing case shows them: their first 120 in hex.
pub fn show_chunked((bytes, chunk): &(Vec<u8>, usize)) -> String {
    let head: String = bytes.iter().take(120).map(|b| format!("{b:02x}")).collect();
    format!("{} bytes in chunks of {chunk}: {head}…", bytes.len())
}

/// Where framed bytes begin their items (after the magic, the length and the header).
pub fn items_at(bytes: &[u8]) -> usize {
    let len = bytes.get(8..PREFIX).map_or(0, |b| {
        u32::from_le_bytes(b.try_into().expect("4 bytes")) as usize
    });
    (PREFIX + len).min(bytes.len())
}

/// `bytes` of `framing`, changed the ways a broken hand-over or a forger could: bytes
/// flipped, set to extremes, cut, added or made random; an item repeated or left out;
/// the header's length huge, zero or off by a little; a number of an item (`numbers`)
/// not finite, -0 or huge; the header's JSON mutated as text.
pub fn mutate_framed(g: &mut Gen, bytes: &mut Vec<u8>, framing: &Framing, numbers: &Numbers) {
    let size = framing.item_bytes;
    for _ in 0..1 + below(g, 4) {
        if bytes.is_empty() {
            return;
        }
        let items = items_at(bytes);
        let at = below(g, bytes.len());
        match below(g, 9) {
            0 => bytes[at] ^= 1 << below(g, 8),
            1 => bytes[at] = *pick(g, &[0, 1, 7, 8, 0x7f, 0x80, 0xff]),
            2 => bytes.truncate(at),
            3 => {
                // An item repeated, or one left out.
                let i = items + below(g, 4) * size;
                if let Some(item) = bytes.get(i..i + size).map(<[u8]>::to_vec) {
                    if chance(g, 50) {
                        bytes.splice(i..i, item);
                    } else {
                        bytes.drain(i..i + size);
                    }
                }
            }
            4 => bytes.extend((0..below(g, 300)).map(|_| g.next_u64() as u8)),
            5 => {
                // The header's length: huge, zero, at the bound and past it, off by a little.
                let max = framing.max_header_bytes as u32;
                let len = *pick(g, &[0u32, 1, 11, u32::MAX, max, max + 1]);
                let len = if chance(g, 50) {
                    len
                } else {
                    (items as u32)
                        .wrapping_sub(PREFIX as u32)
                        .wrapping_add(below(g, 5) as u32)
                        .wrapping_sub(2)
                };
                if bytes.len() >= PREFIX {
                    bytes[8..PREFIX].copy_from_slice(&len.to_le_bytes());
                }
            }
            6 => {
                // A number's bits: NaN, infinities, -0, huge.
                let v: f64 = *pick(g, &[f64::NAN, f64::INFINITY, -0.0, 1e308, -1.0, 5e-324]);
                let i = items + below(g, 6) * size + numbers.at + 8 * below(g, numbers.count);
                if let Some(b) = bytes.get_mut(i..i + 8) {
                    b.copy_from_slice(&v.to_bits().to_le_bytes());
                }
            }
            7 => {
                // The header's JSON as text, mutated.
                let text = String::from_utf8_lossy(&bytes[PREFIX.min(items)..items]).into_owned();
                let header = mutate_text(g, &text);
                let mut out = bytes[..8.min(bytes.len())].to_vec();
                out.extend_from_slice(&(header.len() as u32).to_le_bytes());
                out.extend_from_slice(header.as_bytes());
                out.extend_from_slice(&bytes[items..]);
                *bytes = out;
            }
            _ => {
                let n = below(g, 64).min(bytes.len() - at);
                for b in &mut bytes[at..at + n] {
                    *b = g.next_u64() as u8;
                }
            }
        }
    }
}
