//! Figure 5 as drawn (`predator_cga::figure5`), read back from its SVG: the titles
//! and axes of a predator's panel and a prey's, two panels stacked, the legend in its
//! strip below the chart with its words inside its box, one line per trial, and any
//! values, however extreme, drawn promptly.
#![cfg(not(target_arch = "wasm32"))]

use plotters::prelude::*;
use predator_cga::cga::side::Role;
use predator_cga::figure5::style::{CAPTURE_COLOUR, ESCAPE_COLOUR};
use predator_cga::figure5::{draw, draw_panels, Figure5Data};

fn sample() -> Figure5Data {
    let trial = |k: u32| {
        (0..=30)
            .map(|i| {
                (
                    i * 10,
                    270.0 + f64::from(k) * 5.0 + 200.0 * (f64::from(i) / 30.0),
                )
            })
            .collect::<Vec<_>>()
    };
    let rate = |k: u32| {
        (0..=30)
            .map(|i| (i * 10, f64::from(i + k) / 40.0))
            .collect::<Vec<_>>()
    };
    Figure5Data {
        generations: 300,
        trials: (0..3).map(trial).collect(),
        capture_rate: (0..3).map(rate).collect(),
        generation_best: (0..=300).map(|g| (g, 400.0 + f64::from(g))).collect(),
        generation_mean: Vec::new(),
        role: Role::Predator,
        bands: Vec::new(),
    }
}

/// A prey population's data: fitness 20 to 220 (so the axis must start at 0), capture
/// rates falling from 90% to 15%.
fn prey_sample() -> Figure5Data {
    let trial = (0..=30)
        .map(|i| (i * 10, 20.0 + 200.0 * f64::from(i) / 30.0))
        .collect::<Vec<_>>();
    let rate = (0..=30)
        .map(|i| (i * 10, 0.9 - 0.75 * f64::from(i) / 30.0))
        .collect::<Vec<_>>();
    Figure5Data {
        generations: 300,
        trials: vec![trial],
        capture_rate: vec![rate],
        ..Figure5Data::default()
    }
    .of_role(Role::Prey)
}

/// The points of the SVG's polylines drawn in `colour` (as `rgb(r,g,b)`), in pixels.
fn polylines_in(out: &str, colour: RGBColor) -> Vec<Vec<(f64, f64)>> {
    let stroke = format!(
        "stroke=\"#{:02X}{:02X}{:02X}\"",
        colour.0, colour.1, colour.2
    );
    out.split("<polyline")
        .skip(1)
        .filter(|p| p.split("/>").next().unwrap().contains(&stroke))
        .map(|p| {
            let from = p.find("points=\"").unwrap() + 8;
            let len = p[from..].find('"').unwrap();
            p[from..from + len]
                .split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

#[test]
fn a_prey_panel_shows_its_escape_rate() {
    let data = prey_sample();
    let out = svg(&data);
    for words in [
        "Prey: population mean fitness on the fixed positions",
        "ESCAPE RATE (%)",
        "escape rate (right axis)",
        "FITNESS",
    ] {
        assert!(out.contains(words), "missing {words:?}");
    }
    assert!(
        !out.contains("CAPTURE"),
        "a prey's panel names no capture rate"
    );
    // The escape rate (orange) rises as the capture rate falls: 10% to 85%, so its
    // line climbs (SVG y grows downwards).
    let lines = polylines_in(&out, ESCAPE_COLOUR);
    let rate = lines
        .iter()
        .find(|l| l.len() > 2)
        .expect("the escape rate's line");
    assert!(rate[0].1 > rate[rate.len() - 1].1, "{rate:?}");
    assert!(polylines_in(&out, CAPTURE_COLOUR).is_empty());
}

/// Two panels, the predators' above the prey's, each with its own title, both axes'
/// titles and its legend, in one picture.
#[test]
fn panels_stack_the_predators_above_the_prey() {
    for size in [(900, 1000), (340, 640)] {
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
            draw_panels(&root, &[sample(), prey_sample()]).unwrap();
        }
        let all = texts(&out);
        let y_of = |words: &str| {
            all.iter()
                .filter(|t| t.1 == words)
                .map(|t| attr(t.0, "y"))
                .collect::<Vec<_>>()
        };
        let narrow = size.0 < 520;
        let (top, bottom) = if narrow {
            (
                "Predators: mean fitness, fixed positions",
                "Prey: mean fitness, fixed positions",
            )
        } else {
            (
                "Predators: population mean fitness on the fixed positions",
                "Prey: population mean fitness on the fixed positions",
            )
        };
        let (top, bottom) = (y_of(top), y_of(bottom));
        assert!(
            top.len() == 1 && bottom.len() == 1,
            "one title each at {size:?}"
        );
        let half = f64::from(size.1) / 2.0;
        assert!(
            top[0] < half && bottom[0] > half,
            "{top:?} {bottom:?} at {size:?}"
        );
        assert_eq!(y_of("GENERATIONS").len(), 2, "two x axes at {size:?}");
        assert_eq!(y_of("FITNESS").len(), 2, "two fitness axes at {size:?}");
        assert_eq!(y_of("CAPTURE RATE (%)").len(), 1);
        assert_eq!(y_of("ESCAPE RATE (%)").len(), 1);
        // Each panel's legend lies within its half of the picture.
        let (mean, escape) = if narrow {
            ("mean capture %", "escape % (right)")
        } else {
            ("mean capture rate (right axis)", "escape rate (right axis)")
        };
        assert!(
            y_of(mean)[0] < half && y_of(escape)[0] > half,
            "legends at {size:?}"
        );
        assert!(y_of(escape)[0] < f64::from(size.1));
    }
}

fn svg(data: &Figure5Data) -> String {
    svg_sized(data, (800, 500))
}

fn svg_sized(data: &Figure5Data, size: (u32, u32)) -> String {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        draw(&root, data).unwrap();
    }
    out
}

/// The value of attribute `name` in the SVG element `tag`.
fn attr(tag: &str, name: &str) -> f64 {
    let key = format!(" {name}=\"");
    let from = tag
        .find(&key)
        .unwrap_or_else(|| panic!("no {name} in {tag}"))
        + key.len();
    let len = tag[from..].find('"').unwrap();
    tag[from..from + len].parse().unwrap()
}

/// The SVG's text elements: (opening tag, text).
fn texts(out: &str) -> Vec<(&str, &str)> {
    out.split("<text")
        .skip(1)
        .map(|t| {
            let (tag, rest) = t.split_once('>').unwrap();
            (tag, rest.split("</text>").next().unwrap().trim())
        })
        .collect()
}

#[test]
fn legend_sits_below_the_chart_and_its_box_holds_its_words() {
    let mut data = sample();
    data.generation_mean = data.generation_best.clone();
    for (size, words) in [
        ((800, 500), "generation mean (own starts)"),
        ((330, 340), "mean (own starts)"),
    ] {
        let out = svg_sized(&data, size);
        let rect = out.split("<rect").last().unwrap();
        let (x, y, w) = (attr(rect, "x"), attr(rect, "y"), attr(rect, "width"));
        let h = attr(rect, "height");
        assert!(
            y + h <= f64::from(size.1),
            "the legend fits the picture at {size:?}"
        );
        let all = texts(&out);
        let (axis, _) = all.iter().find(|t| t.1 == "GENERATIONS").unwrap();
        assert!(
            y > attr(axis, "y"),
            "the legend is below the x axis title at {size:?}"
        );
        let legend: Vec<_> = all.iter().filter(|t| attr(t.0, "y") > y).collect();
        // Own-start best and mean, the three trials, their mean and the capture rate.
        assert_eq!(legend.len(), 7, "seven entries at {size:?}");
        assert!(legend.iter().any(|t| t.1 == words), "{words:?} at {size:?}");
        for (tag, text) in legend {
            // A generous 0.6 em a character of the size the SVG asks for.
            let right = attr(tag, "x") + 0.6 * attr(tag, "font-size") * text.len() as f64;
            assert!(
                attr(tag, "x") > x && right < x + w,
                "{text:?} inside the legend box at {size:?}"
            );
        }
    }
}

#[test]
fn svg_has_axis_titles_and_a_line_per_trial() {
    let data = sample();
    let out = svg(&data);
    for title in [
        "GENERATIONS",
        "FITNESS",
        "CAPTURE RATE (%)",
        "trial 1",
        "trial 2",
        "trial 3",
        "mean of 3 trials",
    ] {
        assert!(out.contains(title), "missing {title:?}");
    }
    assert!(out.contains("<text"), "labels are drawn as SVG text");
    // Three trials, their mean and the generation best are solid polylines; the
    // capture rates and legend marks add more.
    let polylines = out.matches("<polyline").count();
    assert!(polylines >= data.trials.len() + 2, "{polylines} polylines");
}

#[test]
fn empty_data_still_draws_axes() {
    let out = svg(&Figure5Data::default());
    assert!(out.contains("GENERATIONS") && out.contains("FITNESS"));
}

/// Draws `data` on another thread and waits at most `limit` for it: a drawing that
/// never returns fails the test instead of hanging it.
fn draws_within(data: Figure5Data, limit: std::time::Duration) -> Result<String, String> {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut out = String::new();
        let drawn = {
            let root = SVGBackend::with_string(&mut out, (800, 500)).into_drawing_area();
            draw(&root, &data)
        };
        let _ = tx.send(drawn.map(|()| out));
    });
    rx.recv_timeout(limit)
        .unwrap_or_else(|_| panic!("drawing did not return within {limit:?}"))
}

/// Any finite values (and the non-finite ones, which no check lets through) draw
/// promptly: a value of 1.72e308 or more, or a spread that overflows, once made
/// plotters' tick search loop forever on an infinite axis span.
#[test]
fn extreme_values_draw_promptly() {
    let extremes = [
        1.75e308,
        f64::MAX,
        -f64::MAX,
        1e300,
        -1e300,
        1e17,
        1e17 + 64.0,
        5e-324,
        -0.0,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
    ];
    for &v in &extremes {
        for &w in &[300.0, -v, v, 1e-300] {
            let data = Figure5Data {
                generations: 10,
                trials: vec![vec![(0, v), (10, w)], vec![(0, w), (10, v)]],
                capture_rate: vec![vec![(0, v), (10, w)], vec![(0, 0.5)]],
                generation_best: vec![(0, v), (5, w)],
                generation_mean: vec![(0, w), (5, v)],
                role: if v > 0.0 { Role::Prey } else { Role::Predator },
                bands: Vec::new(),
            };
            let out = draws_within(data, std::time::Duration::from_secs(5))
                .unwrap_or_else(|e| panic!("{v}, {w}: {e}"));
            assert!(out.contains("FITNESS"), "{v}, {w}");
        }
    }
    let far = Figure5Data {
        generations: u32::MAX,
        trials: vec![vec![(0, 1.75e308), (u32::MAX, -1.75e308)]],
        ..Figure5Data::default()
    };
    draws_within(far, std::time::Duration::from_secs(5)).unwrap();
}

/// The style's text scale makes every word of the figure larger, and only its words:
/// at 1.7 (the page's presentation mode) the smallest text of a 1,000 px picture is
/// 1.7 times the smallest at 1, past 20 px on screen, and its lines are the same.
#[test]
fn the_text_scale_makes_the_words_larger_and_only_them() {
    use predator_cga::figure5::{draw_styled, style::Figure5Style};
    let drawn = |scale: f64| {
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, (1000, 560)).into_drawing_area();
            let style = Figure5Style { text_scale: scale };
            draw_styled(&root, &[sample()], &style).unwrap();
        }
        out
    };
    let (plain, large) = (drawn(1.0), drawn(1.7));
    // The SVG backend writes font-size as the font's size / 1.24.
    let smallest = |out: &str| {
        texts(out)
            .iter()
            .map(|(tag, _)| 1.24 * attr(tag, "font-size"))
            .fold(f64::INFINITY, f64::min)
    };
    let (a, b) = (smallest(&plain), smallest(&large));
    assert!((b / a - 1.7).abs() < 0.1, "{a} → {b}");
    assert!(b >= 20.0, "the smallest text at 1.7 is {b} px");
    let mean = |out: &str| polylines_in(out, RGBColor(31, 119, 180)).len();
    assert_eq!(mean(&plain), mean(&large), "the lines are the same lines");
    assert_eq!(
        drawn(f64::NAN),
        plain,
        "a text scale that is no number is 1"
    );
}
