//! `octoslam run --diagnostics OUT.csv`: one line per registered scan, for finding the scans
//! where a match went wrong (a jump in the pose, a collapsed eigenvalue, few endpoints used).

use std::io::Write;
use std::path::Path;

use octoslam::slam::Estimate;
use octoslam::Result;
use octoslam_tools::io::write_atomic;

const HEADER: &str = "stamp,x,y,yaw,var_x,var_y,var_yaw,eig_min,eig_mid,eig_max,\
points_matched,points_used,steps_per_level,final_residual,mapped,filter_ms,matching_ms,mapping_ms,\
occupied_fraction,searched,rejected";

/// Writes `estimates` as CSV (SI units; `steps_per_level` finest level first, `;`-separated),
/// atomically.
pub fn write(path: &Path, estimates: &[Estimate]) -> Result<()> {
    write_atomic(path, |out| {
        writeln!(out, "{HEADER}")?;
        for e in estimates {
            writeln!(out, "{}", line(e))?;
        }
        Ok(())
    })
}

fn line(e: &Estimate) -> String {
    let d = &e.diagnostics;
    let steps: Vec<String> = d
        .iterations_per_level
        .iter()
        .map(|n| n.to_string())
        .collect();
    let ms = |t: std::time::Duration| t.as_secs_f64() * 1e3;
    format!(
        "{:.9},{:.6},{:.6},{:.6},{:.3e},{:.3e},{:.3e},{:.4e},{:.4e},{:.4e},{},{},{},{:.5},{},{:.3},{:.3},{:.3},{:.4},{},{}",
        e.stamp,
        e.pose.x,
        e.pose.y,
        e.pose.yaw,
        e.covariance[(0, 0)],
        e.covariance[(1, 1)],
        e.covariance[(2, 2)],
        d.eigenvalues.x,
        d.eigenvalues.y,
        d.eigenvalues.z,
        d.points_matched,
        d.points_used,
        steps.join(";"),
        d.final_residual,
        u8::from(d.mapped),
        ms(d.times.filter),
        ms(d.times.matching),
        ms(d.times.mapping),
        d.occupied_fraction,
        u8::from(d.started_from_search),
        u8::from(d.rejected),
    )
}
