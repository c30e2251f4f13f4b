//! Hostile bags against the streaming reader: bz2 and lz4 chunks are read; a chunk that
//! inflates past what it announces, announces more than the per-chunk limit, or a bag whose
//! decoded messages exceed the memory budget is an error naming the file, the chunk's offset and
//! the reason; a bag whose every scan is unusable reports the skip counts.

#[path = "tools/hostile_bags.rs"]
mod hostile_bags;

use hostile_bags::*;
use octoslam::Error;
use octoslam_tools::io::msg_defs;
use octoslam_tools::io::ros_msg::{Header, LaserScanMsg, RosMessage};
use octoslam_tools::io::{read_sensor_log, read_sensor_log_with, BagTopics, MemoryBudget, RosTime};
use std::path::PathBuf;

/// Offset of the first chunk in bags made by [`bag`].
const FIRST_CHUNK: u64 = 13 + 81;

fn write(name: &str, bytes: &[u8]) -> PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("bag_bombs");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

fn topics() -> BagTopics {
    BagTopics::default()
}

#[test]
fn bz2_and_lz4_chunks_are_read() {
    let content = scan_chunk_content(5, 100);
    let n = content.len() as u32;
    let mut records = chunk("bz2", n, &bz2(&content));
    records.extend(chunk("lz4", n, &lz4(&content)));
    records.extend(chunk("none", n, &content));
    let path = write("three.bag", &bag(&records, &[]));
    let log = read_sensor_log(&[&path], &topics()).unwrap();
    assert_eq!(log.scans.len(), 15);
    assert_eq!(log.scans[14].ranges, vec![2.5; 100]);
}

#[test]
fn a_chunk_inflating_past_its_announcement_fails_at_the_announcement() {
    let path = write(
        "lz4_bomb.bag",
        &bag(&chunk("lz4", 1000, &lz4_zeros(64 << 20)), &[]),
    );
    let e = read_sensor_log(&[&path], &topics()).unwrap_err();
    let text = e.to_string();
    assert!(matches!(e, Error::Format(_)), "{e}");
    assert!(text.contains(&path.display().to_string()), "{text}");
    assert!(
        text.contains(&format!("chunk at offset {FIRST_CHUNK}")),
        "{text}"
    );
    assert!(text.contains("inflates past the 1000 bytes"), "{text}");
    let content = scan_chunk_content(3, 10);
    let data = bz2(&content);
    let path = write("bz2_short.bag", &bag(&chunk("bz2", 10, &data), &[]));
    let e = read_sensor_log(&[&path], &topics())
        .unwrap_err()
        .to_string();
    assert!(e.contains("inflates past the 10 bytes"), "{e}");
    let path = write("bz2_long.bag", &bag(&chunk("bz2", 1 << 20, &data), &[]));
    let e = read_sensor_log(&[&path], &topics())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("of the 1048576 bytes the chunk announces"),
        "{e}"
    );
}

#[test]
fn a_chunk_announcing_more_than_the_limit_is_refused_before_decompression() {
    let path = write(
        "huge.bag",
        &bag(&chunk("bz2", u32::MAX, b"BZh91AY&SY"), &[]),
    );
    let e = read_sensor_log(&[&path], &topics())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains(&format!(
            "chunk at offset {FIRST_CHUNK}: announces 4294967295"
        )),
        "{e}"
    );
    let content = scan_chunk_content(50, 100);
    let path = write(
        "small_budget.bag",
        &bag(&chunk("none", content.len() as u32, &content), &[]),
    );
    let e = read_sensor_log_with(&[&path], &topics(), MemoryBudget::new(10_000)).unwrap_err();
    assert!(
        e.to_string().contains("over the limit of 10000 bytes"),
        "{e}"
    );
}

#[test]
fn decoded_messages_are_bounded_by_the_budget() {
    // 20 chunks of 400 scans × 1000 beams: ≈ 32 MB decoded from a few kB of bz2.
    let bomb = bz2_bomb(20, 400, 1000);
    assert!(bomb.len() < 200_000, "{} bytes", bomb.len());
    let path = write("bz2_bomb.bag", &bomb);
    let budget = MemoryBudget::new(8 << 20);
    let e = read_sensor_log_with(&[&path], &topics(), budget).unwrap_err();
    let text = e.to_string();
    assert!(matches!(e, Error::Rejected(_)), "{e}");
    assert!(
        text.contains(&path.display().to_string()) && text.contains("chunk at offset"),
        "{text}"
    );
    assert!(
        text.contains("over the memory budget of 8388608 bytes"),
        "{text}"
    );
    let log = read_sensor_log_with(&[&path], &topics(), MemoryBudget::new(256 << 20)).unwrap();
    assert_eq!(log.scans.len(), 8000);
}

#[test]
fn all_scans_unusable_reports_the_skip_counts() {
    let bad = LaserScanMsg {
        header: Header {
            stamp: RosTime { sec: 3, nsec: 0 },
            ..Default::default()
        },
        angle_increment: f32::NAN,
        range_max: 10.0,
        ranges: vec![1.0; 4],
        ..Default::default()
    };
    let mut content = connection(0, "/scan", msg_defs::LASER_SCAN);
    for k in 0..7 {
        content.extend(message(
            0,
            RosTime {
                sec: 1 + k,
                nsec: 0,
            },
            &bad.encode().unwrap(),
        ));
    }
    let path = write(
        "unusable.bag",
        &bag(&chunk("none", content.len() as u32, &content), &[]),
    );
    let e = read_sensor_log(&[&path], &topics())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("none of the 7 sensor_msgs/LaserScan messages on /scan"),
        "{e}"
    );
    assert!(
        e.contains("skipped 7 messages: LaserScan with non-finite limits"),
        "{e}"
    );
    let empty = bag(&[], &connection(0, "/scan", msg_defs::LASER_SCAN));
    let e = read_sensor_log(&[&write("empty.bag", &empty)], &topics()).unwrap_err();
    assert!(
        e.to_string().contains("no sensor_msgs/LaserScan on /scan"),
        "{e}"
    );
}
