//! The arena scene's colours and the few constructors its shapes are made with, shared
//! by the floor ([`super::arena`]) and the robots ([`super::robots`]).

use super::{Cap, Geometry, Join, Paint, Part, Shape, Stroke};

pub(super) const FLOOR: &str = "#f6f3ec";
pub(super) const OUTSIDE: &str = "#d9d4c7";
pub(super) const GRID: &str = "rgba(120, 110, 90, 0.16)";
pub(super) const GRID_5: &str = "rgba(120, 110, 90, 0.32)";
pub(super) const WALL: &str = "#4a4236";
pub(super) const PREDATOR: &str = "#b3261e";
pub(super) const PREDATOR_DARK: &str = "#6e1510";
pub(super) const PREY: &str = "#1f5fa8";
pub(super) const PREY_DARK: &str = "#123a66";

/// A solid line of `width` arena units.
pub(super) fn line(colour: &'static str, alpha: f64, width: f64) -> Stroke {
    Stroke {
        colour,
        alpha,
        width,
        dash: None,
        cap: Cap::Butt,
        join: Join::Miter,
    }
}

/// A fill.
pub(super) fn paint(colour: &'static str, alpha: f64) -> Option<Paint> {
    Some(Paint { colour, alpha })
}

/// A shape.
pub(super) fn shape(
    part: Part,
    geometry: Geometry,
    fill: Option<Paint>,
    stroke: Option<Stroke>,
) -> Shape {
    Shape {
        part,
        geometry,
        fill,
        stroke,
    }
}
