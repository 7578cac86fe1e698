//! A sweep's bands on Figure 5 (docs/sweeps.md): per setting, the median over seeds of
//! the population mean on the fixed positions, thick, inside its bootstrap 95 % band,
//! one colour a setting, each named in the legend by its parameters. A band of more
//! points than the chart has pixels is drawn at its resolution, as a run's series are.

use super::axes::on_axis;
use super::data::Figure5Data;
use super::resolution::{is_dense, thinned};
use super::style::{band_colour, Drawn};
use plotters::coord::types::{RangedCoordf64, RangedCoordu32};
use plotters::prelude::*;

/// Draws each band (filled, faint) and its median (thick) onto `chart`, `x_max`
/// generations across `columns` pixels.
pub(super) fn draw<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordu32, RangedCoordf64>>,
    data: &Figure5Data,
    x_max: u32,
    columns: u32,
) -> Drawn
where
    DB::ErrorType: 'static,
{
    // One of the band's series (median, low or high) as the chart can show it.
    let series = |points: &[(u32, f64, f64, f64)], pick: fn(&(u32, f64, f64, f64)) -> f64| {
        let point = |p: &(u32, f64, f64, f64)| (p.0, on_axis(pick(p)));
        if is_dense(points, columns) {
            thinned(points, point, x_max, columns)
        } else {
            points.iter().map(point).collect()
        }
    };
    for (k, band) in data.bands.iter().enumerate() {
        let c = band_colour(k);
        let mut outline = series(&band.points, |p| p.3);
        outline.extend(series(&band.points, |p| p.2).into_iter().rev());
        chart.draw_series(std::iter::once(Polygon::new(outline, c.mix(0.18).filled())))?;
    }
    for (k, band) in data.bands.iter().enumerate() {
        chart.draw_series(LineSeries::new(
            series(&band.points, |p| p.1),
            band_colour(k).stroke_width(2),
        ))?;
    }
    Ok(())
}
