//! `octoslam run`'s output paths, checked before anything is read: the trajectory, the map
//! (`.bt` or `.ot`) and the diagnostics must lie in writable directories and be none of the
//! inputs (bags, CARMEN log, configuration) nor each other.

use octoslam::Result;
use octoslam_tools::io::Outputs;

use super::Args;

/// Checks every output of `a` against its inputs.
///
/// # Errors
/// As [`Outputs::add`].
pub fn check(a: &Args) -> Result<()> {
    let mut inputs = a.bag.clone();
    inputs.extend(a.carmen.iter().cloned());
    inputs.extend(a.config.iter().cloned());
    let mut outputs = Outputs::new(&inputs);
    if let Some(p) = &a.trajectory {
        outputs.add(p, &[])?;
    }
    if let Some(p) = &a.map {
        outputs.add(p, &["bt", "ot"])?;
    }
    if let Some(p) = &a.diagnostics {
        outputs.add(p, &[])?;
    }
    Ok(())
}
