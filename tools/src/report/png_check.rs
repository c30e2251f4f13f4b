//! Structural validation of PNG files (used by the tests and the demo's self-check): signature,
//! chunk lengths and CRCs, one IHDR first, IEND last, and IDAT data that inflates to exactly the
//! size the header announces.
//!
//! Entry point: [`check_png`].

use octoslam::{Error, Result};
use std::io::Read;

const SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', b'\r', b'\n', 0x1a, b'\n'];

fn be32(b: &[u8]) -> u32 {
    u32::from_be_bytes([b[0], b[1], b[2], b[3]])
}

/// Bytes per pixel of an 8-bit PNG colour type (grey, RGB, palette, grey+alpha, RGBA).
fn channels(color_type: u8) -> Option<usize> {
    match color_type {
        0 | 3 => Some(1),
        2 => Some(3),
        4 => Some(2),
        6 => Some(4),
        _ => None,
    }
}

/// Checks that `bytes` is a well-formed, non-interlaced 8-bit PNG and returns `(width, height)`.
///
/// # Errors
/// [`Error::Format`] naming the first problem found.
pub fn check_png(bytes: &[u8]) -> Result<(u32, u32)> {
    if bytes.len() < 8 || bytes[..8] != SIGNATURE {
        return Err(Error::format("PNG: bad signature"));
    }
    let (mut pos, mut header, mut idat, mut ended) = (8usize, None, Vec::new(), false);
    while pos < bytes.len() && !ended {
        let rest = &bytes[pos..];
        if rest.len() < 12 {
            return Err(Error::format(format!("PNG: truncated chunk at byte {pos}")));
        }
        let len = be32(rest) as usize;
        let body = rest
            .get(4..8 + len)
            .ok_or_else(|| Error::format("PNG: chunk runs past the end"))?;
        let crc = rest
            .get(8 + len..12 + len)
            .ok_or_else(|| Error::format("PNG: missing CRC"))?;
        let mut hasher = flate2::Crc::new();
        hasher.update(body);
        if hasher.sum() != be32(crc) {
            return Err(Error::format(format!(
                "PNG: CRC mismatch in chunk at byte {pos}"
            )));
        }
        let (kind, data) = (&body[..4], &body[4..]);
        match (kind, header.is_some()) {
            (b"IHDR", false) if data.len() == 13 => {
                header = Some((be32(data), be32(&data[4..]), data[8], data[9], data[12]))
            }
            (b"IHDR", _) => return Err(Error::format("PNG: bad or repeated IHDR")),
            (_, false) => return Err(Error::format("PNG: first chunk is not IHDR")),
            (b"IDAT", true) => idat.extend_from_slice(data),
            (b"IEND", true) => ended = true,
            _ => {}
        }
        pos += 12 + len;
    }
    let (w, h, depth, color, interlace) = header.ok_or_else(|| Error::format("PNG: no IHDR"))?;
    if !ended {
        return Err(Error::format("PNG: no IEND"));
    }
    let bpp = channels(color).filter(|_| depth == 8 && interlace == 0);
    let bpp = bpp.ok_or_else(|| {
        Error::format(format!(
            "PNG: unsupported depth {depth} / colour {color} / interlace {interlace}"
        ))
    })?;
    let mut raw = Vec::new();
    flate2::read::ZlibDecoder::new(idat.as_slice())
        .read_to_end(&mut raw)
        .map_err(|e| Error::format(format!("PNG: IDAT does not inflate: {e}")))?;
    let expect = h as usize * (1 + w as usize * bpp);
    if w == 0 || h == 0 || raw.len() != expect {
        return Err(Error::format(format!(
            "PNG: {w}×{h} needs {expect} bytes of scanlines, IDAT has {}",
            raw.len()
        )));
    }
    Ok((w, h))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_garbage_and_truncation() {
        assert!(check_png(b"not a png").is_err());
        assert!(check_png(&SIGNATURE).is_err());
        let mut short = SIGNATURE.to_vec();
        short.extend_from_slice(&[0, 0, 0, 13, b'I', b'H', b'D', b'R']);
        assert!(check_png(&short).is_err());
    }
}
