//! A drawing backend whose text is measured by its caller ([`Measured`]): everything
//! else is the wrapped backend's own. The page measures on a canvas in the font the
//! text is drawn in, because plotters' own measure in the browser adds a `<span>` with
//! an inline `style`, which the page's Content-Security-Policy refuses (it would
//! measure the wrong font and report a violation on every draw). The legend's layout
//! (`super::legend`) is made from these measures.

use plotters::prelude::DrawingBackend;
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
};

/// What measures a text: its width and height in pixels in `font` (a CSS font, `style
/// size family`, as `"normal 12px sans-serif"`), or None when it cannot.
pub trait MeasureText {
    fn measure(&self, text: &str, font: &str) -> Option<(f64, f64)>;
}

/// `backend`, its text measured by `measure`.
pub struct Measured<B: DrawingBackend, M: MeasureText> {
    pub backend: B,
    pub measure: M,
}

/// The size `measure` gives `text` in `style`: its width, and its height unless that
/// is not a positive number (then 1.2 em); without a measure, plotters' own estimate
/// of 0.6 em a letter and 1.2 em. Whole pixels, rounded up.
pub fn text_size<S: BackendTextStyle>(
    measure: &impl MeasureText,
    text: &str,
    style: &S,
) -> (u32, u32) {
    let font = format!(
        "{} {}px {}",
        style.style().as_str(),
        style.size(),
        style.family().as_str()
    );
    let em = style.size();
    let (width, height) = match measure.measure(text, &font) {
        Some((w, h)) => (
            w,
            if h.is_finite() && h > 0.0 {
                h
            } else {
                1.2 * em
            },
        ),
        None => (0.6 * em * text.chars().count() as f64, 1.2 * em),
    };
    (width.ceil().max(0.0) as u32, height.ceil().max(0.0) as u32)
}

impl<B: DrawingBackend, M: MeasureText> DrawingBackend for Measured<B, M> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.backend.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.backend.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.backend.present()
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.backend.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.backend.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.backend
            .draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.backend.draw_path(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.backend.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.backend.fill_polygon(vert, style)
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.backend.draw_text(text, style, pos)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<B::ErrorType>> {
        Ok(text_size(&self.measure, text, style))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figure5::{draw, Figure5Data};
    use plotters::prelude::*;
    use std::cell::RefCell;

    /// Measures every text `width` px a letter, `height` tall, and keeps the fonts asked.
    struct Fixed {
        width: f64,
        height: f64,
        fonts: RefCell<Vec<String>>,
    }

    impl MeasureText for Fixed {
        fn measure(&self, text: &str, font: &str) -> Option<(f64, f64)> {
            self.fonts.borrow_mut().push(font.to_string());
            (self.width >= 0.0).then_some((self.width * text.len() as f64, self.height))
        }
    }

    fn fixed(width: f64, height: f64) -> Fixed {
        Fixed {
            width,
            height,
            fonts: RefCell::new(Vec::new()),
        }
    }

    #[test]
    fn a_measure_gives_the_size_and_falls_back_to_plotters_estimate() {
        let style = TextStyle::from(("sans-serif", 12).into_font());
        let m = fixed(5.1, 14.2);
        assert_eq!(text_size(&m, "abcd", &style), (21, 15));
        assert_eq!(m.fonts.borrow()[0], "normal 12px sans-serif");
        // A height that is not a positive number: 1.2 em.
        assert_eq!(text_size(&fixed(5.0, f64::NAN), "ab", &style), (10, 15));
        assert_eq!(text_size(&fixed(5.0, 0.0), "ab", &style), (10, 15));
        // No measure: 0.6 em a letter.
        assert_eq!(text_size(&fixed(-1.0, 0.0), "abcd", &style), (29, 15));
    }

    /// The legend is laid out from the measure: letters measured twice as wide make its
    /// box (the picture's last rectangle) wider, as many columns as still fit.
    #[test]
    fn the_legend_is_laid_out_from_the_measure() {
        let data = Figure5Data {
            generations: 10,
            trials: vec![vec![(0, 300.0)], vec![(0, 320.0)]],
            capture_rate: vec![vec![(0, 0.1)], vec![(0, 0.2)]],
            ..Figure5Data::default()
        };
        let legend_box = |width: f64| {
            let mut out = String::new();
            {
                let backend = SVGBackend::with_string(&mut out, (900, 500));
                let measure = fixed(width, 12.0);
                let root = Measured { backend, measure }.into_drawing_area();
                draw(&root, &data).unwrap();
            }
            let rect = out.split("<rect").last().unwrap().to_string();
            let attr = |name: &str| -> f64 {
                let from = rect.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
                rect[from..].split('"').next().unwrap().parse().unwrap()
            };
            (attr("width"), attr("height"))
        };
        let (narrow_w, narrow_h) = legend_box(6.0);
        let (wide_w, wide_h) = legend_box(12.0);
        assert!(wide_w > narrow_w, "{wide_w} > {narrow_w}");
        assert!(wide_h >= narrow_h, "{wide_h} >= {narrow_h}");
    }
}
