//! The text header shared by `.bt` and `.ot` files (docs/octomap-compat.md §10.1) and C's `%g`
//! number format that OctoMap's `operator<<` uses for the resolution.
//!
//! Entry points: [`BT_MAGIC`], [`OT_MAGIC`], [`format_g`]; for the readers and writers
//! `write_header`, `first_line`, `read_header` → `Header`.

use crate::{Error, Result};

/// First line of a `.bt` file (`AbstractOccupancyOcTree::binaryFileHeader`).
pub const BT_MAGIC: &str = "# Octomap OcTree binary file";
/// First line of a `.ot` file (`AbstractOcTree::fileHeader`).
pub const OT_MAGIC: &str = "# Octomap OcTree file";
/// Tree type id written by an `OcTree`.
pub(super) const OCTREE_ID: &str = "OcTree";

/// The parsed header fields.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Header {
    /// Tree type (`id`), with the deprecated `1` mapped to `OcTree`.
    pub id: String,
    /// Node count (`size`).
    pub size: u32,
    /// Resolution (`res`, m), > 0.
    pub resolution: f64,
}

/// C `printf("%g", v)`: 6 significant digits, trailing zeros stripped, exponent form when the
/// decimal exponent is < -4 or ≥ 6. (Rust's formatter has no `%g`; both round the exact binary
/// value half-to-even, so the digits agree.)
pub fn format_g(v: f64) -> String {
    if v == 0.0 {
        return if v.is_sign_negative() {
            "-0".into()
        } else {
            "0".into()
        };
    }
    if !v.is_finite() {
        return if v.is_nan() {
            "nan".into()
        } else if v > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    let sci = format!("{v:.5e}");
    let (mantissa, exp) = sci.split_once('e').expect("`{:e}` always has an exponent");
    let exp: i32 = exp.parse().expect("`{:e}` exponent is an integer");
    if !(-4..6).contains(&exp) {
        let m = strip_zeros(mantissa);
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{m}e{sign}{:02}", exp.abs())
    } else {
        strip_zeros(&format!("{v:.*}", (5 - exp) as usize)).to_string()
    }
}

fn strip_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// Writes the header lines, ending with `data\n`.
pub(super) fn write_header(out: &mut Vec<u8>, magic: &str, id: &str, size: usize, resolution: f64) {
    out.extend_from_slice(magic.as_bytes());
    out.extend_from_slice(
        b"\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n",
    );
    let res = format_g(resolution);
    out.extend_from_slice(format!("id {id}\nsize {size}\nres {res}\ndata\n").as_bytes());
}

/// Splits off the first line; `None` if there is no newline (OctoMap's getline then sees EOF).
pub(super) fn first_line(data: &[u8]) -> (&[u8], &[u8]) {
    match data.iter().position(|&b| b == b'\n') {
        Some(i) => (&data[..i], &data[i + 1..]),
        None => (data, &[]),
    }
}

/// `AbstractOcTree::readHeader` on the bytes after the first line: returns the header and the
/// payload that follows the `data` line.
///
/// # Errors
/// No `data` keyword, an empty id, a missing/unparsable size or a resolution that is not > 0.
pub(super) fn read_header(mut rest: &[u8]) -> Result<(Header, &[u8])> {
    let (mut id, mut size, mut res) = (String::new(), 0u32, 0.0f64);
    loop {
        let (tok, after) =
            next_token(rest).ok_or_else(|| Error::format("header has no `data` line"))?;
        rest = after;
        match tok {
            b"data" => {
                rest = skip_line(rest);
                break;
            }
            t if t.starts_with(b"#") => rest = skip_line(rest),
            b"id" => id = parse_next(&mut rest, "id")?,
            b"size" => size = parse_next(&mut rest, "size")?,
            b"res" => res = parse_next(&mut rest, "res")?,
            _ => rest = skip_line(rest),
        }
    }
    if id.is_empty() {
        return Err(Error::format("header has an empty tree id"));
    }
    if !(res > 0.0 && res.is_finite()) {
        return Err(Error::format(format!("header resolution {res} is not > 0")));
    }
    if id == "1" {
        id = OCTREE_ID.into();
    }
    Ok((
        Header {
            id,
            size,
            resolution: res,
        },
        rest,
    ))
}

fn next_token(data: &[u8]) -> Option<(&[u8], &[u8])> {
    let start = data.iter().position(|b| !b.is_ascii_whitespace())?;
    let d = &data[start..];
    let end = d
        .iter()
        .position(|b| b.is_ascii_whitespace())
        .unwrap_or(d.len());
    Some((&d[..end], &d[end..]))
}

fn skip_line(data: &[u8]) -> &[u8] {
    first_line(data).1
}

fn parse_next<T: std::str::FromStr>(rest: &mut &[u8], what: &str) -> Result<T> {
    let (tok, after) =
        next_token(rest).ok_or_else(|| Error::format(format!("header `{what}` has no value")))?;
    *rest = after;
    std::str::from_utf8(tok)
        .ok()
        .and_then(|s| s.parse().ok())
        .ok_or_else(|| Error::format(format!("header `{what}` value is not a number")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_g_matches_printf() {
        let cases = [
            (0.05, "0.05"),
            (0.1, "0.1"),
            (0.025, "0.025"),
            (0.03333, "0.03333"),
            (1.0, "1"),
            (100.0, "100"),
            (1e-5, "1e-05"),
            (0.123456789, "0.123457"),
            (1234567.0, "1.23457e+06"),
            (0.08, "0.08"),
            (123456.0, "123456"),
            (0.0001, "0.0001"),
            (2.5e10, "2.5e+10"),
            (9.999995, "10"),
            (9.999994, "9.99999"),
            (0.2, "0.2"),
        ];
        for (v, s) in cases {
            assert_eq!(format_g(v), s, "{v}");
        }
    }

    #[test]
    fn header_round_trip_and_errors() {
        let mut out = Vec::new();
        write_header(&mut out, OT_MAGIC, OCTREE_ID, 33, 0.1);
        assert_eq!(out.len(), 130); // tiny.ot's header (docs/octomap-compat.md §10.1)
        let (_, rest) = first_line(&out);
        let (h, payload) = read_header(rest).unwrap();
        assert_eq!(
            h,
            Header {
                id: "OcTree".into(),
                size: 33,
                resolution: 0.1
            }
        );
        assert!(payload.is_empty());
        assert!(read_header(b"id OcTree\nsize 3\nres 0\ndata\n").is_err());
        assert!(read_header(b"id OcTree\nsize 3\nres 0.1\n").is_err());
        assert!(read_header(b"size 3\nres 0.1\ndata\n").is_err());
        assert!(read_header(b"id OcTree\nsize x\nres 0.1\ndata\n").is_err());
        let (h, _) = read_header(b"foo bar\nid 1\nres 0.2\ndata\n").unwrap();
        assert_eq!(h.id, "OcTree");
    }
}
