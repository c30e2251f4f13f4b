//! The data of one bag chunk, decompressed with its size bounded (docs/design.md §17.5): the
//! output may not exceed the `size` its header announces, and the announced size may not exceed
//! the limit the caller gives (the memory budget). bz2 goes through the bzip2 crate's streaming
//! decoder and lz4 (the LZ4 frame format roslz4 writes) through the lz4 crate's streaming
//! decoder (liblz4's `LZ4F_decompress`), each read through `Read::take(size + 1)`: one byte past
//! the announced size proves the header wrong, and nothing beyond it is ever inflated. (The
//! `rosbag` crate inflates lz4 with `std::io::copy` into a vector, without a bound; lz4_flex's
//! frame decoder would serve as well as liblz4's but needs Rust 1.81, above this workspace's
//! 1.80.) The output buffer grows with fallible allocation and never past `size + 1` bytes.
//!
//! Entry points: [`Compression`], [`read_chunk_data`].

use std::io::Read;

/// Step of the output buffer's growth (bytes).
const GROWTH: usize = 1 << 20;

/// A chunk's `compression` field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Compression {
    /// `none`.
    None,
    /// `bz2`.
    Bz2,
    /// `lz4`.
    Lz4,
}

impl Compression {
    /// The value of a chunk header's `compression` field.
    pub(crate) fn from_field(value: &[u8]) -> Result<Self, String> {
        match value {
            b"none" => Ok(Compression::None),
            b"bz2" => Ok(Compression::Bz2),
            b"lz4" => Ok(Compression::Lz4),
            other => Err(format!(
                "unknown compression {:?}",
                String::from_utf8_lossy(other)
            )),
        }
    }
}

/// Reads the `data_len` bytes of a chunk's data from `src` and decompresses them into exactly
/// `size` bytes.
///
/// # Errors
/// A reason when `size` exceeds `limit`, the data is not of its compression, it inflates to
/// more or fewer bytes than `size`, the file ends early, or memory cannot be had.
pub(crate) fn read_chunk_data(
    src: &mut impl Read,
    data_len: u32,
    compression: Compression,
    size: u32,
    limit: u64,
) -> Result<Vec<u8>, String> {
    if size as u64 > limit {
        return Err(format!(
            "announces {size} bytes decompressed, over the limit of {limit} bytes per chunk \
             (the memory budget; raise it with --max-memory)"
        ));
    }
    let compressed = src.take(data_len as u64);
    let out = match compression {
        Compression::None if size != data_len => {
            return Err(format!(
                "uncompressed chunk of {data_len} bytes announces {size}"
            ))
        }
        Compression::None => read_bounded(compressed, size, "chunk data")?,
        Compression::Bz2 => {
            read_bounded(bzip2::read::BzDecoder::new(compressed), size, "bz2 data")?
        }
        Compression::Lz4 => {
            let decoder = lz4::Decoder::new(compressed).map_err(|e| format!("lz4: {e}"))?;
            read_bounded(decoder, size, "lz4 data")?
        }
    };
    if out.len() < size as usize {
        return Err(format!(
            "{compression:?} data ends after {} of the {size} bytes the chunk announces",
            out.len()
        ));
    }
    Ok(out)
}

/// Up to `size` bytes of `r`; an error if `r` has more.
fn read_bounded(r: impl Read, size: u32, what: &str) -> Result<Vec<u8>, String> {
    let size = size as usize;
    let mut r = r.take(size as u64 + 1);
    let mut scratch = vec![0u8; 64 << 10];
    let mut out: Vec<u8> = Vec::new();
    loop {
        let got = match r.read(&mut scratch) {
            Ok(0) => return Ok(out),
            Ok(got) => got,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(format!("{what}: {e}")),
        };
        if out.len() + got > size {
            return Err(format!(
                "{what} inflates past the {size} bytes the chunk announces"
            ));
        }
        if out.capacity() - out.len() < got {
            // Doubling, at least GROWTH, never past `size`.
            let cap = (out.capacity() * 2).max(GROWTH).min(size);
            out.try_reserve_exact(cap - out.len())
                .map_err(|_| format!("cannot allocate {cap} bytes for {what}"))?;
        }
        out.extend_from_slice(&scratch[..got]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn bz2(data: &[u8]) -> Vec<u8> {
        let mut e = bzip2::write::BzEncoder::new(Vec::new(), bzip2::Compression::best());
        e.write_all(data).unwrap();
        e.finish().unwrap()
    }

    pub(crate) fn lz4(data: &[u8]) -> Vec<u8> {
        let mut e = lz4::EncoderBuilder::new().build(Vec::new()).unwrap();
        e.write_all(data).unwrap();
        let (out, r) = e.finish();
        r.unwrap();
        out
    }

    fn read(data: &[u8], c: Compression, size: u32, limit: u64) -> Result<Vec<u8>, String> {
        read_chunk_data(&mut &data[..], data.len() as u32, c, size, limit)
    }

    #[test]
    fn each_compression_round_trips() {
        let plain: Vec<u8> = (0..300_000u32).map(|i| (i % 251) as u8).collect();
        let n = plain.len() as u32;
        assert_eq!(read(&plain, Compression::None, n, 1 << 30).unwrap(), plain);
        assert_eq!(
            read(&bz2(&plain), Compression::Bz2, n, 1 << 30).unwrap(),
            plain
        );
        assert_eq!(
            read(&lz4(&plain), Compression::Lz4, n, 1 << 30).unwrap(),
            plain
        );
    }

    #[test]
    fn sizes_are_bounded_by_the_announcement_and_the_limit() {
        let zeros = vec![0u8; 1 << 20];
        for (data, c) in [
            (bz2(&zeros), Compression::Bz2),
            (lz4(&zeros), Compression::Lz4),
        ] {
            let e = read(&data, c, 1000, 1 << 30).unwrap_err();
            assert!(e.contains("inflates past the 1000 bytes"), "{e}");
            let e = read(&data, c, 2 << 20, 1 << 30).unwrap_err();
            assert!(e.contains("ends after 1048576 of the 2097152"), "{e}");
            let e = read(&data, c, 1 << 20, 1000).unwrap_err();
            assert!(e.contains("over the limit of 1000"), "{e}");
            assert!(read(&data[..data.len() / 2], c, 1 << 20, 1 << 30).is_err());
        }
        assert!(read(b"garbage!", Compression::Bz2, 8, 100).is_err());
        assert!(read(b"garbage!", Compression::Lz4, 8, 100).is_err());
        assert!(read(b"abc", Compression::None, 4, 100).is_err());
        assert!(Compression::from_field(b"zstd").is_err());
    }
}
