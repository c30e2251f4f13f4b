//! Trial statistics as table rows, and plain-text tables for the terminal.
//!
//! Entry points: [`trial_row`], [`TRIAL_COLUMNS`], [`text_table`].

use crate::eval::TrialSummary;

/// Column headers of the statistics [`trial_row`] appends (values in m).
pub const TRIAL_COLUMNS: [&str; 4] = ["mean RMSE (m)", "95 % CI (m)", "std (m)", "trial RMSEs (m)"];

/// `labels` followed by mean, 95 % CI, std and the trial values of `s`, 4 decimals.
pub fn trial_row(labels: &[&str], s: &TrialSummary) -> Vec<String> {
    let ci = s
        .ci95()
        .map_or("–".to_string(), |(lo, hi)| format!("[{lo:.4}, {hi:.4}]"));
    let trials: Vec<String> = s.values.iter().map(|v| format!("{v:.4}")).collect();
    let mut row: Vec<String> = labels.iter().map(|l| l.to_string()).collect();
    row.extend([
        format!("{:.4}", s.mean),
        ci,
        format!("{:.4}", s.std),
        trials.join(" "),
    ]);
    row
}

/// A table with columns padded to a common width, a rule under the header.
pub fn text_table<S: AsRef<str>>(header: &[S], rows: &[Vec<String>]) -> String {
    let n = header
        .len()
        .max(rows.iter().map(Vec::len).max().unwrap_or(0));
    let mut widths = vec![0usize; n];
    let head: Vec<&str> = header.iter().map(AsRef::as_ref).collect();
    for row in std::iter::once(&head.iter().map(|s| s.to_string()).collect::<Vec<_>>()).chain(rows)
    {
        for (w, c) in widths.iter_mut().zip(row) {
            *w = (*w).max(c.chars().count());
        }
    }
    let line = |cells: &[String]| {
        let padded: Vec<String> = (0..n)
            .map(|i| {
                let c = cells.get(i).map_or("", String::as_str);
                format!("{c}{}", " ".repeat(widths[i] - c.chars().count()))
            })
            .collect();
        padded.join("  ").trim_end().to_string() + "\n"
    };
    let head_cells: Vec<String> = head.iter().map(|s| s.to_string()).collect();
    let mut out = line(&head_cells);
    out.push_str(
        &(widths
            .iter()
            .map(|w| "-".repeat(*w))
            .collect::<Vec<_>>()
            .join("  ")
            + "\n"),
    );
    for row in rows {
        out.push_str(&line(row));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_and_text() {
        let s = TrialSummary::new(&[0.01, 0.03]).unwrap();
        let row = trial_row(&["corridor", "3D"], &s);
        assert_eq!(row[..3], ["corridor", "3D", "0.0200"]);
        assert!(
            row[3].starts_with("[-0.") && row[5] == "0.0100 0.0300",
            "{row:?}"
        );
        let one = trial_row(&[], &TrialSummary::new(&[0.5]).unwrap());
        assert_eq!(one[1], "–");
        let t = text_table(
            &["a", "long header"],
            &[vec!["wide cell".into(), "x".into()]],
        );
        assert_eq!(
            t,
            "a          long header\n---------  -----------\nwide cell  x\n"
        );
    }
}
