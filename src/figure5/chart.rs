//! Figure 5's chart: the fitness axis with one thin line per trial and their mean
//! thick, the capture rate (a prey's: its escape rate) dashed on a secondary axis, the
//! faint per-generation series behind them, and the legend ([`super::legend`]) in a
//! strip below. [`draw_panels`] stacks several such panels, one per population.

use super::legend::Legend;
use super::Figure5Data;
use crate::cga::side::Role;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Colours of the individual trials (thin lines), cycled.
pub(super) const TRIAL_COLOURS: [RGBColor; 5] = [
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
];
pub(super) const MEAN_COLOUR: RGBColor = RGBColor(0, 0, 0);
pub(super) const CAPTURE_COLOUR: RGBColor = RGBColor(214, 39, 40);
/// A prey's escape rate: orange, apart from the predators' red and every trial colour.
pub(super) const ESCAPE_COLOUR: RGBColor = RGBColor(217, 95, 2);
pub(super) const GENERATION_COLOUR: RGBColor = RGBColor(150, 150, 150);

/// The paper's fitness axis starts here; the chart goes lower only if the data does.
const PAPER_Y_MIN: f64 = 250.0;
/// A prey's fitness axis starts here (its fitness is never negative: docs/model.md
/// section 11, a capture at step t scores 19.26·t/100).
const PREY_Y_MIN: f64 = 0.0;

/// The colour of the rate `role`'s panel draws dashed.
pub(super) fn rate_colour(role: Role) -> RGBColor {
    match role {
        Role::Predator => CAPTURE_COLOUR,
        Role::Prey => ESCAPE_COLOUR,
    }
}

/// No fitness of any configuration comes near this (the largest possible is
/// 2·D_max·1000, about 850,000); values beyond it, which only a damaged or forged run
/// could hold, are drawn at this edge. It keeps the axis range, its span and its tick
/// computation finite for any input, where plotters would loop forever on an infinite
/// span (a value of 1.72e308 or more gives one through the headroom below).
const AXIS_LIMIT: f64 = 1e7;

/// `v` within the axis limits (0 for what is not a number, which is never drawn).
pub(super) fn on_axis(v: f64) -> f64 {
    if v.is_nan() {
        0.0
    } else {
        v.clamp(-AXIS_LIMIT, AXIS_LIMIT)
    }
}

/// A rate as drawn on the secondary axis: a percentage in 0..=100.
fn percent(rate: f64) -> f64 {
    if rate.is_nan() {
        0.0
    } else {
        100.0 * rate.clamp(0.0, 1.0)
    }
}

/// The fitness axis range: from 250 (a prey's: from 0; or lower, to a multiple of 50)
/// up past the largest value with a little headroom, at least 100 units tall; finite
/// and within ±[`AXIS_LIMIT`] (plus headroom) whatever the data.
fn fitness_range(data: &Figure5Data) -> (f64, f64) {
    let floor = match data.role {
        Role::Predator => PAPER_Y_MIN,
        Role::Prey => PREY_Y_MIN,
    };
    let values = data
        .trials
        .iter()
        .flatten()
        .chain(&data.generation_best)
        .chain(&data.generation_mean)
        .copied()
        .chain(super::bands::values(data))
        .map(|p| p.1)
        .filter(|v| v.is_finite())
        .map(on_axis);
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() {
        return (floor, floor + 250.0);
    }
    let lo = floor.min((lo / 50.0).floor() * 50.0);
    let hi = ((hi + 0.05 * (hi - lo).max(1.0)) / 50.0).ceil() * 50.0;
    (lo, hi.max(lo + 100.0))
}

pub(super) fn to_text<E: std::fmt::Display>(e: E) -> String {
    format!("cannot draw Figure 5: {e}")
}

/// The chart's title for `data`, alone in the picture or one of `several` panels;
/// `narrow` picks shorter words.
fn caption(data: &Figure5Data, several: bool, narrow: bool) -> &'static str {
    match (data.role, several, narrow) {
        (Role::Predator, false, _) => "Population mean fitness on the fixed positions",
        (Role::Predator, true, false) => {
            "Predators: population mean fitness on the fixed positions"
        }
        (Role::Predator, true, true) => "Predators: mean fitness, fixed positions",
        (Role::Prey, _, false) => "Prey: population mean fitness on the fixed positions",
        (Role::Prey, _, true) => "Prey: mean fitness, fixed positions",
    }
}

/// Draws Figure 5 onto `root` (filling it white first) and presents it.
///
/// The legend goes in a strip below the chart, so it never covers a line; below 520 px
/// across, the fonts are smaller and the legend's words shorter.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    data: &Figure5Data,
) -> Result<(), String> {
    draw_panels(root, std::slice::from_ref(data))
}

/// Draws one Figure 5 panel per population in `panels` onto `root`, stacked in equal
/// shares of its height (each with its own axes, title and legend: a co-evolution's
/// predators above its prey), fills it white first and presents it.
pub fn draw_panels<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: &[Figure5Data],
) -> Result<(), String> {
    root.fill(&WHITE).map_err(to_text)?;
    let areas = root.split_evenly((panels.len().max(1), 1));
    for (area, data) in areas.iter().zip(panels) {
        draw_panel(area, data, panels.len() > 1)?;
    }
    root.present().map_err(to_text)
}

/// Draws one population's panel onto `root` (already white); `several_panels` when it
/// shares the picture with others.
fn draw_panel<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    data: &Figure5Data,
    several_panels: bool,
) -> Result<(), String> {
    let (width, height) = root.dim_in_pixel();
    let narrow = width < 520;
    let x_max = data.generations.max(1);
    let (y_lo, y_hi) = fitness_range(data);
    let size = if narrow { 12 } else { 14 };
    let font = ("sans-serif", size);
    let margin = if narrow { 8 } else { 12 };
    // The legend's grid, centred under the chart.
    let legend = Legend::lay_out(root, data, narrow, width as i32 - 2 * margin)?;
    let strip = legend.height();
    let (chart_area, legend_area) = root.split_vertically((height as i32 - strip).max(1));
    // About one fitness label per 30 px of plot, so a short chart does not crowd its axes.
    let y_labels = ((height as i32 - strip - 90) / 30).clamp(3, 10) as usize;
    let rate_colour = rate_colour(data.role);
    let rate_axis = match data.role {
        Role::Predator => "CAPTURE RATE (%)",
        Role::Prey => "ESCAPE RATE (%)",
    };

    let mut chart = ChartBuilder::on(&chart_area)
        .caption(
            caption(data, several_panels, narrow),
            ("sans-serif", if narrow { 14 } else { 16 }),
        )
        .margin(margin)
        .margin_bottom(4)
        .x_label_area_size(if narrow { 34 } else { 40 })
        .y_label_area_size(if narrow { 50 } else { 60 })
        // Room for "100%" and, clear of it, the rotated axis title.
        .right_y_label_area_size(if narrow { 62 } else { 76 })
        .build_cartesian_2d(0u32..x_max, y_lo..y_hi)
        .map_err(to_text)?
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
        .draw()
        .map_err(to_text)?;
    chart
        .configure_secondary_axes()
        .y_desc(rate_axis)
        .y_labels(if narrow { 6 } else { 11 }.min(y_labels + 1))
        .y_label_formatter(&|v| format!("{v:.0}%"))
        .label_style(font)
        .axis_desc_style(font)
        .draw()
        .map_err(to_text)?;

    // Faint context first, so the figure's own lines are drawn on top of it.
    if !data.generation_best.is_empty() {
        chart
            .draw_series(LineSeries::new(
                data.generation_best.iter().map(|&(g, v)| (g, on_axis(v))),
                GENERATION_COLOUR.mix(0.5),
            ))
            .map_err(to_text)?;
    }
    if !data.generation_mean.is_empty() {
        chart
            .draw_series(DashedLineSeries::new(
                data.generation_mean.iter().map(|&(g, v)| (g, on_axis(v))),
                4,
                3,
                GENERATION_COLOUR.mix(0.5).into(),
            ))
            .map_err(to_text)?;
    }

    super::bands::draw(&mut chart, data)?;
    let several = data.trials.len() > 1;
    for rates in &data.capture_rate {
        chart
            .draw_secondary_series(DashedLineSeries::new(
                rates.iter().map(|&(g, r)| (g, percent(data.shown_rate(r)))),
                5,
                4,
                rate_colour.mix(if several { 0.35 } else { 0.9 }).into(),
            ))
            .map_err(to_text)?;
    }
    if several {
        let mean_rate = Figure5Data::mean_over_trials(&data.capture_rate);
        chart
            .draw_secondary_series(DashedLineSeries::new(
                mean_rate
                    .into_iter()
                    .map(|(g, r)| (g, percent(data.shown_rate(r)))),
                6,
                4,
                rate_colour.stroke_width(3),
            ))
            .map_err(to_text)?;
    }

    for (k, trial) in data.trials.iter().enumerate() {
        let colour = TRIAL_COLOURS[k % TRIAL_COLOURS.len()];
        chart
            .draw_series(LineSeries::new(
                trial.iter().map(|&(g, v)| (g, on_axis(v))),
                colour.stroke_width(1),
            ))
            .map_err(to_text)?;
    }
    if several {
        chart
            .draw_series(LineSeries::new(
                Figure5Data::mean_over_trials(&data.trials)
                    .into_iter()
                    .map(|(g, v)| (g, on_axis(v))),
                MEAN_COLOUR.stroke_width(3),
            ))
            .map_err(to_text)?;
    }

    legend.draw(&legend_area, width)
}
#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Figure5Data {
        let trial = |k: u32| {
            (0..=30)
                .map(|i| {
                    (
                        i * 10,
                        270.0 + f64::from(k) * 5.0 + 200.0 * (f64::from(i) / 30.0),
                    )
                })
                .collect::<Vec<_>>()
        };
        let rate = |k: u32| {
            (0..=30)
                .map(|i| (i * 10, f64::from(i + k) / 40.0))
                .collect::<Vec<_>>()
        };
        Figure5Data {
            generations: 300,
            trials: (0..3).map(trial).collect(),
            capture_rate: (0..3).map(rate).collect(),
            generation_best: (0..=300).map(|g| (g, 400.0 + f64::from(g))).collect(),
            generation_mean: Vec::new(),
            role: Role::Predator,
            bands: Vec::new(),
        }
    }

    /// A prey population's data: fitness 20 to 220 (so the axis must start at 0), capture
    /// rates falling from 90% to 15%.
    fn prey_sample() -> Figure5Data {
        let trial = (0..=30)
            .map(|i| (i * 10, 20.0 + 200.0 * f64::from(i) / 30.0))
            .collect::<Vec<_>>();
        let rate = (0..=30)
            .map(|i| (i * 10, 0.9 - 0.75 * f64::from(i) / 30.0))
            .collect::<Vec<_>>();
        Figure5Data {
            generations: 300,
            trials: vec![trial],
            capture_rate: vec![rate],
            ..Figure5Data::default()
        }
        .of_role(Role::Prey)
    }

    /// The points of the SVG's polylines drawn in `colour` (as `rgb(r,g,b)`), in pixels.
    fn polylines_in(out: &str, colour: RGBColor) -> Vec<Vec<(f64, f64)>> {
        let stroke = format!(
            "stroke=\"#{:02X}{:02X}{:02X}\"",
            colour.0, colour.1, colour.2
        );
        out.split("<polyline")
            .skip(1)
            .filter(|p| p.split("/>").next().unwrap().contains(&stroke))
            .map(|p| {
                let from = p.find("points=\"").unwrap() + 8;
                let len = p[from..].find('"').unwrap();
                p[from..from + len]
                    .split_whitespace()
                    .map(|xy| {
                        let (x, y) = xy.split_once(',').unwrap();
                        (x.parse().unwrap(), y.parse().unwrap())
                    })
                    .collect()
            })
            .collect()
    }

    #[test]
    fn a_prey_panel_shows_its_escape_rate_on_an_axis_from_zero() {
        let data = prey_sample();
        assert_eq!(
            fitness_range(&data).0,
            0.0,
            "the prey's fitness axis starts at 0"
        );
        let out = svg(&data);
        for words in [
            "Prey: population mean fitness on the fixed positions",
            "ESCAPE RATE (%)",
            "escape rate (right axis)",
            "FITNESS",
        ] {
            assert!(out.contains(words), "missing {words:?}");
        }
        assert!(
            !out.contains("CAPTURE"),
            "a prey's panel names no capture rate"
        );
        // The escape rate (orange) rises as the capture rate falls: 10% to 85%, so its
        // line climbs (SVG y grows downwards).
        let lines = polylines_in(&out, ESCAPE_COLOUR);
        let rate = lines
            .iter()
            .find(|l| l.len() > 2)
            .expect("the escape rate's line");
        assert!(rate[0].1 > rate[rate.len() - 1].1, "{rate:?}");
        assert!(polylines_in(&out, CAPTURE_COLOUR).is_empty());
    }

    /// Two panels, the predators' above the prey's, each with its own title, both axes'
    /// titles and its legend, in one picture.
    #[test]
    fn panels_stack_the_predators_above_the_prey() {
        for size in [(900, 1000), (340, 640)] {
            let mut out = String::new();
            {
                let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
                draw_panels(&root, &[sample(), prey_sample()]).unwrap();
            }
            let all = texts(&out);
            let y_of = |words: &str| {
                all.iter()
                    .filter(|t| t.1 == words)
                    .map(|t| attr(t.0, "y"))
                    .collect::<Vec<_>>()
            };
            let narrow = size.0 < 520;
            let (top, bottom) = if narrow {
                (
                    "Predators: mean fitness, fixed positions",
                    "Prey: mean fitness, fixed positions",
                )
            } else {
                (
                    "Predators: population mean fitness on the fixed positions",
                    "Prey: population mean fitness on the fixed positions",
                )
            };
            let (top, bottom) = (y_of(top), y_of(bottom));
            assert!(
                top.len() == 1 && bottom.len() == 1,
                "one title each at {size:?}"
            );
            let half = f64::from(size.1) / 2.0;
            assert!(
                top[0] < half && bottom[0] > half,
                "{top:?} {bottom:?} at {size:?}"
            );
            assert_eq!(y_of("GENERATIONS").len(), 2, "two x axes at {size:?}");
            assert_eq!(y_of("FITNESS").len(), 2, "two fitness axes at {size:?}");
            assert_eq!(y_of("CAPTURE RATE (%)").len(), 1);
            assert_eq!(y_of("ESCAPE RATE (%)").len(), 1);
            // Each panel's legend lies within its half of the picture.
            let (mean, escape) = if narrow {
                ("mean capture %", "escape % (right)")
            } else {
                ("mean capture rate (right axis)", "escape rate (right axis)")
            };
            assert!(
                y_of(mean)[0] < half && y_of(escape)[0] > half,
                "legends at {size:?}"
            );
            assert!(y_of(escape)[0] < f64::from(size.1));
        }
    }

    fn svg(data: &Figure5Data) -> String {
        svg_sized(data, (800, 500))
    }

    fn svg_sized(data: &Figure5Data, size: (u32, u32)) -> String {
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
            draw(&root, data).unwrap();
        }
        out
    }

    /// The value of attribute `name` in the SVG element `tag`.
    fn attr(tag: &str, name: &str) -> f64 {
        let key = format!(" {name}=\"");
        let from = tag
            .find(&key)
            .unwrap_or_else(|| panic!("no {name} in {tag}"))
            + key.len();
        let len = tag[from..].find('"').unwrap();
        tag[from..from + len].parse().unwrap()
    }

    /// The SVG's text elements: (opening tag, text).
    fn texts(out: &str) -> Vec<(&str, &str)> {
        out.split("<text")
            .skip(1)
            .map(|t| {
                let (tag, rest) = t.split_once('>').unwrap();
                (tag, rest.split("</text>").next().unwrap().trim())
            })
            .collect()
    }

    #[test]
    fn legend_sits_below_the_chart_and_its_box_holds_its_words() {
        let mut data = sample();
        data.generation_mean = data.generation_best.clone();
        for (size, words) in [
            ((800, 500), "generation mean (own starts)"),
            ((330, 340), "mean (own starts)"),
        ] {
            let out = svg_sized(&data, size);
            let rect = out.split("<rect").last().unwrap();
            let (x, y, w) = (attr(rect, "x"), attr(rect, "y"), attr(rect, "width"));
            let h = attr(rect, "height");
            assert!(
                y + h <= f64::from(size.1),
                "the legend fits the picture at {size:?}"
            );
            let all = texts(&out);
            let (axis, _) = all.iter().find(|t| t.1 == "GENERATIONS").unwrap();
            assert!(
                y > attr(axis, "y"),
                "the legend is below the x axis title at {size:?}"
            );
            let legend: Vec<_> = all.iter().filter(|t| attr(t.0, "y") > y).collect();
            // Own-start best and mean, the three trials, their mean and the capture rate.
            assert_eq!(legend.len(), 7, "seven entries at {size:?}");
            assert!(legend.iter().any(|t| t.1 == words), "{words:?} at {size:?}");
            for (tag, text) in legend {
                // A generous 0.6 em a character of the size the SVG asks for.
                let right = attr(tag, "x") + 0.6 * attr(tag, "font-size") * text.len() as f64;
                assert!(
                    attr(tag, "x") > x && right < x + w,
                    "{text:?} inside the legend box at {size:?}"
                );
            }
        }
    }

    #[test]
    fn svg_has_axis_titles_and_a_line_per_trial() {
        let data = sample();
        let out = svg(&data);
        for title in [
            "GENERATIONS",
            "FITNESS",
            "CAPTURE RATE (%)",
            "trial 1",
            "trial 2",
            "trial 3",
            "mean of 3 trials",
        ] {
            assert!(out.contains(title), "missing {title:?}");
        }
        assert!(out.contains("<text"), "labels are drawn as SVG text");
        // Three trials, their mean and the generation best are solid polylines; the
        // capture rates and legend marks add more.
        let polylines = out.matches("<polyline").count();
        assert!(polylines >= data.trials.len() + 2, "{polylines} polylines");
    }

    #[test]
    fn empty_data_still_draws_axes() {
        let out = svg(&Figure5Data::default());
        assert!(out.contains("GENERATIONS") && out.contains("FITNESS"));
    }

    #[test]
    fn range_starts_at_250_and_fits_captures() {
        let mut d = sample();
        assert_eq!(fitness_range(&d).0, 250.0);
        d.generation_best.push((300, 1230.0));
        let (lo, hi) = fitness_range(&d);
        assert_eq!(lo, 250.0);
        assert!(hi >= 1230.0);
        d.trials[0][0].1 = 180.0;
        assert_eq!(fitness_range(&d).0, 150.0);
    }

    /// Draws `data` on another thread and waits at most `limit` for it: a drawing that
    /// never returns fails the test instead of hanging it.
    fn draws_within(data: Figure5Data, limit: std::time::Duration) -> Result<String, String> {
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut out = String::new();
            let drawn = {
                let root = SVGBackend::with_string(&mut out, (800, 500)).into_drawing_area();
                draw(&root, &data)
            };
            let _ = tx.send(drawn.map(|()| out));
        });
        rx.recv_timeout(limit)
            .unwrap_or_else(|_| panic!("drawing did not return within {limit:?}"))
    }

    /// Any finite values (and the non-finite ones, which no check lets through) draw
    /// promptly: a value of 1.72e308 or more, or a spread that overflows, once made
    /// plotters' tick search loop forever on an infinite axis span.
    #[test]
    fn extreme_values_draw_promptly() {
        let extremes = [
            1.75e308,
            f64::MAX,
            -f64::MAX,
            1e300,
            -1e300,
            1e17,
            1e17 + 64.0,
            5e-324,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        for &v in &extremes {
            for &w in &[300.0, -v, v, 1e-300] {
                let data = Figure5Data {
                    generations: 10,
                    trials: vec![vec![(0, v), (10, w)], vec![(0, w), (10, v)]],
                    capture_rate: vec![vec![(0, v), (10, w)], vec![(0, 0.5)]],
                    generation_best: vec![(0, v), (5, w)],
                    generation_mean: vec![(0, w), (5, v)],
                    role: if v > 0.0 { Role::Prey } else { Role::Predator },
                    bands: Vec::new(),
                };
                let out = draws_within(data, std::time::Duration::from_secs(5))
                    .unwrap_or_else(|e| panic!("{v}, {w}: {e}"));
                assert!(out.contains("FITNESS"), "{v}, {w}");
            }
        }
        let far = Figure5Data {
            generations: u32::MAX,
            trials: vec![vec![(0, 1.75e308), (u32::MAX, -1.75e308)]],
            ..Figure5Data::default()
        };
        draws_within(far, std::time::Duration::from_secs(5)).unwrap();
    }
}
