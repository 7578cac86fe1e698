//! Figure 5 in the page: [`crate::figure5`] drawn with plotters-canvas.
//!
//! The canvas holds `css size × devicePixelRatio` pixels for a sharp picture, and the
//! context is scaled by the ratio; the chart is laid out on a drawing area of the CSS
//! size, so its fonts and lines keep their intended size on every screen.
//!
//! Text is measured on a canvas ([`Measured`]): plotters' own measure
//! in the browser adds a `<span>` to the page with an inline `style` attribute, which
//! the page's Content-Security-Policy (`style-src 'self'`, no `'unsafe-inline'`)
//! refuses, so it would measure the wrong font and report a violation on every draw.

use super::{js_error, Run};
use crate::cga::side::Role;
use crate::figure5::{self, Figure5Data};
use plotters::prelude::*;
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
};
use plotters_canvas::CanvasBackend;
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// A backend (the page's [`CanvasBackend`], or the SVG one for a download) whose text
/// is measured with a canvas's `measureText`, in the font the backend draws it in;
/// everything else is the backend's own.
pub(crate) struct Measured<B: DrawingBackend> {
    canvas: B,
    context: CanvasRenderingContext2d,
}

impl<B: DrawingBackend> Measured<B> {
    /// `canvas`, its text measured on `context`.
    pub(crate) fn new(canvas: B, context: CanvasRenderingContext2d) -> Self {
        Measured { canvas, context }
    }
}

impl<B: DrawingBackend> DrawingBackend for Measured<B> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.canvas.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.canvas.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.canvas.present()
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.canvas.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.canvas.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.canvas.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.canvas.draw_path(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.canvas.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.canvas.fill_polygon(vert, style)
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.canvas.draw_text(text, style, pos)
    }

    /// The text's width by `measureText` in the font `draw_text` sets (the same
    /// `style size family` string), and its height as the font's ascent and descent:
    /// the line box plotters' `<span>` measure gave.
    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<B::ErrorType>> {
        let font = format!(
            "{} {}px {}",
            style.style().as_str(),
            style.size(),
            style.family().as_str()
        );
        self.context.save();
        self.context.set_font(&font);
        let metrics = self.context.measure_text(text);
        self.context.restore();
        let (width, height) = match metrics {
            Ok(m) => {
                let height = m.font_bounding_box_ascent() + m.font_bounding_box_descent();
                let height = if height.is_finite() && height > 0.0 {
                    height
                } else {
                    1.2 * style.size()
                };
                (m.width(), height)
            }
            // A context that cannot measure: plotters' own estimate of 0.6 em a letter.
            Err(_) => (
                0.6 * style.size() * text.chars().count() as f64,
                1.2 * style.size(),
            ),
        };
        Ok((width.ceil().max(0.0) as u32, height.ceil().max(0.0) as u32))
    }
}

/// The panels of Figure 5 for `run`, one per population (a co-evolution's predators,
/// then its prey): every trial's fixed-position mean and capture rate, plus the
/// per-generation best and mean of the latest trial.
pub(crate) fn figure5_panels(run: &Run) -> Vec<Figure5Data> {
    Figure5Data::panels(
        &run.setup(),
        run.generations(),
        |role| run.histories_of(role),
        run.latest().map(|(k, _)| k),
    )
}

/// Draws Figure 5 of `run` on `canvas`, `width`×`height` CSS pixels at `dpr` device
/// pixels per CSS pixel (the canvas is resized when those change).
#[wasm_bindgen]
pub fn draw_figure5(
    canvas: HtmlCanvasElement,
    run: &Run,
    width: u32,
    height: u32,
    dpr: f64,
) -> Result<(), JsError> {
    let area = canvas_area(canvas, width.max(50), height.max(50), dpr, "plot")?;
    figure5::draw_panels(&area, &figure5_panels(run)).map_err(js_error)
}

/// The drawing area of `canvas`, `width`×`height` CSS pixels at `dpr` device pixels per
/// CSS pixel (resized when those change, `dpr` taken as 1 unless finite and positive,
/// and at most 4), with text measured on the canvas ([`Measured`]). `what` names the
/// canvas in the errors.
pub(crate) fn canvas_area(
    canvas: HtmlCanvasElement,
    width: u32,
    height: u32,
    dpr: f64,
    what: &str,
) -> Result<DrawingArea<Measured<CanvasBackend>, plotters::coord::Shift>, JsError> {
    let dpr = if dpr.is_finite() && dpr > 0.0 {
        dpr.min(4.0)
    } else {
        1.0
    };
    let (pw, ph) = (
        (f64::from(width) * dpr).round() as u32,
        (f64::from(height) * dpr).round() as u32,
    );
    if canvas.width() != pw || canvas.height() != ph {
        canvas.set_width(pw);
        canvas.set_height(ph);
    }
    let no_context = || js_error(format!("The {what} canvas has no 2D context."));
    let ctx: CanvasRenderingContext2d = canvas
        .get_context("2d")
        .map_err(|_| no_context())?
        .ok_or_else(no_context)?
        .dyn_into()
        .map_err(|_| no_context())?;
    ctx.set_transform(dpr, 0.0, 0.0, dpr, 0.0, 0.0)
        .map_err(|_| js_error(format!("The {what} canvas cannot be scaled.")))?;
    let backend = CanvasBackend::with_canvas_object(canvas)
        .ok_or_else(|| js_error(format!("The {what} canvas cannot be drawn on.")))?;
    Ok(Measured::new(backend, ctx)
        .into_drawing_area()
        .shrink((0, 0), (width, height)))
}

/// Figure 5 of `run` as an SVG document, `width`×`height` pixels a panel (a
/// co-evolution's two stacked: twice as tall), for download: the same drawing as the
/// canvas, with its lines as vectors, and as `cga`'s figure5.svg at 900×560.
#[wasm_bindgen]
pub fn figure5_svg(run: &Run, width: u32, height: u32) -> Result<String, JsError> {
    // A canvas of its own, never added to the page, to measure the text with.
    let context: CanvasRenderingContext2d = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.create_element("canvas").ok())
        .and_then(|e| e.dyn_into::<HtmlCanvasElement>().ok())
        .and_then(|c| c.get_context("2d").ok().flatten())
        .and_then(|c| c.dyn_into().ok())
        .ok_or_else(|| js_error("No canvas to measure Figure 5's text with."))?;
    let panels = figure5_panels(run);
    let tall = height.max(150).saturating_mul(panels.len().max(1) as u32);
    let mut out = String::new();
    {
        let svg = SVGBackend::with_string(&mut out, (width.max(200), tall));
        let root = Measured {
            canvas: svg,
            context,
        }
        .into_drawing_area();
        figure5::draw_panels(&root, &panels).map_err(js_error)?;
    }
    Ok(out)
}

/// One point of Figure 5: a fixed-position evaluation.
#[derive(Clone, Copy, Debug, Serialize)]
struct FixedPoint {
    generation: u32,
    mean: f64,
    capture_rate: f64,
    /// The rate the panel draws: the capture rate for predators, the escape rate for prey.
    rate: f64,
}

/// The numbers of one panel: one population's.
#[derive(Clone, Debug, Serialize)]
struct PanelNumbers {
    /// `predator` or `prey`.
    role: &'static str,
    /// What `rate` is: `capture rate` or `escape rate`.
    rate_name: &'static str,
    /// Per trial, its fixed-position evaluations.
    trials: Vec<Vec<FixedPoint>>,
    /// Their mean, where every trial has one (the thick line).
    mean: Vec<FixedPoint>,
}

/// The numbers Figure 5 draws, for its text alternative and its table.
#[derive(Clone, Debug, Serialize)]
struct Figure5Numbers {
    generations: u32,
    /// One per panel, in the panels' order (a co-evolution's predators, then its prey).
    panels: Vec<PanelNumbers>,
}

fn points(data: &Figure5Data, means: &[(u32, f64)], rates: &[(u32, f64)]) -> Vec<FixedPoint> {
    means
        .iter()
        .zip(rates)
        .map(|(&(generation, mean), &(_, capture_rate))| FixedPoint {
            generation,
            mean,
            capture_rate,
            rate: data.shown_rate(capture_rate),
        })
        .collect()
}

/// The numbers behind Figure 5 of `run`: `{ generations, panels: [{ role, rate_name,
/// trials: [[{ generation, mean, capture_rate, rate }]], mean: [...] }] }`, the same
/// series the plot draws, a panel per population.
#[wasm_bindgen]
pub fn figure5_numbers(run: &Run) -> Result<JsValue, JsError> {
    let panels = figure5_panels(run)
        .iter()
        .map(|data| PanelNumbers {
            role: data.role.name(),
            rate_name: match data.role {
                Role::Predator => "capture rate",
                Role::Prey => "escape rate",
            },
            trials: data
                .trials
                .iter()
                .zip(&data.capture_rate)
                .map(|(m, r)| points(data, m, r))
                .collect(),
            mean: points(
                data,
                &Figure5Data::mean_over_trials(&data.trials),
                &Figure5Data::mean_over_trials(&data.capture_rate),
            ),
        })
        .collect();
    let numbers = Figure5Numbers {
        generations: run.generations(),
        panels,
    };
    serde_wasm_bindgen::to_value(&numbers).map_err(js_error)
}
