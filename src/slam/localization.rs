//! The localization start (docs/design.md §19): after a prior map is loaded, or an initial
//! pose is set while one is loaded, the next registered scan starts Gauss–Newton from a
//! correlative search over `[localization]`'s window instead of the prediction alone.
//!
//! Entry point: the crate-internal `LocalizationStart`.

use crate::config::LocalizationConfig;
use crate::matching::{CorrelativeStart, MatcherConfig};

/// Whether a prior map is loaded and whether the next scan searches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct LocalizationStart {
    /// A map was loaded into the registration target (mode "3d", occupancy).
    prior_map: bool,
    /// The next registered scan runs the search.
    pending: bool,
}

impl LocalizationStart {
    /// A prior map was loaded: the next scan searches.
    pub(crate) fn map_loaded(&mut self) {
        self.prior_map = true;
        self.pending = true;
    }

    /// The pose was set: the next scan searches if a prior map is loaded.
    pub(crate) fn pose_set(&mut self) {
        self.pending = self.prior_map;
    }

    /// The maps were emptied: no prior map any more.
    pub(crate) fn cleared(&mut self) {
        *self = Self::default();
    }

    /// A scan was registered: the search, if it was pending, is done.
    pub(crate) fn registered(&mut self) {
        self.pending = false;
    }

    /// Whether a prior map is loaded.
    pub(crate) fn has_prior_map(&self) -> bool {
        self.prior_map
    }

    /// Whether the next registered scan runs the search.
    pub(crate) fn is_pending(&self) -> bool {
        self.pending
    }

    /// `matcher` for the next scan: unchanged unless the search is pending and the window is
    /// not empty; then the correlative start runs before Gauss–Newton
    /// ([`CorrelativeStart::Always`]) over the localization window (eq. (54)).
    pub(crate) fn matcher(
        &self,
        matcher: MatcherConfig,
        window: &LocalizationConfig,
    ) -> MatcherConfig {
        if !(self.pending && window.searches()) {
            return matcher;
        }
        MatcherConfig {
            correlative_start: CorrelativeStart::Always,
            correlative_window_translation: window.search_radius,
            correlative_window_rotation: window.search_yaw,
            correlative_candidates: window.candidates,
            correlative_score_tie: window.score_tie,
            ..matcher
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_loaded_map_arms_the_search() {
        let window = LocalizationConfig::default();
        let mut start = LocalizationStart::default();
        start.pose_set();
        assert!(!start.is_pending(), "no prior map: plain SLAM");
        let plain = MatcherConfig::default();
        assert_eq!(start.matcher(plain.clone(), &window), plain);
        start.map_loaded();
        let searching = start.matcher(plain.clone(), &window);
        assert_eq!(searching.correlative_start, CorrelativeStart::Always);
        assert_eq!(searching.correlative_window_translation, 0.6);
        start.registered();
        assert_eq!(start.matcher(plain.clone(), &window), plain);
        start.pose_set();
        assert!(start.is_pending() && start.has_prior_map());
        start.cleared();
        assert!(!start.is_pending() && !start.has_prior_map());
    }
}
