//! A sweep's bands on Figure 5 (docs/sweeps.md): per setting, the median over seeds of
//! the population mean on the fixed positions, thick, inside its bootstrap 95 % band,
//! one colour a setting, each named in the legend by its parameters.

use super::chart::{on_axis, to_text};
use super::Figure5Data;
use plotters::coord::types::{RangedCoordf64, RangedCoordu32};
use plotters::prelude::*;

/// One setting's band: `(generation, median, low, high)` in generation order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Band {
    /// The setting's parameters, e.g. "prey_hazard=30 start_min_sep=100".
    pub label: String,
    pub points: Vec<(u32, f64, f64, f64)>,
}

/// The settings' colours, cycled (Tableau 10: told apart on white, and from the
/// figure's black mean and red capture rate by their place in the legend).
pub(super) const BAND_COLOURS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The colour of band `k`.
pub(super) fn colour(k: usize) -> RGBColor {
    BAND_COLOURS[k % BAND_COLOURS.len()]
}

/// Every value the bands draw, for the fitness axis's range.
pub(super) fn values(data: &Figure5Data) -> impl Iterator<Item = (u32, f64)> + '_ {
    data.bands
        .iter()
        .flat_map(|b| &b.points)
        .flat_map(|&(g, m, lo, hi)| [(g, m), (g, lo), (g, hi)])
}

/// Draws each band (filled, faint) and its median (thick) onto `chart`.
pub(super) fn draw<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordu32, RangedCoordf64>>,
    data: &Figure5Data,
) -> Result<(), String> {
    for (k, band) in data.bands.iter().enumerate() {
        let c = colour(k);
        let outline: Vec<(u32, f64)> = band
            .points
            .iter()
            .map(|&(g, _, _, hi)| (g, on_axis(hi)))
            .chain(
                band.points
                    .iter()
                    .rev()
                    .map(|&(g, _, lo, _)| (g, on_axis(lo))),
            )
            .collect();
        chart
            .draw_series(std::iter::once(Polygon::new(outline, c.mix(0.18).filled())))
            .map_err(to_text)?;
    }
    for (k, band) in data.bands.iter().enumerate() {
        chart
            .draw_series(LineSeries::new(
                band.points.iter().map(|&(g, m, _, _)| (g, on_axis(m))),
                colour(k).stroke_width(2),
            ))
            .map_err(to_text)?;
    }
    Ok(())
}
