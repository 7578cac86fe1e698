//! Pictures as data: the arena at one frame of a recorded episode as plain shapes in
//! arena coordinates (origin bottom-left, y up, 1 unit ~ 1 inch as in the paper's lab),
//! computed here once and painted by whoever shows it: the page's canvas
//! (`src/wasm/arena_view.rs`, which only paints) or SVG ([`svg`], for `cga replay
//! --svg` and the page's download). Every rule of what is drawn (which sensor is lit,
//! where the prey believes its hazard is, which perception zone is current, when the
//! capture shows) is taken from the model ([`crate::world`]), not restated.
//!
//! A [`Scene`] is drawn for a view `side` CSS pixels wide: line widths and marks that
//! should look the same at any size are given in arena units worth so many pixels.

pub mod arena;
mod palette;
mod robots;
pub mod svg;

use crate::config::ARENA_SIZE;
use crate::world::geometry::Vec2;
use crate::world::perception::Situation;

/// Arena units of floor shown around the walls.
pub const MARGIN: f64 = 6.0;
/// The side of the square shown, in arena units.
pub const SPAN: f64 = ARENA_SIZE + 2.0 * MARGIN;

/// A CSS colour.
pub type Colour = &'static str;

/// A fill: a colour and its opacity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Paint {
    pub colour: Colour,
    pub alpha: f64,
}

/// How a line ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cap {
    Butt,
    Round,
}

impl Cap {
    /// Its name in CSS and SVG (`stroke-linecap`, a canvas's `lineCap`).
    pub fn css(self) -> &'static str {
        ["butt", "round"][self as usize]
    }
}

/// How a line turns a corner.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Join {
    Miter,
    Round,
}

impl Join {
    /// Its name in CSS and SVG (`stroke-linejoin`, a canvas's `lineJoin`).
    pub fn css(self) -> &'static str {
        ["miter", "round"][self as usize]
    }
}

/// An outline: colour, opacity, width and dashes (on, off) in arena units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stroke {
    pub colour: Colour,
    pub alpha: f64,
    pub width: f64,
    pub dash: Option<[f64; 2]>,
    pub cap: Cap,
    pub join: Join,
}

/// A shape's outline, in arena coordinates; angles in radians counter-clockwise from
/// the x axis.
#[derive(Clone, Debug, PartialEq)]
pub enum Geometry {
    /// An axis-aligned rectangle from its lower-left corner.
    Rect {
        min: Vec2,
        size: Vec2,
    },
    Circle {
        centre: Vec2,
        radius: f64,
    },
    /// An ellipse whose first radius lies along `angle`.
    Ellipse {
        centre: Vec2,
        radii: Vec2,
        angle: f64,
    },
    /// A ring's sector between radii `inner` and `outer`, swept counter-clockwise from
    /// `from` to `to`; a wedge from the centre when `inner` is 0.
    Sector {
        centre: Vec2,
        inner: f64,
        outer: f64,
        from: f64,
        to: f64,
    },
    /// Open lines, each through its points in order.
    Lines(Vec<Vec<Vec2>>),
    /// A closed polygon.
    Polygon(Vec<Vec2>),
}

/// What a shape shows, so a test (or an SVG reader) can find it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// The floor beyond the walls, the floor, its 1-foot grid, the walls, the origin.
    Outside,
    Floor,
    Grid,
    Wall,
    Origin,
    /// A target zone of the predator's perception; `current` when the prey is in it.
    Zone {
        situation: Situation,
        current: bool,
    },
    /// An obstacle band along one of the predator's sensor axes.
    Band {
        situation: Situation,
        current: bool,
    },
    /// A robot's path so far, and where it started.
    Trail {
        prey: bool,
    },
    StartMark {
        prey: bool,
    },
    /// Sensor `index` of a robot's table (its field or its ray); `lit` when it detects
    /// something (a robot in its field, or for a ray a wall within its range).
    Sensor {
        prey: bool,
        index: usize,
        lit: bool,
    },
    /// Where sensor `index`'s axis meets the wall it measures.
    WallMark {
        prey: bool,
        index: usize,
    },
    /// Where the fleeing prey believes the hazard is.
    Hazard,
    /// The capture distance around the predator, and the flash of a capture.
    Reach,
    Flash,
    /// A robot: the disc the movement check keeps inside the walls, its legs, body and
    /// nose; the prey's two LEDs.
    Disc {
        prey: bool,
    },
    Legs {
        prey: bool,
    },
    Body {
        prey: bool,
    },
    Nose {
        prey: bool,
    },
    Led,
}

/// One shape: filled, then outlined.
#[derive(Clone, Debug, PartialEq)]
pub struct Shape {
    pub part: Part,
    pub geometry: Geometry,
    pub fill: Option<Paint>,
    pub stroke: Option<Stroke>,
}

/// Where a label's text is anchored horizontally, and vertically.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Align {
    Start,
    Centre,
}

impl Align {
    /// Its name as a canvas's `textAlign`.
    pub fn css(self) -> &'static str {
        ["left", "center"][self as usize]
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Baseline {
    Top,
    Middle,
}

impl Baseline {
    /// Its name as a canvas's `textBaseline`.
    pub fn css(self) -> &'static str {
        ["top", "middle"][self as usize]
    }
}

/// The box behind a label.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Fit {
    /// This rectangle, in arena coordinates.
    Box { min: Vec2, size: Vec2 },
    /// Around the text as wide as it is measured plus `pad` pixels and `height` pixels
    /// high, centred on the anchor, which moves so that the box stays in the view.
    Text { pad: f64, height: f64 },
}

/// Text laid over the arena, upright whatever the arena's axes; sizes in CSS pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub text: String,
    /// The anchor, in arena coordinates.
    pub at: Vec2,
    pub size: f64,
    pub weight: u16,
    pub colour: Colour,
    pub align: Align,
    pub baseline: Baseline,
    pub backdrop: Option<(Colour, Fit)>,
}

/// The arena at one frame: painted in this order, `inside` clipped to the walls.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The view's side in CSS pixels.
    pub side: f64,
    /// The floor, its grid and the walls.
    pub floor: Vec<Shape>,
    /// What the robots sense and where they went, which stops at the walls as the
    /// robots' view does: perception zones, trails, sensors, the prey's hazard.
    pub inside: Vec<Shape>,
    /// The capture distance and the robots themselves.
    pub over: Vec<Shape>,
    pub labels: Vec<Label>,
}

impl Scene {
    /// CSS pixels per arena unit.
    pub fn scale(&self) -> f64 {
        self.side / SPAN
    }

    /// Arena units per CSS pixel.
    pub fn unit(&self) -> f64 {
        SPAN / self.side
    }

    /// An arena point in the view's pixels, y down from the top-left corner.
    pub fn to_view(&self, p: Vec2) -> (f64, f64) {
        let k = self.scale();
        ((p.x + MARGIN) * k, (ARENA_SIZE + MARGIN - p.y) * k)
    }

    /// A point of the view, in pixels from its top-left corner, in arena coordinates.
    pub fn from_view(&self, x: f64, y: f64) -> Vec2 {
        let u = self.unit();
        Vec2::new(x * u - MARGIN, ARENA_SIZE + MARGIN - y * u)
    }

    /// Every shape, in the order painted.
    pub fn shapes(&self) -> impl Iterator<Item = &Shape> {
        self.floor.iter().chain(&self.inside).chain(&self.over)
    }

    /// The label's anchor in view pixels and its box (left, top, width, height), for
    /// text measured `text_width` pixels wide: what both painters draw.
    pub fn place(&self, label: &Label, text_width: f64) -> ((f64, f64), Option<[f64; 4]>) {
        let (x, y) = self.to_view(label.at);
        match label.backdrop {
            None => ((x, y), None),
            Some((_, Fit::Box { min, size })) => {
                let (left, bottom) = self.to_view(min);
                let k = self.scale();
                let (w, h) = (size.x * k, size.y * k);
                ((x, y), Some([left, bottom - h, w, h]))
            }
            Some((_, Fit::Text { pad, height })) => {
                let w = text_width + pad;
                let x = x.clamp(w / 2.0, self.side - w / 2.0);
                let y = y.clamp(height / 2.0 + 1.0, self.side - height / 2.0 - 1.0);
                ((x, y), Some([x - w / 2.0, y - height / 2.0, w, height]))
            }
        }
    }
}
