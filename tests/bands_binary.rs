//! The bytes a reading worker hands the page for a sweep's bands file
//! ([`bands_binary`]) give the bands the file gives, however they are cut into chunks;
//! bytes that are not whole, checked bands are refused with a sentence; and what a bands
//! file may hold is bounded (settings, points, text), so the page takes in and draws
//! any bands it is given without a long task. A file given to Open run file…
//! ([`opened`]) is told apart by its kind, in the worker and again from its bytes.

use predator_cga::cga::fingerprint::{hex, Fingerprint};
use predator_cga::figure5;
use predator_cga::formats::RunFile;
use predator_cga::opened::{self, Opened};
use predator_cga::sweep::bands::{
    Bands, SettingBands, KIND, MAX_POINTS, MAX_SETTINGS, MAX_TEXT_BYTES,
};
use predator_cga::sweep::bands_binary::{from_binary, to_binary, BandsBuilder, POINT_BYTES};
use predator_cga::Experiment;

mod common;

/// `settings` settings of `points` points each, with values no decimal shortens.
fn bands(settings: usize, points: usize) -> Bands {
    Bands {
        kind: KIND.into(),
        command: "experiment".into(),
        generations: 10 * points as u32,
        statistic: "median over seeds, bootstrap 95% percentile band".into(),
        settings: (0..settings)
            .map(|k| SettingBands {
                label: format!("prey_hazard={k}"),
                values: vec![["prey_hazard".into(), k.to_string()]],
                seeds: vec![1, 2, u64::MAX],
                points: (0..points)
                    .map(|i| {
                        let x = i as f64 + k as f64 / 3.0;
                        (10 * i as u32, 300.0 + x.sin(), -0.0, 1e300 / (x + 1.0))
                    })
                    .collect(),
            })
            .collect(),
    }
}

/// The bytes pushed `chunk` bytes at a time.
fn built(bytes: &[u8], chunk: usize) -> Result<Bands, String> {
    let mut b = BandsBuilder::new();
    for part in bytes.chunks(chunk) {
        b.push(part)?;
    }
    b.finish()
}

#[test]
fn the_bytes_give_the_bands_the_file_gives_in_chunks_of_any_size() {
    for (settings, points) in [(0, 0), (1, 0), (1, 1), (2, 31), (5, 200), (3, 0)] {
        let parsed = Bands::from_json(&bands(settings, points).to_json()).expect("a bands file");
        let bytes = to_binary(&parsed);
        for chunk in [1, 5, POINT_BYTES - 1, POINT_BYTES, 1000, bytes.len().max(1)] {
            let got = built(&bytes, chunk).unwrap_or_else(|e| panic!("{settings}×{points}: {e}"));
            // Bit for bit: -0.0 stays -0.0.
            assert_eq!(
                got.to_json(),
                parsed.to_json(),
                "{settings}×{points}, chunks of {chunk}"
            );
            assert_eq!(got, parsed);
        }
    }
}

/// The bytes written are pinned: their length and FNV-1a digest, for small bands, so a
/// change to the framing or to a point's layout is seen here.
#[test]
fn the_bytes_written_are_the_ones_pinned() {
    let written = [(0, 0), (2, 31)].map(|(settings, points)| {
        let bytes = to_binary(&bands(settings, points));
        format!(
            "{} {}",
            bytes.len(),
            hex(Fingerprint::default().bytes(&bytes).finish())
        )
    });
    assert_eq!(written, ["176 e63e8111a1b74801", "2126 e851cd7160357735"]);
}

#[test]
fn bytes_cut_short_lengthened_or_not_bands_are_refused_with_a_sentence() {
    let bytes = to_binary(&bands(2, 10));
    let cases: [(&[u8], &str); 5] = [
        (
            &bytes[..bytes.len() - 1],
            "they end before their last point",
        ),
        (
            &bytes[..bytes.len() - POINT_BYTES],
            "they end before their last point",
        ),
        (
            &[&bytes[..], &bytes[bytes.len() - POINT_BYTES..]].concat(),
            "more points than their header counts",
        ),
        (b"pcga-rb1\0\0\0\0", "they do not begin as checked bands do"),
        (b"pcga-bb1", "they end before their header"),
    ];
    for (bytes, message) in cases {
        assert_eq!(from_binary(bytes), Err(message.to_string()));
    }
    // A number no file can hold (JSON has no NaN): the last point's high.
    let mut nan = bytes.clone();
    let at = nan.len() - 8;
    nan[at..].copy_from_slice(&f64::NAN.to_bits().to_le_bytes());
    assert_eq!(
        from_binary(&nan),
        Err("prey_hazard=1: a point that is not a finite number".to_string())
    );
    // A header that says more than a bands file holds is refused before anything is kept.
    let mut huge = b"pcga-bb1".to_vec();
    huge.extend_from_slice(&u32::MAX.to_le_bytes());
    assert_eq!(
        from_binary(&huge),
        Err(format!("a header of {} bytes", u32::MAX))
    );
}

#[test]
fn a_bands_file_holds_at_most_its_settings_points_and_text() {
    let cases = [
        (
            bands(MAX_SETTINGS + 1, 0),
            format!(
                "a bands file of {} settings, more than {MAX_SETTINGS}",
                MAX_SETTINGS + 1
            ),
        ),
        (
            bands(2, MAX_POINTS / 2 + 1),
            format!(
                "a bands file of {} points, more than the {MAX_POINTS} the page takes",
                MAX_POINTS + 2
            ),
        ),
    ];
    for (b, message) in cases {
        assert_eq!(Bands::from_json(&b.to_json()), Err(message.clone()));
        // The worker never writes such bytes; given them, the page refuses them too.
        assert!(
            built(&to_binary(&b), 1 << 18).is_err_and(|e| e.contains("more than")),
            "{message}"
        );
    }
    let mut long = bands(1, 1);
    long.settings[0].label = "x".repeat(MAX_TEXT_BYTES);
    let e = Bands::from_json(&long.to_json()).unwrap_err();
    assert!(
        e.starts_with("a bands file whose labels, values and seeds take ")
            && e.ends_with(&format!("more than the {MAX_TEXT_BYTES} the page takes")),
        "{e}"
    );
    assert!(built(&to_binary(&long), 1 << 18).is_err());
    // At the bounds, they open.
    let full = bands(MAX_SETTINGS, MAX_POINTS / MAX_SETTINGS);
    assert_eq!(built(&to_binary(&full), 1 << 18).as_ref(), Ok(&full));
}

#[test]
fn a_file_opens_as_a_run_or_as_bands_with_the_sentence_of_its_kind() {
    let mut exp = Experiment::new(common::small(), 42).expect("a valid configuration");
    exp.step_generation();
    let run = RunFile::parse(&RunFile::of(&exp).to_json()).expect("a run file");
    let sweep = bands(2, 31);
    let open = |text: &str| -> Result<Opened, String> {
        let bytes = opened::to_bytes(text)?;
        let mut b = opened::Builder::new();
        for part in bytes.chunks(3) {
            b.push(part)?;
        }
        b.finish()
    };
    assert!(matches!(open(&run.to_json()), Ok(Opened::Run(r)) if *r == run));
    assert!(matches!(open(&sweep.to_json()), Ok(Opened::Bands(b)) if b == sweep));

    let damaged = sweep
        .to_json()
        .replacen("\"settings\": [", "\"settings\": 3, \"x\": [", 1);
    let e = open(&damaged).err().expect("refused");
    assert!(
        e.starts_with("This bands file cannot be opened: a bands file: "),
        "{e}"
    );
    assert_eq!(
        open("[0, 0]").err().as_deref(),
        Some(
            "This file cannot be opened: it is not a predator-cga run \
             (its \"format\" is not \"predator-cga run\")."
        )
    );
    for bytes in [&b""[..], b"pcga", b"pcga-bb1\x05\0\0\0{}"] {
        let mut b = opened::Builder::new();
        let e = b
            .push(bytes)
            .and_then(|()| b.finish().map(|_| ()))
            .unwrap_err();
        assert!(e.starts_with("This "), "{e}");
    }
}

#[test]
fn a_band_of_more_points_than_pixels_is_drawn_at_its_resolution() {
    let svg = |b: &Bands| {
        let mut out = String::new();
        {
            let backend = plotters::prelude::SVGBackend::with_string(&mut out, (800, 400));
            use plotters::prelude::IntoDrawingArea;
            figure5::draw(&backend.into_drawing_area(), &b.figure5()).expect("drawn");
        }
        out.len()
    };
    let (small, dense) = (svg(&bands(1, 1_000)), svg(&bands(1, 200_000)));
    assert!(
        dense < 2 * small,
        "200,000 points draw as about 1,000 do: {dense} against {small} bytes"
    );
}
