//! Every file of the committed fuzz corpus (`fuzz/corpus/TARGET/`) through the fuzz targets'
//! own entry points (`octoslam_tools::fuzzing`), in a child process (this test binary run
//! again) whose address space is limited with `setrlimit(RLIMIT_AS)`: no input may panic,
//! abort or need more memory than the limit. `write_seed_corpus` (ignored) makes the seeds.

#[path = "tools/hostile_bags.rs"]
mod hostile_bags;

use octoslam_tools::fuzzing::TARGETS;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Set in the child.
const CHILD: &str = "OCTOSLAM_FUZZ_REPLAY_CHILD";
/// The child's address-space limit (bytes).
const LIMIT_AS: u64 = 1 << 30;

fn corpus() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz/corpus")
}

#[test]
fn corpus_replays_without_panic_under_a_memory_limit() {
    if std::env::var_os(CHILD).is_some() {
        return;
    }
    let exe = std::env::current_exe().unwrap();
    let out = Command::new(exe)
        .args([
            "--exact",
            "replay_in_child",
            "--nocapture",
            "--test-threads=1",
        ])
        .env(CHILD, "1")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "child failed ({:?})\n{stdout}\n{stderr}",
        out.status
    );
    let line = stdout
        .lines()
        .find(|l| l.starts_with("replayed "))
        .unwrap_or_default();
    let n: usize = line
        .split(' ')
        .nth(1)
        .and_then(|n| n.parse().ok())
        .unwrap_or(0);
    assert!(n >= 2 * TARGETS.len(), "{stdout}");
}

/// The child's work (a no-op unless run by the test above).
#[test]
fn replay_in_child() {
    if std::env::var_os(CHILD).is_none() {
        return;
    }
    let limit = libc::rlimit {
        rlim_cur: LIMIT_AS,
        rlim_max: LIMIT_AS,
    };
    // SAFETY: setrlimit only reads the struct it is given.
    assert_eq!(unsafe { libc::setrlimit(libc::RLIMIT_AS, &limit) }, 0);
    let mut n = 0;
    for (name, run) in TARGETS {
        let dir = corpus().join(name);
        let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
            .map(|e| e.unwrap().path())
            .collect();
        files.sort();
        assert!(!files.is_empty(), "{}: no seeds", dir.display());
        for f in files {
            println!("{name}: {}", f.display());
            run(&std::fs::read(&f).unwrap());
            n += 1;
        }
    }
    println!("replayed {n} files");
}

fn put(target: &str, name: &str, bytes: &[u8]) {
    let dir = corpus().join(target);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(name), bytes).unwrap();
}

fn copy(target: &str, data: &str) {
    let from = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/data")
        .join(data);
    put(target, data, &std::fs::read(from).unwrap());
}

/// Writes the seeds (run with `--ignored` after changing the formats).
#[test]
#[ignore]
fn write_seed_corpus() {
    use hostile_bags::*;
    use octoslam_tools::io::msg_defs;
    let content = scan_chunk_content(2, 8);
    let n = content.len() as u32;
    let index = connection(0, "/scan", msg_defs::LASER_SCAN);
    put("bag", "none.bag", &bag(&chunk("none", n, &content), &index));
    put(
        "bag",
        "bz2.bag",
        &bag(&chunk("bz2", n, &bz2(&content)), &index),
    );
    put(
        "bag",
        "lz4.bag",
        &bag(&chunk("lz4", n, &lz4(&content)), &index),
    );
    for (kind, name, data) in [
        (0u8, "none", content.clone()),
        (1, "bz2", bz2(&content)),
        (2, "lz4", lz4(&content)),
    ] {
        let mut seed = vec![kind];
        seed.extend(n.to_le_bytes());
        seed.extend(data);
        put("bag_chunk", &format!("{name}.bin"), &seed);
    }
    seed_messages();
    let clf = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/mit-csail-head12.clf"),
    )
    .unwrap();
    let head: String = clf
        .lines()
        .filter(|l| !l.starts_with('#'))
        .take(3)
        .map(|l| format!("{l}\n"))
        .collect();
    put("carmen", "head3.clf", head.as_bytes());
    put("carmen", "odom.clf", b"ODOM 1.0 2.0 0.5 0 0 0 10.0 host 10.0\nFLASER 3 1.0 2.0 3.0 1.0 2.0 0.5 0.1 0.2 0.3 11.0 host 11.0\n");
    put("tum", "three.tum", b"# t x y z qx qy qz qw\n1.0 0 0 0 0 0 0 1\n1.1 0.1 0 0 0 0 0.0499792 0.99875\n1.2\t0.2 0.01 0 0 0 0.0998 0.995\n");
    put(
        "tum",
        "equal.tum",
        b"5 0 0 0 0 0 0 1\n5 0 0 0 0 0 0 1\n5 1 0 0 0 0 0 1\n",
    );
    let cfg = octoslam::config::SlamConfig::default()
        .to_toml_string()
        .unwrap();
    put("config", "default.toml", cfg.as_bytes());
    let planar = octoslam::config::SlamConfig::for_planar_logs()
        .to_toml_string()
        .unwrap();
    put("config", "planar.toml", planar.as_bytes());
    copy("bt", "tiny.bt");
    copy("bt", "prune_earlybreak_writeBinary.bt");
    copy("ot", "tiny.ot");
    copy("ot", "prune_earlybreak_after.ot");
    copy("graph", "log2graph_example.graph");
    let graph = std::fs::read(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/log2graph_random.graph"),
    )
    .unwrap();
    put("graph", "log2graph_random.graph", &graph);
    seed_sdf();
    seed_abi();
}

/// Replaces the trailer with the CRC-32 of the (edited) body.
fn reseal(mut bytes: Vec<u8>) -> Vec<u8> {
    let n = bytes.len() - 4;
    let mut crc = flate2::Crc::new();
    crc.update(&bytes[..n]);
    bytes[n..].copy_from_slice(&crc.sum().to_le_bytes());
    bytes
}

/// A one-level 2D and 3D map of a few beams onto a wall, and each with a header that
/// announces far more than the file holds (a 2^20 × 2^20 grid, 2^40 blocks).
fn seed_sdf() {
    use octoslam::math::Vec3;
    use octoslam::sdf::{encode_sdf, SdfConfig, SdfMap2, SdfMap3, HEADER_BYTES};
    let config = SdfConfig {
        levels: 1,
        resolution: 0.1,
        grid_size: 8,
        ..SdfConfig::default()
    };
    let origin = Vec3::new(0.0, 0.03, 0.55);
    let wall: Vec<Vec3> = (-2..=2)
        .map(|k| Vec3::new(0.3, 0.03 + 0.1 * k as f64, 0.55))
        .collect();
    let mut two = SdfMap2::new(&config).unwrap();
    two.fuse_scan(&origin, &wall).unwrap();
    let mut three = SdfMap3::new(&config).unwrap();
    three.fuse_scan(&origin, &wall).unwrap();
    let (two, three) = (encode_sdf(&two), encode_sdf(&three));
    let mut huge_grid = two.clone();
    let side = (1u64 << 20).to_le_bytes();
    huge_grid[HEADER_BYTES + 16..HEADER_BYTES + 24].copy_from_slice(&side);
    huge_grid[HEADER_BYTES + 24..HEADER_BYTES + 32].copy_from_slice(&side);
    let mut many_blocks = three.clone();
    many_blocks[HEADER_BYTES..HEADER_BYTES + 8].copy_from_slice(&(1u64 << 40).to_le_bytes());
    put("sdf", "wall_2d.sdf", &two);
    put("sdf", "wall_3d.sdf", &three);
    put("sdf", "huge_grid_2d.sdf", &reseal(huge_grid));
    put("sdf", "many_blocks_3d.sdf", &reseal(many_blocks));
}

fn seed_messages() {
    use octoslam_tools::io::ros_msg::*;
    use octoslam_tools::io::RosTime;
    let header = Header {
        seq: 1,
        stamp: RosTime { sec: 5, nsec: 7 },
        frame_id: "laser".into(),
    };
    let scan = LaserScanMsg {
        header: header.clone(),
        angle_increment: 0.01,
        range_max: 10.0,
        ranges: vec![1.0, 2.0, f32::INFINITY],
        intensities: vec![3.0, 4.0, 5.0],
        ..Default::default()
    };
    let mut imu = ImuMsg {
        header: header.clone(),
        ..Default::default()
    };
    imu.orientation = [0.0, 0.0, 0.0, 1.0];
    let range = RangeMsg {
        header: header.clone(),
        max_range: 5.0,
        range: 1.5,
        ..Default::default()
    };
    let mut odom = OdometryMsg {
        header: header.clone(),
        ..Default::default()
    };
    odom.pose.orientation = [0.0, 0.0, 0.0, 1.0];
    let mut pose = PoseStampedMsg {
        header: header.clone(),
        ..Default::default()
    };
    pose.pose.orientation = [0.0, 0.0, 0.0, 1.0];
    let mut t = TransformStampedMsg {
        header,
        child_frame_id: "base_link".into(),
        ..Default::default()
    };
    t.transform.orientation = [0.0, 0.0, 0.0, 1.0];
    let tf = TfMessageMsg {
        transforms: vec![t],
    };
    let seeds = [
        ("scan", scan.encode().unwrap()),
        ("imu", imu.encode().unwrap()),
        ("range", range.encode().unwrap()),
        ("odom", odom.encode().unwrap()),
        ("pose", pose.encode().unwrap()),
        ("tf", tf.encode().unwrap()),
    ];
    for (kind, (name, bytes)) in seeds.into_iter().enumerate() {
        let mut seed = vec![kind as u8];
        seed.extend(bytes);
        put("ros_msg", &format!("{name}.bin"), &seed);
    }
}

/// A program of the `abi` target (`tools/src/fuzzing/abi.rs`): operation bytes and values.
#[derive(Default)]
struct AbiProgram(Vec<u8>);

impl AbiProgram {
    /// Operation codes, in the order of the target's `OPS`.
    const SLAM_DEFAULT: u8 = 0;
    const SLAM_TOML: u8 = 1;
    const PROCESS: u8 = 2;
    const MAP_ROUND_TRIP: u8 = 5;
    const TREE_NEW: u8 = 7;
    const TREE_READ_BYTES: u8 = 8;
    const TREE_INSERT: u8 = 9;
    const TREE_QUERY: u8 = 10;
    const TREE_WRITE: u8 = 11;
    const MAP_COPY: u8 = 12;
    const READERS: u8 = 13;
    const SYNC: u8 = 14;

    fn op(&mut self, op: u8) -> &mut Self {
        self.0.push(op);
        self
    }
    fn byte(&mut self, b: u8) -> &mut Self {
        self.0.push(b);
        self
    }
    fn u16(&mut self, v: u16) -> &mut Self {
        self.0.extend(v.to_le_bytes());
        self
    }
    /// A value in centimetre steps (the reader's plausible mode).
    fn value(&mut self, v: f64) -> &mut Self {
        self.0.push(1);
        self.0.extend(((v * 100.0).round() as i16).to_le_bytes());
        self
    }
    /// Any f64 bit pattern (the reader's raw mode).
    fn raw(&mut self, v: f64) -> &mut Self {
        self.0.push(0);
        self.0.extend(v.to_le_bytes());
        self
    }
    /// A 200-beam scan at 2 m (constant ranges), level and 1.2 m up, at `stamp`.
    fn scan(&mut self, stamp: f64) -> &mut Self {
        self.op(Self::PROCESS).u16(200).byte(0x11).value(2.0);
        self.value(stamp)
            .value(-1.0)
            .value(0.01)
            .value(0.1)
            .value(10.0);
        self.byte(0).value(0.0).value(0.0).value(0.0).value(0.0);
        self.value(stamp).value(0.0).value(0.0);
        self.value(stamp).value(1.2).byte(0)
    }
}

/// Programs of the C ABI target: a pipeline mapping scans, written, read back and queried; a
/// pipeline from TOML; a tree filled with points (one far); the sensor synchroniser; a huge
/// stamp and a NaN scan.
fn seed_abi() {
    let mut slam = AbiProgram::default();
    slam.op(AbiProgram::SLAM_DEFAULT);
    for k in 1..=5 {
        slam.scan(0.1 * k as f64);
    }
    slam.op(AbiProgram::MAP_ROUND_TRIP)
        .byte(1)
        .u16(u16::MAX)
        .byte(2);
    slam.op(AbiProgram::MAP_COPY);
    slam.op(AbiProgram::READERS).byte(1);
    slam.op(AbiProgram::TREE_QUERY);
    slam.value(0.5)
        .value(0.0)
        .value(1.2)
        .value(1.0)
        .value(0.0)
        .value(0.0);
    slam.value(5.0).byte(0).value(2.0).value(0.0).value(1.2);
    slam.op(AbiProgram::TREE_WRITE).byte(1).u16(100).byte(0);
    put("abi", "slam_maps_and_writes.bin", &slam.0);

    let mut toml = AbiProgram::default();
    let text = b"mode = \"2d\"\nresolution = 0.1\n";
    toml.op(AbiProgram::SLAM_TOML).byte(text.len() as u8);
    toml.0.extend(text);
    toml.scan(0.1).scan(0.2);
    put("abi", "slam_from_toml_2d.bin", &toml.0);

    let mut tree = AbiProgram::default();
    tree.op(AbiProgram::TREE_NEW).value(0.05);
    tree.op(AbiProgram::TREE_INSERT).byte(3);
    for p in [[1.0, 0.0, 0.5], [0.0, 2.0, 0.5], [300.0, 0.0, 0.0]] {
        p.iter().for_each(|&c| {
            tree.value(c);
        });
    }
    tree.value(0.0)
        .value(0.0)
        .value(0.5)
        .value(-1.0)
        .byte(0)
        .byte(1);
    tree.value(0.2).value(0.2).value(0.2).byte(1);
    tree.op(AbiProgram::TREE_WRITE).byte(1).u16(4096).byte(0);
    let tiny =
        std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/tiny.bt")).unwrap();
    tree.op(AbiProgram::TREE_READ_BYTES).u16(tiny.len() as u16);
    tree.0.extend(&tiny);
    tree.byte(1);
    put("abi", "tree_insert_and_read.bin", &tree.0);

    let mut sync = AbiProgram::default();
    sync.op(AbiProgram::SYNC);
    sync.value(0.05)
        .value(0.5)
        .value(0.1)
        .value(1.0)
        .u16(256)
        .u16(0);
    for t in [0.1, 0.2] {
        sync.value(t).value(0.01).value(-0.02).value(0.0).value(0.1);
        sync.value(t).value(1.2).byte(0);
        sync.value(t).value(0.0).value(0.0).value(0.0);
        sync.value(0.0).value(0.0).value(0.0).value(1.0);
        sync.value(t);
        sync.op(AbiProgram::SYNC);
    }
    put("abi", "sensor_sync.bin", &sync.0);

    let mut hostile = AbiProgram::default();
    hostile.op(AbiProgram::SLAM_DEFAULT);
    hostile
        .op(AbiProgram::PROCESS)
        .u16(1081)
        .byte(0x31)
        .raw(f64::NAN);
    hostile
        .raw(1e308)
        .value(-1.0)
        .raw(f64::MIN_POSITIVE)
        .value(0.1)
        .raw(f64::INFINITY);
    hostile.byte(1).raw(1e308).value(0.0).value(0.0).value(0.0);
    hostile.raw(1e308).raw(f64::NAN).value(0.0);
    hostile.raw(1e308).raw(3e38).byte(0);
    hostile.scan(0.1);
    put("abi", "hostile_values.bin", &hostile.0);
}
