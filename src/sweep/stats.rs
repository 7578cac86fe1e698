//! The statistics of a sweep's report: medians, bootstrap percentile bands, the
//! Mann–Whitney U test and the Vargha–Delaney A effect size.
//!
//! No well-kept Rust crate has the Mann–Whitney test (statrs has the distributions, not
//! the test), so it is written here and checked against published values: the example
//! of SciPy's `mannwhitneyu` documentation (Conover's ages of five men and four women,
//! U = 17, exact p = 0.1111, normal approximation p = 0.1113), and a tied example whose
//! p follows from the tie-corrected variance by hand. Results are skewed, so the report
//! compares medians with ranks (the field's norm), never means with t-tests.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// The median of `values` (the mean of the two middle ones for an even count); NaN
/// for none.
pub fn median(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    match n {
        0 => f64::NAN,
        _ if n % 2 == 1 => v[n / 2],
        _ => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

/// The `q`-quantile of sorted `v` by linear interpolation between order statistics
/// (R's type 7, NumPy's default).
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let h = (sorted.len() - 1) as f64 * q;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// Resamples of the bootstrap.
pub const BOOTSTRAP_RESAMPLES: usize = 2_000;
/// The bootstrap's generator seed: the same runs give the same band, byte for byte.
pub const BOOTSTRAP_SEED: u64 = 0x5eed_ba4d;

/// The median of each column of `rows` (one row a seed's run, one column a generation)
/// with a bootstrap 95 % percentile band: [`BOOTSTRAP_RESAMPLES`] resamples of the rows
/// with replacement, the same resampled rows for every column (so a band is the
/// uncertainty of one curve), drawn from [`BOOTSTRAP_SEED`]. Returns `(median, low,
/// high)` per column.
pub fn median_bands(rows: &[Vec<f64>]) -> Vec<(f64, f64, f64)> {
    let columns = rows.iter().map(Vec::len).min().unwrap_or(0);
    let n = rows.len();
    let mut rng = Pcg64Mcg::seed_from_u64(BOOTSTRAP_SEED);
    let mut resampled: Vec<Vec<f64>> = vec![Vec::with_capacity(BOOTSTRAP_RESAMPLES); columns];
    let mut column = vec![0.0; n];
    for _ in 0..BOOTSTRAP_RESAMPLES {
        let picks: Vec<usize> = (0..n).map(|_| rng.random_range(0..n)).collect();
        for (c, out) in resampled.iter_mut().enumerate() {
            for (slot, &p) in column.iter_mut().zip(&picks) {
                *slot = rows[p][c];
            }
            out.push(median(&column));
        }
    }
    resampled
        .into_iter()
        .enumerate()
        .map(|(c, mut m)| {
            m.sort_by(f64::total_cmp);
            let at: Vec<f64> = rows.iter().map(|r| r[c]).collect();
            (median(&at), quantile(&m, 0.025), quantile(&m, 0.975))
        })
        .collect()
}

/// A two-sided Mann–Whitney U test of `x` against `y`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MannWhitney {
    /// U of `x`: the pairs (xᵢ, yⱼ) with xᵢ > yⱼ, ties counting one half.
    pub u: f64,
    /// The two-sided p-value.
    pub p: f64,
    /// Vargha–Delaney A: the probability that a value of `x` exceeds one of `y`, ties
    /// counting one half (U / (n·m)); 0.5 is no effect, 0.71 and above a large one.
    pub a: f64,
    /// Whether `p` is exact (no ties, small samples) or the normal approximation.
    pub exact: bool,
}

/// The most values of both samples together for the exact distribution.
const EXACT_LIMIT: usize = 60;

/// Mann–Whitney U of `x` against `y` (each non-empty), as SciPy's `mannwhitneyu` with
/// `alternative='two-sided'`: without ties and at most [`EXACT_LIMIT`] values together,
/// the exact p (`method='exact'`); otherwise the normal approximation with the tie
/// correction and the continuity correction (`method='asymptotic'`).
pub fn mann_whitney(x: &[f64], y: &[f64]) -> Option<MannWhitney> {
    let (n1, n2) = (x.len(), y.len());
    if n1 == 0 || n2 == 0 {
        return None;
    }
    let mut all: Vec<(f64, usize)> = x
        .iter()
        .map(|&v| (v, 0))
        .chain(y.iter().map(|&v| (v, 1)))
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Mid-ranks, and Σ(t³ − t) over the groups of ties.
    let mut rank_sum_x = 0.0;
    let mut ties = 0.0;
    let mut i = 0;
    while i < all.len() {
        let mut j = i + 1;
        while j < all.len() && all[j].0 == all[i].0 {
            j += 1;
        }
        let t = (j - i) as f64;
        ties += t * t * t - t;
        let rank = (i + j + 1) as f64 / 2.0; // ranks i+1 ..= j
        rank_sum_x += all[i..j].iter().filter(|p| p.1 == 0).count() as f64 * rank;
        i = j;
    }
    let (f1, f2) = (n1 as f64, n2 as f64);
    let u = rank_sum_x - f1 * (f1 + 1.0) / 2.0;
    let big = u.max(f1 * f2 - u);
    let exact = ties == 0.0 && n1 + n2 <= EXACT_LIMIT;
    let p = if exact {
        2.0 * upper_tail(big.round() as usize, n1, n2)
    } else {
        let n = f1 + f2;
        let mean = f1 * f2 / 2.0;
        let var = f1 * f2 / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0)));
        if var <= 0.0 {
            1.0
        } else {
            let z = (big - mean - 0.5) / var.sqrt();
            libm::erfc(z / std::f64::consts::SQRT_2)
        }
    };
    Some(MannWhitney {
        u,
        p: p.clamp(0.0, 1.0),
        a: u / (f1 * f2),
        exact,
    })
}

/// P(U ≥ u) under the null hypothesis for samples of `n1` and `n2` without ties: the
/// share of the C(n1+n2, n1) orderings whose U is at least `u`, counted by the
/// recurrence c(m, n, u) = c(m−1, n, u−n) + c(m, n−1, u).
fn upper_tail(u: usize, n1: usize, n2: usize) -> f64 {
    let max = n1 * n2;
    if u > max {
        return 0.0;
    }
    // counts[n][k]: orderings of m values of x and n of y with U = k, for the current m.
    let mut counts: Vec<Vec<f64>> = (0..=n2).map(|_| vec![0.0; max + 1]).collect();
    for row in counts.iter_mut() {
        row[0] = 1.0; // m = 0: U is 0
    }
    for _m in 1..=n1 {
        let mut next: Vec<Vec<f64>> = (0..=n2).map(|_| vec![0.0; max + 1]).collect();
        next[0][0] = 1.0; // n = 0: U is 0
        for n in 1..=n2 {
            for k in 0..=max {
                let from_x = if k >= n { counts[n][k - n] } else { 0.0 };
                next[n][k] = from_x + next[n - 1][k];
            }
        }
        counts = next;
    }
    let all: f64 = counts[n2].iter().sum();
    counts[n2][u..].iter().sum::<f64>() / all
}

/// Holm's step-down adjustment of `p` (in their order): controls the chance of any
/// false finding among all the tests of a report.
pub fn holm(p: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..p.len()).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]).then(a.cmp(&b)));
    let m = p.len() as f64;
    let mut out = vec![0.0; p.len()];
    let mut running: f64 = 0.0;
    for (k, &i) in order.iter().enumerate() {
        running = running.max(((m - k as f64) * p[i]).min(1.0));
        out[i] = running;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// SciPy's documentation of `mannwhitneyu` (Conover, Practical Nonparametric
    /// Statistics): ages of men and women; U1 = 17, exact p = 0.1111111111111111,
    /// asymptotic p = 0.11134688653314041.
    #[test]
    fn the_published_example() {
        let males = [19.0, 22.0, 16.0, 29.0, 24.0];
        let females = [20.0, 11.0, 17.0, 12.0];
        let t = mann_whitney(&males, &females).unwrap();
        assert_eq!(t.u, 17.0);
        assert!(t.exact);
        assert!((t.p - 0.111_111_111_111_111_1).abs() < 1e-12, "{}", t.p);
        assert!((t.a - 0.85).abs() < 1e-12);
        let back = mann_whitney(&females, &males).unwrap();
        assert_eq!(back.u, 3.0);
        assert!((back.p - t.p).abs() < 1e-12 && (back.a + t.a - 1.0).abs() < 1e-12);
        // With a tie the normal approximation is used: moving one man to a woman's age
        // (17) makes a tie; U = 17.5, and the variance's tie term Σ(t³−t) = 6 gives
        // σ² = 20/12·(10 − 6/72) = 16.52778, z = (17.5 − 10 − 0.5)/σ = 1.721832,
        // p = erfc(z/√2) = 0.0850999.
        let tied = [19.0, 22.0, 17.0, 29.0, 24.0];
        let t = mann_whitney(&tied, &females).unwrap();
        assert_eq!(t.u, 17.5);
        assert!(!t.exact);
        assert!((t.p - 0.085_099_93).abs() < 1e-7, "{}", t.p);
    }

    /// Without ties, the normal approximation of the same data is SciPy's asymptotic p.
    #[test]
    fn the_normal_approximation_matches_scipy() {
        let (n1, n2, big) = (5.0f64, 4.0f64, 17.0f64);
        let z = (big - n1 * n2 / 2.0 - 0.5) / (n1 * n2 * (n1 + n2 + 1.0) / 12.0).sqrt();
        let p = libm::erfc(z / std::f64::consts::SQRT_2);
        assert!((p - 0.111_346_886_533_140_41).abs() < 1e-12, "{p}");
        // The exact tail: 7 of the C(9,4) = 126 orderings have U ≥ 17.
        assert!((upper_tail(17, 5, 4) - 7.0 / 126.0).abs() < 1e-15);
        assert_eq!(upper_tail(0, 3, 3), 1.0);
        assert_eq!(upper_tail(10, 3, 3), 0.0);
        // Equal samples: no evidence at all.
        let t = mann_whitney(&[1.0, 1.0], &[1.0, 1.0]).unwrap();
        assert_eq!((t.p, t.a), (1.0, 0.5));
        assert!(mann_whitney(&[], &[1.0]).is_none());
    }

    #[test]
    fn medians_quantiles_and_holm() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
        assert!(median(&[]).is_nan());
        assert_eq!(quantile(&[1.0, 2.0, 3.0, 4.0, 5.0], 0.25), 2.0);
        assert_eq!(quantile(&[1.0, 2.0], 0.975), 1.975);
        let adjusted = holm(&[0.01, 0.04, 0.03]);
        assert_eq!(adjusted, vec![0.03, 0.06, 0.06]);
    }

    /// The band holds the median, is reproducible, and one run has no spread.
    #[test]
    fn bootstrap_bands_are_fixed_by_their_seed() {
        let rows: Vec<Vec<f64>> = (0..10)
            .map(|k| vec![f64::from(k), 100.0 + f64::from(k * k)])
            .collect();
        let a = median_bands(&rows);
        assert_eq!(a, median_bands(&rows));
        for &(m, lo, hi) in &a {
            assert!(lo <= m && m <= hi, "{lo} {m} {hi}");
            assert!(lo < hi);
        }
        assert_eq!(a[0].0, 4.5);
        assert_eq!(median_bands(&[vec![7.0]]), vec![(7.0, 7.0, 7.0)]);
        // The bands of 10 runs × 40 generations of scattered values are pinned by their
        // digest: another generator seed (or order of draws) gives other bands.
        let mut x: u64 = 12_345;
        let mut next = || {
            x = x
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (x >> 11) as f64 / (1u64 << 53) as f64 * 500.0
        };
        let rows: Vec<Vec<f64>> = (0..10).map(|_| (0..40).map(|_| next()).collect()).collect();
        let mut digest = crate::cga::fingerprint::Fingerprint::default();
        for (m, lo, hi) in median_bands(&rows) {
            digest.f64(m).f64(lo).f64(hi);
        }
        assert_eq!(format!("{:016x}", digest.finish()), "6bde6b466656e20c");
    }
}
