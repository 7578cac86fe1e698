//! The arena view: paints the core's scene of one frame of a [`Replay`]
//! ([`crate::scene::arena`]) on a canvas, shape by shape; what is drawn, and every rule
//! behind it, is the scene's. The canvas holds `CSS size × devicePixelRatio` pixels, so
//! it stays sharp; the context's transform flips y, as arena coordinates are y up.

use super::js_error;
use super::world::Replay;
use crate::config::ARENA_SIZE;
use crate::scene::arena::{scene, Options};
use crate::scene::{Align, Baseline, Cap, Geometry, Join, Label, Scene, Shape, MARGIN, SPAN};
use wasm_bindgen::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// Draws replay frames on one canvas.
#[wasm_bindgen]
pub struct ArenaView {
    canvas: HtmlCanvasElement,
    ctx: CanvasRenderingContext2d,
    /// The canvas's CSS side in pixels, and device pixels per CSS pixel.
    css: f64,
    dpr: f64,
    /// Whether to draw the predator's perception zones.
    zones: bool,
    /// The scene's text scale.
    text_scale: f64,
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

    fn shape(&self, s: &Shape) -> Result<(), JsError> {
        let ctx = &self.ctx;
        ctx.begin_path();
        match &s.geometry {
            // Rectangles are filled and stroked as such (below), not as paths: the canvas
            // antialiases their edges its own way.
            Geometry::Rect { .. } => {}
            Geometry::Circle { centre, radius } => {
                let (x, y) = (centre.x, centre.y);
                ctx.arc(x, y, *radius, 0.0, std::f64::consts::TAU)
                    .map_err(canvas_error)?
            }
            Geometry::Ellipse {
                centre,
                radii,
                angle,
            } => {
                let (x, y, tau) = (centre.x, centre.y, std::f64::consts::TAU);
                ctx.ellipse(x, y, radii.x, radii.y, *angle, 0.0, tau)
                    .map_err(canvas_error)?
            }
            Geometry::Sector {
                centre: c,
                inner,
                outer,
                from,
                to,
            } => {
                if *inner == 0.0 {
                    ctx.move_to(c.x, c.y);
                }
                ctx.arc(c.x, c.y, *outer, *from, *to)
                    .map_err(canvas_error)?;
                if *inner > 0.0 {
                    ctx.arc_with_anticlockwise(c.x, c.y, *inner, *to, *from, true)
                        .map_err(canvas_error)?;
                }
                ctx.close_path();
            }
            Geometry::Lines(lines) => lines.iter().for_each(|l| self.through(l)),
            Geometry::Polygon(points) => {
                self.through(points);
                ctx.close_path();
            }
        }
        let rect = match s.geometry {
            Geometry::Rect { min, size } => Some((min, size)),
            _ => None,
        };
        if let Some(f) = s.fill {
            ctx.set_global_alpha(f.alpha);
            ctx.set_fill_style_str(f.colour);
            match rect {
                Some((p, d)) => ctx.fill_rect(p.x, p.y, d.x, d.y),
                None => ctx.fill(),
            }
        }
        if let Some(k) = s.stroke {
            let dash = js_sys::Array::new();
            for d in k.dash.iter().flatten() {
                dash.push(&JsValue::from_f64(*d));
            }
            ctx.set_line_dash(&dash).map_err(canvas_error)?;
            ctx.set_global_alpha(k.alpha);
            ctx.set_stroke_style_str(k.colour);
            ctx.set_line_width(k.width);
            ctx.set_line_cap(if k.cap == Cap::Round { "round" } else { "butt" });
            ctx.set_line_join(if k.join == Join::Round {
                "round"
            } else {
                "miter"
            });
            match rect {
                Some((p, d)) => ctx.stroke_rect(p.x, p.y, d.x, d.y),
                None => ctx.stroke(),
            }
        }
        ctx.set_global_alpha(1.0);
        Ok(())
    }

    fn through(&self, points: &[crate::world::geometry::Vec2]) {
        for (i, p) in points.iter().enumerate() {
            if i == 0 {
                self.ctx.move_to(p.x, p.y);
            } else {
                self.ctx.line_to(p.x, p.y);
            }
        }
    }

    fn label(&self, scene: &Scene, l: &Label) -> Result<(), JsError> {
        let ctx = &self.ctx;
        ctx.set_font(&format!("{} {}px system-ui, sans-serif", l.weight, l.size));
        ctx.set_text_baseline(if l.baseline == Baseline::Top {
            "top"
        } else {
            "middle"
        });
        ctx.set_text_align(if l.align == Align::Start {
            "left"
        } else {
            "center"
        });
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
        let ctx: CanvasRenderingContext2d = canvas
            .get_context("2d")
            .ok()
            .flatten()
            .and_then(|c| c.dyn_into().ok())
            .ok_or_else(|| js_error("The arena canvas has no 2D context."))?;
        let css = f64::from(canvas.width().max(1));
        Ok(ArenaView {
            canvas,
            ctx,
            css,
            dpr: 1.0,
            zones: false,
            text_scale: 1.0,
        })
    }

    /// Sizes the canvas for `css` CSS pixels a side at `dpr` device pixels each.
    pub fn resize(&mut self, css: f64, dpr: f64) {
        self.css = if css.is_finite() && css >= 50.0 {
            css
        } else {
            300.0
        };
        self.dpr = if dpr.is_finite() && dpr > 0.0 {
            dpr.min(4.0)
        } else {
            1.0
        };
        let px = (self.css * self.dpr).round() as u32;
        if self.canvas.width() != px || self.canvas.height() != px {
            self.canvas.set_width(px);
            self.canvas.set_height(px);
        }
    }

    /// Draws the predator's perception zones from now on (`true`) or not.
    pub fn set_zones(&mut self, on: bool) {
        self.zones = on;
    }

    /// Draws the text `scale` times its usual size from now on (the scene's
    /// `text_scale`: presentation mode's is larger).
    pub fn set_text_scale(&mut self, scale: f64) {
        self.text_scale = scale;
    }

    /// Draws `frame` of `replay`; `now_ms` animates the capture flash.
    pub fn draw(
        &self,
        replay: &Replay,
        frame: u32,
        now_ms: f64,
        predator: bool,
        prey: bool,
    ) -> Result<(), JsError> {
        let options = Options {
            side: self.css,
            zones: self.zones,
            predator_sensors: predator,
            prey_sensors: prey,
            now_ms,
            text_scale: self.text_scale,
        };
        self.ctx.save();
        let painted = self.paint(&scene(&replay.model, &replay.recording, frame, &options));
        self.ctx.restore();
        painted
    }
}
