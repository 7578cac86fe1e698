//! The arena view: paints the core's scene of a [`Replay`] frame ([`crate::scene::arena`])
//! on a canvas of `CSS size × devicePixelRatio` pixels, y flipped (arena y is up).

use super::plot::{context_2d, device_ratio, fit};
use super::world::Replay;
use super::{js_error, options_of};
use crate::config::ARENA_SIZE;
use crate::scene::arena::{scene, Options};
use crate::scene::svg::path_data;
use crate::scene::{Geometry, Label, Scene, Shape, MARGIN, SPAN};
use wasm_bindgen::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, Path2d};

/// Draws replay frames on one canvas.
#[wasm_bindgen]
pub struct ArenaView {
    canvas: HtmlCanvasElement,
    ctx: CanvasRenderingContext2d,
    /// The canvas's CSS side in pixels, and device pixels per CSS pixel.
    css: f64,
    dpr: f64,
}

fn canvas_error(_: JsValue) -> JsError {
    js_error("The arena canvas refused a drawing command.")
}

impl ArenaView {
    /// Paints `scene`: the floor, what lies inside the walls clipped to them, the
    /// robots, then the labels in CSS pixels.
    fn paint(&self, scene: &Scene) -> Result<(), JsError> {
        let (ctx, k) = (&self.ctx, self.css * self.dpr / SPAN);
        ctx.set_transform(k, 0.0, 0.0, -k, MARGIN * k, (ARENA_SIZE + MARGIN) * k)
            .map_err(canvas_error)?;
        scene.floor.iter().try_for_each(|s| self.shape(s))?;
        ctx.save();
        ctx.begin_path();
        ctx.rect(0.0, 0.0, ARENA_SIZE, ARENA_SIZE);
        ctx.clip();
        let inside = scene.inside.iter().try_for_each(|s| self.shape(s));
        ctx.restore();
        inside?;
        scene.over.iter().try_for_each(|s| self.shape(s))?;
        ctx.set_transform(self.dpr, 0.0, 0.0, self.dpr, 0.0, 0.0)
            .map_err(canvas_error)?;
        scene.labels.iter().try_for_each(|l| self.label(scene, l))
    }

    /// Paints a shape as the SVG document draws it, from its path data; a rectangle as
    /// such, as the canvas antialiases a rectangle's edges its own way.
    fn shape(&self, s: &Shape) -> Result<(), JsError> {
        let (ctx, d) = (&self.ctx, path_data(&s.geometry));
        let path = Path2d::new_with_path_string(&d).map_err(canvas_error)?;
        let rect = match s.geometry {
            Geometry::Rect { min, size } => Some((min, size)),
            _ => None,
        };
        if let Some(f) = s.fill {
            ctx.set_global_alpha(f.alpha);
            ctx.set_fill_style_str(f.colour);
            match rect {
                Some((p, d)) => ctx.fill_rect(p.x, p.y, d.x, d.y),
                None => ctx.fill_with_path_2d(&path),
            }
        }
        if let Some(k) = s.stroke {
            let dash: js_sys::Array = k.dash.iter().flatten().map(|d| JsValue::from(*d)).collect();
            ctx.set_line_dash(&dash).map_err(canvas_error)?;
            ctx.set_global_alpha(k.alpha);
            ctx.set_stroke_style_str(k.colour);
            ctx.set_line_width(k.width);
            ctx.set_line_cap(k.cap.css());
            ctx.set_line_join(k.join.css());
            match rect {
                Some((p, d)) => ctx.stroke_rect(p.x, p.y, d.x, d.y),
                None => ctx.stroke_with_path(&path),
            }
        }
        ctx.set_global_alpha(1.0);
        Ok(())
    }

    fn label(&self, scene: &Scene, l: &Label) -> Result<(), JsError> {
        let ctx = &self.ctx;
        ctx.set_font(&format!("{} {}px system-ui, sans-serif", l.weight, l.size));
        ctx.set_text_baseline(l.baseline.css());
        ctx.set_text_align(l.align.css());
        let width = ctx.measure_text(&l.text).map_err(canvas_error)?.width();
        let ((x, y), backdrop) = scene.place(l, width);
        if let (Some((colour, _)), Some([left, top, w, h])) = (l.backdrop, backdrop) {
            ctx.set_fill_style_str(colour);
            ctx.fill_rect(left, top, w, h);
        }
        ctx.set_fill_style_str(l.colour);
        ctx.fill_text(&l.text, x, y).map_err(canvas_error)
    }
}

#[wasm_bindgen]
impl ArenaView {
    /// A view drawing on `canvas`.
    #[wasm_bindgen(constructor)]
    pub fn new(canvas: HtmlCanvasElement) -> Result<ArenaView, JsError> {
        let ctx = context_2d(&canvas, "arena")?;
        let css = f64::from(canvas.width().max(1));
        Ok(ArenaView {
            canvas,
            ctx,
            css,
            dpr: 1.0,
        })
    }

    /// Sizes the canvas for `css` CSS pixels a side at `dpr` device pixels each.
    pub fn resize(&mut self, css: f64, dpr: f64) {
        self.css = if css.is_finite() && css >= 50.0 {
            css
        } else {
            300.0
        };
        self.dpr = device_ratio(dpr);
        let px = self.css * self.dpr;
        fit(&self.canvas, px, px);
    }

    /// Draws `frame` of `replay` with `options` (the scene's [`Options`], a plain object:
    /// those left out keep their defaults), as large as the canvas.
    pub fn draw(&self, replay: &Replay, frame: u32, options: JsValue) -> Result<(), JsError> {
        let options = Options {
            side: self.css,
            ..options_of(options)?
        };
        self.ctx.save();
        let painted = self.paint(&scene(&replay.model, &replay.recording, frame, &options));
        self.ctx.restore();
        painted
    }
}
