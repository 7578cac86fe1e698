//! The chromosome's text form (docs/model.md section 8): 64 octal digits, digit i = block i,
//! bit 3i the most significant bit of block i. Parse and Display round-trip, the
//! paper's spaced form (Figure 4) reads, every malformed text gives its own
//! `ChromosomeError` with the right count or 1-based position, and serde stores a
//! chromosome as that string.
#![cfg(not(target_arch = "wasm32"))]

use predator_cga::cga::chromosome::{BITS, BLOCKS};
use predator_cga::{Chromosome, ChromosomeError};
use proptest::prelude::*;

fn digits(n: usize) -> String {
    (0..n).map(|i| char::from(b'0' + (i % 8) as u8)).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn parse_and_display_round_trip(v in prop::collection::vec(0u8..8, BLOCKS)) {
        let blocks: [u8; BLOCKS] = v.clone().try_into().unwrap();
        let c = Chromosome::from_blocks(blocks).unwrap();
        let text = c.to_string();
        prop_assert_eq!(text.len(), 64);
        for (i, ch) in text.chars().enumerate() {
            prop_assert_eq!(ch, char::from(b'0' + v[i]));
        }
        prop_assert_eq!(Chromosome::parse(&text), Ok(c));
        prop_assert_eq!(text.parse::<Chromosome>(), Ok(c));
        // Spaced out like the paper's figure, it reads the same.
        let spaced = text.chars().map(String::from).collect::<Vec<_>>().join(" ");
        prop_assert_eq!(Chromosome::parse(&spaced), Ok(c));
        // And through serde as a JSON string.
        let json = serde_json::to_string(&c).unwrap();
        prop_assert_eq!(&json, &format!("\"{text}\""));
        prop_assert_eq!(serde_json::from_str::<Chromosome>(&json).unwrap(), c);
    }

    #[test]
    fn any_non_octal_character_is_named_with_its_position(
        pos in 0usize..BLOCKS,
        bad in prop_oneof![Just('8'), Just('9'), Just('a'), Just('Z'), Just('-'), Just('é')],
    ) {
        let mut chars: Vec<char> = digits(BLOCKS).chars().collect();
        chars[pos] = bad;
        let text: String = chars.into_iter().collect();
        prop_assert_eq!(
            Chromosome::parse(&text),
            Err(ChromosomeError::Character { position: pos + 1, found: bad })
        );
    }
}

#[test]
fn the_papers_spaced_form_parses() {
    // Figure 4 style: digits separated by spaces, over several lines.
    let text = "1 5 7 3 1 4 6 0\n2 2 2 2 2 2 2 2\n 3 3 3 3 3 3 3 3\n4 4 4 4 4 4 4 4\n\
                5 5 5 5 5 5 5 5\t6 6 6 6 6 6 6 6\n7 7 7 7 7 7 7 7\n0 0 0 0 0 0 0 1\n";
    let c = Chromosome::parse(text).unwrap();
    assert_eq!(&c.blocks()[..8], &[1, 5, 7, 3, 1, 4, 6, 0]);
    assert_eq!(c.action(8), 2);
    assert_eq!(c.action(62), 0);
    assert_eq!(c.action(63), 1);
    assert_eq!(
        c.to_string(),
        "15731460222222223333333344444444555555556666666677777777".to_owned() + "00000001"
    );
}

#[test]
fn digits_are_blocks_and_bit_3i_is_the_most_significant() {
    // Block 0 = 1 (001, Backwards), block 1 = 4 (100), block 2 = 6 (110).
    let text = format!("146{}", "0".repeat(61));
    let c = Chromosome::parse(&text).unwrap();
    assert_eq!(c.action(0), 1);
    assert_eq!(c.action(1), 4);
    assert_eq!(c.action(2), 6);
    let bits = c.to_bit_string();
    assert_eq!(bits.len(), BITS);
    assert_eq!(&bits[..9], "001100110");
    assert!(bits[9..].chars().all(|b| b == '0'));
    assert!(!c.bit(0) && !c.bit(1) && c.bit(2));
    assert!(c.bit(3) && !c.bit(4) && !c.bit(5));
    // Flipping bit 3·63 (block 63's most significant bit) makes the last digit 4.
    let mut d = c;
    d.flip(189);
    assert!(d.to_string().ends_with('4'));
    assert_eq!(Chromosome::uniform(5).to_string(), "5".repeat(64));
}

#[test]
fn too_short_and_too_long_give_the_digit_count() {
    assert_eq!(
        Chromosome::parse(&digits(63)),
        Err(ChromosomeError::Length { found: 63 })
    );
    assert_eq!(
        Chromosome::parse(&digits(65)),
        Err(ChromosomeError::Length { found: 65 })
    );
    assert_eq!(
        Chromosome::parse(""),
        Err(ChromosomeError::Length { found: 0 })
    );
    assert_eq!(
        Chromosome::parse("   \n\t "),
        Err(ChromosomeError::Length { found: 0 })
    );
    // Whitespace does not count as digits.
    let spaced_short = digits(63)
        .chars()
        .map(String::from)
        .collect::<Vec<_>>()
        .join("  ");
    assert_eq!(
        Chromosome::parse(&spaced_short),
        Err(ChromosomeError::Length { found: 63 })
    );
    let e = Chromosome::parse(&digits(63)).unwrap_err().to_string();
    assert!(e.contains("64") && e.contains("63"), "{e}");
}

#[test]
fn a_bad_character_gives_its_one_based_position() {
    // '8' as the 10th character.
    let mut text = digits(64);
    text.replace_range(9..10, "8");
    assert_eq!(
        Chromosome::parse(&text),
        Err(ChromosomeError::Character {
            position: 10,
            found: '8'
        })
    );
    // A letter first.
    let text = format!("x{}", &digits(64)[1..]);
    assert_eq!(
        Chromosome::parse(&text),
        Err(ChromosomeError::Character {
            position: 1,
            found: 'x'
        })
    );
    // Positions count characters of the text, spaces included: in "1 5 9 …" the '9' is
    // character 5.
    let text = format!("1 5 9 {}", &digits(64)[3..]);
    assert_eq!(
        Chromosome::parse(&text),
        Err(ChromosomeError::Character {
            position: 5,
            found: '9'
        })
    );
    // A bad character after 64 good digits is still reported as a character.
    let text = format!("{}8", digits(64));
    assert_eq!(
        Chromosome::parse(&text),
        Err(ChromosomeError::Character {
            position: 65,
            found: '8'
        })
    );
    let e = Chromosome::parse(&format!("{}8", digits(63)))
        .unwrap_err()
        .to_string();
    assert!(e.contains("64") && e.contains("'8'"), "{e}");
}

#[test]
fn a_block_above_7_is_refused() {
    let mut blocks = [0u8; BLOCKS];
    blocks[17] = 8;
    assert_eq!(
        Chromosome::from_blocks(blocks),
        Err(ChromosomeError::Block {
            index: 17,
            value: 8
        })
    );
}

#[test]
fn serde_stores_the_string_and_refuses_bad_ones() {
    let c = Chromosome::parse(&digits(64)).unwrap();
    let json = serde_json::to_string(&c).unwrap();
    assert_eq!(json, format!("\"{}\"", digits(64)));
    assert_eq!(serde_json::from_str::<Chromosome>(&json).unwrap(), c);
    // In a structure too.
    let v: Vec<Chromosome> = serde_json::from_str(&format!("[{json}, {json}]")).unwrap();
    assert_eq!(v, vec![c, c]);
    // A '9', a short string, a number: errors, not panics.
    let bad = format!("\"9{}\"", &digits(64)[1..]);
    let e = serde_json::from_str::<Chromosome>(&bad).unwrap_err();
    assert!(e.to_string().contains("'9'"), "{e}");
    assert!(serde_json::from_str::<Chromosome>(&format!("\"{}\"", digits(10))).is_err());
    assert!(serde_json::from_str::<Chromosome>("17").is_err());
}
