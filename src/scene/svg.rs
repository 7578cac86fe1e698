//! A [`Scene`] as an SVG document, written by hand: what `cga replay --svg` saves and
//! the page's "Download arena (SVG)" offers, the same picture the canvas paints.
//!
//! The arena's shapes sit in a group whose transform flips y (arena coordinates are y
//! up), the ones inside the walls clipped to them; the labels are laid out in the view's
//! pixels on top, upright. Each shape carries a `class` naming its part (`sensor
//! predator lit`, `body prey`, …), so a reader can find what is drawn. Text is not
//! measured here: a label's box fitted to its text takes 0.6 of its size per character.

use super::{Align, Baseline, Cap, Geometry, Join, Part, Scene, Shape, MARGIN};
use crate::config::ARENA_SIZE;
use std::f64::consts::{PI, TAU};
use std::fmt::Write;

/// A number as short text: at most three decimals, no trailing zeros.
fn n(x: f64) -> String {
    let s = format!("{x:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

/// Text with the characters XML reserves escaped.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The part's class names.
fn class(part: &Part) -> String {
    let who = |prey: &bool| if *prey { "prey" } else { "predator" };
    match part {
        Part::Outside => "outside".into(),
        Part::Floor => "floor".into(),
        Part::Grid => "grid".into(),
        Part::Wall => "wall".into(),
        Part::Origin => "origin".into(),
        Part::Zone { situation, current } | Part::Band { situation, current } => format!(
            "{} {}{}",
            if matches!(part, Part::Zone { .. }) {
                "zone"
            } else {
                "band"
            },
            situation.name().to_lowercase().replace(' ', "-"),
            if *current { " current" } else { "" }
        ),
        Part::Trail { prey } => format!("trail {}", who(prey)),
        Part::StartMark { prey } => format!("start {}", who(prey)),
        Part::Sensor { prey, index, lit } => format!(
            "sensor {} s{index}{}",
            who(prey),
            if *lit { " lit" } else { "" }
        ),
        Part::WallMark { prey, index } => format!("wall-mark {} s{index}", who(prey)),
        Part::Hazard => "hazard".into(),
        Part::Reach => "reach".into(),
        Part::Flash => "flash".into(),
        Part::Disc { prey } => format!("disc {}", who(prey)),
        Part::Legs { prey } => format!("legs {}", who(prey)),
        Part::Body { prey } => format!("body {}", who(prey)),
        Part::Nose { prey } => format!("nose {}", who(prey)),
        Part::Led => "led prey".into(),
    }
}

/// Path data through `points`.
fn through(d: &mut String, points: &[crate::world::geometry::Vec2]) {
    for (i, p) in points.iter().enumerate() {
        let _ = write!(
            d,
            "{}{} {} ",
            if i == 0 { 'M' } else { 'L' },
            n(p.x),
            n(p.y)
        );
    }
}

/// One shape's element.
fn element(out: &mut String, s: &Shape) {
    let mut style = String::new();
    match s.fill {
        Some(f) => {
            let _ = write!(
                style,
                r#" fill="{}" fill-opacity="{}""#,
                f.colour,
                n(f.alpha)
            );
        }
        None => style.push_str(r#" fill="none""#),
    }
    if let Some(k) = s.stroke {
        let _ = write!(
            style,
            r#" stroke="{}" stroke-opacity="{}" stroke-width="{}""#,
            k.colour,
            n(k.alpha),
            n(k.width)
        );
        if let Some([on, off]) = k.dash {
            let _ = write!(style, r#" stroke-dasharray="{} {}""#, n(on), n(off));
        }
        if k.cap == Cap::Round {
            let _ = write!(style, r#" stroke-linecap="{}""#, k.cap.css());
        }
        if k.join == Join::Round {
            let _ = write!(style, r#" stroke-linejoin="{}""#, k.join.css());
        }
    }
    let class = class(&s.part);
    let _ = match &s.geometry {
        Geometry::Rect { min, size } => writeln!(
            out,
            r#"<rect class="{class}" x="{}" y="{}" width="{}" height="{}"{style}/>"#,
            n(min.x),
            n(min.y),
            n(size.x),
            n(size.y)
        ),
        Geometry::Circle { centre, radius } => writeln!(
            out,
            r#"<circle class="{class}" cx="{}" cy="{}" r="{}"{style}/>"#,
            n(centre.x),
            n(centre.y),
            n(*radius)
        ),
        Geometry::Ellipse {
            centre,
            radii,
            angle,
        } => writeln!(
            out,
            r#"<ellipse class="{class}" cx="{x}" cy="{y}" rx="{}" ry="{}" transform="rotate({} {x} {y})"{style}/>"#,
            n(radii.x),
            n(radii.y),
            n(angle.to_degrees()),
            x = n(centre.x),
            y = n(centre.y),
        ),
        g => writeln!(
            out,
            r#"<path class="{class}" d="{}"{style}/>"#,
            path_data(g)
        ),
    };
}

/// The geometry as SVG path data, in arena coordinates: what the SVG document draws a
/// sector, lines or a polygon with, and what the page's canvas paints every shape with
/// (a `Path2D` made from it).
pub fn path_data(g: &Geometry) -> String {
    let mut d = String::new();
    let _ = match g {
        Geometry::Rect { min, size } => write!(
            d,
            "M{} {} h{} v{} h{} Z",
            n(min.x),
            n(min.y),
            n(size.x),
            n(size.y),
            n(-size.x)
        ),
        Geometry::Circle { centre, radius } => {
            let r = n(*radius);
            let (a, b, y) = (n(centre.x + radius), n(centre.x - radius), n(centre.y));
            write!(
                d,
                "M{a} {y} A{r} {r} 0 1 1 {b} {y} A{r} {r} 0 1 1 {a} {y} Z"
            )
        }
        Geometry::Ellipse {
            centre,
            radii,
            angle,
        } => {
            let (dx, dy) = (radii.x * angle.cos(), radii.x * angle.sin());
            let (a, b) = (
                (centre.x + dx, centre.y + dy),
                (centre.x - dx, centre.y - dy),
            );
            let (rx, ry, deg) = (n(radii.x), n(radii.y), n(angle.to_degrees()));
            let (ax, ay, bx, by) = (n(a.0), n(a.1), n(b.0), n(b.1));
            write!(
                d,
                "M{ax} {ay} A{rx} {ry} {deg} 1 1 {bx} {by} A{rx} {ry} {deg} 1 1 {ax} {ay} Z"
            )
        }
        Geometry::Sector {
            centre,
            inner,
            outer,
            from,
            to,
        } => {
            let sweep = (to - from).rem_euclid(TAU);
            let large = u8::from(sweep > PI);
            let point = |r: f64, a: f64| (n(centre.x + r * a.cos()), n(centre.y + r * a.sin()));
            let (ax, ay) = point(*outer, *from);
            let (bx, by) = point(*outer, *to);
            let o = n(*outer);
            if *inner > 0.0 {
                let (cx, cy) = point(*inner, *to);
                let (ex, ey) = point(*inner, *from);
                let i = n(*inner);
                write!(
                    d,
                    "M{ax} {ay} A{o} {o} 0 {large} 1 {bx} {by} L{cx} {cy} A{i} {i} 0 {large} 0 {ex} {ey} Z"
                )
            } else {
                let (x, y) = (n(centre.x), n(centre.y));
                write!(d, "M{x} {y} L{ax} {ay} A{o} {o} 0 {large} 1 {bx} {by} Z")
            }
        }
        Geometry::Lines(lines) => {
            lines.iter().for_each(|l| through(&mut d, l));
            d.truncate(d.trim_end().len());
            Ok(())
        }
        Geometry::Polygon(points) => {
            through(&mut d, points);
            d.push('Z');
            Ok(())
        }
    };
    d
}

/// The scene as a complete SVG document, `scene.side` pixels square.
pub fn to_svg(scene: &Scene) -> String {
    let side = n(scene.side);
    let k = scene.scale();
    let mut out = String::with_capacity(64 * 1024);
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{side}" height="{side}" viewBox="0 0 {side} {side}" font-family="system-ui, sans-serif">"#
    );
    let _ = writeln!(
        out,
        r#"<defs><clipPath id="walls"><rect x="0" y="0" width="{a}" height="{a}"/></clipPath></defs>"#,
        a = n(ARENA_SIZE)
    );
    let _ = writeln!(
        out,
        r#"<g class="arena" transform="matrix({k:.6} 0 0 {:.6} {:.6} {:.6})">"#,
        -k,
        MARGIN * k,
        (ARENA_SIZE + MARGIN) * k
    );
    scene.floor.iter().for_each(|s| element(&mut out, s));
    out.push_str("<g clip-path=\"url(#walls)\">\n");
    scene.inside.iter().for_each(|s| element(&mut out, s));
    out.push_str("</g>\n");
    scene.over.iter().for_each(|s| element(&mut out, s));
    out.push_str("</g>\n");
    for l in &scene.labels {
        let width = 0.6 * l.size * l.text.chars().count() as f64;
        let ((x, y), backdrop) = scene.place(l, width);
        if let (Some((colour, _)), Some([left, top, w, h])) = (l.backdrop, backdrop) {
            let _ = writeln!(
                out,
                r#"<rect class="label-box" x="{}" y="{}" width="{}" height="{}" fill="{colour}"/>"#,
                n(left),
                n(top),
                n(w),
                n(h)
            );
        }
        let anchor = match l.align {
            Align::Start => "start",
            Align::Centre => "middle",
        };
        let baseline = match l.baseline {
            Baseline::Top => "hanging",
            Baseline::Middle => "middle",
        };
        let _ = writeln!(
            out,
            r#"<text class="label" x="{}" y="{}" font-size="{}" font-weight="{}" fill="{}" text-anchor="{anchor}" dominant-baseline="{baseline}">{}</text>"#,
            n(x),
            n(y),
            n(l.size),
            l.weight,
            l.colour,
            escape(&l.text)
        );
    }
    out.push_str("</svg>\n");
    out
}
