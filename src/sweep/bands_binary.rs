//! A checked bands file as compact bytes, so the page can take in bands that a Web
//! Worker has read and checked without parsing their JSON again, a chunk at a time (as
//! [`crate::formats::run_binary`] does for a run).
//!
//! [`to_binary`] writes [`Bands`] as a header (the bands without their points, and each
//! setting's count of points, as JSON of at most [`MAX_TEXT_BYTES`] and a little more)
//! and then every point as [`POINT_BYTES`] fixed-width bytes, setting by setting: the
//! generation (u32), then the median, low and high (f64s as their bits), little-endian;
//! framed as a run's bytes are ([`crate::formats::framed`]). [`BandsBuilder`] reads them
//! back, cut anywhere; its finish runs the checks of [`Bands::from_json`], so the bytes
//! give the bands the file gives, or an error: they are untrusted too.

use super::bands::{Bands, MAX_POINTS, MAX_TEXT_BYTES};
use crate::formats::framed::{Contents, Framing, Reader};
use serde::{Deserialize, Serialize};

/// What the bytes begin with.
pub const MAGIC: &[u8; 8] = b"pcga-bb1";
/// The bytes of one point.
pub const POINT_BYTES: usize = 4 + 3 * 8;
/// The bands' framing: their header of at most the text [`Bands::check`] allows and
/// room for the counts, then their points.
pub const FRAMING: Framing = Framing {
    magic: MAGIC,
    item_bytes: POINT_BYTES,
    max_header_bytes: MAX_TEXT_BYTES + (1 << 16),
    not_begun: "they do not begin as checked bands do",
    header_unread: "their header does not read",
    ends_early: "they end before their last point",
};

/// The bands without their points, and how many each setting has.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Header {
    bands: Bands,
    points: Vec<u32>,
}

/// Checked bands as bytes (see the module's description).
pub fn to_binary(bands: &Bands) -> Vec<u8> {
    let header = Header {
        bands: bands.without_points(),
        points: bands
            .settings
            .iter()
            .map(|s| s.points.len() as u32)
            .collect(),
    };
    let points = bands.settings.iter().map(|s| s.points.len()).sum();
    FRAMING.write(&header, points, |out| {
        for &(generation, median, low, high) in bands.settings.iter().flat_map(|s| &s.points) {
            out.extend_from_slice(&generation.to_le_bytes());
            for v in [median, low, high] {
                out.extend_from_slice(&v.to_bits().to_le_bytes());
            }
        }
    })
}

fn read_point(bytes: &[u8]) -> (u32, f64, f64, f64) {
    let word = |at: usize| u64::from_le_bytes(bytes[at..at + 8].try_into().expect("8 bytes"));
    let generation = u32::from_le_bytes(bytes[..4].try_into().expect("4 bytes"));
    let [median, low, high] = [4, 12, 20].map(|at| f64::from_bits(word(at)));
    (generation, median, low, high)
}

/// Bands' bytes as they are read: the header's bands filling with points.
pub struct BandsContents {
    header: Header,
    /// The setting the next point is for.
    setting: usize,
}

/// Takes in bands' bytes a chunk at a time (cut anywhere), then checks them whole.
pub type BandsBuilder = Reader<BandsContents>;

impl Contents for BandsContents {
    const FRAMING: &'static Framing = &FRAMING;
    type Header = Header;
    type Whole = Bands;
    type Error = String;

    fn broken(reason: String) -> String {
        reason
    }

    fn begin(header: Header) -> Result<BandsContents, String> {
        if header.points.len() != header.bands.settings.len() {
            return Err("their header counts the points of another number of settings".into());
        }
        if header.bands.settings.iter().any(|s| !s.points.is_empty()) {
            return Err("their header holds points".into());
        }
        let points: u64 = header.points.iter().map(|&n| u64::from(n)).sum();
        if points > MAX_POINTS as u64 {
            return Err(format!("{points} points, more than a bands file holds"));
        }
        let mut bands = BandsContents { header, setting: 0 };
        bands.next_setting();
        Ok(bands)
    }

    /// Adds one point where it is due.
    fn add(&mut self, bytes: &[u8]) -> Result<(), String> {
        let Some(setting) = self.header.bands.settings.get_mut(self.setting) else {
            return Err("more points than their header counts".into());
        };
        setting.points.push(read_point(bytes));
        self.next_setting();
        Ok(())
    }

    fn is_whole(&self) -> bool {
        self.setting >= self.header.points.len()
    }

    /// The bands, checked as [`Bands::from_json`] checks a file's.
    fn finish(self) -> Result<Bands, String> {
        self.header.bands.check()?;
        Ok(self.header.bands)
    }
}

impl BandsContents {
    /// Moves on past the settings whose points are all in.
    fn next_setting(&mut self) {
        let header = &self.header;
        while let Some(&n) = header.points.get(self.setting) {
            if header.bands.settings[self.setting].points.len() < n as usize {
                return;
            }
            self.setting += 1;
        }
    }
}

/// The bands in `bytes` (all of them at once), checked.
pub fn from_binary(bytes: &[u8]) -> Result<Bands, String> {
    BandsBuilder::read(bytes)
}
