//! The paper's Figure 5: the population's mean fitness on the 100 fixed start
//! positions against the generation, each trial thin and the mean over trials thick.
//!
//! Beyond the paper (docs/model.md section 10) a population of prey is drawn the same
//! way, its dashed line the rate at which it escapes; a co-evolution draws both
//! populations, each in a panel of its own ([`draw_panels`]), because the prey's
//! fitness has a scale of its own (at most 424, any escape above any capture) and
//! sharing an axis with the predator's (up to about 1,230 a capture) would flatten it.
//!
//! The paper plots only fitness (rising from about 260–290 to about 430 in the first
//! ~50 generations, then slowly). Under its ×3 capture reward a population that
//! captures often scores well above the paper's level (docs/model.md section 9), so
//! this chart also shows the fixed-position capture rate on a secondary axis (0–100 %,
//! dashed), which is the plain number behind the fitness. The fitness axis starts at
//! 250 like the paper's, or lower when the data does, and extends to fit the data.
//!
//! [`draw`] works on any plotters backend: the CLI draws into an SVG file, the browser
//! onto a canvas. It needs no font files: the SVG backend writes `<text>` elements and
//! the canvas draws text itself, while plotters' built-in estimate lays the labels out.
//! The legend is a strip of its own below the chart, sized from those estimates with a
//! margin, so it covers no line at any width.
//!
//! `data` holds what the figure shows ([`Figure5Data`]); `chart` draws it, `axes`
//! sets its ranges, `bands` draws a sweep's bands ([`Band`]), `legend` lays out and draws its legend, [`style`] holds its colours
//! and words, and [`numbers`] gives the numbers it draws, for the page's table; `resolution`
//! thins a series of more points than the chart has pixels.

mod axes;
mod bands;
mod chart;
mod data;
mod legend;
pub mod measured;
pub mod numbers;
mod resolution;
pub mod style;

pub use chart::{draw, draw_panels, draw_styled};
pub use data::Band;
pub use data::Figure5Data;
