//! A sweep's bands file (`cga sweep report`'s bands.json), read by [`crate::sweep::bands`]
//! and drawn on Figure 5's canvas as bands.svg is: one band a setting.

use super::js_error;
use super::plot::canvas_area;
use crate::figure5::{self, Figure5Data};
use crate::sweep::bands::Bands;
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// An opened bands file (a [`super::FileBuilder`] gives it), as Figure 5 and in words.
#[wasm_bindgen]
pub struct SweepBands {
    figure: Figure5Data,
    settings: usize,
    summary: String,
}

impl From<Bands> for SweepBands {
    fn from(bands: Bands) -> SweepBands {
        SweepBands {
            settings: bands.settings.len(),
            summary: bands.summary(),
            figure: bands.into_figure5(),
        }
    }
}

#[wasm_bindgen]
impl SweepBands {
    /// Draws the bands as Figure 5 on `canvas`, `width`×`height` CSS pixels at `dpr`.
    pub fn draw(
        &self,
        canvas: HtmlCanvasElement,
        width: u32,
        height: u32,
        dpr: f64,
    ) -> Result<(), JsError> {
        let area = canvas_area(canvas, width.max(50), height.max(50), dpr, "plot")?;
        figure5::draw(&area, &self.figure).map_err(js_error)
    }

    /// The number of settings.
    pub fn settings(&self) -> usize {
        self.settings
    }

    /// The figure in words, for screen readers ([`Bands::summary`]).
    pub fn summary(&self) -> String {
        self.summary.clone()
    }
}
