//! TUM trajectory files (the format of the TUM RGB-D benchmark and the `evo` tool): one pose per
//! line, `t x y z qx qy qz qw` separated by spaces or tabs; lines starting with `#` and blank
//! lines are ignored. Values are written in Rust's shortest round-trip form, so a written file
//! reads back bit for bit (quaternions are normalized on reading).
//!
//! Entry points: [`read_tum`], [`write_tum`], [`read_tum_file`], [`write_tum_file`].

use super::StampedPose;
use nalgebra::{Quaternion, Translation3};
use octoslam::math::{Iso3, UnitQuat};
use octoslam::{Error, Result};
use std::io::{BufRead, BufReader, Read, Write};
use std::path::Path;

/// Longest line accepted (bytes; a TUM line is under 200).
const MAX_LINE: usize = 4096;

/// Reads a TUM trajectory.
///
/// # Errors
/// [`Error::Io`] on read failure; [`Error::Format`] (with the line number) when a line is longer
/// than 4096 bytes, not UTF-8, does not hold exactly 8 finite numbers, or its quaternion is zero
/// or does not normalise to a unit quaternion.
pub fn read_tum(mut reader: impl BufRead) -> Result<Vec<StampedPose>> {
    let mut poses = Vec::new();
    let mut line = Vec::new();
    for number in 1.. {
        line.clear();
        let n = (&mut reader)
            .take(MAX_LINE as u64 + 1)
            .read_until(b'\n', &mut line)?;
        if n == 0 {
            break;
        }
        let err = |e: String| Error::format(format!("TUM line {number}: {e}"));
        if n > MAX_LINE && line.last() != Some(&b'\n') {
            return Err(err(format!("longer than {MAX_LINE} bytes")));
        }
        let text = std::str::from_utf8(&line).map_err(|_| err("not UTF-8".into()))?;
        let text = text.trim();
        if text.is_empty() || text.starts_with('#') {
            continue;
        }
        poses.push(parse_line(text).map_err(err)?);
    }
    Ok(poses)
}

fn parse_line(text: &str) -> std::result::Result<StampedPose, String> {
    let mut v = [0.0f64; 8];
    let mut fields = text.split_whitespace();
    for (k, slot) in v.iter_mut().enumerate() {
        let field = fields.next().ok_or(format!("expected 8 values, got {k}"))?;
        *slot = field
            .parse()
            .map_err(|_| format!("not a number: {field:?}"))?;
        if !slot.is_finite() {
            return Err(format!("non-finite value {field:?}"));
        }
    }
    if fields.next().is_some() {
        return Err("more than 8 values".into());
    }
    let pose = Iso3::from_parts(
        Translation3::new(v[1], v[2], v[3]),
        unit_quaternion(v[7], v[4], v[5], v[6])?,
    );
    Ok(StampedPose::new(v[0], pose))
}

/// `w x y z` normalised; an error for a zero quaternion and for one whose norm overflows (it
/// would normalise to zero).
fn unit_quaternion(w: f64, x: f64, y: f64, z: f64) -> std::result::Result<UnitQuat, String> {
    let q = Quaternion::new(w, x, y, z);
    let norm = q.norm();
    if norm < 1e-9 {
        return Err("zero quaternion".into());
    }
    let unit = UnitQuat::new_normalize(q);
    let unit_norm = unit.quaternion().norm();
    if !norm.is_finite() || !unit_norm.is_finite() || (unit_norm - 1.0).abs() > 1e-9 {
        return Err(format!(
            "quaternion ({x} {y} {z} {w}) does not normalise (norm {norm})"
        ));
    }
    Ok(unit)
}

/// Writes a TUM trajectory (no header line).
///
/// # Errors
/// [`Error::NonFinite`] when a stamp or pose holds NaN or ±∞ (nothing of that line is written);
/// [`Error::Io`] on write failure.
pub fn write_tum(mut writer: impl Write, poses: &[StampedPose]) -> Result<()> {
    for p in poses {
        let t = p.pose.translation.vector;
        let q = p.pose.rotation.quaternion();
        let v = [p.stamp, t.x, t.y, t.z, q.i, q.j, q.k, q.w];
        if v.iter().any(|x| !x.is_finite()) {
            return Err(Error::NonFinite(format!("TUM pose at t = {}", p.stamp)));
        }
        let line: Vec<String> = v.iter().map(|x| x.to_string()).collect();
        writeln!(writer, "{}", line.join(" "))?;
    }
    writer.flush()?;
    Ok(())
}

/// [`read_tum`] from a file.
///
/// # Errors
/// As [`read_tum`], plus [`Error::Io`] when the file cannot be opened.
pub fn read_tum_file(path: impl AsRef<Path>) -> Result<Vec<StampedPose>> {
    read_tum(BufReader::new(std::fs::File::open(path)?))
}

/// [`write_tum`] to a file, atomically ([`super::write_atomic`]: a failure leaves the old file).
///
/// # Errors
/// As [`write_tum`], plus [`Error::Io`] when the file cannot be created.
pub fn write_tum_file(path: impl AsRef<Path>, poses: &[StampedPose]) -> Result<()> {
    super::write_atomic(path.as_ref(), |w| write_tum(w, poses))
}

#[cfg(test)]
mod tests {
    use super::*;
    use octoslam::math::iso3_from_xyz_rpy;

    #[test]
    fn round_trip_is_exact() {
        let poses: Vec<StampedPose> = (0..20)
            .map(|i| {
                let f = i as f64;
                let pose = iso3_from_xyz_rpy(f * 0.1, -f / 3.0, 1e-7 * f, 0.01 * f, -0.02, 0.3 * f);
                StampedPose::new(1_700_000_000.0 + f / 7.0, pose)
            })
            .collect();
        let mut buf = Vec::new();
        write_tum(&mut buf, &poses).unwrap();
        let back = read_tum(buf.as_slice()).unwrap();
        assert_eq!(back.len(), poses.len());
        for (a, b) in poses.iter().zip(&back) {
            assert_eq!(a.stamp, b.stamp);
            assert_eq!(a.pose.translation, b.pose.translation);
            assert!(a.pose.rotation.angle_to(&b.pose.rotation) < 1e-15);
        }
    }

    #[test]
    fn comments_tabs_and_normalization() {
        let text =
            "# timestamp tx ty tz qx qy qz qw\n\n1.5\t1 2 3  0 0 0 2\n  # indented comment\n";
        let p = read_tum(text.as_bytes()).unwrap();
        assert_eq!(p.len(), 1);
        assert_eq!(p[0].stamp, 1.5);
        assert_eq!(p[0].pose.rotation, UnitQuat::identity());
    }

    #[test]
    fn malformed_lines_are_errors_with_line_numbers() {
        for (text, line) in [
            ("1 2 3\n", 1),
            ("# c\n1 2 3 4 5 6 7 8 9\n", 2),
            ("1 2 3 4 x 0 0 1\n", 1),
            ("1 nan 3 4 0 0 0 1\n", 1),
            ("1 2 3 4 0 0 0 0\n", 1),
            ("1 2 3 4 0 0 1e200 1e200\n", 1),
            ("# c\n\n1 2 3 4 0 0 1e-300 0\n", 3),
            ("1 2 3 4 0 0 0 1\n1 2 3 4 0 0 0 1 \u{ff}\n", 2),
        ] {
            let e = read_tum(text.as_bytes()).unwrap_err().to_string();
            assert!(e.contains(&format!("line {line}")), "{text:?}: {e}");
        }
        let long = format!("1 2 3 4 0 0 0 1\n{}\n", " ".repeat(5000));
        let e = read_tum(long.as_bytes()).unwrap_err().to_string();
        assert!(e.contains("line 2: longer than 4096"), "{e}");
        let bad = StampedPose::new(f64::NAN, Iso3::identity());
        assert!(matches!(
            write_tum(Vec::new(), &[bad]),
            Err(Error::NonFinite(_))
        ));
    }
}
