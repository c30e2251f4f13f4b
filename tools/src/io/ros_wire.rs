//! The ROS 1 serialization primitives: little-endian scalars, `time`, length-prefixed strings and
//! arrays. Every read is bounds-checked and returns [`Error::Format`] on short input; no length
//! read from the input is trusted before the bytes it announces are known to be there.
//!
//! Entry points: [`WireReader`] (decoding) and [`WireWriter`] (encoding), [`RosTime`].

use octoslam::{Error, Result};

/// A ROS 1 `time`: seconds and nanoseconds since the epoch (or since any origin the recorder
/// used).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Default, Hash)]
pub struct RosTime {
    /// Whole seconds.
    pub sec: u32,
    /// Nanoseconds, normally `< 1_000_000_000`.
    pub nsec: u32,
}

impl RosTime {
    /// The time in seconds (f64; sub-microsecond resolution for epoch times).
    pub fn to_secs(self) -> f64 {
        self.sec as f64 + self.nsec as f64 * 1e-9
    }

    /// The time in nanoseconds.
    pub fn to_nanos(self) -> u64 {
        self.sec as u64 * 1_000_000_000 + self.nsec as u64
    }

    /// The time nearest to `t` seconds, rounded to whole nanoseconds.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] when `t` is negative, not finite or beyond `u32::MAX` s.
    pub fn from_secs(t: f64) -> Result<Self> {
        if !t.is_finite() || t < 0.0 || t >= u32::MAX as f64 {
            return Err(Error::invalid(format!(
                "time {t} s is not representable as ROS time"
            )));
        }
        let mut sec = t.floor();
        let mut nsec = ((t - sec) * 1e9).round();
        if nsec >= 1e9 {
            sec += 1.0;
            nsec -= 1e9;
        }
        Ok(RosTime {
            sec: sec as u32,
            nsec: nsec as u32,
        })
    }
}

/// A bounds-checked cursor over one serialized ROS message.
#[derive(Debug)]
pub struct WireReader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> WireReader<'a> {
    /// A reader at the start of `buf`.
    pub fn new(buf: &'a [u8]) -> Self {
        WireReader { buf, pos: 0 }
    }

    /// Bytes not read yet.
    pub fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }

    /// Takes the next `n` bytes.
    ///
    /// # Errors
    /// [`Error::Format`] when fewer than `n` bytes are left.
    pub fn bytes(&mut self, n: usize) -> Result<&'a [u8]> {
        if n > self.remaining() {
            return Err(Error::format(format!(
                "message truncated: need {n} bytes at offset {}, {} left",
                self.pos,
                self.remaining()
            )));
        }
        let out = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(out)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N]> {
        let mut out = [0u8; N];
        out.copy_from_slice(self.bytes(N)?);
        Ok(out)
    }

    /// Reads a `uint8`.
    pub fn u8(&mut self) -> Result<u8> {
        Ok(self.array::<1>()?[0])
    }

    /// Reads a `uint32`.
    pub fn u32(&mut self) -> Result<u32> {
        Ok(u32::from_le_bytes(self.array()?))
    }

    /// Reads a `float32`.
    pub fn f32(&mut self) -> Result<f32> {
        Ok(f32::from_le_bytes(self.array()?))
    }

    /// Reads a `float64`.
    pub fn f64(&mut self) -> Result<f64> {
        Ok(f64::from_le_bytes(self.array()?))
    }

    /// Reads a `time`.
    pub fn time(&mut self) -> Result<RosTime> {
        Ok(RosTime {
            sec: self.u32()?,
            nsec: self.u32()?,
        })
    }

    /// Reads a `string` (u32 length + bytes); invalid UTF-8 is replaced, not rejected.
    pub fn string(&mut self) -> Result<String> {
        let n = self.u32()? as usize;
        Ok(String::from_utf8_lossy(self.bytes(n)?).into_owned())
    }

    /// Reads a variable-length `float32[]`; the length is checked against the bytes left before
    /// anything is allocated.
    pub fn f32_seq(&mut self) -> Result<Vec<f32>> {
        let n = self.seq_len(4)?;
        let raw = self.bytes(n * 4)?;
        Ok(raw
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect())
    }

    /// Reads a fixed-length `float64[N]`.
    pub fn f64_fixed<const N: usize>(&mut self) -> Result<[f64; N]> {
        let mut out = [0.0; N];
        for v in out.iter_mut() {
            *v = self.f64()?;
        }
        Ok(out)
    }

    /// Reads the u32 length of a variable-length array whose elements take at least
    /// `min_elem_bytes` each, and checks that so many bytes can still follow.
    ///
    /// # Errors
    /// [`Error::Format`] when the announced length cannot fit in the rest of the message.
    pub fn seq_len(&mut self, min_elem_bytes: usize) -> Result<usize> {
        let n = self.u32()? as usize;
        if n.saturating_mul(min_elem_bytes.max(1)) > self.remaining() {
            return Err(Error::format(format!(
                "array of {n} elements cannot fit in the {} bytes left",
                self.remaining()
            )));
        }
        Ok(n)
    }

    /// Checks that the whole message was consumed.
    ///
    /// # Errors
    /// [`Error::Format`] when bytes are left over (a different message layout).
    pub fn finish(&self) -> Result<()> {
        if self.remaining() != 0 {
            return Err(Error::format(format!(
                "{} trailing bytes after the message",
                self.remaining()
            )));
        }
        Ok(())
    }
}

/// Appends ROS 1 serialized values to a byte buffer.
#[derive(Debug, Default)]
pub struct WireWriter {
    /// The bytes written so far.
    pub buf: Vec<u8>,
}

impl WireWriter {
    /// Writes a `uint8`.
    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }

    /// Writes a `uint32`.
    pub fn u32(&mut self, v: u32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// Writes a `float32`.
    pub fn f32(&mut self, v: f32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// Writes a `float64`.
    pub fn f64(&mut self, v: f64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// Writes a `time`.
    pub fn time(&mut self, t: RosTime) {
        self.u32(t.sec);
        self.u32(t.nsec);
    }

    /// Writes a length prefix.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] when `n` exceeds `u32::MAX`.
    pub fn length(&mut self, n: usize) -> Result<()> {
        let n = u32::try_from(n).map_err(|_| Error::invalid("sequence longer than 2^32 - 1"))?;
        self.u32(n);
        Ok(())
    }

    /// Writes a `string`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] when longer than `u32::MAX` bytes.
    pub fn string(&mut self, s: &str) -> Result<()> {
        self.length(s.len())?;
        self.buf.extend_from_slice(s.as_bytes());
        Ok(())
    }

    /// Writes a variable-length `float32[]`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] when longer than `u32::MAX` elements.
    pub fn f32_seq(&mut self, v: &[f32]) -> Result<()> {
        self.length(v.len())?;
        v.iter().for_each(|x| self.f32(*x));
        Ok(())
    }

    /// Writes a fixed-length `float64[N]`.
    pub fn f64_fixed(&mut self, v: &[f64]) {
        v.iter().for_each(|x| self.f64(*x));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_round_trip() {
        let t = RosTime::from_secs(1_134_865_053.682_367).unwrap();
        assert_eq!(t.sec, 1_134_865_053);
        assert!((t.nsec as i64 - 682_367_000).abs() < 1000);
        assert_eq!(
            RosTime::from_secs(2.999_999_999_9).unwrap(),
            RosTime { sec: 3, nsec: 0 }
        );
        assert!(RosTime::from_secs(-1.0).is_err());
        assert!(RosTime::from_secs(f64::NAN).is_err());
        assert_eq!(RosTime { sec: 2, nsec: 5 }.to_nanos(), 2_000_000_005);
    }

    #[test]
    fn reader_rejects_short_input_and_huge_lengths() {
        let mut r = WireReader::new(&[1, 2, 3]);
        assert!(matches!(r.u32(), Err(Error::Format(_))));
        // A string announcing 4 GiB must fail without allocating.
        let mut r = WireReader::new(&[0xff, 0xff, 0xff, 0xff, b'a']);
        assert!(matches!(r.string(), Err(Error::Format(_))));
        let mut r = WireReader::new(&[0xff, 0xff, 0xff, 0x7f, 0, 0, 0, 0]);
        assert!(matches!(r.f32_seq(), Err(Error::Format(_))));
    }

    #[test]
    fn writer_reader_round_trip() {
        let mut w = WireWriter::default();
        w.u8(7);
        w.string("laser").unwrap();
        w.f32_seq(&[1.5, f32::INFINITY]).unwrap();
        w.f64_fixed(&[1.0, -2.0]);
        w.time(RosTime { sec: 10, nsec: 20 });
        let mut r = WireReader::new(&w.buf);
        assert_eq!(r.u8().unwrap(), 7);
        assert_eq!(r.string().unwrap(), "laser");
        assert_eq!(r.f32_seq().unwrap(), vec![1.5, f32::INFINITY]);
        assert_eq!(r.f64_fixed::<2>().unwrap(), [1.0, -2.0]);
        assert_eq!(r.time().unwrap(), RosTime { sec: 10, nsec: 20 });
        r.finish().unwrap();
    }
}
