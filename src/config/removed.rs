//! Keys an earlier configuration could set and this version no longer reads. A TOML file that
//! still sets one is refused with a message naming the key and why it went, instead of the
//! generic "unknown field".
//!
//! Entry points: [`REMOVED_KEYS`], [`check`] (called by [`super::SlamConfig::from_toml_str`]).

use crate::{Error, Result};

/// A key that is no longer read: its section, its name and why it was removed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RemovedKey {
    /// The TOML table (`"map"`, `"matcher"` …).
    pub section: &'static str,
    /// The key within it.
    pub key: &'static str,
    /// Why it was removed, and what the pipeline does instead.
    pub reason: &'static str,
}

/// Every removed key.
pub const REMOVED_KEYS: [RemovedKey; 2] = [
    RemovedKey {
        section: "map",
        key: "free_space_stop_distance",
        reason: "a ray clears free space up to its endpoint, as OctoMap's insertPointCloud \
                 does; stopping it short left the walls mapped from slightly wrong poses in \
                 the map and made tracking worse (docs/experiments.md §4)",
    },
    RemovedKey {
        section: "map",
        key: "free_space_grazing_margin",
        reason: "a ray clears free space up to its endpoint, as OctoMap's insertPointCloud \
                 does; stopping grazing rays short of the wall helped some flights and hurt \
                 others (docs/experiments.md §4)",
    },
];

/// Refuses a parsed configuration that sets a removed key.
///
/// # Errors
/// [`Error::Config`]: "`<section>.<key>` was removed: `<reason>`" for the first one found.
pub fn check(table: &toml::Table) -> Result<()> {
    for removed in &REMOVED_KEYS {
        let section = table.get(removed.section).and_then(toml::Value::as_table);
        if section.is_some_and(|s| s.contains_key(removed.key)) {
            return Err(Error::Config(format!(
                "{}.{} was removed: {}",
                removed.section, removed.key, removed.reason
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::SlamConfig;
    use crate::Error;

    #[test]
    fn a_removed_key_is_refused_by_name() {
        for (text, key) in [
            (
                "[map]\nfree_space_stop_distance = 0.05\n",
                "map.free_space_stop_distance",
            ),
            (
                "[map]\nfree_space_grazing_margin = 0\n",
                "map.free_space_grazing_margin",
            ),
        ] {
            let Err(Error::Config(message)) = SlamConfig::from_toml_str(text) else {
                panic!("{text} was accepted");
            };
            assert!(
                message.starts_with(&format!("{key} was removed: ")),
                "{message}"
            );
            assert!(message.contains("docs/experiments.md"), "{message}");
        }
    }

    #[test]
    fn the_same_name_elsewhere_is_an_ordinary_unknown_key() {
        let Err(Error::Config(message)) =
            SlamConfig::from_toml_str("[matcher]\nfree_space_stop_distance = 0.05\n")
        else {
            panic!("accepted");
        };
        assert!(!message.contains("was removed"), "{message}");
        assert!(SlamConfig::from_toml_str("[map]\ninterpolate_z = false\n").is_ok());
    }
}
