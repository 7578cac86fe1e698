//! The framing of the compact bytes a reading worker hands the page: a run
//! ([`super::run_binary`]) or a sweep's bands ([`crate::sweep::bands_binary`]). Eight bytes
//! of magic, the header's length (u32, little-endian), the header as JSON, then items of
//! a fixed size, as many as the header counts.
//!
//! [`Framing::write`] writes them. A [`Reader`] takes them in a chunk at a time, cut
//! anywhere, and hands the header and then each whole item to the format's
//! [`Contents`]; the first error met is kept, and every later push and the finish give
//! it again. The reader owns the refusals of the framing (the magic, the header's length
//! and JSON, bytes that end early); the contents own what the header and items mean.

use serde::de::DeserializeOwned;
use serde::Serialize;

/// The bytes before the header: the magic and the header's length.
pub const PREFIX: usize = 8 + 4;

/// One format's framing, and how its refusals of the framing read.
pub struct Framing {
    /// What the bytes begin with.
    pub magic: &'static [u8; 8],
    /// The bytes of one item.
    pub item_bytes: usize,
    /// The longest header read.
    pub max_header_bytes: usize,
    /// Bytes that do not begin with the magic.
    pub not_begun: &'static str,
    /// A header that does not read (the JSON parser's reason follows).
    pub header_unread: &'static str,
    /// Bytes that end before the last item their header counts.
    pub ends_early: &'static str,
}

impl Framing {
    /// `header` as JSON, framed, then the `items` items that `write_items` appends.
    pub fn write(
        &self,
        header: &impl Serialize,
        items: usize,
        write_items: impl FnOnce(&mut Vec<u8>),
    ) -> Vec<u8> {
        let header = serde_json::to_vec(header).expect("a header always serialises");
        let len = PREFIX + header.len() + items * self.item_bytes;
        let mut out = Vec::with_capacity(len);
        out.extend_from_slice(self.magic);
        out.extend_from_slice(&(header.len() as u32).to_le_bytes());
        out.extend_from_slice(&header);
        write_items(&mut out);
        debug_assert_eq!(out.len(), len, "{items} items of {} bytes", self.item_bytes);
        out
    }
}

/// What a format's bytes are read into: made from their header, then given each item.
pub trait Contents: Sized {
    const FRAMING: &'static Framing;
    type Header: DeserializeOwned;
    /// What the bytes give once whole and checked.
    type Whole;
    type Error: Clone;
    /// The format's error for bytes that are not what it writes, for `reason`.
    fn broken(reason: String) -> Self::Error;
    /// The contents a header announces, before any item; or why the header is refused.
    fn begin(header: Self::Header) -> Result<Self, Self::Error>;
    /// Takes in the next item ([`Framing::item_bytes`] bytes).
    fn add(&mut self, item: &[u8]) -> Result<(), Self::Error>;
    /// Whether every item the header counts is in.
    fn is_whole(&self) -> bool;
    /// What they hold, checked as a whole.
    fn finish(self) -> Result<Self::Whole, Self::Error>;
}

/// Takes in framed bytes a chunk at a time (cut anywhere), then gives what they hold.
pub struct Reader<C: Contents> {
    /// Bytes of the header or of an item not yet whole.
    pending: Vec<u8>,
    /// Made once the header is read.
    contents: Option<C>,
    /// The first error met; every later push and the finish give it.
    failed: Option<C::Error>,
}

impl<C: Contents> Default for Reader<C> {
    fn default() -> Self {
        Reader {
            pending: Vec::new(),
            contents: None,
            failed: None,
        }
    }
}

impl<C: Contents> Reader<C> {
    pub fn new() -> Self {
        Self::default()
    }

    /// What `bytes` (all of them at once) hold, checked.
    pub fn read(bytes: &[u8]) -> Result<C::Whole, C::Error> {
        let mut reader = Self::new();
        reader.push(bytes)?;
        reader.finish()
    }

    /// Takes in the next `bytes`. An error is kept and given again by [`Self::finish`].
    pub fn push(&mut self, bytes: &[u8]) -> Result<(), C::Error> {
        if let Some(e) = &self.failed {
            return Err(e.clone());
        }
        let result = self.take(bytes);
        result.inspect_err(|e| self.failed = Some(e.clone()))
    }

    fn take(&mut self, mut bytes: &[u8]) -> Result<(), C::Error> {
        if self.contents.is_none() {
            bytes = &bytes[self.read_header(bytes)?..];
        }
        let Some(contents) = &mut self.contents else {
            return Ok(());
        };
        let size = C::FRAMING.item_bytes;
        if !self.pending.is_empty() {
            bytes = &bytes[fill(&mut self.pending, bytes, size)..];
            if self.pending.len() < size {
                return Ok(());
            }
            contents.add(&self.pending)?;
            self.pending.clear();
        }
        let mut whole = bytes.chunks_exact(size);
        for item in whole.by_ref() {
            contents.add(item)?;
        }
        self.pending.extend_from_slice(whole.remainder());
        Ok(())
    }

    /// Reads as much of the header as `bytes` hold; returns how many it took.
    fn read_header(&mut self, bytes: &[u8]) -> Result<usize, C::Error> {
        let framing = C::FRAMING;
        let mut taken = fill(&mut self.pending, bytes, PREFIX);
        if self.pending.len() < PREFIX {
            return Ok(taken);
        }
        let (magic, len) = self.pending[..PREFIX].split_at(framing.magic.len());
        if magic != framing.magic {
            return Err(C::broken(framing.not_begun.into()));
        }
        let len = u32::from_le_bytes(len.try_into().expect("4 bytes")) as usize;
        if len > framing.max_header_bytes {
            return Err(C::broken(format!("a header of {len} bytes")));
        }
        taken += fill(&mut self.pending, &bytes[taken..], PREFIX + len);
        if self.pending.len() < PREFIX + len {
            return Ok(taken);
        }
        let header = serde_json::from_slice(&self.pending[PREFIX..])
            .map_err(|e| C::broken(format!("{}: {e}", framing.header_unread)))?;
        self.pending.clear();
        self.contents = Some(C::begin(header)?);
        Ok(taken)
    }

    /// What the bytes hold, checked as the format checks it.
    pub fn finish(self) -> Result<C::Whole, C::Error> {
        if let Some(e) = self.failed {
            return Err(e);
        }
        let Some(contents) = self.contents else {
            return Err(C::broken("they end before their header".into()));
        };
        if !self.pending.is_empty() || !contents.is_whole() {
            return Err(C::broken(C::FRAMING.ends_early.into()));
        }
        contents.finish()
    }
}

/// Moves bytes from the front of `bytes` into `pending` until it holds `want`; returns
/// how many it moved.
fn fill(pending: &mut Vec<u8>, bytes: &[u8], want: usize) -> usize {
    let n = want.saturating_sub(pending.len()).min(bytes.len());
    pending.extend_from_slice(&bytes[..n]);
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A format of items of 3 bytes, its header the count of them.
    struct Triples {
        count: usize,
        items: Vec<[u8; 3]>,
    }

    const TRIPLES: Framing = Framing {
        magic: b"triples1",
        item_bytes: 3,
        max_header_bytes: 10,
        not_begun: "not triples",
        header_unread: "no count",
        ends_early: "short",
    };

    impl Contents for Triples {
        const FRAMING: &'static Framing = &TRIPLES;
        type Header = usize;
        type Whole = Vec<[u8; 3]>;
        type Error = String;
        fn broken(reason: String) -> String {
            reason
        }
        fn begin(count: usize) -> Result<Triples, String> {
            let items = Vec::new();
            Ok(Triples { count, items })
        }
        fn add(&mut self, item: &[u8]) -> Result<(), String> {
            if item == b"bad" || self.items.len() == self.count {
                return Err(format!("item {} refused", self.items.len() + 1));
            }
            self.items.push(item.try_into().expect("3 bytes"));
            Ok(())
        }
        fn is_whole(&self) -> bool {
            self.items.len() == self.count
        }
        fn finish(self) -> Result<Vec<[u8; 3]>, String> {
            Ok(self.items)
        }
    }

    fn written(items: &[&[u8; 3]]) -> Vec<u8> {
        TRIPLES.write(&items.len(), items.len(), |out| {
            items.iter().for_each(|i| out.extend_from_slice(*i))
        })
    }

    fn pushed(bytes: &[u8], chunk: usize) -> Result<Vec<[u8; 3]>, String> {
        let mut reader = Reader::<Triples>::new();
        for part in bytes.chunks(chunk) {
            reader.push(part)?;
        }
        reader.finish()
    }

    #[test]
    fn bytes_cut_anywhere_give_the_items_written() {
        let bytes = written(&[b"abc", b"def", b"ghi"]);
        assert_eq!(&bytes[..PREFIX], b"triples1\x01\0\0\0");
        for chunk in 1..=bytes.len() {
            assert_eq!(pushed(&bytes, chunk), Ok(vec![*b"abc", *b"def", *b"ghi"]));
        }
        let refused = |b: &[u8]| Reader::<Triples>::read(b).unwrap_err();
        assert_eq!(refused(&bytes[..bytes.len() - 1]), "short");
        assert_eq!(refused(&bytes[..bytes.len() - 3]), "short");
        assert_eq!(refused(&bytes[..PREFIX]), "they end before their header");
        assert_eq!(
            refused(&[bytes.as_slice(), b"jkl"].concat()),
            "item 4 refused"
        );
        assert_eq!(refused(b"triples2\x01\0\0\0"), "not triples");
        assert_eq!(refused(b"triples1\x0b\0\0\0"), "a header of 11 bytes");
        let e = refused(b"triples1\x01\0\0\0x");
        assert!(e.starts_with("no count: "), "{e}");
    }

    #[test]
    fn the_first_error_is_given_again_by_every_later_push_and_the_finish() {
        let bytes = written(&[b"abc", b"bad", b"ghi"]);
        let mut reader = Reader::<Triples>::new();
        let (first, rest) = bytes.split_at(bytes.len() - 3);
        assert_eq!(reader.push(first), Err("item 2 refused".to_string()));
        assert_eq!(reader.push(rest), Err("item 2 refused".to_string()));
        assert_eq!(reader.finish(), Err("item 2 refused".to_string()));
    }
}
