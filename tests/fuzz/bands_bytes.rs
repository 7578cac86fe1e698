//! The `bands_bytes` target: a sweep's bands as the worker that read their file hands
//! them to the page (`sweep::bands_binary`), through the page's one way in for an opened
//! file (`opened::Builder`), in chunks of any size. They are untrusted too: taken in
//! only if they are whole and hold bands a file could (`Bands::check`).

use super::framed_bytes::{mutate_framed, show_chunked, Numbers};
use super::{below, chance, mutate_json, pick, plot, Clock, Gen, Target, Tree};
use predator_cga::opened::{self, Opened};
use predator_cga::sweep::bands::{Bands, SettingBands, KIND};
use predator_cga::sweep::bands_binary::{self, from_binary, to_binary, POINT_BYTES};
use rand::RngCore;

pub struct BandsBytesTarget {
    files: Vec<Tree>,
    bytes: Vec<Vec<u8>>,
}

/// Bands of `settings` settings of `points` points, as `cga sweep report` writes them.
fn bands(settings: usize, points: usize) -> Bands {
    Bands {
        kind: KIND.into(),
        command: if settings == 1 {
            "evolve-prey"
        } else {
            "experiment"
        }
        .into(),
        generations: 10 * points as u32,
        statistic: "median over seeds, bootstrap 95% percentile band".into(),
        settings: (0..settings)
            .map(|k| SettingBands {
                label: format!("prey_hazard={} start_min_sep=100", 30 + k),
                values: vec![
                    ["prey_hazard".into(), (30 + k).to_string()],
                    ["start_min_sep".into(), "100".into()],
                ],
                seeds: (1..=3).collect(),
                points: (0..points)
                    .map(|i| {
                        let m = 300.0 + (i as f64 + k as f64).sin() * 40.0;
                        (10 * i as u32, m, m - 12.5, m + 7.25)
                    })
                    .collect(),
            })
            .collect(),
    }
}

impl BandsBytesTarget {
    pub fn new() -> Self {
        let all = [bands(2, 31), bands(1, 5), bands(3, 0), bands(0, 0)];
        BandsBytesTarget {
            files: all
                .iter()
                .map(|b| Tree::new(serde_json::from_str(&b.to_json()).expect("JSON")))
                .collect(),
            bytes: all.iter().map(to_binary).collect(),
        }
    }
}

impl Target for BandsBytesTarget {
    /// The bytes, and the size of the chunks they are pushed in.
    type Input = (Vec<u8>, usize);
    type Accepted = Bands;
    fn name(&self) -> &'static str {
        "bands_bytes"
    }
    fn generate(&self, g: &mut Gen) -> (Vec<u8>, usize) {
        let bytes = match below(g, 20) {
            0 => {
                let mut b = if chance(g, 50) {
                    bands_binary::MAGIC.to_vec()
                } else {
                    Vec::new()
                };
                b.extend((0..below(g, 2_000)).map(|_| g.next_u64() as u8));
                b
            }
            1..=7 => {
                // A bands file mutated, written as bytes when it still reads (unchecked).
                let tree = pick(g, &self.files);
                let mut v = tree.value.clone();
                mutate_json(g, &mut v, &tree.paths);
                match serde_json::from_value::<Bands>(v) {
                    Ok(b) => to_binary(&b),
                    Err(_) => pick(g, &self.bytes).clone(),
                }
            }
            _ => {
                let mut b = pick(g, &self.bytes).clone();
                // A point's median, low and high.
                let numbers = Numbers { at: 4, count: 3 };
                mutate_framed(g, &mut b, &bands_binary::FRAMING, &numbers);
                b
            }
        };
        let chunk = *pick(g, &[1, 3, 12, 100, POINT_BYTES, 4096, 1 << 18]);
        (bytes, chunk)
    }
    fn show(&self, input: &(Vec<u8>, usize)) -> String {
        show_chunked(input)
    }
    fn parse(&self, (bytes, chunk): &(Vec<u8>, usize)) -> Option<Bands> {
        let mut builder = opened::Builder::new();
        for part in bytes.chunks((*chunk).max(1)) {
            builder.push(part).ok()?;
        }
        match builder.finish().ok()? {
            Opened::Bands(b) => Some(b),
            Opened::Run(_) => None,
        }
    }
    fn next(&self, bands: Bands, clock: &mut Clock) -> Result<(), String> {
        // The bands are what their file gives, their bytes give them again, and they draw.
        let text = clock.time(|| bands.to_json());
        let parsed =
            Bands::from_json(&text).map_err(|e| format!("their file does not open: {e}"))?;
        if parsed != bands {
            return Err("their file opens as other bands".into());
        }
        let again = clock.time(|| from_binary(&to_binary(&bands)));
        if again.as_ref() != Ok(&bands) {
            return Err("their bytes written again give other bands".into());
        }
        clock.time(|| plot(&bands.figure5()))
    }
}
