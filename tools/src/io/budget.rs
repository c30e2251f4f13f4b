//! The memory budget of the readers (docs/design.md §17.5): how many bytes a reader may hold for
//! what it reads from its inputs — decompressed bag chunks, decoded messages, records waiting
//! for their connection — so that a corrupt or hostile file ends in an error instead of
//! exhausting the process's memory. The budget bounds what the reader keeps; the allocator's
//! overhead and the caller's own work (the SLAM map) come on top.
//!
//! Entry points: [`MemoryBudget`] (`--max-memory` on the command line), [`parse_bytes`].

use octoslam::{Error, Result};

/// Default budget of one read: 2 GiB (an hour of a 40 Hz, 1081-beam laser holds ≈ 0.6 GiB).
pub const DEFAULT_MAX_MEMORY: u64 = 2 << 30;

/// Largest decompressed chunk accepted whatever the budget (rosbag's chunks hold 768 KiB by
/// default; `rosbag record --chunksize` rarely exceeds a few MiB).
pub const MAX_CHUNK_BYTES: u64 = 256 << 20;

/// The bytes a read may hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MemoryBudget {
    /// Upper bound of the bytes held (decoded data plus the chunk being decompressed).
    pub max_bytes: u64,
}

impl Default for MemoryBudget {
    /// [`DEFAULT_MAX_MEMORY`].
    fn default() -> Self {
        MemoryBudget {
            max_bytes: DEFAULT_MAX_MEMORY,
        }
    }
}

impl MemoryBudget {
    /// A budget of `max_bytes`.
    pub fn new(max_bytes: u64) -> Self {
        MemoryBudget { max_bytes }
    }

    /// The largest decompressed chunk: [`MAX_CHUNK_BYTES`] or the whole budget if smaller.
    pub fn chunk_limit(&self) -> u64 {
        MAX_CHUNK_BYTES.min(self.max_bytes)
    }
}

/// What a read holds against its budget.
#[derive(Debug)]
pub(crate) struct Ledger {
    budget: MemoryBudget,
    used: u64,
}

impl Ledger {
    pub(crate) fn new(budget: MemoryBudget) -> Self {
        Ledger { budget, used: 0 }
    }

    /// Bytes still free.
    pub(crate) fn free(&self) -> u64 {
        self.budget.max_bytes.saturating_sub(self.used)
    }

    /// The largest decompressed chunk ([`MemoryBudget::chunk_limit`]).
    pub(crate) fn chunk_limit(&self) -> u64 {
        self.budget.chunk_limit()
    }

    /// Gives back `bytes` booked before.
    pub(crate) fn release(&mut self, bytes: u64) {
        self.used = self.used.saturating_sub(bytes);
    }

    /// Books `bytes`; [`Error::Rejected`] when they do not fit, naming `what`.
    pub(crate) fn charge(&mut self, bytes: u64, what: &dyn Fn() -> String) -> Result<()> {
        if bytes > self.free() {
            return Err(over_budget(&what(), self.budget.max_bytes));
        }
        self.used += bytes;
        Ok(())
    }
}

/// "…: the data read so far exceeds the memory budget of N bytes (--max-memory)".
pub(crate) fn over_budget(what: &str, max_bytes: u64) -> Error {
    Error::Rejected(format!(
        "{what}: over the memory budget of {max_bytes} bytes (raise it with --max-memory)"
    ))
}

/// [`Error::Rejected`]: the allocator refused `bytes` for `what`.
pub(crate) fn alloc_failed(what: &str, bytes: u64) -> Error {
    Error::Rejected(format!("{what}: cannot allocate {bytes} bytes"))
}

/// Parses a byte count: digits with an optional binary suffix `K`, `M`, `G` or `T` (`KiB`, `MB`
/// … are read the same), e.g. `256M` = 256 × 2²⁰.
///
/// # Errors
/// A message for anything else, zero, or a count beyond 2⁶⁴ − 1.
pub fn parse_bytes(text: &str) -> std::result::Result<u64, String> {
    let t = text.trim();
    let digits = t.find(|c: char| !c.is_ascii_digit()).unwrap_or(t.len());
    let (num, unit) = t.split_at(digits);
    let shift = match unit.trim().to_ascii_uppercase().as_str() {
        "" | "B" => 0,
        "K" | "KB" | "KIB" => 10,
        "M" | "MB" | "MIB" => 20,
        "G" | "GB" | "GIB" => 30,
        "T" | "TB" | "TIB" => 40,
        _ => return Err(format!("{text:?} is not a byte count (e.g. 512M, 2G)")),
    };
    let n: u64 = num
        .parse()
        .map_err(|_| format!("{text:?} is not a byte count (e.g. 512M, 2G)"))?;
    let bytes = n
        .checked_mul(1u64 << shift)
        .ok_or_else(|| format!("{text:?} is too large"))?;
    if bytes == 0 {
        return Err("the memory budget must be at least 1 byte".into());
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn byte_counts() {
        assert_eq!(parse_bytes("256M"), Ok(256 << 20));
        assert_eq!(parse_bytes("2GiB"), Ok(2 << 30));
        assert_eq!(parse_bytes("1000"), Ok(1000));
        assert_eq!(parse_bytes("4k"), Ok(4096));
        for bad in ["", "0", "x", "1.5G", "-1", "99999999999T"] {
            assert!(parse_bytes(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn ledger_refuses_past_the_budget() {
        let mut l = Ledger::new(MemoryBudget::new(100));
        l.charge(60, &|| "a".into()).unwrap();
        let e = l.charge(41, &|| "b".into()).unwrap_err();
        assert!(
            e.to_string().contains("b: over the memory budget of 100"),
            "{e}"
        );
        assert_eq!(l.free(), 40);
        assert_eq!(MemoryBudget::new(1 << 40).chunk_limit(), MAX_CHUNK_BYTES);
    }
}
