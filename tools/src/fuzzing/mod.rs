//! The entry points of the fuzz targets (`fuzz/`, run by `scripts/fuzz`) and of the corpus
//! replay test (`tools/tests/fuzz_corpus.rs`): each takes arbitrary bytes, runs one reader of
//! hostile input under a fixed memory budget and discards the result. None may panic, abort or
//! exceed the budget, whatever the bytes (docs/design.md §17.5).
//!
//! Entry points: [`TARGETS`] (name → function), one function per target.

mod abi;

pub use abi::abi;

use crate::io::ros_msg::{
    ImuMsg, LaserScanMsg, OdometryMsg, PoseStampedMsg, RangeMsg, RosMessage, TfMessageMsg,
};
use crate::io::{read_carmen, read_sensor_log_bytes, read_tum, BagTopics};
use crate::io::{CarmenOptions, MemoryBudget};
use octoslam::config::SlamConfig;
use octoslam::octree::io::ScanGraph;
use octoslam::octree::OcTree;

/// Budget of the bag readers under fuzzing (bytes).
pub const FUZZ_BUDGET: u64 = 64 << 20;

/// One fuzz entry point: it takes the fuzzer's bytes and must not panic.
pub type Target = fn(&[u8]);

/// Every target: its name (a `fuzz/fuzz_targets/NAME.rs` and a `fuzz/corpus/NAME/` folder) and
/// its function.
pub const TARGETS: [(&str, Target); 11] = [
    ("bag", bag),
    ("bag_chunk", bag_chunk),
    ("ros_msg", ros_msg),
    ("carmen", carmen),
    ("tum", tum),
    ("config", config),
    ("bt", bt),
    ("ot", ot),
    ("graph", graph),
    ("sdf", sdf),
    ("abi", abi),
];

/// A whole bag → [`crate::io::read_sensor_log_bytes`] with the default topics.
pub fn bag(data: &[u8]) {
    let _ = read_sensor_log_bytes(data, &BagTopics::default(), MemoryBudget::new(FUZZ_BUDGET));
}

/// One chunk record: byte 0 picks the compression (none, bz2, lz4), bytes 1–4 the announced
/// size (little-endian), the rest is the chunk's data; read inside a bag whose index holds a
/// `/scan` LaserScan connection.
pub fn bag_chunk(data: &[u8]) {
    let Some((&kind, rest)) = data.split_first() else {
        return;
    };
    let Some((size, chunk)) = rest.split_first_chunk::<4>() else {
        return;
    };
    let compression = ["none", "bz2", "lz4"][kind as usize % 3];
    let size = u32::from_le_bytes(*size);
    let Ok(bag) = crate::io::single_chunk_bag(compression, size, chunk) else {
        return;
    };
    let _ = read_sensor_log_bytes(&bag, &BagTopics::default(), MemoryBudget::new(FUZZ_BUDGET));
}

/// One ROS message: byte 0 picks the type, the rest is decoded and converted.
pub fn ros_msg(data: &[u8]) {
    let Some((&kind, msg)) = data.split_first() else {
        return;
    };
    match kind % 6 {
        0 => {
            let _ = LaserScanMsg::decode(msg).map(|m| m.to_scan());
        }
        1 => {
            let _ = ImuMsg::decode(msg).map(|m| m.to_attitude());
        }
        2 => {
            let _ = RangeMsg::decode(msg).map(|m| m.to_altitude());
        }
        3 => {
            let _ = OdometryMsg::decode(msg).map(|m| m.to_stamped_pose());
        }
        4 => {
            let _ = PoseStampedMsg::decode(msg).map(|m| m.to_stamped_pose());
        }
        _ => {
            if let Ok(m) = TfMessageMsg::decode(msg) {
                m.transforms
                    .iter()
                    .for_each(|t| drop(t.parent_from_child()));
            }
        }
    }
}

/// A CARMEN log (plain or gzip).
pub fn carmen(data: &[u8]) {
    let _ = read_carmen(data, &CarmenOptions::default());
}

/// A TUM trajectory.
pub fn tum(data: &[u8]) {
    let _ = read_tum(data);
}

/// A TOML configuration, parsed and validated.
pub fn config(data: &[u8]) {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = SlamConfig::from_toml_str(text).map(|c| c.validate());
    }
}

/// A `.bt` tree.
pub fn bt(data: &[u8]) {
    let _ = OcTree::from_bt(data).map(|t| t.size());
}

/// A `.ot` tree.
pub fn ot(data: &[u8]) {
    let _ = OcTree::from_ot(data).map(|t| t.size());
}

/// A `.graph` ScanGraph.
pub fn graph(data: &[u8]) {
    let _ = ScanGraph::from_bytes(data).map(|g| g.nodes.len());
}

/// A signed-distance map file (docs/design.md §18.6), decoded; a map it accepts is encoded again
/// and its zero crossing exported as an octree (§18.8).
pub fn sdf(data: &[u8]) {
    use octoslam::sdf::{decode_sdf, encode_sdf, grid_surface_to_octree, surface_to_octree};
    match decode_sdf(data) {
        Ok(octoslam::sdf::AnySdfMap::TwoD(map)) => {
            drop(encode_sdf(&map));
            let _ = grid_surface_to_octree(&map, 0.0).map(|t| t.size());
        }
        Ok(octoslam::sdf::AnySdfMap::ThreeD(map)) => {
            drop(encode_sdf(&map));
            let _ = surface_to_octree(&map).map(|t| t.size());
        }
        Err(_) => {}
    }
}
