//! A series as the chart can show it: a run of 100,000 generations has far more points
//! than the chart has pixels across, and drawing every one (a canvas stroke per dash)
//! took seconds. [`at_resolution`] keeps, per slice of the x axis half a pixel wide, the
//! lowest and the highest point, in generation order: a line through them covers the
//! pixels the whole series covers. A series with at most four points a pixel is kept
//! as it is, so every figure of an ordinary run is drawn exactly as before.

use std::borrow::Cow;

/// `series` (`(generation, value)` in generation order, over 0..=`x_max`) for a chart
/// `width` pixels across.
pub(super) fn at_resolution(
    series: &[(u32, f64)],
    x_max: u32,
    width: u32,
) -> Cow<'_, [(u32, f64)]> {
    if !is_dense(series, width) {
        return Cow::Borrowed(series);
    }
    Cow::Owned(thinned(series, |&p| p, x_max, width))
}

/// `point` of each of `points` (in generation order, over 0..=`x_max`), per slice half
/// a pixel wide its lowest and its highest, in generation order.
pub(super) fn thinned<T>(
    points: &[T],
    point: impl Fn(&T) -> (u32, f64),
    x_max: u32,
    width: u32,
) -> Vec<(u32, f64)> {
    let slices = 2 * u64::from(width.max(1));
    let span = u64::from(x_max) + 1;
    let mut out = Vec::with_capacity(2 * slices as usize + 2);
    let mut points = points.iter().map(point).peekable();
    while let Some(first) = points.next() {
        // `first`'s slice: the generations g with g × slices in start..start + span (a
        // product a point, not a division: a million points are thinned at every draw).
        let start = u64::from(first.0) * slices / span * span;
        let same_slice =
            |p: &&(u32, f64)| (start..start + span).contains(&(u64::from(p.0) * slices));
        let (mut lo, mut hi) = (first, first);
        let (mut lo_at, mut hi_at) = (0usize, 0usize);
        let mut at = 0;
        while let Some(&p) = points.peek().filter(same_slice) {
            points.next();
            at += 1;
            // NaN never replaces an extreme; the chart draws it at 0 (axes::on_axis).
            if p.1 < lo.1 {
                (lo, lo_at) = (p, at);
            }
            if p.1 > hi.1 {
                (hi, hi_at) = (p, at);
            }
        }
        match lo_at.cmp(&hi_at) {
            std::cmp::Ordering::Less => out.extend([lo, hi]),
            std::cmp::Ordering::Greater => out.extend([hi, lo]),
            std::cmp::Ordering::Equal => out.push(lo),
        }
    }
    out
}

/// Whether `series` has more than four points a pixel of a chart `width` pixels across
/// (then [`at_resolution`] thins it).
pub(super) fn is_dense<T>(series: &[T], width: u32) -> bool {
    series.len() as u64 > 4 * u64::from(width.max(1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_short_series_is_kept_as_it_is() {
        let s: Vec<(u32, f64)> = (0..=300).map(|g| (g, f64::from(g % 7))).collect();
        assert!(matches!(at_resolution(&s, 300, 500), Cow::Borrowed(_)));
    }

    #[test]
    fn a_long_series_keeps_each_slices_extremes_in_order() {
        let s: Vec<(u32, f64)> = (0..=100_000).map(|g| (g, f64::from(g % 1000))).collect();
        let thin = at_resolution(&s, 100_000, 500);
        assert!(
            thin.len() <= 2 * 1000 && thin.len() > 1000,
            "{}",
            thin.len()
        );
        assert!(
            thin.windows(2).all(|w| w[0].0 < w[1].0),
            "in generation order"
        );
        let (lo, hi) = thin
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
        assert_eq!((lo, hi), (0.0, 999.0), "the extremes are kept");
        assert_eq!(thin.first(), Some(&(0, 0.0)));
    }
}
