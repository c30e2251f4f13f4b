//! The file format: round trips of 2D and 3D maps, atomic saves, and hostile files —
//! truncations, bit flips, lying sizes, wrong magic, version or checksum — refused with an
//! error, never a panic.

use super::*;
use crate::math::Vec3;
use crate::sdf::{SdfConfig, SdfMap2, SdfMap3};

fn small_config() -> SdfConfig {
    SdfConfig {
        levels: 2,
        grid_size: 16,
        ..SdfConfig::default()
    }
}

/// A fan of beams from (0, 0, 1) onto a wall at x = 0.4 (few cells, so the files stay small).
fn fan() -> (Vec3, Vec<Vec3>) {
    let o = Vec3::new(0.0, 0.013, 1.0);
    let pts = (-10..=10)
        .map(|k| Vec3::new(0.4, 0.013 + 0.4 * (0.05 * k as f64).tan(), 1.0))
        .collect();
    (o, pts)
}

fn maps() -> (SdfMap2, SdfMap3) {
    let (o, pts) = fan();
    let mut m2 = SdfMap2::new(&small_config()).unwrap();
    let mut m3 = SdfMap3::new(&small_config()).unwrap();
    m2.fuse_scan(&o, &pts).unwrap();
    m3.fuse_scan(&o, &pts).unwrap();
    (m2, m3)
}

/// Replaces the trailer with the checksum of the (edited) body, so a test reaches the checks
/// behind the checksum.
fn reseal(mut bytes: Vec<u8>) -> Vec<u8> {
    let n = bytes.len() - 4;
    let crc = crc32(&bytes[..n]);
    bytes[n..].copy_from_slice(&crc.to_le_bytes());
    bytes
}

#[test]
fn round_trips_keep_every_cell() {
    let (m2, m3) = maps();
    let (b2, b3) = (encode_sdf(&m2), encode_sdf(&m3));
    let AnySdfMap::TwoD(back2) = decode_sdf(&b2).unwrap() else {
        panic!("kind")
    };
    let AnySdfMap::ThreeD(back3) = decode_sdf(&b3).unwrap() else {
        panic!("kind")
    };
    assert_eq!(back2.level(0), m2.level(0));
    assert_eq!(back2.level(1), m2.level(1));
    assert_eq!(back3.level(0), m3.level(0));
    assert!(m3.level(0).unwrap().block_count() > 0);
    // Encoding is deterministic (blocks sorted) and a re-encoded map is byte-identical.
    assert_eq!(encode_sdf(&back3), b3);
    assert_eq!(encode_sdf(&back2), b2);
}

#[test]
fn saves_atomically_and_loads() {
    let dir = std::env::temp_dir().join(format!("octoslam-sdf-io-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (m2, m3) = maps();
    let path = dir.join("map.sdf");
    save_sdf(&m2, &path).unwrap();
    save_sdf(&m3, &path).unwrap(); // replaces the 2D file
    assert!(matches!(load_sdf(&path).unwrap(), AnySdfMap::ThreeD(m) if m.level(0) == m3.level(0)));
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        names,
        vec![std::ffi::OsString::from("map.sdf")],
        "no temporary file left"
    );
    assert!(save_sdf(&m2, dir.join("missing").join("map.sdf")).is_err());
    assert!(load_sdf(dir.join("none.sdf")).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn truncations_and_bit_flips_are_refused() {
    let (m2, m3) = maps();
    for bytes in [encode_sdf(&m2), encode_sdf(&m3)] {
        let step = bytes.len() / 1500 + 1;
        for n in (0..bytes.len())
            .step_by(step)
            .chain(HEADER_BYTES - 8..HEADER_BYTES + 40)
        {
            assert!(decode_sdf(&bytes[..n]).is_err(), "truncated to {n}");
        }
        for i in (0..bytes.len()).step_by(step).chain(0..HEADER_BYTES + 40) {
            for bit in [0, 5] {
                let mut b = bytes.clone();
                b[i] ^= 1 << bit;
                assert!(decode_sdf(&b).is_err(), "flip at {i}");
            }
        }
    }
}

#[test]
fn wrong_magic_version_checksum_and_trailing_bytes() {
    let (m2, _) = maps();
    let bytes = encode_sdf(&m2);
    let mut b = bytes.clone();
    b[0] = b'X';
    assert_eq!(decode_sdf(&b), Err(SdfFileError::BadMagic));
    let mut b = bytes.clone();
    b[8..12].copy_from_slice(&2u32.to_le_bytes());
    assert_eq!(
        decode_sdf(&reseal(b)),
        Err(SdfFileError::UnsupportedVersion(2))
    );
    let mut b = bytes.clone();
    let n = b.len();
    b[n - 1] ^= 0xFF;
    assert!(matches!(decode_sdf(&b), Err(SdfFileError::Checksum { .. })));
    let mut b = bytes.clone();
    b.splice(n - 4..n - 4, [0u8; 8]);
    assert_eq!(decode_sdf(&reseal(b)), Err(SdfFileError::TrailingBytes(8)));
    assert!(decode_sdf(b"").is_err() && decode_sdf(&MAGIC).is_err());
    let e: crate::Error = SdfFileError::BadMagic.into();
    assert!(matches!(e, crate::Error::Format(_)));
}

/// Offset of the first level record.
const LEVEL0: usize = HEADER_BYTES;

#[test]
fn lying_sizes_are_refused_before_allocating() {
    let (m2, m3) = maps();
    let b2 = encode_sdf(&m2);
    // The 2D grid claims 2^20 × 2^20 cells (16 TiB) and then 2^40 × 1.
    for (x, y) in [
        (1u64 << 20, 1u64 << 20),
        (1 << 40, 1),
        (0, 5),
        (u64::MAX, u64::MAX),
    ] {
        let mut b = b2.clone();
        b[LEVEL0 + 16..LEVEL0 + 24].copy_from_slice(&x.to_le_bytes());
        b[LEVEL0 + 24..LEVEL0 + 32].copy_from_slice(&y.to_le_bytes());
        assert!(
            matches!(decode_sdf(&reseal(b)), Err(SdfFileError::Limit(_))),
            "{x} × {y}"
        );
    }
    // The 3D level claims 2^62 blocks, then one more block than it has.
    let b3 = encode_sdf(&m3);
    let count = u64::from_le_bytes(b3[LEVEL0..LEVEL0 + 8].try_into().unwrap());
    for claim in [1u64 << 62, count + 1, u64::MAX] {
        let mut b = b3.clone();
        b[LEVEL0..LEVEL0 + 8].copy_from_slice(&claim.to_le_bytes());
        assert!(decode_sdf(&reseal(b)).is_err(), "{claim} blocks");
    }
    // 1000 levels; a resolution of zero; a NaN distance; a weight over the cap.
    let mut b = b2.clone();
    b[16..20].copy_from_slice(&1000u32.to_le_bytes());
    assert!(matches!(
        decode_sdf(&reseal(b)),
        Err(SdfFileError::Limit(_))
    ));
    let mut b = b2.clone();
    b[24..32].copy_from_slice(&0f64.to_le_bytes());
    assert!(matches!(
        decode_sdf(&reseal(b)),
        Err(SdfFileError::Invalid(_))
    ));
    for (offset, value) in [(0, f64::NAN), (8, 1e9), (0, 5.0), (8, -1.0)] {
        let mut b = b2.clone();
        let cell = LEVEL0 + 32 + offset;
        b[cell..cell + 8].copy_from_slice(&value.to_le_bytes());
        assert!(
            matches!(decode_sdf(&reseal(b)), Err(SdfFileError::Invalid(_))),
            "{value}"
        );
    }
}

#[test]
fn duplicate_blocks_are_refused() {
    let (_, m3) = maps();
    let b3 = encode_sdf(&m3);
    let count = u64::from_le_bytes(b3[LEVEL0..LEVEL0 + 8].try_into().unwrap());
    assert!(count >= 1);
    let block = &b3[LEVEL0 + 8..LEVEL0 + 8 + levels::BLOCK_BYTES];
    let mut b = b3[..LEVEL0].to_vec();
    b.extend_from_slice(&(count + 1).to_le_bytes());
    b.extend_from_slice(block);
    b.extend_from_slice(&b3[LEVEL0 + 8..]);
    assert!(matches!(
        decode_sdf(&reseal(b)),
        Err(SdfFileError::Invalid(_))
    ));
}
