//! The arena view: one frame of a [`Replay`] drawn with `CanvasRenderingContext2d`.
//!
//! The 300×300 colony space of the paper with the origin at the bottom-left and y up
//! (the context's transform flips the canvas's y), its floor divided into 1-foot
//! squares (12 units, 1 unit ~ 1 inch, as in the paper's lab), both hexapods with
//! their headings, their trails, and every sensor drawn from the same sensor tables
//! the simulation reads (bearing, field of view, range): a wedge for a sensor with a
//! field of view, a ray for one that looks along its axis. A sensor that detects
//! something is drawn strong, with a dot where its axis meets the wall it measures.
//! The canvas holds `CSS size × devicePixelRatio` pixels, so it stays sharp.
//!
//! On demand it also draws the predator's perception zones ([`crate::world::zones`]):
//! the wedges of the target channel and the bands of the obstacle channel along the
//! sensor axes, the ones in effect at the frame shown outlined and named.

use super::js_error;
use super::world::{FrameView, Replay};
use crate::config::{ARENA_SIZE, D_MAX};
use crate::world::geometry::{Pose, Vec2};
use crate::world::perception::{Percept, Situation};
use crate::world::sensors::{Reading, Sensor, SensorKind, PREDATOR_SENSORS, PREY_SENSORS};
use crate::world::zones::{obstacle_bands, target_zones};
use wasm_bindgen::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// World units of floor shown around the walls.
const MARGIN: f64 = 6.0;
const SPAN: f64 = ARENA_SIZE + 2.0 * MARGIN;
/// One foot of the paper's lab in arena units.
const FOOT: f64 = 12.0;

const FLOOR: &str = "#f6f3ec";
const OUTSIDE: &str = "#d9d4c7";
const GRID: &str = "rgba(120, 110, 90, 0.16)";
const GRID_5: &str = "rgba(120, 110, 90, 0.32)";
const WALL: &str = "#4a4236";
const PREDATOR: &str = "#b3261e";
const PREDATOR_DARK: &str = "#6e1510";
const PREY: &str = "#1f5fa8";
const PREY_DARK: &str = "#123a66";
const LED: &str = "#a8ff3e";

/// How each kind of sensor is coloured: (idle, detecting); strength comes from the
/// context's global alpha, so a frame formats no colour strings.
fn palette(kind: SensorKind, prey: bool) -> (&'static str, &'static str) {
    match (kind, prey) {
        (SensorKind::Sonar, false) => ("rgb(0, 128, 128)", "rgb(0, 150, 136)"),
        (SensorKind::Sonar, true) => ("rgb(31, 95, 168)", "rgb(21, 101, 192)"),
        (SensorKind::InfraRed, _) => ("rgb(156, 39, 176)", "rgb(156, 39, 176)"),
        (SensorKind::Antenna, _) => ("rgb(121, 85, 72)", "rgb(230, 81, 0)"),
        (SensorKind::Light, _) => ("rgb(200, 150, 0)", "rgb(245, 180, 0)"),
    }
}

/// Draws replay frames on one canvas.
#[wasm_bindgen]
pub struct ArenaView {
    canvas: HtmlCanvasElement,
    ctx: CanvasRenderingContext2d,
    /// The canvas's CSS side in pixels, and device pixels per CSS pixel.
    css: f64,
    dpr: f64,
    solid: JsValue,
    dashed: JsValue,
    fine_dash: JsValue,
    /// Whether to draw the predator's perception zones.
    zones: bool,
}

fn canvas_error(_: JsValue) -> JsError {
    js_error("The arena canvas refused a drawing command.")
}

fn dash(a: f64, b: f64) -> JsValue {
    let arr = js_sys::Array::new();
    arr.push(&JsValue::from_f64(a));
    arr.push(&JsValue::from_f64(b));
    arr.into()
}

impl ArenaView {
    /// World units per CSS pixel.
    fn unit(&self) -> f64 {
        SPAN / self.css
    }

    /// Draws in world units: origin bottom-left, y up.
    fn world(&self) -> Result<(), JsError> {
        let k = self.css * self.dpr / SPAN;
        self.ctx
            .set_transform(k, 0.0, 0.0, -k, MARGIN * k, (ARENA_SIZE + MARGIN) * k)
            .map_err(canvas_error)
    }

    /// Draws in CSS pixels, y down (for text).
    fn screen(&self) -> Result<(), JsError> {
        self.ctx
            .set_transform(self.dpr, 0.0, 0.0, self.dpr, 0.0, 0.0)
            .map_err(canvas_error)
    }

    /// Draws in a robot's frame: x along its heading, y to its left.
    fn robot_frame(&self, pose: &Pose) -> Result<(), JsError> {
        self.world()?;
        let (h, p) = (pose.heading, pose.position);
        self.ctx
            .transform(h.x, h.y, -h.y, h.x, p.x, p.y)
            .map_err(canvas_error)
    }

    fn set_dash(&self, which: &JsValue) -> Result<(), JsError> {
        self.ctx.set_line_dash(which).map_err(canvas_error)
    }

    /// A straight stroke from the robot's centre along `dir` (a unit vector, robot
    /// frame) to `length`.
    fn ray(
        &self,
        dash: &JsValue,
        width: f64,
        alpha: f64,
        style: &str,
        dir: (f64, f64),
        length: f64,
    ) -> Result<(), JsError> {
        let ctx = &self.ctx;
        self.set_dash(dash)?;
        ctx.set_line_width(width);
        ctx.set_global_alpha(alpha);
        ctx.set_stroke_style_str(style);
        ctx.begin_path();
        ctx.move_to(0.0, 0.0);
        ctx.line_to(dir.0 * length, dir.1 * length);
        ctx.stroke();
        Ok(())
    }

    fn floor(&self) -> Result<(), JsError> {
        let ctx = &self.ctx;
        ctx.set_transform(1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
            .map_err(canvas_error)?;
        ctx.set_fill_style_str(OUTSIDE);
        ctx.fill_rect(
            0.0,
            0.0,
            f64::from(self.canvas.width()),
            f64::from(self.canvas.height()),
        );
        self.world()?;
        ctx.set_fill_style_str(FLOOR);
        ctx.fill_rect(0.0, 0.0, ARENA_SIZE, ARENA_SIZE);
        let u = self.unit();
        for (every, colour) in [(1, GRID), (5, GRID_5)] {
            ctx.begin_path();
            let mut i = every;
            while f64::from(i) * FOOT < ARENA_SIZE {
                let v = f64::from(i) * FOOT;
                ctx.move_to(v, 0.0);
                ctx.line_to(v, ARENA_SIZE);
                ctx.move_to(0.0, v);
                ctx.line_to(ARENA_SIZE, v);
                i += every;
            }
            ctx.set_stroke_style_str(colour);
            ctx.set_line_width(u);
            ctx.stroke();
        }
        ctx.set_stroke_style_str(WALL);
        ctx.set_line_width(3.0 * u);
        ctx.stroke_rect(0.0, 0.0, ARENA_SIZE, ARENA_SIZE);
        // The origin, as the paper places it.
        ctx.set_fill_style_str(WALL);
        ctx.begin_path();
        ctx.arc(0.0, 0.0, 3.0 * u, 0.0, std::f64::consts::TAU)
            .map_err(canvas_error)?;
        ctx.fill();
        Ok(())
    }

    fn trails(&self, replay: &Replay, frame: u32) -> Result<(), JsError> {
        let ctx = &self.ctx;
        self.world()?;
        self.set_dash(&self.solid)?;
        ctx.set_line_width(1.6 * self.unit());
        ctx.set_line_join("round");
        for (prey, colour) in [
            (false, "rgba(179, 38, 30, 0.55)"),
            (true, "rgba(31, 95, 168, 0.55)"),
        ] {
            ctx.begin_path();
            for (i, (a, b)) in replay.trail(frame).enumerate() {
                let p = if prey { b.position } else { a.position };
                if i == 0 {
                    ctx.move_to(p.x, p.y);
                } else {
                    ctx.line_to(p.x, p.y);
                }
            }
            ctx.set_stroke_style_str(colour);
            ctx.stroke();
        }
        // Where the episode started: hollow rings.
        if let Some((a, b)) = replay.trail(0).next() {
            ctx.set_line_width(1.2 * self.unit());
            for (p, colour) in [(a.position, PREDATOR), (b.position, PREY)] {
                ctx.begin_path();
                ctx.arc(p.x, p.y, 3.0, 0.0, std::f64::consts::TAU)
                    .map_err(canvas_error)?;
                ctx.set_stroke_style_str(colour);
                ctx.stroke();
            }
        }
        Ok(())
    }

    /// Every sensor of one robot, in its frame.
    fn sensors(
        &self,
        pose: &Pose,
        specs: &[Sensor],
        readings: &[Reading],
        prey: bool,
    ) -> Result<(), JsError> {
        let ctx = &self.ctx;
        let u = self.unit();
        self.robot_frame(pose)?;
        for (s, r) in specs.iter().zip(readings) {
            let (idle, hot) = palette(s.kind, prey);
            let axis = s.bearing.to_radians();
            let sees_robot = r.robot.is_finite();
            let sees_wall = r.wall.is_finite();
            if s.half_fov > 0.0 {
                let half = s.half_fov.to_radians();
                ctx.begin_path();
                ctx.move_to(0.0, 0.0);
                ctx.arc(0.0, 0.0, s.range, axis - half, axis + half)
                    .map_err(canvas_error)?;
                ctx.close_path();
                let fill_alpha = match (sees_robot, prey) {
                    (true, false) => 0.30,
                    (true, true) => 0.16,
                    (false, false) => 0.06,
                    (false, true) => 0.0,
                };
                if fill_alpha > 0.0 {
                    ctx.set_global_alpha(fill_alpha);
                    ctx.set_fill_style_str(if sees_robot { hot } else { idle });
                    ctx.fill();
                }
                self.set_dash(if sees_robot {
                    &self.solid
                } else {
                    &self.fine_dash
                })?;
                ctx.set_line_width(if sees_robot { 1.6 * u } else { 0.8 * u });
                let stroke_alpha = match (sees_robot, prey) {
                    (true, _) => 0.95,
                    (false, false) => 0.45,
                    (false, true) => 0.22,
                };
                ctx.set_global_alpha(stroke_alpha);
                ctx.set_stroke_style_str(if sees_robot { hot } else { idle });
                ctx.stroke();
            } else {
                // A ray: drawn to its range, strong up to the wall it touches.
                let dir = (axis.cos(), axis.sin());
                self.ray(&self.dashed, 0.9 * u, 0.45, idle, dir, s.range)?;
                if sees_wall {
                    self.ray(&self.solid, 2.2 * u, 0.95, hot, dir, r.wall)?;
                }
            }
            if sees_wall && s.walls {
                // Where the axis meets the wall it measures.
                let (dx, dy) = (axis.cos(), axis.sin());
                ctx.set_global_alpha(if prey { 0.6 } else { 0.9 });
                ctx.set_fill_style_str(hot);
                ctx.begin_path();
                ctx.arc(
                    dx * r.wall,
                    dy * r.wall,
                    2.2 * u,
                    0.0,
                    std::f64::consts::TAU,
                )
                .map_err(canvas_error)?;
                ctx.fill();
            }
        }
        ctx.set_global_alpha(1.0);
        self.set_dash(&self.solid)
    }

    /// The predator's perception zones, the ones in effect at this frame strong; returns
    /// where to name them (world position, name), drawn last over everything.
    fn perception_zones(
        &self,
        replay: &Replay,
        v: &FrameView,
        percept: Percept,
    ) -> Result<[(Vec2, &'static str); 2], JsError> {
        let ctx = &self.ctx;
        let u = self.unit();
        let t = &replay.model.thresholds;
        let rad = |deg: f64| deg.to_radians();
        let at = |bearing: f64, d: f64| {
            v.predator.position
                + v.predator
                    .heading
                    .rotate(Vec2::from_degrees(bearing))
                    .scale(d)
        };
        let mut names = [(v.predator.position, ""); 2];
        self.robot_frame(&v.predator)?;
        self.set_dash(&self.solid)?;
        for z in target_zones(t) {
            let current = z.situation == percept.target;
            let near = matches!(
                z.situation,
                Situation::NearFront | Situation::NearLeft | Situation::NearRight
            );
            ctx.begin_path();
            ctx.arc(0.0, 0.0, z.outer, rad(z.from), rad(z.to))
                .map_err(canvas_error)?;
            ctx.arc_with_anticlockwise(0.0, 0.0, z.inner, rad(z.to), rad(z.from), true)
                .map_err(canvas_error)?;
            ctx.close_path();
            let base = match (z.situation, near) {
                (Situation::FarAhead, _) => 0.07,
                (_, true) => 0.30,
                (_, false) => 0.14,
            };
            ctx.set_global_alpha(if current { base + 0.25 } else { base });
            ctx.set_fill_style_str("rgb(230, 160, 0)");
            ctx.fill();
            ctx.set_global_alpha(if current { 0.95 } else { 0.35 });
            ctx.set_line_width(if current { 2.2 * u } else { 0.7 * u });
            ctx.set_stroke_style_str("rgb(140, 90, 0)");
            ctx.stroke();
            if current {
                names[0] = (
                    at((z.from + z.to) / 2.0, (z.inner + z.outer) / 2.0),
                    z.situation.name(),
                );
            }
        }
        for b in obstacle_bands(t) {
            let spec = &PREDATOR_SENSORS[b.sensor];
            let wall = v.predator_readings[b.sensor].wall;
            let current = b.situation == percept.obstacle && wall >= b.from && wall <= b.to;
            let colour = match b.situation {
                Situation::NearFront | Situation::NearLeft | Situation::NearRight => {
                    "rgb(179, 38, 30)"
                }
                Situation::MediumFront => "rgb(230, 120, 0)",
                _ => "rgb(110, 100, 80)",
            };
            let dir = Vec2::from_degrees(spec.bearing);
            ctx.set_global_alpha(if current { 0.95 } else { 0.5 });
            ctx.set_stroke_style_str(colour);
            ctx.set_line_width(if current { 6.0 * u } else { 3.0 * u });
            ctx.set_line_cap("butt");
            ctx.begin_path();
            ctx.move_to(dir.x * b.from, dir.y * b.from);
            ctx.line_to(dir.x * b.to, dir.y * b.to);
            ctx.stroke();
            if current {
                names[1] = (at(spec.bearing, (b.from + b.to) / 2.0), b.situation.name());
            }
        }
        ctx.set_global_alpha(1.0);
        Ok(names)
    }

    /// The names of the zones in effect, in CSS pixels over the arena.
    fn zone_names(&self, names: &[(Vec2, &'static str); 2]) -> Result<(), JsError> {
        let ctx = &self.ctx;
        self.screen()?;
        ctx.set_font("600 11px system-ui, sans-serif");
        ctx.set_text_baseline("middle");
        ctx.set_text_align("center");
        let k = self.css / SPAN;
        for (i, (p, name)) in names.iter().enumerate() {
            if name.is_empty() {
                continue;
            }
            let text = format!("{} {name}", if i == 0 { "target" } else { "obstacle" });
            let w = ctx.measure_text(&text).map_err(canvas_error)?.width() + 8.0;
            let x = ((p.x + MARGIN) * k).clamp(w / 2.0, self.css - w / 2.0);
            let y = ((ARENA_SIZE + MARGIN - p.y) * k + if i == 0 { 0.0 } else { 14.0 })
                .clamp(9.0, self.css - 9.0);
            ctx.set_fill_style_str("rgba(255, 255, 255, 0.88)");
            ctx.fill_rect(x - w / 2.0, y - 8.0, w, 16.0);
            ctx.set_fill_style_str(if i == 0 { "#6b4400" } else { PREDATOR_DARK });
            ctx.fill_text(&text, x, y).map_err(canvas_error)?;
        }
        Ok(())
    }

    /// The prey's estimate of the hazard it flees from, marked ×, when it flees.
    fn prey_hazard(&self, replay: &Replay, v: &FrameView) -> Result<(), JsError> {
        let model = &replay.model;
        let nearest = v
            .prey_readings
            .iter()
            .enumerate()
            .map(|(i, r)| (r.nearest(), i))
            .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a });
        if nearest.0 >= model.prey_hazard {
            return Ok(());
        }
        let h = v.prey.position + model.prey_sensors.axis(nearest.1, &v.prey).scale(nearest.0);
        let ctx = &self.ctx;
        let u = self.unit();
        self.world()?;
        ctx.set_stroke_style_str(PREY);
        ctx.set_line_width(2.0 * u);
        let a = 4.0 * u;
        ctx.begin_path();
        ctx.move_to(h.x - a, h.y - a);
        ctx.line_to(h.x + a, h.y + a);
        ctx.move_to(h.x - a, h.y + a);
        ctx.line_to(h.x + a, h.y - a);
        ctx.stroke();
        Ok(())
    }

    /// A six-legged body in the robot's frame, nose forward.
    fn hexapod(&self, pose: &Pose, radius: f64, prey: bool) -> Result<(), JsError> {
        let ctx = &self.ctx;
        let u = self.unit();
        // Drawn a little larger than the disc, so the legs can be seen at arena scale.
        let r = 1.3 * radius.max(3.0);
        let (body, dark) = if prey {
            (PREY, PREY_DARK)
        } else {
            (PREDATOR, PREDATOR_DARK)
        };
        // The disc the movement check keeps inside the walls.
        self.world()?;
        ctx.set_line_width(0.8 * u);
        ctx.set_stroke_style_str("rgba(0, 0, 0, 0.25)");
        ctx.begin_path();
        ctx.arc(
            pose.position.x,
            pose.position.y,
            radius,
            0.0,
            std::f64::consts::TAU,
        )
        .map_err(canvas_error)?;
        ctx.stroke();
        self.robot_frame(pose)?;
        // Legs: three a side, splayed.
        ctx.set_stroke_style_str(dark);
        ctx.set_line_width((0.16 * r).max(1.4 * u));
        ctx.set_line_cap("round");
        ctx.begin_path();
        for side in [-1.0, 1.0] {
            for i in [-1.0, 0.0, 1.0] {
                let hip = (0.55 * i * r, side * 0.35 * r);
                let knee = (0.7 * i * r + 0.05 * r, side * 0.85 * r);
                let foot = (0.95 * i * r + 0.1 * r, side * 1.2 * r);
                ctx.move_to(hip.0, hip.1);
                ctx.line_to(knee.0, knee.1);
                ctx.line_to(foot.0, foot.1);
            }
        }
        ctx.stroke();
        // Body and nose.
        ctx.set_fill_style_str(body);
        ctx.begin_path();
        ctx.ellipse(0.0, 0.0, 0.95 * r, 0.5 * r, 0.0, 0.0, std::f64::consts::TAU)
            .map_err(canvas_error)?;
        ctx.fill();
        ctx.set_fill_style_str(dark);
        ctx.begin_path();
        ctx.move_to(1.35 * r, 0.0);
        ctx.line_to(0.65 * r, 0.33 * r);
        ctx.line_to(0.65 * r, -0.33 * r);
        ctx.close_path();
        ctx.fill();
        if prey {
            // The two LEDs that let the predator tell the prey from a wall.
            for y in [-0.22 * r, 0.22 * r] {
                ctx.set_fill_style_str("rgba(168, 255, 62, 0.35)");
                ctx.begin_path();
                ctx.arc(0.1 * r, y, 0.32 * r, 0.0, std::f64::consts::TAU)
                    .map_err(canvas_error)?;
                ctx.fill();
                ctx.set_fill_style_str(LED);
                ctx.begin_path();
                ctx.arc(0.1 * r, y, 0.16 * r, 0.0, std::f64::consts::TAU)
                    .map_err(canvas_error)?;
                ctx.fill();
            }
        }
        Ok(())
    }

    /// The capture distance around the predator, and the capture itself.
    fn capture(
        &self,
        replay: &Replay,
        v: &FrameView,
        captured: bool,
        now_ms: f64,
    ) -> Result<(), JsError> {
        let ctx = &self.ctx;
        let u = self.unit();
        let reach = (D_MAX - replay.model.capture_score).max(0.0);
        self.world()?;
        self.set_dash(&self.fine_dash)?;
        ctx.set_line_width(0.8 * u);
        ctx.set_stroke_style_str("rgba(179, 38, 30, 0.35)");
        ctx.begin_path();
        ctx.arc(
            v.predator.position.x,
            v.predator.position.y,
            reach,
            0.0,
            std::f64::consts::TAU,
        )
        .map_err(canvas_error)?;
        ctx.stroke();
        self.set_dash(&self.solid)?;
        if captured {
            let phase = (now_ms / 600.0).fract();
            let mid = v.predator.position + (v.prey.position - v.predator.position).scale(0.5);
            ctx.set_global_alpha(0.9 * (1.0 - phase));
            ctx.set_stroke_style_str("rgb(255, 111, 0)");
            ctx.set_line_width(3.0 * u);
            ctx.begin_path();
            ctx.arc(
                mid.x,
                mid.y,
                reach + 6.0 + 24.0 * phase,
                0.0,
                std::f64::consts::TAU,
            )
            .map_err(canvas_error)?;
            ctx.stroke();
            ctx.set_global_alpha(1.0);
        }
        Ok(())
    }

    /// Text over the arena, in CSS pixels.
    fn captions(&self, replay: &Replay, frame: u32) -> Result<(), JsError> {
        let ctx = &self.ctx;
        self.screen()?;
        ctx.set_font("600 12px system-ui, sans-serif");
        ctx.set_text_baseline("top");
        ctx.set_text_align("left");
        let shown = frame.min(replay.steps());
        let text = format!("step {shown} of {}", replay.model.steps);
        ctx.set_fill_style_str("rgba(255, 255, 255, 0.8)");
        ctx.fill_rect(10.0, 10.0, 7.0 * text.len() as f64 + 8.0, 18.0);
        ctx.set_fill_style_str(WALL);
        ctx.fill_text(&text, 14.0, 13.0).map_err(canvas_error)?;
        if let (Some(t), true) = (replay.capture_step(), replay.is_last(frame)) {
            let text = format!("Captured at step {t}!");
            ctx.set_font("700 16px system-ui, sans-serif");
            ctx.set_text_align("center");
            let mid = self.css / 2.0;
            ctx.set_fill_style_str("rgba(255, 111, 0, 0.92)");
            ctx.fill_rect(mid - 95.0, 34.0, 190.0, 26.0);
            ctx.set_fill_style_str("#ffffff");
            ctx.fill_text(&text, mid, 39.0).map_err(canvas_error)?;
        }
        Ok(())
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
            solid: js_sys::Array::new().into(),
            dashed: dash(4.0, 3.0),
            fine_dash: dash(2.0, 2.0),
            zones: false,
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

    /// Draws `frame` of `replay`; `now_ms` animates the capture flash.
    pub fn draw(
        &self,
        replay: &Replay,
        frame: u32,
        now_ms: f64,
        predator_sensors: bool,
        prey_sensors: bool,
    ) -> Result<(), JsError> {
        let v = replay.view(frame);
        self.ctx.save();
        let drawn = (|| {
            self.floor()?;
            // Sensor fields and trails stop at the walls, as the robots' view does.
            self.ctx.save();
            self.world()?;
            self.ctx.begin_path();
            self.ctx.rect(0.0, 0.0, ARENA_SIZE, ARENA_SIZE);
            self.ctx.clip();
            let inside = (|| {
                let names = if self.zones {
                    let percept = Percept::from_state(usize::from(replay.state_at(frame)));
                    Some(self.perception_zones(replay, &v, percept)?)
                } else {
                    None
                };
                self.trails(replay, frame)?;
                if prey_sensors {
                    self.sensors(&v.prey, &PREY_SENSORS, &v.prey_readings, true)?;
                    self.prey_hazard(replay, &v)?;
                }
                if predator_sensors {
                    self.sensors(&v.predator, &PREDATOR_SENSORS, &v.predator_readings, false)?;
                }
                Ok::<_, JsError>(names)
            })();
            self.ctx.restore();
            let names = inside?;
            let captured = replay.capture_step().is_some() && replay.is_last(frame);
            self.capture(replay, &v, captured, now_ms)?;
            self.hexapod(&v.prey, replay.model.radius, true)?;
            self.hexapod(&v.predator, replay.model.radius, false)?;
            if let Some(names) = names {
                self.zone_names(&names)?;
            }
            self.captions(replay, frame)
        })();
        self.ctx.restore();
        drawn
    }
}
