//! Plain-text point clouds as OctoMap's `Pointcloud::read(istream)` reads them
//! (`Pointcloud.cpp`; docs/octomap-compat.md §11.4): whitespace-separated `x y z` f32 triples,
//! read until the first value that fails to parse — the format of OctoMap's `scan.dat`.
//!
//! Entry points: [`parse_points`] (bytes in memory), [`read_points`] (a stream),
//! [`read_points_bz2`] (a bzip2-compressed stream, e.g. `scan.dat.bz2`), [`load_points`] (a file,
//! decompressed when its name ends in `.bz2`).
//!
//! Numbers are extracted as libstdc++'s `istream >> float` does in the "C" locale: leading
//! whitespace is skipped, the longest prefix of the form `[+-]digits[.digits][(e|E)[+-]digits]`
//! is taken (so `1.5abc` yields 1.5 and leaves `abc`), and it is rounded correctly to f32; a
//! prefix that is not a number (`nan`, `inf`, `.`, `1e`) or overflows f32 is a failure.

use std::io::{ErrorKind, Read};
use std::path::Path;

use crate::error::{Error, Result};
use crate::octree::octomath::Point3f;

/// `Pointcloud::read`: all complete triples up to the first extraction failure (a trailing
/// partial triple is dropped). Never fails: text that is not a number simply ends the cloud.
pub fn parse_points(text: &[u8]) -> Vec<Point3f> {
    let mut points = Vec::new();
    let mut pos = 0;
    'triples: loop {
        let mut p = [0.0f32; 3];
        for c in &mut p {
            match extract_f32(text, &mut pos) {
                Ok(v) => *c = v,
                Err(_) => break 'triples,
            }
        }
        points.push(p);
    }
    points
}

/// Reads the whole stream and parses it with [`parse_points`].
///
/// # Errors
/// [`Error::Io`] if reading fails.
pub fn read_points(mut reader: impl Read) -> Result<Vec<Point3f>> {
    let mut text = Vec::new();
    reader.read_to_end(&mut text)?;
    Ok(parse_points(&text))
}

/// Decompresses a bzip2 stream (concatenated streams included) and parses it with
/// [`parse_points`].
///
/// # Errors
/// [`Error::Format`] if the data is not valid or is truncated bzip2; [`Error::Io`] if reading
/// fails.
pub fn read_points_bz2(reader: impl Read) -> Result<Vec<Point3f>> {
    let mut text = Vec::new();
    let mut decoder = bzip2::read::MultiBzDecoder::new(reader);
    decoder.read_to_end(&mut text).map_err(|e| match e.kind() {
        ErrorKind::InvalidInput | ErrorKind::InvalidData | ErrorKind::UnexpectedEof => {
            Error::format(format!("bad bzip2 data: {e}"))
        }
        _ => Error::Io(e),
    })?;
    Ok(parse_points(&text))
}

/// Reads a point file, decompressing it with [`read_points_bz2`] when its name ends in `.bz2`.
///
/// # Errors
/// [`Error::Io`] if the file cannot be read; [`Error::Format`] for bad bzip2 data.
pub fn load_points(path: impl AsRef<Path>) -> Result<Vec<Point3f>> {
    let path = path.as_ref();
    let file = std::io::BufReader::new(std::fs::File::open(path)?);
    if path.extension().is_some_and(|e| e == "bz2") {
        read_points_bz2(file)
    } else {
        read_points(file)
    }
}

/// `isspace` in the "C" locale.
pub(super) fn is_c_space(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\n' | 0x0b | 0x0c | b'\r')
}

/// One `istream >> float` (libstdc++, "C" locale) from `text[*pos..]`, advancing `pos` past
/// what it consumed.
///
/// `Ok(v)` on success. `Err(v)` on failure, where `v` is what libstdc++ stores in the target:
/// 0 for a non-number, ±`f32::MAX` on overflow (and 0 when only whitespace was left, where
/// libstdc++ leaves the target untouched). After a failure the stream is in a failed state:
/// callers must stop extracting.
pub(super) fn extract_f32(text: &[u8], pos: &mut usize) -> std::result::Result<f32, f32> {
    let mut i = *pos;
    while i < text.len() && is_c_space(text[i]) {
        i += 1;
    }
    let start = i;
    let at = |i: usize| text.get(i).copied();
    let digits = |mut i: usize| {
        while at(i).is_some_and(|b| b.is_ascii_digit()) {
            i += 1;
        }
        i
    };
    if matches!(at(i), Some(b'+' | b'-')) {
        i += 1;
    }
    let int_end = digits(i);
    let mut mantissa = int_end > i;
    i = int_end;
    if at(i) == Some(b'.') {
        let frac_end = digits(i + 1);
        mantissa |= frac_end > i + 1;
        i = frac_end;
    }
    if mantissa && matches!(at(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(at(i), Some(b'+' | b'-')) {
            i += 1;
        }
        i = digits(i);
    }
    *pos = i;
    // The accepted prefix is ASCII by construction.
    let token = std::str::from_utf8(&text[start..i]).unwrap_or("");
    match token.parse::<f32>() {
        Ok(v) if v == f32::INFINITY => Err(f32::MAX),
        Ok(v) if v == f32::NEG_INFINITY => Err(-f32::MAX),
        Ok(v) => Ok(v),
        Err(_) => Err(0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triples_until_failure() {
        assert_eq!(
            parse_points(b"1 2 3\n4 5 6\n"),
            vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]
        );
        assert_eq!(parse_points(b"1 2 3 4 5"), vec![[1.0, 2.0, 3.0]]);
        assert_eq!(parse_points(b"1\n2\n3 x 5 6"), vec![[1.0, 2.0, 3.0]]);
        assert_eq!(parse_points(b"1.5e1 -2. .25abc"), vec![[15.0, -2.0, 0.25]]);
        assert_eq!(parse_points(b"1 2 nan 4 5 6"), Vec::<Point3f>::new());
        assert_eq!(parse_points(b"1 2 1e39"), Vec::<Point3f>::new());
        assert!(parse_points(b"").is_empty());
    }

    #[test]
    fn extraction_consumes_the_numeric_prefix() {
        let text = b"  -1.5e+2x";
        let mut pos = 0;
        assert_eq!(extract_f32(text, &mut pos), Ok(-150.0));
        assert_eq!(pos, 9);
        assert_eq!(extract_f32(text, &mut pos), Err(0.0));
        let mut pos = 0;
        assert_eq!(extract_f32(b"-1e99", &mut pos), Err(-f32::MAX));
        let mut pos = 0;
        assert_eq!(extract_f32(b"1e", &mut pos), Err(0.0));
        let mut pos = 0;
        assert_eq!(extract_f32(b"1e-50", &mut pos), Ok(0.0));
    }

    #[test]
    fn bz2_round_trip_and_garbage() {
        use std::io::Write;
        let mut enc = bzip2::write::BzEncoder::new(Vec::new(), bzip2::Compression::fast());
        enc.write_all(b"0.5 1 2\n3 4 5\n").unwrap();
        let compressed = enc.finish().unwrap();
        assert_eq!(
            read_points_bz2(&compressed[..]).unwrap(),
            vec![[0.5, 1.0, 2.0], [3.0, 4.0, 5.0]]
        );
        assert!(matches!(
            read_points_bz2(&b"not bzip2 at all"[..]),
            Err(Error::Format(_))
        ));
        let cut = &compressed[..compressed.len() / 2];
        assert!(matches!(read_points_bz2(cut), Err(Error::Format(_))));
    }
}
