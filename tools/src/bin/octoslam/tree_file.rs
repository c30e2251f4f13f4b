//! Reading and writing tree files by extension, shared by the subcommands: errors name the
//! file, writes are atomic.

use std::io::Write as _;
use std::path::Path;

use octoslam::octree::OcTree;
use octoslam::{Error, Result};
use octoslam_tools::io::write_atomic;

/// Prefixes the file's name to the message of an error about its content or its reading.
pub fn named(path: &Path) -> impl Fn(Error) -> Error + '_ {
    move |e| {
        let p = path.display();
        match e {
            Error::Format(m) => Error::Format(format!("{p}: {m}")),
            Error::InvalidArgument(m) => Error::InvalidArgument(format!("{p}: {m}")),
            Error::UnsupportedTreeType(m) => Error::UnsupportedTreeType(format!("{p}: {m}")),
            Error::Io(io) if !io.to_string().contains(&p.to_string()) => {
                Error::Io(std::io::Error::new(io.kind(), format!("{p}: {io}")))
            }
            other => other,
        }
    }
}

/// The bytes of a file, the file named in the error.
pub fn read_bytes(path: &Path) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|e| named(path)(e.into()))
}

/// True when the path ends in `.bt` (OctoMap's tools test the last three characters).
pub fn is_bt(path: &Path) -> bool {
    path.to_string_lossy().ends_with(".bt")
}

/// Reads a `.bt` (by extension) or `.ot` file.
pub fn read_tree(path: &Path) -> Result<OcTree> {
    let bytes = read_bytes(path)?;
    let tree = if is_bt(path) {
        OcTree::from_bt(&bytes)
    } else {
        OcTree::from_ot(&bytes)
    };
    tree.map_err(named(path))
}

/// Writes bytes to a file atomically, naming the file in the error.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    write_atomic(path, |w| Ok(w.write_all(bytes)?)).map_err(named(path))
}
