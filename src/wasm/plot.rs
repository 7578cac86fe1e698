//! Figure 5 in the page: [`crate::figure5`] drawn with plotters-canvas on a canvas of
//! `CSS size × devicePixelRatio` pixels, laid out in CSS pixels (so fonts keep their
//! size), its text measured on the canvas ([`CanvasMeasure`]).

use super::{js_error, Run};
use crate::figure5;
use crate::figure5::measured::{MeasureText, Measured};
use crate::figure5::numbers::Figure5Numbers;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use wasm_bindgen::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// Measures text with a canvas's `measureText`: its width, and the font's ascent and
/// descent as its height (the line box plotters' `<span>` measure gave).
pub(crate) struct CanvasMeasure(pub(crate) CanvasRenderingContext2d);

impl MeasureText for CanvasMeasure {
    fn measure(&self, text: &str, font: &str) -> Option<(f64, f64)> {
        self.0.save();
        self.0.set_font(font);
        let metrics = self.0.measure_text(text);
        self.0.restore();
        let m = metrics.ok()?;
        Some((
            m.width(),
            m.font_bounding_box_ascent() + m.font_bounding_box_descent(),
        ))
    }
}

/// Draws Figure 5 of `run` on `canvas`, `width`×`height` CSS pixels at `dpr`, its text
/// `text_scale` times its usual size (presentation mode's is larger).
#[wasm_bindgen]
pub fn draw_figure5(
    canvas: HtmlCanvasElement,
    run: &Run,
    width: u32,
    height: u32,
    dpr: f64,
    text_scale: f64,
) -> Result<(), JsError> {
    let area = canvas_area(canvas, width.max(50), height.max(50), dpr, "plot")?;
    let style = figure5::style::Figure5Style { text_scale };
    figure5::draw_styled(&area, &run.0.figure5(), &style).map_err(js_error)
}

/// The drawing area of `canvas`, resized to `width`×`height` CSS pixels at `dpr` device
/// pixels each, with text measured on it; `what` names the canvas in the errors.
pub(crate) fn canvas_area(
    canvas: HtmlCanvasElement,
    width: u32,
    height: u32,
    dpr: f64,
    what: &str,
) -> Result<DrawingArea<Measured<CanvasBackend, CanvasMeasure>, plotters::coord::Shift>, JsError> {
    let dpr = device_ratio(dpr);
    fit(&canvas, f64::from(width) * dpr, f64::from(height) * dpr);
    let ctx = context_2d(&canvas, what)?;
    ctx.set_transform(dpr, 0.0, 0.0, dpr, 0.0, 0.0)
        .map_err(|_| js_error(format!("The {what} canvas cannot be scaled.")))?;
    let backend = CanvasBackend::with_canvas_object(canvas)
        .ok_or_else(|| js_error(format!("The {what} canvas cannot be drawn on.")))?;
    let measure = CanvasMeasure(ctx);
    Ok(Measured { backend, measure }
        .into_drawing_area()
        .shrink((0, 0), (width, height)))
}

/// Device pixels per CSS pixel: 1 unless finite and positive, and at most 4.
pub(crate) fn device_ratio(dpr: f64) -> f64 {
    if dpr.is_finite() && dpr > 0.0 {
        dpr.min(4.0)
    } else {
        1.0
    }
}

/// Resizes `canvas` to `width`×`height` device pixels (rounded) when it is not so.
pub(crate) fn fit(canvas: &HtmlCanvasElement, width: f64, height: f64) {
    let (w, h) = (width.round() as u32, height.round() as u32);
    if canvas.width() != w || canvas.height() != h {
        canvas.set_width(w);
        canvas.set_height(h);
    }
}

/// The 2D context of `canvas`; `what` names the canvas in the error.
pub(crate) fn context_2d(
    canvas: &HtmlCanvasElement,
    what: &str,
) -> Result<CanvasRenderingContext2d, JsError> {
    let context = canvas.get_context("2d").ok().flatten();
    let context = context.and_then(|c| c.dyn_into().ok());
    context.ok_or_else(|| js_error(format!("The {what} canvas has no 2D context.")))
}

/// Figure 5 of `run` as an SVG document, `width`×`height` pixels a panel (stacked), the
/// canvas's drawing as vectors (`cga`'s figure5.svg at 900×560).
#[wasm_bindgen]
pub fn figure5_svg(run: &Run, width: u32, height: u32) -> Result<String, JsError> {
    // A canvas of its own, never added to the page, to measure the text with.
    let document = web_sys::window().and_then(|w| w.document());
    let canvas = document.and_then(|d| d.create_element("canvas").ok());
    let canvas: Option<HtmlCanvasElement> = canvas.and_then(|e| e.dyn_into().ok());
    let no_canvas = || js_error("No canvas to measure Figure 5's text with.");
    let context = context_2d(&canvas.ok_or_else(no_canvas)?, "measuring")?;
    let panels = run.0.figure5();
    let tall = height.max(150).saturating_mul(panels.len().max(1) as u32);
    let mut out = String::new();
    {
        let backend = SVGBackend::with_string(&mut out, (width.max(200), tall));
        let measure = CanvasMeasure(context);
        let root = Measured { backend, measure }.into_drawing_area();
        figure5::draw_panels(&root, &panels).map_err(js_error)?;
    }
    Ok(out)
}

/// The numbers behind Figure 5 of `run` ([`Figure5Numbers`]), for its text alternative
/// and its table: the same series the plot draws, a panel per population.
#[wasm_bindgen]
pub fn figure5_numbers(run: &Run) -> Result<JsValue, JsError> {
    let numbers = Figure5Numbers::of(run.0.config().generations, &run.0.figure5());
    super::plain(&numbers)
}
