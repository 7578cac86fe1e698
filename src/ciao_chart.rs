//! The CIAO matrix of a co-evolution as a heatmap (docs/model.md section 10,
//! "Measuring an arms race"): predator champions' generations up the side, prey
//! champions' along the bottom, each cell the predator's capture rate against that
//! prey on the trial's fixed positions, from white (never caught) to dark blue
//! (always caught). An arms race that progresses darkens below the diagonal (later
//! predators against earlier prey) and pales above it.
//!
//! [`draw`] works on any plotters backend, as Figure 5's does: the CLI draws into an
//! SVG file, the page on a canvas (`src/wasm/ciao.rs`). It draws one panel per matrix
//! given (each trial, their mean), in a grid, and a colour scale in a strip below, and
//! returns where each panel's cells landed ([`CellMap`]) so a pointer can find one.

use crate::cga::ciao::Ciao;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The colour of a capture rate in [0, 1]: white to dark blue.
pub fn colour(rate: f64) -> RGBColor {
    let t = rate.clamp(0.0, 1.0);
    let mix = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
    RGBColor(mix(255.0, 8.0), mix(255.0, 48.0), mix(255.0, 107.0))
}

/// What a drawing step returns: plotters' error of any backend, boxed, so each step is
/// a plain `?`; it becomes one sentence in [`draw`].
type Drawn<T = ()> = Result<T, Box<dyn std::error::Error>>;

/// The height of the colour scale's strip below the panels.
const SCALE_STRIP: u32 = 56;

/// Each cell's edges along one axis: halfway to its neighbours, the ends extended by
/// half the neighbouring gap.
fn edges(generations: &[u32]) -> Vec<(f64, f64)> {
    let g: Vec<f64> = generations.iter().map(|&g| f64::from(g)).collect();
    (0..g.len())
        .map(|k| {
            let left_gap = if k > 0 {
                g[k] - g[k - 1]
            } else {
                g.get(1).map_or(1.0, |n| n - g[0])
            };
            let right_gap = if k + 1 < g.len() {
                g[k + 1] - g[k]
            } else {
                left_gap
            };
            (g[k] - left_gap / 2.0, g[k] + right_gap / 2.0)
        })
        .collect()
}

/// Where a panel's cells are drawn: its plotting area in the backend's pixels and the
/// cells' edges in generations (as [`edges`] gives them, for rows and columns alike).
#[derive(Clone, Debug, PartialEq)]
pub struct CellMap {
    /// Left, right, top, bottom of the plotting area, in pixels.
    pub pixels: (i32, i32, i32, i32),
    /// The generations at the area's edges: low (left and bottom), high (right and top).
    pub range: (f64, f64),
    cells: Vec<(f64, f64)>,
}

impl CellMap {
    /// The cell (row i: predator champion, column j: prey champion) under pixel
    /// (`x`, `y`), if any.
    pub fn cell_at(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let (left, right, top, bottom) = self.pixels;
        let (lo, hi) = self.range;
        if right <= left || bottom <= top {
            return None;
        }
        let gx = lo + (x - f64::from(left)) / f64::from(right - left) * (hi - lo);
        let gy = hi - (y - f64::from(top)) / f64::from(bottom - top) * (hi - lo);
        let find = |g: f64| self.cells.iter().position(|&(a, b)| a <= g && g < b);
        Some((find(gy)?, find(gx)?))
    }
}

/// Draws one heatmap per `(title, matrix)` onto `root` (filling it white first), in a
/// grid of up to three columns, with the colour scale below, and presents it; returns
/// each panel's [`CellMap`].
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: &[(String, &Ciao)],
) -> Result<Vec<CellMap>, String>
where
    DB::ErrorType: 'static,
{
    draw_marked(root, panels, None)
}

/// [`draw`], with cell `marked` (row i, column j) of every panel outlined: the pair
/// chosen to replay (the page's pressed cell).
pub fn draw_marked<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: &[(String, &Ciao)],
    marked: Option<(usize, usize)>,
) -> Result<Vec<CellMap>, String>
where
    DB::ErrorType: 'static,
{
    let drawn = || -> Drawn<Vec<CellMap>> {
        root.fill(&WHITE)?;
        let (_, height) = root.dim_in_pixel();
        let (grid, scale) = root.split_vertically(height.saturating_sub(SCALE_STRIP).max(1));
        let columns = panels.len().clamp(1, 3);
        let rows = panels.len().div_ceil(columns).max(1);
        let areas = grid.split_evenly((rows, columns));
        let mut maps = Vec::with_capacity(panels.len());
        for ((title, ciao), area) in panels.iter().zip(&areas) {
            maps.push(panel(area, title, ciao, marked)?);
        }
        draw_scale(&scale)?;
        root.present()?;
        Ok(maps)
    };
    drawn().map_err(|e| format!("cannot draw the CIAO heatmap: {e}"))
}

/// One matrix: cells, axes and title, and the `marked` cell outlined. An empty one has
/// no ticks (its range is a placeholder: they would read "0 0 0 1 1 1").
fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    ciao: &Ciao,
    marked: Option<(usize, usize)>,
) -> Drawn<CellMap>
where
    DB::ErrorType: 'static,
{
    let cells = edges(&ciao.generations);
    let (lo, hi) = match (cells.first(), cells.last()) {
        (Some(first), Some(last)) => (first.0, last.1),
        _ => (0.0, 1.0),
    };
    let font = ("sans-serif", 12);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 14))
        .margin(8)
        .x_label_area_size(34)
        .y_label_area_size(44)
        .build_cartesian_2d(lo..hi, lo..hi)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("prey champion's generation")
        .y_desc("predator champion's generation")
        .x_labels(if cells.is_empty() { 0 } else { 7 })
        .y_labels(if cells.is_empty() { 0 } else { 7 })
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .label_style(font)
        .axis_desc_style(font)
        .draw()?;
    let n = ciao.len();
    chart.draw_series((0..n * n).map(|k| {
        let (i, j) = (k / n, k % n);
        let (x0, x1) = cells[j];
        let (y0, y1) = cells[i];
        Rectangle::new(
            [(x0, y0), (x1, y1)],
            colour(ciao.capture_rate(i, j)).filled(),
        )
    }))?;
    // A faint outline on every cell, so a capture rate of 0% (white) still shows as a
    // cell measured, not as a gap.
    chart.draw_series((0..n * n).map(|k| {
        let (x0, x1) = cells[k % n];
        let (y0, y1) = cells[k / n];
        Rectangle::new([(x0, y0), (x1, y1)], BLACK.mix(0.15))
    }))?;
    // The diagonal: champions of the same generation.
    chart.draw_series(LineSeries::new([(lo, lo), (hi, hi)], BLACK.mix(0.35)))?;
    // The pair chosen: a thick orange outline inside a black one, seen on white and on
    // dark blue alike.
    if let Some((i, j)) = marked.filter(|&(i, j)| i < n && j < n) {
        let ((x0, x1), (y0, y1)) = (cells[j], cells[i]);
        let corners = [(x0, y0), (x1, y1)];
        chart.draw_series([
            Rectangle::new(corners, BLACK.stroke_width(5)),
            Rectangle::new(corners, RGBColor(255, 140, 0).stroke_width(3)),
        ])?;
    }
    let (xs, ys) = chart.plotting_area().get_pixel_range();
    Ok(CellMap {
        pixels: (xs.start, xs.end, ys.start, ys.end),
        range: (lo, hi),
        cells,
    })
}

/// The colour scale: capture rates 0 % to 100 % in ten steps, labelled. Where the
/// strip is narrower than the title and eleven 36 px boxes (a phone, or the matrix
/// beside Figure 5 on a laptop), the title goes above boxes that share the width, and
/// only every other box is labelled, so no label is cut or crowds its neighbour.
fn draw_scale<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>) -> Drawn
where
    DB::ErrorType: 'static,
{
    let (width, _) = area.dim_in_pixel();
    let width = width as i32;
    let steps = 11;
    let style = ("sans-serif", 12).into_font().color(&BLACK);
    if width < 460 {
        let box_w = ((width - 16) / steps).clamp(6, 36);
        let left = (width - steps * box_w) / 2;
        area.draw_text("capture rate", &style, (left, 0))?;
        let every = if box_w < 34 { 2 } else { 1 };
        let centred = style.pos(Pos::new(HPos::Center, VPos::Top));
        for k in 0..steps {
            let rate = f64::from(k) / f64::from(steps - 1);
            let x = left + k * box_w;
            scale_box(area, x, 16, box_w, rate)?;
            if k % every == 0 {
                area.draw_text(
                    &format!("{:.0}%", 100.0 * rate),
                    &centred,
                    (x + box_w / 2, 38),
                )?;
            }
        }
        return Ok(());
    }
    let box_w = 36i32;
    let left = (width - steps * box_w) / 2 - 60;
    area.draw_text("capture rate", &style, (left.max(4), 14))?;
    for k in 0..steps {
        let rate = f64::from(k) / f64::from(steps - 1);
        let x = left + 90 + k * box_w;
        scale_box(area, x, 8, box_w, rate)?;
        area.draw_text(&format!("{:.0}%", 100.0 * rate), &style, (x + 4, 32))?;
    }
    Ok(())
}

/// One box of the colour scale: `rate`'s colour, outlined, `w` wide and 18 tall at
/// (`x`, `y`).
fn scale_box<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    x: i32,
    y: i32,
    w: i32,
    rate: f64,
) -> Drawn
where
    DB::ErrorType: 'static,
{
    let corners = [(x, y), (x + w, y + 18)];
    area.draw(&Rectangle::new(corners, colour(rate).filled()))?;
    Ok(area.draw(&Rectangle::new(corners, BLACK.mix(0.3)))?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_meet_halfway_and_colours_run_white_to_blue() {
        assert_eq!(
            edges(&[0, 10, 20]),
            vec![(-5.0, 5.0), (5.0, 15.0), (15.0, 25.0)]
        );
        assert_eq!(
            edges(&[0, 10, 15]),
            vec![(-5.0, 5.0), (5.0, 12.5), (12.5, 17.5)]
        );
        assert_eq!(edges(&[4]), vec![(3.5, 4.5)]);
        assert_eq!(colour(0.0), RGBColor(255, 255, 255));
        assert_eq!(colour(1.0), RGBColor(8, 48, 107));
    }

    #[test]
    fn a_pixel_finds_the_cell_drawn_under_it() {
        let ciao = Ciao {
            generations: vec![0, 10, 20],
            capture_rates: vec![0.0; 9],
        };
        let mut out = String::new();
        let root = SVGBackend::with_string(&mut out, (400, 400)).into_drawing_area();
        let maps = draw(&root, &[("trial 1".to_string(), &ciao)]).unwrap();
        let m = &maps[0];
        let (left, right, top, bottom) = m.pixels;
        let (w, h) = (f64::from(right - left), f64::from(bottom - top));
        // The lower left third is row 0 (generation 0's predator), column 0.
        let at = |fx: f64, fy: f64| m.cell_at(f64::from(left) + fx * w, f64::from(top) + fy * h);
        assert_eq!(at(0.1, 0.9), Some((0, 0)));
        assert_eq!(at(0.9, 0.1), Some((2, 2)));
        assert_eq!(
            at(0.9, 0.9),
            Some((0, 2)),
            "the lower right: the first predator against the last prey"
        );
        assert_eq!(at(0.5, 0.1), Some((2, 1)));
        assert_eq!(at(-0.2, 0.5), None, "left of the plot");
    }

    #[test]
    fn the_pair_chosen_is_outlined_and_an_empty_matrix_has_no_ticks() {
        let ciao = Ciao {
            generations: vec![0, 10],
            capture_rates: vec![0.0, 0.5, 1.0, 0.25],
        };
        let svg = |ciao: &Ciao, marked| {
            let mut out = String::new();
            let root = SVGBackend::with_string(&mut out, (400, 400)).into_drawing_area();
            draw_marked(&root, &[("trial 1".to_string(), ciao)], marked).unwrap();
            drop(root);
            out
        };
        let orange = "#FF8C00";
        assert!(svg(&ciao, Some((1, 0))).contains(orange));
        assert!(!svg(&ciao, None).contains(orange));
        assert!(!svg(&ciao, Some((2, 0))).contains(orange), "no such cell");
        let empty = Ciao {
            generations: vec![],
            capture_rates: vec![],
        };
        let text = svg(&empty, None);
        let ticks = text
            .split("</text>")
            .filter(|t| matches!(t.rsplit('>').next().map(str::trim), Some("0" | "1")))
            .count();
        assert_eq!(ticks, 0, "no ticks on an empty matrix:\n{text}");
    }

    #[test]
    fn draws_an_svg_with_a_cell_per_pair() {
        let ciao = Ciao {
            generations: vec![0, 10],
            capture_rates: vec![0.0, 0.5, 1.0, 0.25],
        };
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, (600, 400)).into_drawing_area();
            draw(&root, &[("trial 1".to_string(), &ciao)]).unwrap();
        }
        assert!(out.contains("trial 1") && out.contains("capture rate"));
        assert!(out.matches("<rect").count() >= 4 + 11, "cells and scale");
    }

    /// On a phone, or beside Figure 5 on a laptop (about 300 px), the colour scale's
    /// labels all lie within the picture and apart from each other.
    #[test]
    fn the_colour_scale_fits_a_narrow_picture() {
        let ciao = Ciao {
            generations: vec![0, 10],
            capture_rates: vec![0.0, 0.5, 1.0, 0.25],
        };
        for width in [260u32, 300, 340, 420, 459, 460, 600] {
            let mut out = String::new();
            {
                let root = SVGBackend::with_string(&mut out, (width, 380)).into_drawing_area();
                draw(&root, &[("trial 1".to_string(), &ciao)]).unwrap();
            }
            // The scale's percentages: (left, right) of each, at 0.6 em a character
            // of the SVG's font size (a generous width for sans-serif digits).
            let mut spans: Vec<(f64, f64)> = out
                .split("<text")
                .skip(1)
                .filter_map(|t| {
                    let (tag, rest) = t.split_once('>')?;
                    let text = rest.split("</text>").next()?.trim();
                    text.ends_with('%').then_some(())?;
                    let num = |k: &str| -> f64 {
                        let from = tag.find(&format!(" {k}=\"")).unwrap() + k.len() + 3;
                        tag[from..].split('"').next().unwrap().parse().unwrap()
                    };
                    let w = 0.6 * num("font-size") * text.len() as f64;
                    let x = num("x");
                    Some(if tag.contains("text-anchor=\"middle\"") {
                        (x - w / 2.0, x + w / 2.0)
                    } else {
                        (x, x + w)
                    })
                })
                .collect();
            spans.sort_by(|a, b| a.0.total_cmp(&b.0));
            assert!(spans.len() >= 6, "{width}: {spans:?}");
            assert!(spans[0].0 >= 0.0, "{width}: the first label is cut");
            let last = spans[spans.len() - 1];
            assert!(
                last.1 <= f64::from(width),
                "{width}: the last label is cut ({last:?})"
            );
            for pair in spans.windows(2) {
                assert!(
                    pair[0].1 <= pair[1].0 + 1.0,
                    "{width}: labels overlap: {pair:?}"
                );
            }
        }
    }
}
