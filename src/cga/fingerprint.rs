//! A stable 64-bit fingerprint of a run: FNV-1a over the canonical configuration, the
//! seed, every recorded statistic (as IEEE-754 bits) and the final population.
//!
//! FNV-1a is written out here because `std`'s hashers are not stable across Rust
//! versions; the same run gives the same 16 hex digits natively and in the browser,
//! which is how a shared link proves that it reproduces.

/// FNV-1a, 64-bit.
#[derive(Clone, Copy, Debug)]
pub struct Fingerprint(u64);

impl Default for Fingerprint {
    fn default() -> Self {
        Fingerprint(0xcbf2_9ce4_8422_2325)
    }
}

impl Fingerprint {
    pub fn bytes(&mut self, data: &[u8]) -> &mut Self {
        for &b in data {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
        self
    }

    pub fn u64(&mut self, v: u64) -> &mut Self {
        self.bytes(&v.to_le_bytes())
    }

    pub fn f64(&mut self, v: f64) -> &mut Self {
        self.u64(v.to_bits())
    }

    /// A length-prefixed string (so "ab"+"c" differs from "a"+"bc").
    pub fn str(&mut self, s: &str) -> &mut Self {
        self.u64(s.len() as u64).bytes(s.as_bytes())
    }

    pub fn finish(&self) -> u64 {
        self.0
    }
}

/// The fingerprint's text form: 16 lower-case hex digits.
pub fn hex(v: u64) -> String {
    format!("{v:016x}")
}

/// Whether `text` is a fingerprint's text form, as [`hex`] writes it.
pub fn is_hex(text: &str) -> bool {
    text.len() == 16 && text.bytes().all(|b| matches!(b, b'0'..=b'9' | b'a'..=b'f'))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_text_form_is_sixteen_lower_case_hex_digits() {
        assert!(is_hex(&hex(0)) && is_hex(&hex(u64::MAX)) && is_hex("eb2b0abb4499c314"));
        for bad in [
            "EB2B0ABB4499C314",
            "eb2b0abb4499c31",
            "eb2b0abb4499c3145",
            "eb2b0abb4499c31g",
            "",
        ] {
            assert!(!is_hex(bad), "{bad}");
        }
    }

    #[test]
    fn matches_the_published_fnv1a_vectors() {
        assert_eq!(Fingerprint::default().finish(), 0xcbf29ce484222325);
        assert_eq!(
            Fingerprint::default().bytes(b"a").finish(),
            0xaf63dc4c8601ec8c
        );
        assert_eq!(
            Fingerprint::default().bytes(b"foobar").finish(),
            0x85944171f73967e8
        );
        assert_eq!(hex(0xab), "00000000000000ab");
    }
}
