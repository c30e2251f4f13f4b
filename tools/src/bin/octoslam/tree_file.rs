//! Reading and writing tree files by extension, shared by the subcommands.

use std::path::Path;

use octoslam::octree::OcTree;
use octoslam::{Error, Result};

/// True when the path ends in `.bt` (OctoMap's tools test the last three characters).
pub fn is_bt(path: &Path) -> bool {
    path.to_string_lossy().ends_with(".bt")
}

/// Reads a `.bt` (by extension) or `.ot` file.
pub fn read_tree(path: &Path) -> Result<OcTree> {
    let bytes = std::fs::read(path).map_err(|e| {
        Error::Io(std::io::Error::new(
            e.kind(),
            format!("{}: {e}", path.display()),
        ))
    })?;
    if is_bt(path) {
        OcTree::from_bt(&bytes)
    } else {
        OcTree::from_ot(&bytes)
    }
}

/// Writes bytes to a file, naming the file in the error.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    std::fs::write(path, bytes).map_err(|e| {
        Error::Io(std::io::Error::new(
            e.kind(),
            format!("{}: {e}", path.display()),
        ))
    })
}
