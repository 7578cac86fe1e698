//! The paper's Figure 5: the population's mean fitness on the 100 fixed start
//! positions against the generation, each trial thin and the mean over trials thick.
//!
//! The paper plots only fitness (rising from about 260–290 to about 430 in the first
//! ~50 generations, then slowly). Under its ×3 capture reward a population that
//! captures often scores well above the paper's level (SPEC section 10), so this chart
//! also shows the fixed-position capture rate on a secondary axis (0–100 %, dashed),
//! which is the plain number behind the fitness. The fitness axis starts at 250 like
//! the paper's, or lower when the data does, and extends to fit the data.
//!
//! [`draw`] works on any plotters backend: the CLI draws into an SVG file, the browser
//! onto a canvas. It needs no font files: the SVG backend writes `<text>` elements and
//! the canvas draws text itself, while plotters' built-in estimate lays the labels out.
//! The legend is a strip of its own below the chart, sized from those estimates with a
//! margin, so it covers no line at any width.

use crate::cga::experiment::GenerationRecord;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// What Figure 5 shows. Each series is `(generation, value)` in generation order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Figure5Data {
    /// The x axis runs from 0 to this.
    pub generations: u32,
    /// Per trial: the population mean on the fixed positions.
    pub trials: Vec<Vec<(u32, f64)>>,
    /// Per trial: the population's capture rate on the fixed positions, 0..1.
    pub capture_rate: Vec<Vec<(u32, f64)>>,
    /// The best fitness of each generation of the current trial on its own starts
    /// (what selection saw); drawn faint, may be empty.
    pub generation_best: Vec<(u32, f64)>,
    /// The mean fitness of each generation of the current trial on its own starts;
    /// drawn faint, may be empty.
    pub generation_mean: Vec<(u32, f64)>,
}

impl Figure5Data {
    /// The fixed-evaluation series of each trial's history (the records whose `fixed`
    /// is set); the per-generation series are left empty.
    pub fn from_records(generations: u32, histories: &[&[GenerationRecord]]) -> Self {
        let fixed = |h: &[GenerationRecord],
                     f: fn(&crate::cga::experiment::PopulationStats) -> f64| {
            h.iter()
                .filter_map(|r| r.fixed.as_ref().map(|s| (r.generation, f(s))))
                .collect::<Vec<_>>()
        };
        Figure5Data {
            generations,
            trials: histories.iter().map(|h| fixed(h, |s| s.mean)).collect(),
            capture_rate: histories
                .iter()
                .map(|h| fixed(h, |s| s.capture_rate))
                .collect(),
            generation_best: Vec::new(),
            generation_mean: Vec::new(),
        }
    }

    /// Adds the per-generation best and mean of `history` (typically the trial in
    /// progress), as selection saw them.
    pub fn with_generation_series(mut self, history: &[GenerationRecord]) -> Self {
        self.generation_best = history
            .iter()
            .map(|r| (r.generation, r.stats.best))
            .collect();
        self.generation_mean = history
            .iter()
            .map(|r| (r.generation, r.stats.mean))
            .collect();
        self
    }

    /// The mean over trials at each generation that every trial has reached, so a
    /// trial still in progress shortens the mean instead of making it jump.
    pub fn mean_over_trials(series: &[Vec<(u32, f64)>]) -> Vec<(u32, f64)> {
        let Some(first) = series.first() else {
            return Vec::new();
        };
        first
            .iter()
            .filter_map(|&(g, _)| {
                let mut sum = 0.0;
                for s in series {
                    // Series are short (31 points), so a linear look-up is fine.
                    sum += s.iter().find(|p| p.0 == g)?.1;
                }
                Some((g, sum / series.len() as f64))
            })
            .collect()
    }
}

/// Colours of the individual trials (thin lines), cycled.
const TRIAL_COLOURS: [RGBColor; 5] = [
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
];
const MEAN_COLOUR: RGBColor = RGBColor(0, 0, 0);
const CAPTURE_COLOUR: RGBColor = RGBColor(214, 39, 40);
const GENERATION_COLOUR: RGBColor = RGBColor(150, 150, 150);

/// The paper's fitness axis starts here; the chart goes lower only if the data does.
const PAPER_Y_MIN: f64 = 250.0;

/// The fitness axis range: from 250 (or lower, to a multiple of 50) up past the
/// largest value with a little headroom, at least 100 units tall.
fn fitness_range(data: &Figure5Data) -> (f64, f64) {
    let values = data
        .trials
        .iter()
        .flatten()
        .chain(&data.generation_best)
        .chain(&data.generation_mean)
        .map(|p| p.1)
        .filter(|v| v.is_finite());
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() {
        return (PAPER_Y_MIN, 500.0);
    }
    let lo = PAPER_Y_MIN.min((lo / 50.0).floor() * 50.0);
    let hi = ((hi + 0.05 * (hi - lo).max(1.0)) / 50.0).ceil() * 50.0;
    (lo, hi.max(lo + 100.0))
}

fn to_text<E: std::fmt::Display>(e: E) -> String {
    format!("cannot draw Figure 5: {e}")
}

/// How a legend entry's sample line is drawn.
#[derive(Clone, Copy, Debug)]
enum Mark {
    /// A solid line of this colour and width.
    Solid(RGBColor, u32),
    /// A dashed line of this colour and width, with dashes `size` long and `gap` apart.
    Dashed(RGBColor, u32, u32, u32),
}

/// One line of the legend: its sample mark and its text.
struct Entry {
    mark: Mark,
    label: String,
}

/// The legend's entries for `data`, in drawing order; `narrow` picks shorter words.
fn legend_entries(data: &Figure5Data, narrow: bool) -> Vec<Entry> {
    let pick = |wide: &str, short: &str| (if narrow { short } else { wide }).to_string();
    let several = data.trials.len() > 1;
    let mut out = Vec::new();
    if !data.generation_best.is_empty() {
        out.push(Entry {
            mark: Mark::Solid(GENERATION_COLOUR, 1),
            label: pick("generation best (own starts)", "best (own starts)"),
        });
    }
    if !data.generation_mean.is_empty() {
        out.push(Entry {
            mark: Mark::Dashed(GENERATION_COLOUR, 1, 4, 3),
            label: pick("generation mean (own starts)", "mean (own starts)"),
        });
    }
    // One entry per trial colour, so the lines can be told apart: "trial 2", or
    // "trials 2, 7" when there are more trials than colours.
    let n = data.trials.len();
    for (c, colour) in TRIAL_COLOURS.iter().enumerate().take(n) {
        let ks: Vec<String> = (c..n)
            .step_by(TRIAL_COLOURS.len())
            .map(|k| (k + 1).to_string())
            .collect();
        let label = match ks.len() {
            1 => format!("trial {}", ks[0]),
            2 | 3 => format!("trials {}", ks.join(", ")),
            _ => format!("trials {}, {}, …", ks[0], ks[1]),
        };
        out.push(Entry {
            mark: Mark::Solid(*colour, 2),
            label,
        });
    }
    if several {
        out.push(Entry {
            mark: Mark::Solid(MEAN_COLOUR, 3),
            label: format!("mean of {} trials", data.trials.len()),
        });
        out.push(Entry {
            mark: Mark::Dashed(CAPTURE_COLOUR, 3, 6, 4),
            label: pick("mean capture rate (right axis)", "mean capture %"),
        });
    } else if !data.capture_rate.is_empty() {
        out.push(Entry {
            mark: Mark::Dashed(CAPTURE_COLOUR, 1, 5, 4),
            label: pick("capture rate (right axis)", "capture % (right)"),
        });
    }
    out
}

/// Length of a legend entry's sample line, and the space between it and the text.
const SAMPLE: i32 = 22;
const SAMPLE_GAP: i32 = 6;
/// Space between legend columns, and around the legend inside its box.
const COLUMN_GAP: i32 = 14;
const LEGEND_PAD: i32 = 5;

/// The width to reserve for `text` at `size` px: the backend's estimate, but never less than
/// half an em of `size` a character. The canvas measures the real text; the SVG backend
/// only guesses (no font files) and writes `font-size` as size / 1.24, at which a viewer's
/// sans-serif draws about 0.55 em a character, or 0.45 em of `size`: half leaves a margin.
fn text_width(estimate: u32, size: u32, text: &str) -> i32 {
    let floor = (0.5 * f64::from(size) * text.chars().count() as f64).ceil() as i32;
    (estimate as i32).max(floor)
}

/// A grid of `count` legend entries whose widest is `item` px, in `avail` px across: the
/// columns, the rows and the box's inner width.
fn legend_grid(count: usize, item: i32, avail: i32) -> (usize, usize, i32) {
    if count == 0 {
        return (0, 0, 0);
    }
    let cols = (((avail + COLUMN_GAP) / (item + COLUMN_GAP)).max(1) as usize).min(count);
    let rows = count.div_ceil(cols);
    // With the rows fixed, use no more columns than they need (3 + 2 rather than 4 + 1).
    let cols = count.div_ceil(rows);
    (
        cols,
        rows,
        cols as i32 * item + (cols as i32 - 1) * COLUMN_GAP,
    )
}

/// Draws Figure 5 onto `root` (filling it white first) and presents it.
///
/// The legend goes in a strip below the chart, so it never covers a line; below 520 px
/// across, the fonts are smaller and the legend's words shorter.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    data: &Figure5Data,
) -> Result<(), String> {
    root.fill(&WHITE).map_err(to_text)?;
    let (width, height) = root.dim_in_pixel();
    let narrow = width < 520;
    let x_max = data.generations.max(1);
    let (y_lo, y_hi) = fitness_range(data);
    let size = if narrow { 12 } else { 14 };
    let font = ("sans-serif", size);
    let legend_size: u32 = if narrow { 11 } else { 12 };
    let legend_font = TextStyle::from(("sans-serif", legend_size).into_font());

    // The legend's grid, centred under the chart.
    let entries = legend_entries(data, narrow);
    let mut item = 0;
    for e in &entries {
        let (w, _) = root
            .estimate_text_size(&e.label, &legend_font)
            .map_err(to_text)?;
        item = item.max(SAMPLE + SAMPLE_GAP + text_width(w, legend_size, &e.label));
    }
    let margin = if narrow { 8 } else { 12 };
    let avail = width as i32 - 2 * margin - 2 * LEGEND_PAD;
    let (cols, rows, inner) = legend_grid(entries.len(), item, avail);
    let line = legend_size as i32 + 5;
    let strip = if rows == 0 {
        0
    } else {
        rows as i32 * line + 2 * LEGEND_PAD + 6
    };
    let (chart_area, legend_area) = root.split_vertically((height as i32 - strip).max(1));
    // About one fitness label per 30 px of plot, so a short chart does not crowd its axes.
    let y_labels = ((height as i32 - strip - 90) / 30).clamp(3, 10) as usize;

    let mut chart = ChartBuilder::on(&chart_area)
        .caption(
            "Population mean fitness on the fixed positions",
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
        .y_desc("CAPTURE RATE (%)")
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
                data.generation_best.iter().copied(),
                GENERATION_COLOUR.mix(0.5),
            ))
            .map_err(to_text)?;
    }
    if !data.generation_mean.is_empty() {
        chart
            .draw_series(DashedLineSeries::new(
                data.generation_mean.iter().copied(),
                4,
                3,
                GENERATION_COLOUR.mix(0.5).into(),
            ))
            .map_err(to_text)?;
    }

    let several = data.trials.len() > 1;
    for rates in &data.capture_rate {
        chart
            .draw_secondary_series(DashedLineSeries::new(
                rates.iter().map(|&(g, r)| (g, 100.0 * r)),
                5,
                4,
                CAPTURE_COLOUR.mix(if several { 0.35 } else { 0.9 }).into(),
            ))
            .map_err(to_text)?;
    }
    if several {
        let mean_rate = Figure5Data::mean_over_trials(&data.capture_rate);
        chart
            .draw_secondary_series(DashedLineSeries::new(
                mean_rate.into_iter().map(|(g, r)| (g, 100.0 * r)),
                6,
                4,
                CAPTURE_COLOUR.stroke_width(3),
            ))
            .map_err(to_text)?;
    }

    for (k, trial) in data.trials.iter().enumerate() {
        let colour = TRIAL_COLOURS[k % TRIAL_COLOURS.len()];
        chart
            .draw_series(LineSeries::new(
                trial.iter().copied(),
                colour.stroke_width(1),
            ))
            .map_err(to_text)?;
    }
    if several {
        chart
            .draw_series(LineSeries::new(
                Figure5Data::mean_over_trials(&data.trials),
                MEAN_COLOUR.stroke_width(3),
            ))
            .map_err(to_text)?;
    }

    if rows > 0 {
        let box_w = inner + 2 * LEGEND_PAD;
        let x0 = ((width as i32 - box_w) / 2).max(0);
        let y0 = 3;
        legend_area
            .draw(&Rectangle::new(
                [
                    (x0, y0),
                    (x0 + box_w, y0 + rows as i32 * line + 2 * LEGEND_PAD),
                ],
                BLACK.mix(0.3),
            ))
            .map_err(to_text)?;
        let text_style = legend_font
            .color(&BLACK)
            .pos(Pos::new(HPos::Left, VPos::Center));
        for (i, e) in entries.iter().enumerate() {
            let (row, col) = ((i / cols) as i32, (i % cols) as i32);
            let x = x0 + LEGEND_PAD + col * (item + COLUMN_GAP);
            let y = y0 + LEGEND_PAD + row * line + line / 2;
            let sample = [(x, y), (x + SAMPLE, y)];
            match e.mark {
                Mark::Solid(c, w) => legend_area.draw(&PathElement::new(sample, c.stroke_width(w))),
                Mark::Dashed(c, w, size, gap) => legend_area.draw(&DashedPathElement::new(
                    sample,
                    size,
                    gap,
                    c.stroke_width(w),
                )),
            }
            .map_err(to_text)?;
            legend_area
                .draw_text(&e.label, &text_style, (x + SAMPLE + SAMPLE_GAP, y))
                .map_err(to_text)?;
        }
    }
    root.present().map_err(to_text)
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
    fn legend_grid_fits_its_width() {
        assert_eq!(legend_grid(0, 100, 300), (0, 0, 0));
        assert_eq!(legend_grid(4, 100, 300), (2, 2, 214));
        assert_eq!(legend_grid(5, 100, 300), (2, 3, 214));
        assert_eq!(legend_grid(5, 100, 1000), (5, 1, 556));
        // Too wide for even one column: one column all the same.
        assert_eq!(legend_grid(3, 400, 300), (1, 3, 400));
        for count in 1..8 {
            for avail in [150, 300, 700] {
                let (cols, rows, inner) = legend_grid(count, 120, avail);
                assert!(cols * rows >= count && cols * (rows - 1) < count);
                assert!(inner <= avail.max(120));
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
    fn the_legend_tells_the_trials_apart() {
        let mut data = sample();
        let labels = |d: &Figure5Data| -> Vec<String> {
            legend_entries(d, false)
                .into_iter()
                .map(|e| e.label)
                .collect()
        };
        assert!(labels(&data).starts_with(&[
            "generation best (own starts)".to_string(),
            "trial 1".into(),
            "trial 2".into(),
            "trial 3".into(),
            "mean of 3 trials".into(),
        ]));
        data.trials = vec![Vec::new(); 7];
        let l = labels(&data);
        assert!(l.contains(&"trials 1, 6".to_string()) && l.contains(&"trials 2, 7".to_string()));
        assert!(l.contains(&"trial 5".to_string()) && !l.iter().any(|t| t == "trial 6"));
        data.trials.truncate(1);
        assert!(labels(&data).contains(&"trial 1".to_string()));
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

    #[test]
    fn mean_over_trials_stops_where_a_trial_stops() {
        let s = vec![vec![(0, 1.0), (10, 3.0)], vec![(0, 3.0)]];
        assert_eq!(Figure5Data::mean_over_trials(&s), vec![(0, 2.0)]);
        assert!(Figure5Data::mean_over_trials(&[]).is_empty());
    }
}
