//! Figure 5's legend: a strip of its own below the chart, so it covers no line at any
//! width. Its entries follow what the data holds (one trial or several, the faint
//! per-generation series or not); their widths come from the backend's text estimate
//! with a margin, and they are set in as many columns as fit.

use super::data::Figure5Data;
use super::style::{
    band_colour, rate_colour, rate_name, Drawn, Figure5Style, GENERATION_COLOUR, MEAN_COLOUR,
    TRIAL_COLOURS,
};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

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
    for (k, band) in data.bands.iter().enumerate() {
        out.push(Entry {
            mark: Mark::Solid(band_colour(k), 3),
            label: band.label.clone(),
        });
    }
    // A predator's rate is its capture rate, a prey's its escape rate.
    let (rate, short) = rate_name(data.role);
    let colour = rate_colour(data.role);
    if several {
        out.push(Entry {
            mark: Mark::Solid(MEAN_COLOUR, 3),
            label: format!("mean of {} trials", data.trials.len()),
        });
        out.push(Entry {
            mark: Mark::Dashed(colour, 3, 6, 4),
            label: pick(
                &format!("mean {rate} (right axis)"),
                &format!("mean {short} %"),
            ),
        });
    } else if !data.capture_rate.is_empty() {
        out.push(Entry {
            mark: Mark::Dashed(colour, 1, 5, 4),
            label: pick(
                &format!("{rate} (right axis)"),
                &format!("{short} % (right)"),
            ),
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

/// The legend laid out for one picture: its entries and their grid.
pub(super) struct Legend {
    entries: Vec<Entry>,
    font: TextStyle<'static>,
    /// The widest entry, px.
    item: i32,
    cols: usize,
    rows: usize,
    /// The width of the grid inside the box, px.
    inner: i32,
    /// The height of a row, px.
    line: i32,
}

impl Legend {
    /// The legend of `data` on `root`, in `avail` px across (the picture less its
    /// margins); `narrow` picks smaller fonts and shorter words, `style` their scale.
    pub(super) fn lay_out<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        data: &Figure5Data,
        narrow: bool,
        avail: i32,
        style: &Figure5Style,
    ) -> Drawn<Legend>
    where
        DB::ErrorType: 'static,
    {
        let size: u32 = style.px(if narrow { 11 } else { 12 });
        let font = TextStyle::from(("sans-serif", size).into_font());
        let entries = legend_entries(data, narrow);
        let mut item = 0;
        for e in &entries {
            let (w, _) = root.estimate_text_size(&e.label, &font)?;
            item = item.max(SAMPLE + SAMPLE_GAP + text_width(w, size, &e.label));
        }
        let (cols, rows, inner) = legend_grid(entries.len(), item, avail - 2 * LEGEND_PAD);
        Ok(Legend {
            entries,
            font,
            item,
            cols,
            rows,
            inner,
            line: size as i32 + 5,
        })
    }

    /// The height of the strip the legend needs below the chart (0 without entries).
    pub(super) fn height(&self) -> i32 {
        if self.rows == 0 {
            0
        } else {
            self.rows as i32 * self.line + 2 * LEGEND_PAD + 6
        }
    }

    /// Draws the legend, boxed and centred across `width` px, at the top of `area`.
    pub(super) fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        width: u32,
    ) -> Drawn
    where
        DB::ErrorType: 'static,
    {
        let (cols, rows, item, line) = (self.cols, self.rows, self.item, self.line);
        if rows == 0 {
            return Ok(());
        }
        let box_w = self.inner + 2 * LEGEND_PAD;
        let x0 = ((width as i32 - box_w) / 2).max(0);
        let y0 = 3;
        area.draw(&Rectangle::new(
            [
                (x0, y0),
                (x0 + box_w, y0 + rows as i32 * line + 2 * LEGEND_PAD),
            ],
            BLACK.mix(0.3),
        ))?;
        let text_style = self
            .font
            .color(&BLACK)
            .pos(Pos::new(HPos::Left, VPos::Center));
        for (i, e) in self.entries.iter().enumerate() {
            let (row, col) = ((i / cols) as i32, (i % cols) as i32);
            let x = x0 + LEGEND_PAD + col * (item + COLUMN_GAP);
            let y = y0 + LEGEND_PAD + row * line + line / 2;
            let sample = [(x, y), (x + SAMPLE, y)];
            match e.mark {
                Mark::Solid(c, w) => area.draw(&PathElement::new(sample, c.stroke_width(w))),
                Mark::Dashed(c, w, size, gap) => area.draw(&DashedPathElement::new(
                    sample,
                    size,
                    gap,
                    c.stroke_width(w),
                )),
            }?;
            area.draw_text(&e.label, &text_style, (x + SAMPLE + SAMPLE_GAP, y))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_legend_tells_the_trials_apart() {
        let mut data = Figure5Data {
            trials: vec![Vec::new(); 3],
            generation_best: vec![(0, 1.0)],
            ..Figure5Data::default()
        };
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
}
