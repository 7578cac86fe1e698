//! Figure 5's chart: the fitness axis with one thin line per trial and their mean
//! thick, the capture rate (a prey's: its escape rate) dashed on a secondary axis, the
//! faint per-generation series behind them, and the legend ([`super::legend`]) in a
//! strip below. [`draw_panels`] stacks several such panels, one per population.

use super::axes::{fitness_range, on_axis, percent};
use super::data::Figure5Data;
use super::legend::Legend;
use super::resolution::{at_resolution, is_dense};
use super::style::{
    caption, failure, rate_axis, rate_colour, Drawn, Figure5Style, GENERATION_COLOUR, MEAN_COLOUR,
    TRIAL_COLOURS,
};
use crate::cga::over_trials::mean_over_trials;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Draws Figure 5 onto `root` (filling it white first) and presents it.
///
/// The legend goes in a strip below the chart, so it never covers a line; below 520 px
/// across, the fonts are smaller and the legend's words shorter.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    data: &Figure5Data,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    draw_panels(root, std::slice::from_ref(data))
}

/// Draws one Figure 5 panel per population in `panels` onto `root`, stacked in equal
/// shares of its height (each with its own axes, title and legend: a co-evolution's
/// predators above its prey), fills it white first and presents it. A failure is one
/// sentence, "cannot draw Figure 5: …".
pub fn draw_panels<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: &[Figure5Data],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    draw_styled(root, panels, &Figure5Style::default())
}

/// [`draw_panels`] in `style` (its text scale).
pub fn draw_styled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: &[Figure5Data],
    style: &Figure5Style,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let drawn = || -> Drawn {
        root.fill(&WHITE)?;
        let areas = root.split_evenly((panels.len().max(1), 1));
        for (area, data) in areas.iter().zip(panels) {
            draw_panel(area, data, panels.len() > 1, style)?;
        }
        Ok(root.present()?)
    };
    drawn().map_err(failure)
}

/// Draws one population's panel onto `root` (already white); `several_panels` when it
/// shares the picture with others; its text at `style`'s scale.
fn draw_panel<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    data: &Figure5Data,
    several_panels: bool,
    style: &Figure5Style,
) -> Drawn
where
    DB::ErrorType: 'static,
{
    let (width, height) = root.dim_in_pixel();
    // Narrow for its text: a picture with larger text is narrower for it.
    let narrow = f64::from(width) / style.text() < 520.0;
    let x_max = data.generations.max(1);
    let (y_lo, y_hi) = fitness_range(data);
    let size = style.px(if narrow { 12 } else { 14 });
    let font = ("sans-serif", size);
    let margin = if narrow { 8 } else { 12 };
    // The legend's grid, centred under the chart.
    let legend = Legend::lay_out(root, data, narrow, width as i32 - 2 * margin, style)?;
    let strip = legend.height();
    let (chart_area, legend_area) = root.split_vertically((height as i32 - strip).max(1));
    // About one fitness label per 30 px of plot (more for larger text), so a short chart
    // does not crowd its axes.
    let per_label = style.px(30) as i32;
    let y_labels = ((height as i32 - strip - 3 * per_label) / per_label).clamp(3, 10) as usize;
    let rate_colour = rate_colour(data.role);

    let mut chart = ChartBuilder::on(&chart_area)
        .caption(
            caption(data.role, several_panels, narrow),
            ("sans-serif", style.px(if narrow { 14 } else { 16 })),
        )
        .margin(margin)
        .margin_bottom(4)
        .x_label_area_size(style.px(if narrow { 34 } else { 40 }))
        .y_label_area_size(style.px(if narrow { 50 } else { 60 }))
        // Room for "100%" and, clear of it, the rotated axis title.
        .right_y_label_area_size(style.px(if narrow { 62 } else { 76 }))
        .build_cartesian_2d(0u32..x_max, y_lo..y_hi)?
        .set_secondary_coord(0u32..x_max, 0.0f64..100.0);

    chart
        .configure_mesh()
        .x_desc("GENERATIONS")
        .y_desc("FITNESS")
        .y_labels(y_labels)
        .y_label_formatter(&|v| format!("{v:.0}"))
        .label_style(font)
        .axis_desc_style(font)
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    chart
        .configure_secondary_axes()
        .y_desc(rate_axis(data.role))
        .y_labels(if narrow { 6 } else { 11 }.min(y_labels + 1))
        .y_label_formatter(&|v| format!("{v:.0}%"))
        .label_style(font)
        .axis_desc_style(font)
        .draw()?;

    // A series of more points than the chart has pixels is drawn at its resolution, and solid: dashes on its
    // zigzag would be a stroke a pixel, seconds of drawing.
    let columns = chart.plotting_area().dim_in_pixel().0;
    // Faint context first, so the figure's own lines are drawn on top of it.
    if !data.generation_best.is_empty() {
        chart.draw_series(LineSeries::new(
            at_resolution(&data.generation_best, x_max, columns)
                .iter()
                .map(|&(g, v)| (g, on_axis(v))),
            GENERATION_COLOUR.mix(0.5),
        ))?;
    }
    if !data.generation_mean.is_empty() {
        let mean = at_resolution(&data.generation_mean, x_max, columns);
        let points = mean.iter().map(|&(g, v)| (g, on_axis(v)));
        let style = GENERATION_COLOUR.mix(0.5);
        if is_dense(&data.generation_mean, columns) {
            chart.draw_series(LineSeries::new(points, style))?;
        } else {
            chart.draw_series(DashedLineSeries::new(points, 4, 3, style.into()))?;
        }
    }

    super::bands::draw(&mut chart, data, x_max, columns)?;
    let several = data.trials.len() > 1;
    let mean_rate = several.then(|| mean_over_trials(&data.capture_rate));
    let rate_lines = data.capture_rate.iter().map(|r| {
        (
            r,
            5,
            4,
            rate_colour.mix(if several { 0.35 } else { 0.9 }).into(),
        )
    });
    for (rates, size, spacing, style) in rate_lines.chain(
        mean_rate
            .as_ref()
            .map(|r| (r, 6, 4, rate_colour.stroke_width(3))),
    ) {
        let dense = is_dense(rates, columns);
        let rates = at_resolution(rates, x_max, columns);
        let points = rates.iter().map(|&(g, r)| (g, percent(data.shown_rate(r))));
        if dense {
            chart.draw_secondary_series(LineSeries::new(points, style))?;
        } else {
            chart.draw_secondary_series(DashedLineSeries::new(points, size, spacing, style))?;
        }
    }

    for (k, trial) in data.trials.iter().enumerate() {
        let colour = TRIAL_COLOURS[k % TRIAL_COLOURS.len()];
        chart.draw_series(LineSeries::new(
            at_resolution(trial, x_max, columns)
                .iter()
                .map(|&(g, v)| (g, on_axis(v))),
            colour.stroke_width(1),
        ))?;
    }
    if several {
        chart.draw_series(LineSeries::new(
            at_resolution(&mean_over_trials(&data.trials), x_max, columns)
                .iter()
                .map(|&(g, v)| (g, on_axis(v))),
            MEAN_COLOUR.stroke_width(3),
        ))?;
    }

    legend.draw(&legend_area, width)
}
