//! The bytes a reading worker hands the page ([`run_binary`]) give the run the file
//! gives: the same `RunFile`, so the same `RunView`, however they are cut into chunks;
//! and bytes that are not a whole, consistent run are refused with a sentence, by the
//! same checks `RunFile::parse` runs.

use predator_cga::cga::chromosome::BLOCKS;
use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::fingerprint::{hex, Fingerprint};
use predator_cga::formats::run_binary::{from_binary, to_binary, RunBuilder, MAGIC, RECORD_BYTES};
use predator_cga::formats::{RunFile, RunFileError};
use predator_cga::run_view::RunView;
use predator_cga::{Chromosome, Experiment};

mod common;

/// A run of `setup` stepped `generations` times: trial 1 finished (0..=5), trial 2 part-way.
fn file(setup: Setup, generations: usize) -> RunFile {
    let mut exp =
        Experiment::with_setup(common::small(), 42, setup).expect("a valid configuration");
    for _ in 0..generations {
        exp.step_generation();
    }
    let json = RunFile::of(&exp).to_json();
    RunFile::parse(&json).expect("the exported file opens")
}

fn setups() -> [Setup; 3] {
    let predator = Chromosome::parse(&"1570".repeat(16)).expect("64 digits");
    [
        Setup::default(),
        Setup::prey_against(predator),
        Setup::Coevolution,
    ]
}

/// The bytes pushed `chunk` bytes at a time.
fn built(bytes: &[u8], chunk: usize) -> Result<RunFile, RunFileError> {
    let mut b = RunBuilder::new();
    for part in bytes.chunks(chunk) {
        b.push(part)?;
    }
    b.finish()
}

#[test]
fn the_bytes_give_the_run_the_file_gives_in_chunks_of_any_size() {
    for setup in setups() {
        for generations in [1, 3, 9, 12] {
            let parsed = file(setup, generations);
            let bytes = to_binary(&parsed);
            for chunk in [1, 7, RECORD_BYTES - 1, RECORD_BYTES, 1000, bytes.len()] {
                let got =
                    built(&bytes, chunk).unwrap_or_else(|e| panic!("{setup:?} {generations}: {e}"));
                assert_eq!(
                    got, parsed,
                    "{setup:?} after {generations} generations, chunks of {chunk}"
                );
            }
            let (a, b) = (
                RunView::loaded(from_binary(&bytes).unwrap()),
                RunView::loaded(parsed),
            );
            assert_eq!(a.status(), b.status());
            assert_eq!(a.summary(&[], true), b.summary(&[], true));
            assert_eq!(
                a.export().to_json(),
                b.export().to_json(),
                "it exports the same file"
            );
        }
    }
}

/// The bytes written are pinned: their length and FNV-1a digest, for a small run of each
/// setup, so a change to the framing or to a record's layout is seen here.
#[test]
fn the_bytes_written_are_the_ones_pinned() {
    let written = setups().map(|setup| {
        let bytes = to_binary(&file(setup, 3));
        format!(
            "{} {}",
            bytes.len(),
            hex(Fingerprint::default().bytes(&bytes).finish())
        )
    });
    assert_eq!(
        written,
        [
            "2033 7acd21761be9e49d",
            "2089 57ef1420a131a928",
            "2708 15b3dbddb0bc7d17"
        ]
    );
}

/// Where the first record of the bytes begins.
fn records_start(bytes: &[u8]) -> usize {
    MAGIC.len() + 4 + u32::from_le_bytes(bytes[8..12].try_into().unwrap()) as usize
}

#[test]
fn a_changed_statistic_or_chromosome_is_refused_by_the_files_checks() {
    let bytes = to_binary(&file(Setup::default(), 9));
    let start = records_start(&bytes);
    // Trial 2's second record: trial 1 has 6.
    let at = start + 7 * RECORD_BYTES;
    let mut mean = bytes.clone();
    mean[at + 5] ^= 1;
    let e = from_binary(&mean).unwrap_err();
    assert!(
        matches!(e, RunFileError::RecordsChanged { trial: 2, .. }),
        "{e}"
    );
    let mut chromosome = bytes.clone();
    chromosome[at + 5 + 2 * 48] ^= 1;
    assert!(matches!(
        from_binary(&chromosome),
        Err(RunFileError::RecordsChanged { trial: 2, .. })
    ));
    let mut code = bytes.clone();
    code[at + 5 + 2 * 48 + BLOCKS - 1] = 9;
    let e = from_binary(&code).unwrap_err().to_string();
    assert!(
        e.contains("did not arrive whole (trial 2: block 63 is 9"),
        "{e}"
    );
}

#[test]
fn bytes_that_are_not_a_whole_run_are_refused_with_a_sentence() {
    let bytes = to_binary(&file(Setup::Coevolution, 9));
    let refused = |b: &[u8]| from_binary(b).unwrap_err().to_string();
    assert!(refused(&bytes[..bytes.len() - 1]).contains("end before their last record"));
    assert!(refused(&bytes[..records_start(&bytes) - 1]).contains("end before their header"));
    assert!(refused(&[]).contains("end before their header"));
    let mut longer = bytes.clone();
    longer.extend_from_slice(&bytes[bytes.len() - RECORD_BYTES..]);
    assert!(refused(&longer).contains("more records than its header counts"));
    let mut magic = bytes.clone();
    magic[0] = b'x';
    assert!(refused(&magic).contains("do not begin as a parsed run does"));
    let mut huge = bytes.clone();
    huge[8..12].copy_from_slice(&u32::MAX.to_le_bytes());
    assert!(refused(&huge).contains("a header of 4294967295 bytes"));
    // Cut into single bytes, an empty header is refused too (the fuzzing found it looping).
    let mut empty = bytes.clone();
    empty[8..12].copy_from_slice(&0u32.to_le_bytes());
    let e = built(&empty, 1).unwrap_err().to_string();
    assert!(e.contains("its header does not read"), "{e}");
    let mut flags = bytes.clone();
    flags[records_start(&bytes) + 4] = 0x80;
    assert!(refused(&flags).contains("a record's flags are 128"));
    // The header's counts and fields are checked as the file's would be.
    let text = String::from_utf8_lossy(&bytes[12..records_start(&bytes)]).into_owned();
    let counted = |from: &str, to: &str| {
        let header = text.replacen(from, to, 1);
        let mut b = MAGIC.to_vec();
        b.extend_from_slice(&(header.len() as u32).to_le_bytes());
        b.extend_from_slice(header.as_bytes());
        b.extend_from_slice(&bytes[records_start(&bytes)..]);
        from_binary(&b)
    };
    let e = counted("\"complete\":false", "\"complete\":true").unwrap_err();
    assert_eq!(e, RunFileError::CompleteFlag);
    let e = counted(
        "\"history\":6,\"prey_history\":6",
        "\"history\":7,\"prey_history\":5",
    )
    .unwrap_err();
    assert!(
        matches!(e, RunFileError::TooManyGenerations { trial: 1, .. }),
        "{e}"
    );
    let e = counted("\"seed\":42", "\"seed\":43").unwrap_err();
    assert!(matches!(e, RunFileError::TrialSeed { trial: 1, .. }), "{e}");
    let e = counted("\"history\":6", "\"history\":999999999").unwrap_err();
    assert!(e.to_string().contains("more than a run file holds"), "{e}");
}
