//! The `[localization]` section: the search that starts tracking in a loaded prior map.
//!
//! Entry points: [`LocalizationConfig`].

use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// The localization start (docs/design.md §19): on the first scan after a prior map is loaded
/// (`Slam::load_map`) or an initial pose is set (`Slam::set_initial_pose`) while one is
/// loaded, a correlative search over this window around the prediction picks the start of
/// Gauss–Newton. Without a loaded map it never runs, so plain SLAM is unchanged.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LocalizationConfig {
    /// ± translation of the search in x and in y (m). Default 0.6: a start 0.5 m off the
    /// truth plus 0.1 m (half a coarse cell at the default levels) for the motion until the
    /// first scan. 0 (with `search_yaw` 0) = no localization start.
    pub search_radius: f64,
    /// ± rotation of the search (rad). Default 0.40 (23°): an initial yaw 20° off with 3° of
    /// margin.
    pub search_yaw: f64,
    /// Coarse candidates refined level by level (the best ones, not neighbours of each other).
    /// Default 8, twice the matcher's `correlative_candidates` for a wider window; 16 and 32
    /// gave the same result as 8 in the one case compared (office, URG-04LX, start off, at
    /// `score_tie` 0.005).
    pub candidates: usize,
    /// Candidates whose mean occupancy is within this of the best tie, and the one nearest the
    /// given pose wins. Default 0: the given pose is the uncertain one, and a tie rule that
    /// favours it kept a start 0.35 m off in the office world with the URG-04LX at the
    /// matcher's 0.005 (docs/results.md §15).
    pub score_tie: f64,
}

impl Default for LocalizationConfig {
    fn default() -> Self {
        Self {
            search_radius: 0.6,
            search_yaw: 0.40,
            candidates: 8,
            score_tie: 0.0,
        }
    }
}

impl LocalizationConfig {
    /// Whether the search window is not empty.
    pub fn searches(&self) -> bool {
        self.search_radius > 0.0 || self.search_yaw > 0.0
    }

    /// Checks the window.
    ///
    /// # Errors
    /// [`Error::Config`] naming the bad field.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: String| Err(Error::Config(format!("localization: {what}")));
        if !(self.search_radius.is_finite() && (0.0..=10.0).contains(&self.search_radius)) {
            return bad(format!(
                "search_radius = {} must be in [0, 10] m",
                self.search_radius
            ));
        }
        let pi = std::f64::consts::PI;
        if !(self.search_yaw.is_finite() && (0.0..=pi).contains(&self.search_yaw)) {
            return bad(format!(
                "search_yaw = {} must be in [0, π] rad",
                self.search_yaw
            ));
        }
        if !(1..=64).contains(&self.candidates) {
            return bad(format!(
                "candidates = {} must be in 1..=64",
                self.candidates
            ));
        }
        if !(self.score_tie.is_finite() && (0.0..1.0).contains(&self.score_tie)) {
            return bad(format!("score_tie = {} must be in [0, 1)", self.score_tie));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_cover_half_a_metre_and_twenty_degrees() {
        let c = LocalizationConfig::default();
        c.validate().unwrap();
        assert!(c.search_radius >= 0.5 && c.search_yaw >= 20f64.to_radians());
        for bad in [
            LocalizationConfig {
                search_radius: -0.1,
                ..c
            },
            LocalizationConfig {
                search_radius: f64::NAN,
                ..c
            },
            LocalizationConfig {
                search_yaw: 4.0,
                ..c
            },
            LocalizationConfig { candidates: 0, ..c },
            LocalizationConfig {
                score_tie: 1.0,
                ..c
            },
        ] {
            assert!(matches!(bad.validate(), Err(Error::Config(_))), "{bad:?}");
        }
        let off = LocalizationConfig {
            search_radius: 0.0,
            search_yaw: 0.0,
            ..c
        };
        assert!(off.validate().is_ok() && !off.searches());
    }
}
