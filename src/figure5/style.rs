//! Figure 5's style: the colours of its lines (and of a sweep's bands), the words of its titles and legend for
//! a predator's panel or a prey's, and the error type every drawing step returns. The
//! chart ([`super::chart`]), its legend ([`super::legend`]), the page's table of the
//! numbers ([`super::numbers`]) and the tests read them here, so a colour or a word is
//! written once.

use crate::cga::side::Role;
use plotters::style::RGBColor;

/// What a drawing step returns: plotters' error of any backend, boxed, so each step is
/// a plain `?`; it becomes a sentence once, where the figure is drawn ([`super::draw`]).
pub(crate) type Drawn<T = ()> = Result<T, Box<dyn std::error::Error>>;

/// The sentence a failed drawing becomes.
pub(crate) fn failure(e: impl std::fmt::Display) -> String {
    format!("cannot draw Figure 5: {e}")
}

/// How large Figure 5 writes: every font, and the room kept for the text, `text_scale`
/// times its usual size (the page asks for more in presentation mode, so a projector's
/// back row reads it; 1 elsewhere). The lines and the picture's size stay as they are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Figure5Style {
    pub text_scale: f64,
}

impl Default for Figure5Style {
    fn default() -> Self {
        Figure5Style { text_scale: 1.0 }
    }
}

impl Figure5Style {
    /// The text scale, made sane: 1 unless finite, and within 0.5 to 3.
    pub fn text(&self) -> f64 {
        if self.text_scale.is_finite() {
            self.text_scale.clamp(0.5, 3.0)
        } else {
            1.0
        }
    }

    /// `base` pixels of text (or of room for text) at this scale.
    pub fn px(&self, base: u32) -> u32 {
        (f64::from(base) * self.text()).round() as u32
    }
}

/// Colours of the individual trials (thin lines), cycled.
pub const TRIAL_COLOURS: [RGBColor; 5] = [
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
];
/// The mean over trials (thick).
pub const MEAN_COLOUR: RGBColor = RGBColor(0, 0, 0);
/// A predator's capture rate (dashed, on the right axis).
pub const CAPTURE_COLOUR: RGBColor = RGBColor(214, 39, 40);
/// A prey's escape rate: orange, apart from the predators' red and every trial colour.
pub const ESCAPE_COLOUR: RGBColor = RGBColor(217, 95, 2);
/// The faint per-generation series (the trial in progress, on its own starts).
pub const GENERATION_COLOUR: RGBColor = RGBColor(150, 150, 150);

/// The colour of the rate `role`'s panel draws dashed.
pub fn rate_colour(role: Role) -> RGBColor {
    match role {
        Role::Predator => CAPTURE_COLOUR,
        Role::Prey => ESCAPE_COLOUR,
    }
}

/// What the rate of `role`'s panel is, in the legend's words and in one word: a
/// predator's capture rate, a prey's escape rate.
pub fn rate_name(role: Role) -> (&'static str, &'static str) {
    match role {
        Role::Predator => ("capture rate", "capture"),
        Role::Prey => ("escape rate", "escape"),
    }
}

/// The title of the right axis of `role`'s panel.
pub fn rate_axis(role: Role) -> &'static str {
    match role {
        Role::Predator => "CAPTURE RATE (%)",
        Role::Prey => "ESCAPE RATE (%)",
    }
}

/// The chart's title for `role`'s panel, alone in the picture or one of `several`
/// panels; `narrow` picks shorter words.
pub fn caption(role: Role, several: bool, narrow: bool) -> &'static str {
    match (role, several, narrow) {
        (Role::Predator, false, _) => "Population mean fitness on the fixed positions",
        (Role::Predator, true, false) => {
            "Predators: population mean fitness on the fixed positions"
        }
        (Role::Predator, true, true) => "Predators: mean fitness, fixed positions",
        (Role::Prey, _, false) => "Prey: population mean fitness on the fixed positions",
        (Role::Prey, _, true) => "Prey: mean fitness, fixed positions",
    }
}

/// The settings' colours, cycled (Tableau 10: told apart on white, and from the
/// figure's black mean and red capture rate by their place in the legend).
pub const BAND_COLOURS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The colour of a sweep's band `k`.
pub fn band_colour(k: usize) -> RGBColor {
    BAND_COLOURS[k % BAND_COLOURS.len()]
}
