//! The octree's memory budget (docs/design.md §17.6, eqs. (52)–(53)): insertion that could
//! take the tree or the scan's key sets past [`OcTree::max_memory_bytes`] is refused with
//! [`Error::OverBudget`] before anything changes, so a cloud with kilometre-far endpoints or a
//! map grown past its limit ends in an error instead of minutes of tracing or an allocation
//! abort. Within the budget the checked calls give exactly the unchecked calls' tree.
//!
//! Two bounds, both upper bounds of the real use:
//! - *tracing*: a ray from key `o` to key `e` visits at most `|e − o|₁ + 1` cells; the scan's
//!   key sets hold at most [`TRACE_BYTES_PER_CELL`] bytes per visited cell plus the bitmap
//!   over its key box (`keyset.rs`), once per tracing thread;
//! - *growth*: the keys of one batch, in Morton order, touch `16 + Σ (16 − common levels with
//!   the previous key)` nodes below the root; each may need a new block of eight children
//!   ([`BLOCK_BYTES`]), on top of [`OcTree::heap_bytes`].
//!
//! Entry points: [`OcTree::set_max_memory_bytes`], [`OcTree::max_memory_bytes`],
//! [`OcTree::try_insert_point_cloud`], [`OcTree::try_insert_point_cloud_parallel`],
//! [`OcTree::try_prepare_insert`] / [`OcTree::try_prepare_update`] and
//! [`OcTree::apply_prepared`] (check first, change later), [`OcTree::try_compute_update`],
//! [`OcTree::try_apply_update`],
//! [`OcTree::try_insert_point_cloud_rays`], [`DEFAULT_MAX_MEMORY_BYTES`].

use super::compute_update::{Collected, KeyUpdate};
use super::keyset::MAX_WORDS;
use super::options::{cut_at_range, InsertOptions};
use super::point_cloud::InsertStats;
use crate::octree::octomath::{Point3f, Vector3};
use crate::octree::tree::OcTree;
use crate::octree::update::BatchItem;
use crate::{Error, Result};

/// Default budget of a tree: 8 GiB (the whole process of an hour's 40 Hz flight through a
/// warehouse peaks at ≈ 70 MB, docs/results.md §13).
pub const DEFAULT_MAX_MEMORY_BYTES: u64 = 8 << 30;

/// Bytes of one block of eight children (an inner block; a leaf block is smaller).
pub const BLOCK_BYTES: u64 = 64;

/// Key-set bytes per visited cell: hash-set entry or Morton code, and the batch item.
pub const TRACE_BYTES_PER_CELL: u64 = 48;

/// Bytes of a brick's bitmap words (`[occupied, free]`).
const WORD_BYTES: u64 = 16;

/// A scan's key sets, checked against the budget ([`OcTree::try_prepare_insert`]): the
/// Morton-ordered batch itself, read out of the sets once for the check and the update.
pub struct PreparedInsert {
    items: Vec<BatchItem>,
    stats: InsertStats,
}

impl PreparedInsert {
    /// Re-weights the batch: every occupied key adds `hit` and every free key `miss` instead of
    /// the log-odds the tree had when the batch was prepared — the same update as setting
    /// `prob_hit` / `prob_miss` to those log-odds' probabilities before preparing it (a
    /// per-scan sensor model, docs/design.md §4.6). `hit` must be > 0 and `miss` < 0, as the
    /// tree's own are.
    pub fn set_log_odds(&mut self, hit: f32, miss: f32) {
        for item in &mut self.items {
            item.delta = if item.delta > 0.0 { hit } else { miss };
        }
    }
}

impl std::fmt::Debug for PreparedInsert {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PreparedInsert")
            .field("stats", &self.stats)
            .finish_non_exhaustive()
    }
}

fn over(what: String, max: u64) -> Error {
    Error::OverBudget(format!(
        "{what}, the octree's budget is {max} bytes ([map] max_memory_bytes)"
    ))
}

impl OcTree {
    /// The most bytes insertion may let the tree and a scan's key sets take
    /// ([`DEFAULT_MAX_MEMORY_BYTES`] unless set).
    pub fn max_memory_bytes(&self) -> u64 {
        self.max_memory_bytes
    }

    /// Sets the budget of [`OcTree::max_memory_bytes`] (the tree already held is kept).
    pub fn set_max_memory_bytes(&mut self, bytes: u64) {
        self.max_memory_bytes = bytes;
    }

    /// Refuses a scan whose key sets could exceed the budget (module docs, *tracing*).
    fn check_trace(&self, points: &[Point3f], origin: Point3f, opts: &InsertOptions) -> Result<()> {
        let Ok(ko) = self.keys.point_to_key_checked(origin) else {
            return Ok(()); // no ray is traced from outside the key space
        };
        let (mut lo, mut hi, mut cells) = (ko.0, ko.0, 0u64);
        for p in points.iter().filter(|p| p.iter().all(|c| c.is_finite())) {
            let far = opts.max_range >= 0.0 && p.sub(origin).norm() > opts.max_range;
            let end = if far {
                cut_at_range(origin, *p, opts.max_range)
            } else {
                *p
            };
            let Ok(ke) = self.keys.point_to_key_checked(end) else {
                continue;
            };
            for i in 0..3 {
                cells += u64::from(ke[i].abs_diff(ko[i]));
                lo[i] = lo[i].min(ke[i]);
                hi[i] = hi[i].max(ke[i]);
            }
            cells += 1;
        }
        let bricks: u64 = (0..3).map(|i| u64::from(hi[i] - lo[i]) / 4 + 2).product();
        let bitmap = if bricks <= MAX_WORDS {
            bricks * WORD_BYTES
        } else {
            0
        };
        let threads = rayon::current_num_threads() as u64;
        let bytes = cells.saturating_mul(TRACE_BYTES_PER_CELL) + bitmap * threads;
        if bytes > self.max_memory_bytes {
            let what = format!(
                "a cloud of {} points whose rays cross up to {cells} cells needs up to {bytes} bytes",
                points.len()
            );
            return Err(over(what, self.max_memory_bytes));
        }
        Ok(())
    }

    /// Refuses a batch whose new nodes could take the tree past the budget (module docs,
    /// *growth*).
    fn check_growth(&self, items: &[BatchItem]) -> Result<()> {
        let (mut touched, mut previous) = (0u64, None::<u64>);
        for &BatchItem { code, .. } in items {
            let common = previous.map_or(0, |p: u64| match p ^ code {
                0 => 16,
                x => (47 - (63 - u64::from(x.leading_zeros()))) / 3,
            });
            touched += 16 - common;
            previous = Some(code);
        }
        self.check_new_nodes(touched)
    }

    /// The batch of `codes`, checked against the budget (*growth*).
    fn prepare_codes(&self, codes: &Collected, skipped: usize) -> Result<PreparedInsert> {
        let (items, stats) = self.batch_items(codes, skipped);
        self.check_growth(&items)?;
        Ok(PreparedInsert { items, stats })
    }

    /// Refuses `nodes` new nodes that could take the tree past the budget.
    fn check_new_nodes(&self, nodes: u64) -> Result<()> {
        let now = self.heap_bytes() as u64;
        let bound = now.saturating_add(nodes.saturating_mul(BLOCK_BYTES));
        if bound > self.max_memory_bytes {
            let what = format!("the tree holds {now} bytes and {nodes} new nodes could follow");
            return Err(over(what, self.max_memory_bytes));
        }
        Ok(())
    }

    /// [`OcTree::insert_point_cloud`] within the budget.
    ///
    /// # Errors
    /// [`Error::OverBudget`] (the tree is unchanged).
    pub fn try_insert_point_cloud(
        &mut self,
        points: &[Point3f],
        origin: Point3f,
        opts: &InsertOptions,
    ) -> Result<InsertStats> {
        let prepared = self.try_prepare_insert(points, origin, opts, false)?;
        Ok(self.apply_prepared(&prepared, opts.lazy))
    }

    /// [`OcTree::insert_point_cloud_parallel`] within the budget.
    ///
    /// # Errors
    /// [`Error::OverBudget`] (the tree is unchanged).
    pub fn try_insert_point_cloud_parallel(
        &mut self,
        points: &[Point3f],
        origin: Point3f,
        opts: &InsertOptions,
    ) -> Result<InsertStats> {
        let prepared = self.try_prepare_insert(points, origin, opts, true)?;
        Ok(self.apply_prepared(&prepared, opts.lazy))
    }

    /// The key sets of [`OcTree::insert_point_cloud`] (with `parallel`, of
    /// [`OcTree::insert_point_cloud_parallel`]), checked against the budget, for
    /// [`OcTree::apply_prepared`] later (e.g. after other maps took the scan).
    ///
    /// # Errors
    /// [`Error::OverBudget`].
    pub fn try_prepare_insert(
        &self,
        points: &[Point3f],
        origin: Point3f,
        opts: &InsertOptions,
        parallel: bool,
    ) -> Result<PreparedInsert> {
        self.check_trace(points, origin, opts)?;
        let (codes, skipped) = self.compute_codes(points, origin, opts, parallel);
        self.prepare_codes(&codes, skipped)
    }

    /// [`OcTree::compute_update`] within the budget (*tracing*).
    ///
    /// # Errors
    /// [`Error::OverBudget`].
    pub fn try_compute_update(
        &self,
        points: &[Point3f],
        origin: Point3f,
        opts: &InsertOptions,
    ) -> Result<KeyUpdate> {
        self.check_trace(points, origin, opts)?;
        Ok(self.compute_update(points, origin, opts))
    }

    /// A [`KeyUpdate`] checked against the budget (*growth*), for [`OcTree::apply_prepared`].
    ///
    /// # Errors
    /// [`Error::OverBudget`].
    pub fn try_prepare_update(&self, up: &KeyUpdate) -> Result<PreparedInsert> {
        self.prepare_codes(&Collected::from_key_update(up), 0)
    }

    /// [`OcTree::apply_update`] within the budget (*growth*).
    ///
    /// # Errors
    /// [`Error::OverBudget`] (the tree is unchanged).
    pub fn try_apply_update(&mut self, up: &KeyUpdate, lazy: bool) -> Result<()> {
        let prepared = self.try_prepare_update(up)?;
        self.apply_prepared(&prepared, lazy);
        Ok(())
    }

    /// Applies key sets checked by [`OcTree::try_prepare_insert`] or
    /// [`OcTree::try_prepare_update`]: a miss per free key, a hit per occupied key. The check
    /// holds for the tree it was made on: apply before any other insertion.
    pub fn apply_prepared(&mut self, prepared: &PreparedInsert, lazy: bool) -> InsertStats {
        self.update_batch(&prepared.items, lazy);
        prepared.stats
    }

    /// [`OcTree::insert_point_cloud_rays`] within the budget: first every cell of every ray as a
    /// new node must fit (else nothing changes), then before each ray its cells times the 16
    /// nodes of a path (rays inserted before such a refusal stay).
    ///
    /// # Errors
    /// [`Error::OverBudget`], naming the ray when one is refused.
    pub fn try_insert_point_cloud_rays(
        &mut self,
        points: &[Point3f],
        origin: Point3f,
        lazy: bool,
    ) -> Result<usize> {
        let cells = points
            .iter()
            .map(|&p| self.ray_cells_bound(origin, p))
            .fold(0u64, u64::saturating_add);
        self.check_new_nodes(cells)?;
        let mut failed = 0;
        for (i, &p) in points.iter().enumerate() {
            let cells = self.ray_cells_bound(origin, p);
            self.check_new_nodes(cells.saturating_mul(16))
                .map_err(|e| Error::OverBudget(format!("ray {i}: {e}")))?;
            failed += self.insert_point_cloud_rays(&[p], origin, lazy);
        }
        Ok(failed)
    }

    /// `|e − o|₁ + 1` in cells, 0 when a key is out of bounds (the ray then fails).
    fn ray_cells_bound(&self, origin: Point3f, end: Point3f) -> u64 {
        let keys = (
            self.keys.point_to_key_checked(origin),
            self.keys.point_to_key_checked(end),
        );
        match keys {
            (Ok(a), Ok(b)) => (0..3).map(|i| u64::from(a[i].abs_diff(b[i]))).sum::<u64>() + 1,
            _ => 0,
        }
    }
}

#[cfg(test)]
#[path = "budget_tests.rs"]
mod tests;
