//! A sweep's bands file (`cga sweep report`'s bands.json), read by [`crate::sweep::bands`]
//! and drawn on Figure 5's canvas as bands.svg is: one band a setting.

use super::js_error;
use super::plot::canvas_area;
use crate::figure5;
use crate::sweep::bands::Bands;
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// An opened bands file.
#[wasm_bindgen]
pub struct SweepBands {
    bands: Bands,
}

#[wasm_bindgen]
impl SweepBands {
    /// Whether `text` is a bands file (rather than a run file).
    pub fn is_bands(text: &str) -> bool {
        Bands::is_bands(text)
    }

    /// Reads a bands file; a bad one is a sentence.
    pub fn open(text: &str) -> Result<SweepBands, JsError> {
        Bands::from_json(text)
            .map(|bands| SweepBands { bands })
            .map_err(|e| js_error(format!("This bands file cannot be opened: {e}.")))
    }

    /// Draws the bands as Figure 5 on `canvas`, `width`×`height` CSS pixels at `dpr`.
    pub fn draw(
        &self,
        canvas: HtmlCanvasElement,
        width: u32,
        height: u32,
        dpr: f64,
    ) -> Result<(), JsError> {
        let area = canvas_area(canvas, width.max(50), height.max(50), dpr, "plot")?;
        figure5::draw(&area, &self.bands.figure5()).map_err(js_error)
    }

    /// The number of settings.
    pub fn settings(&self) -> usize {
        self.bands.settings.len()
    }

    /// The figure in words, for screen readers: each setting's median at its first and
    /// last generation with the band there.
    pub fn summary(&self) -> String {
        let parts: Vec<String> = self
            .bands
            .settings
            .iter()
            .filter_map(|s| {
                let (first, last) = (s.points.first()?, s.points.last()?);
                Some(format!(
                    "{}: median {:.1} at generation {} to {:.1} at generation {} (95% band {:.1} to {:.1}), {} seeds",
                    s.label, first.1, first.0, last.1, last.0, last.2, last.3, s.seeds.len()
                ))
            })
            .collect();
        format!(
            "Figure 5 of a sweep of cga {}, {} settings: {}.",
            self.bands.command,
            self.bands.settings.len(),
            parts.join("; ")
        )
    }
}
