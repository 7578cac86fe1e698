//! A sweep's bands on Figure 5 (docs/sweeps.md): per setting, the median over seeds of
//! the population mean on the fixed positions, thick, inside its bootstrap 95 % band,
//! one colour a setting, each named in the legend by its parameters.

use super::axes::on_axis;
use super::data::Figure5Data;
use super::style::{band_colour, Drawn};
use plotters::coord::types::{RangedCoordf64, RangedCoordu32};
use plotters::prelude::*;

/// Draws each band (filled, faint) and its median (thick) onto `chart`.
pub(super) fn draw<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordu32, RangedCoordf64>>,
    data: &Figure5Data,
) -> Drawn
where
    DB::ErrorType: 'static,
{
    for (k, band) in data.bands.iter().enumerate() {
        let c = band_colour(k);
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
        chart.draw_series(std::iter::once(Polygon::new(outline, c.mix(0.18).filled())))?;
    }
    for (k, band) in data.bands.iter().enumerate() {
        chart.draw_series(LineSeries::new(
            band.points.iter().map(|&(g, m, _, _)| (g, on_axis(m))),
            band_colour(k).stroke_width(2),
        ))?;
    }
    Ok(())
}
