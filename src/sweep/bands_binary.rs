//! A checked bands file as compact bytes, so the page can take in bands that a Web
//! Worker has read and checked without parsing their JSON again, a chunk at a time (as
//! [`crate::formats::run_binary`] does for a run).
//!
//! [`to_binary`] writes [`Bands`] as a header (the bands without their points, and each
//! setting's count of points, as JSON of at most [`MAX_TEXT_BYTES`] and a little more)
//! and then every point as [`POINT_BYTES`] fixed-width bytes, setting by setting: the
//! generation (u32), then the median, low and high (f64s as their bits), little-endian.
//! [`BandsBuilder`] reads them back, cut anywhere; [`BandsBuilder::finish`] runs the
//! checks of [`Bands::from_json`], so the bytes give the bands the file gives, or an
//! error: they are untrusted too.

use super::bands::{Bands, MAX_POINTS, MAX_TEXT_BYTES};
use serde::{Deserialize, Serialize};

/// What the bytes begin with.
pub const MAGIC: &[u8; 8] = b"pcga-bb1";
/// The bytes of one point.
pub const POINT_BYTES: usize = 4 + 3 * 8;
const PREFIX: usize = MAGIC.len() + 4;
/// The longest header read: the text [`Bands::check`] allows, and room for the counts.
const MAX_HEADER_BYTES: usize = MAX_TEXT_BYTES + (1 << 16);

/// The bands without their points, and how many each setting has.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Header {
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
    let header = serde_json::to_vec(&header).expect("a header always serialises");
    let points: usize = bands.settings.iter().map(|s| s.points.len()).sum();
    let mut out = Vec::with_capacity(PREFIX + header.len() + points * POINT_BYTES);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&(header.len() as u32).to_le_bytes());
    out.extend_from_slice(&header);
    for &(generation, median, low, high) in bands.settings.iter().flat_map(|s| &s.points) {
        out.extend_from_slice(&generation.to_le_bytes());
        for v in [median, low, high] {
            out.extend_from_slice(&v.to_bits().to_le_bytes());
        }
    }
    out
}

fn read_point(bytes: &[u8]) -> (u32, f64, f64, f64) {
    let word = |at: usize| u64::from_le_bytes(bytes[at..at + 8].try_into().expect("8 bytes"));
    let generation = u32::from_le_bytes(bytes[..4].try_into().expect("4 bytes"));
    let [median, low, high] = [4, 12, 20].map(|at| f64::from_bits(word(at)));
    (generation, median, low, high)
}

/// Takes in bands' bytes a chunk at a time (cut anywhere), then checks them whole.
#[derive(Default)]
pub struct BandsBuilder {
    /// Bytes of the header or of a point not yet whole.
    pending: Vec<u8>,
    /// The header read, its bands filling with points.
    header: Option<Header>,
    /// The setting the next point is for.
    setting: usize,
    /// The first error met; every later push and the finish give it.
    failed: Option<String>,
}

impl BandsBuilder {
    pub fn new() -> BandsBuilder {
        BandsBuilder::default()
    }

    /// Takes in the next `bytes`. An error is kept and given again by [`Self::finish`].
    pub fn push(&mut self, bytes: &[u8]) -> Result<(), String> {
        if let Some(e) = &self.failed {
            return Err(e.clone());
        }
        let result = self.take(bytes);
        result.inspect_err(|e| self.failed = Some(e.clone()))
    }

    fn take(&mut self, mut bytes: &[u8]) -> Result<(), String> {
        if self.header.is_none() {
            bytes = &bytes[self.read_header(bytes)?..];
            if self.header.is_none() {
                return Ok(());
            }
        }
        if !self.pending.is_empty() {
            bytes = &bytes[self.fill(bytes, POINT_BYTES)..];
            if self.pending.len() < POINT_BYTES {
                return Ok(());
            }
            let point = std::mem::take(&mut self.pending);
            self.add(&point)?;
        }
        let mut whole = bytes.chunks_exact(POINT_BYTES);
        for point in whole.by_ref() {
            self.add(point)?;
        }
        self.pending.extend_from_slice(whole.remainder());
        Ok(())
    }

    /// Reads as much of the header as `bytes` hold; returns how many it took.
    fn read_header(&mut self, bytes: &[u8]) -> Result<usize, String> {
        let mut taken = self.fill(bytes, PREFIX);
        if self.pending.len() < PREFIX {
            return Ok(taken);
        }
        if &self.pending[..MAGIC.len()] != MAGIC {
            return Err("they do not begin as checked bands do".into());
        }
        let len = u32::from_le_bytes(
            self.pending[MAGIC.len()..PREFIX]
                .try_into()
                .expect("4 bytes"),
        );
        let len = len as usize;
        if len > MAX_HEADER_BYTES {
            return Err(format!("a header of {len} bytes"));
        }
        taken += self.fill(&bytes[taken..], PREFIX + len);
        if self.pending.len() < PREFIX + len {
            return Ok(taken);
        }
        let header: Header = serde_json::from_slice(&self.pending[PREFIX..])
            .map_err(|e| format!("their header does not read: {e}"))?;
        self.pending.clear();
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
        self.header = Some(header);
        self.next_setting();
        Ok(taken)
    }

    /// Moves bytes from the front of `bytes` into `pending` until it holds `want`;
    /// returns how many it moved.
    fn fill(&mut self, bytes: &[u8], want: usize) -> usize {
        let n = want.saturating_sub(self.pending.len()).min(bytes.len());
        self.pending.extend_from_slice(&bytes[..n]);
        n
    }

    /// Moves on past the settings whose points are all in.
    fn next_setting(&mut self) {
        let header = self.header.as_ref().expect("the header is read");
        while let Some(&n) = header.points.get(self.setting) {
            if header.bands.settings[self.setting].points.len() < n as usize {
                return;
            }
            self.setting += 1;
        }
    }

    /// Adds one point where it is due.
    fn add(&mut self, bytes: &[u8]) -> Result<(), String> {
        let header = self.header.as_mut().expect("the header is read");
        let Some(setting) = header.bands.settings.get_mut(self.setting) else {
            return Err("more points than their header counts".into());
        };
        setting.points.push(read_point(bytes));
        self.next_setting();
        Ok(())
    }

    /// The bands, checked as [`Bands::from_json`] checks a file's.
    pub fn finish(self) -> Result<Bands, String> {
        if let Some(e) = self.failed {
            return Err(e);
        }
        let Some(header) = self.header else {
            return Err("they end before their header".into());
        };
        if !self.pending.is_empty() || self.setting < header.points.len() {
            return Err("they end before their last point".into());
        }
        header.bands.check()?;
        Ok(header.bands)
    }
}

/// The bands in `bytes` (all of them at once), checked.
pub fn from_binary(bytes: &[u8]) -> Result<Bands, String> {
    let mut builder = BandsBuilder::new();
    builder.push(bytes)?;
    builder.finish()
}
