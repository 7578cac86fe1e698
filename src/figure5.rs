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

use crate::experiment::GenerationRecord;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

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
        let fixed = |h: &[GenerationRecord], f: fn(&crate::experiment::PopulationStats) -> f64| {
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

/// Draws Figure 5 onto `root` (filling it white first) and presents it.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    data: &Figure5Data,
) -> Result<(), String> {
    root.fill(&WHITE).map_err(to_text)?;
    let x_max = data.generations.max(1);
    let (y_lo, y_hi) = fitness_range(data);
    let font = ("sans-serif", 14);

    let mut chart = ChartBuilder::on(root)
        .caption(
            "Population mean fitness on the fixed positions",
            ("sans-serif", 16),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .right_y_label_area_size(60)
        .build_cartesian_2d(0u32..x_max, y_lo..y_hi)
        .map_err(to_text)?
        .set_secondary_coord(0u32..x_max, 0.0f64..100.0);

    chart
        .configure_mesh()
        .x_desc("GENERATIONS")
        .y_desc("FITNESS")
        .y_label_formatter(&|v| format!("{v:.0}"))
        .label_style(font)
        .axis_desc_style(font)
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(to_text)?;
    chart
        .configure_secondary_axes()
        .y_desc("CAPTURE RATE (%)")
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
            .map_err(to_text)?
            .label("generation best (own starts)")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], GENERATION_COLOUR));
    }
    if !data.generation_mean.is_empty() {
        chart
            .draw_series(DashedLineSeries::new(
                data.generation_mean.iter().copied(),
                4,
                3,
                GENERATION_COLOUR.mix(0.5).into(),
            ))
            .map_err(to_text)?
            .label("generation mean (own starts)")
            .legend(|(x, y)| {
                DashedPathElement::new([(x, y), (x + 20, y)], 4, 3, GENERATION_COLOUR)
            });
    }

    let several = data.trials.len() > 1;
    for (k, rates) in data.capture_rate.iter().enumerate() {
        let anno = chart
            .draw_secondary_series(DashedLineSeries::new(
                rates.iter().map(|&(g, r)| (g, 100.0 * r)),
                5,
                4,
                CAPTURE_COLOUR.mix(if several { 0.35 } else { 0.9 }).into(),
            ))
            .map_err(to_text)?;
        if k == 0 && !several {
            anno.label("capture rate (right axis)").legend(|(x, y)| {
                DashedPathElement::new([(x, y), (x + 20, y)], 5, 4, CAPTURE_COLOUR)
            });
        }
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
            .map_err(to_text)?
            .label("mean capture rate (right axis)")
            .legend(|(x, y)| {
                DashedPathElement::new([(x, y), (x + 20, y)], 6, 4, CAPTURE_COLOUR.stroke_width(3))
            });
    }

    for (k, trial) in data.trials.iter().enumerate() {
        let colour = TRIAL_COLOURS[k % TRIAL_COLOURS.len()];
        let anno = chart
            .draw_series(LineSeries::new(
                trial.iter().copied(),
                colour.stroke_width(1),
            ))
            .map_err(to_text)?;
        // One legend entry for all trials keeps the legend small.
        if k == 0 {
            anno.label(if several { "each trial" } else { "trial" })
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour));
        }
    }
    if several {
        chart
            .draw_series(LineSeries::new(
                Figure5Data::mean_over_trials(&data.trials),
                MEAN_COLOUR.stroke_width(3),
            ))
            .map_err(to_text)?
            .label(format!("mean of {} trials", data.trials.len()))
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], MEAN_COLOUR.stroke_width(3)));
    }

    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .label_font(("sans-serif", 12))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .draw()
        .map_err(to_text)?;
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
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, (800, 500)).into_drawing_area();
            draw(&root, data).unwrap();
        }
        out
    }

    #[test]
    fn svg_has_axis_titles_and_a_line_per_trial() {
        let data = sample();
        let out = svg(&data);
        for title in [
            "GENERATIONS",
            "FITNESS",
            "CAPTURE RATE (%)",
            "each trial",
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

    #[test]
    fn mean_over_trials_stops_where_a_trial_stops() {
        let s = vec![vec![(0, 1.0), (10, 3.0)], vec![(0, 3.0)]];
        assert_eq!(Figure5Data::mean_over_trials(&s), vec![(0, 2.0)]);
        assert!(Figure5Data::mean_over_trials(&[]).is_empty());
    }
}
