//! Fuzz input as a stream of values, and the inverse ([`Writer`]) for hand-made seeds. Reading
//! past the end gives zeros, so every input decodes to something.

/// Reads values from the fuzz input.
pub struct Reader<'a> {
    data: &'a [u8],
    pos: usize,
}

/// The special Reals a selector byte picks (see [`Reader::real`]); `RAW` takes 8 more bytes,
/// `SMALL` 2 more (an i16 in thousandths), `FRACTION` 2 more (a u16 in 1e-5).
pub const REALS: [f64; 21] = [
    0.0,
    -0.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MIN_POSITIVE,
    5e-324,
    f64::MAX,
    f64::MIN,
    1e-6,
    1e-3,
    1.5e-3,
    0.01,
    0.1,
    1.0,
    -1.0,
    3.0,
    12.0,
    60.0,
    200.0,
    1e300,
];
pub const RAW: u8 = REALS.len() as u8;
pub const SMALL: u8 = RAW + 1;
pub const FRACTION: u8 = RAW + 2;
const REAL_KINDS: u8 = FRACTION + 1;

/// The special Integers a selector byte picks (see [`Reader::integer`]); `RAW_INT` takes 4 more bytes.
pub const INTEGERS: [i32; 9] = [0, 1, 2, 3, 4, 5, -1, i32::MIN, i32::MAX];
pub const RAW_INT: u8 = INTEGERS.len() as u8;

impl<'a> Reader<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Reader { data, pos: 0 }
    }

    pub fn is_empty(&self) -> bool {
        self.pos >= self.data.len()
    }

    pub fn u8(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }

    /// Up to `n` bytes (fewer at the end of the input).
    pub fn bytes(&mut self, n: usize) -> &'a [u8] {
        let start = self.pos.min(self.data.len());
        let end = self.pos.saturating_add(n).min(self.data.len());
        self.pos = self.pos.saturating_add(n);
        &self.data[start..end]
    }

    fn array<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0; N];
        let b = self.bytes(N);
        out[..b.len()].copy_from_slice(b);
        out
    }

    pub fn u16(&mut self) -> u16 {
        u16::from_le_bytes(self.array())
    }

    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.array())
    }

    pub fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.array())
    }

    /// An element of `items` (not empty).
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.u8() as usize % items.len()]
    }

    /// A Real: mostly the values that break things (NaN, infinities, extremes, zeros of both
    /// signs), sometimes any bit pattern or a small decimal.
    pub fn real(&mut self) -> f64 {
        match self.u8() % REAL_KINDS {
            RAW => f64::from_bits(self.u64()),
            SMALL => self.u16() as i16 as f64 / 1000.0,
            FRACTION => self.u16() as f64 * 1e-5,
            k => REALS[k as usize],
        }
    }

    /// An Integer: the edges and the enumeration items, or any value.
    pub fn integer(&mut self) -> i32 {
        match self.u8() % (RAW_INT + 1) {
            RAW_INT => self.u32() as i32,
            k => INTEGERS[k as usize],
        }
    }
}

/// Writes what [`Reader`] reads, for seeds.
#[derive(Default)]
pub struct Writer(pub Vec<u8>);

impl Writer {
    pub fn u8(&mut self, v: u8) -> &mut Self {
        self.0.push(v);
        self
    }

    pub fn bytes(&mut self, v: &[u8]) -> &mut Self {
        self.0.extend_from_slice(v);
        self
    }

    pub fn u16(&mut self, v: u16) -> &mut Self {
        self.bytes(&v.to_le_bytes())
    }

    pub fn u32(&mut self, v: u32) -> &mut Self {
        self.bytes(&v.to_le_bytes())
    }

    /// A Real as [`Reader::real`] reads it: a special value by its selector, else raw bits.
    pub fn real(&mut self, v: f64) -> &mut Self {
        match REALS.iter().position(|r| r.to_bits() == v.to_bits()) {
            Some(k) => self.u8(k as u8),
            None => self.u8(RAW).bytes(&v.to_bits().to_le_bytes()),
        }
    }

    /// An Integer as [`Reader::integer`] reads it.
    pub fn integer(&mut self, v: i32) -> &mut Self {
        match INTEGERS.iter().position(|&i| i == v) {
            Some(k) => self.u8(k as u8),
            None => self.u8(RAW_INT).u32(v as u32),
        }
    }

    pub fn into_bytes(self) -> Vec<u8> {
        self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writer_and_reader_agree() {
        let mut w = Writer::default();
        w.real(f64::NAN).real(0.0015).real(1.5e-3).integer(7).integer(-1).u16(513);
        let bytes = w.into_bytes();
        let mut r = Reader::new(&bytes);
        assert!(r.real().is_nan());
        assert_eq!(r.real(), 0.0015);
        assert_eq!(r.real(), 1.5e-3);
        assert_eq!(r.integer(), 7);
        assert_eq!(r.integer(), -1);
        assert_eq!(r.u16(), 513);
        assert!(r.is_empty());
    }
}
