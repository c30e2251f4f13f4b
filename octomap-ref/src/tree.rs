//! [`RefOcTree`] node updates, whole-tree operations, queries and statistics.

use std::ffi::c_int;

use super::{c_bool, check, ffi, node_value, RefOcTree};

impl RefOcTree {
    /// `updateNode(key, delta, lazy)`: the log-odds of the node OctoMap returns, `None` for NULL.
    pub fn update_node_key(&mut self, key: [u16; 3], delta: f32, lazy: bool) -> Option<f32> {
        let mut v = 0.0;
        // SAFETY: valid handle, a 3-key array and an out-pointer.
        let s = unsafe {
            ffi::octoslam_ref_tree_update_node_key(
                self.raw_mut(),
                key.as_ptr(),
                delta,
                c_bool(lazy),
                &mut v,
            )
        };
        node_value(s, v, "updateNode(key)")
    }

    /// `updateNode(point, occupied, lazy)`: `None` when OctoMap returns NULL (out of bounds).
    pub fn update_node_point(&mut self, p: [f32; 3], occupied: bool, lazy: bool) -> Option<f32> {
        let mut v = 0.0;
        // SAFETY: valid handle, a 3-float array and an out-pointer.
        let s = unsafe {
            ffi::octoslam_ref_tree_update_node_point(
                self.raw_mut(),
                p.as_ptr(),
                c_bool(occupied),
                c_bool(lazy),
                &mut v,
            )
        };
        node_value(s, v, "updateNode(point)")
    }

    /// `setNodeValue(key, value, lazy)` (value is log-odds, clamped by OctoMap).
    pub fn set_node_value_key(&mut self, key: [u16; 3], value: f32, lazy: bool) -> Option<f32> {
        let mut v = 0.0;
        // SAFETY: valid handle, a 3-key array and an out-pointer.
        let s = unsafe {
            ffi::octoslam_ref_tree_set_node_value_key(
                self.raw_mut(),
                key.as_ptr(),
                value,
                c_bool(lazy),
                &mut v,
            )
        };
        node_value(s, v, "setNodeValue(key)")
    }

    fn apply(&mut self, op: c_int, what: &str) {
        // SAFETY: valid handle; `op` is one of the shim's selector values.
        check(
            unsafe { ffi::octoslam_ref_tree_apply(self.raw_mut(), op) },
            what,
        );
    }

    /// `updateInnerOccupancy()` (after lazy updates; does not prune).
    pub fn update_inner_occupancy(&mut self) {
        self.apply(ffi::OP_UPDATE_INNER, "updateInnerOccupancy");
    }

    /// `prune()` (depth loop 15 → 1 with OctoMap's early break).
    pub fn prune(&mut self) {
        self.apply(ffi::OP_PRUNE, "prune");
    }

    /// `expand()`.
    pub fn expand(&mut self) {
        self.apply(ffi::OP_EXPAND, "expand");
    }

    /// `toMaxLikelihood()` (no pruning).
    pub fn to_max_likelihood(&mut self) {
        self.apply(ffi::OP_TO_ML, "toMaxLikelihood");
    }

    /// `clear()`.
    pub fn clear(&mut self) {
        self.apply(ffi::OP_CLEAR, "clear");
    }

    /// `deleteNode(key, depth)` (depth 0 means 16). Aborts (OctoMap assert) if the node found
    /// at `depth` is an inner node with children.
    pub fn delete_node_key(&mut self, key: [u16; 3], depth: u8) -> bool {
        // SAFETY: valid handle and a 3-key array.
        check(
            unsafe { ffi::octoslam_ref_tree_delete_node_key(self.raw_mut(), key.as_ptr(), depth) },
            "deleteNode",
        )
    }

    /// `search(key, depth)` (depth 0 means 16): the node's log-odds, `None` if there is no node.
    pub fn search_key(&self, key: [u16; 3], depth: u8) -> Option<f32> {
        let mut v = 0.0;
        // SAFETY: valid handle, a 3-key array and an out-pointer.
        let s =
            unsafe { ffi::octoslam_ref_tree_search_key(self.raw(), key.as_ptr(), depth, &mut v) };
        node_value(s, v, "search(key)")
    }

    /// `search(point, depth)`: `None` if there is no node or the point is out of bounds.
    pub fn search_point(&self, p: [f32; 3], depth: u8) -> Option<f32> {
        let mut v = 0.0;
        // SAFETY: valid handle, a 3-float array and an out-pointer.
        let s =
            unsafe { ffi::octoslam_ref_tree_search_point(self.raw(), p.as_ptr(), depth, &mut v) };
        node_value(s, v, "search(point)")
    }

    fn count(&self, which: c_int, what: &str) -> u64 {
        let mut out = 0;
        // SAFETY: valid handle and out-pointer; the counts only read the tree.
        check(
            unsafe { ffi::octoslam_ref_tree_count(self.raw_mut(), which, &mut out) },
            what,
        );
        out
    }

    /// `size()`: the maintained node count (root included).
    pub fn size(&self) -> usize {
        self.count(ffi::COUNT_SIZE, "size") as usize
    }

    /// `calcNumNodes()`: node count by traversal.
    pub fn calc_num_nodes(&self) -> usize {
        self.count(ffi::COUNT_CALC_NUM_NODES, "calcNumNodes") as usize
    }

    /// `getNumLeafNodes()`.
    pub fn num_leaf_nodes(&self) -> usize {
        self.count(ffi::COUNT_NUM_LEAF_NODES, "getNumLeafNodes") as usize
    }

    /// `memoryUsage()` (bytes, OctoMap's accounting formula).
    pub fn memory_usage(&self) -> usize {
        self.count(ffi::COUNT_MEMORY_USAGE, "memoryUsage") as usize
    }

    /// `memoryFullGrid()` (bytes of a dense float grid over the metric extent).
    pub fn memory_full_grid(&self) -> u64 {
        self.count(ffi::COUNT_MEMORY_FULL_GRID, "memoryFullGrid")
    }

    fn metric(&self, which: c_int, what: &str) -> [f64; 3] {
        let mut out = [0.0; 3];
        // SAFETY: valid handle and a 3-double out array; the non-const C++ overloads only
        // refresh the metric cache (see RefOcTree::raw_mut).
        check(
            unsafe { ffi::octoslam_ref_tree_metric(self.raw_mut(), which, out.as_mut_ptr()) },
            what,
        );
        out
    }

    /// `getMetricMin()` (m; (0, 0, 0) for an empty tree).
    pub fn metric_min(&self) -> [f64; 3] {
        self.metric(ffi::METRIC_MIN, "getMetricMin")
    }

    /// `getMetricMax()` (m).
    pub fn metric_max(&self) -> [f64; 3] {
        self.metric(ffi::METRIC_MAX, "getMetricMax")
    }

    /// `getMetricSize()` (m).
    pub fn metric_size(&self) -> [f64; 3] {
        self.metric(ffi::METRIC_SIZE, "getMetricSize")
    }

    /// `volume()` (m³).
    pub fn volume(&self) -> f64 {
        let mut out = 0.0;
        // SAFETY: valid handle and out-pointer (non-const call refreshing the metric cache only).
        check(
            unsafe { ffi::octoslam_ref_tree_volume(self.raw_mut(), &mut out) },
            "volume",
        );
        out
    }

    /// OctoMap's `operator==`: same depth, resolution, size, then lock-step tree iteration
    /// comparing depth, key and value.
    #[allow(clippy::should_implement_trait)] // the name is the contract; PartialEq delegates here
    pub fn eq(&self, other: &RefOcTree) -> bool {
        let mut out: c_int = 0;
        // SAFETY: two valid handles (possibly the same) and an out-pointer.
        check(
            unsafe { ffi::octoslam_ref_tree_eq(self.raw(), other.raw(), &mut out) },
            "operator==",
        );
        out != 0
    }
}

impl PartialEq for RefOcTree {
    fn eq(&self, other: &RefOcTree) -> bool {
        RefOcTree::eq(self, other)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ORIGIN_KEY: [u16; 3] = [32768, 32768, 32768];

    #[test]
    fn update_then_search_returns_the_hit_log_odds() {
        let mut t = RefOcTree::new(0.1);
        let v = t.update_node_key(ORIGIN_KEY, 0.5, false);
        assert_eq!(v, Some(0.5));
        assert_eq!(t.search_key(ORIGIN_KEY, 0), Some(0.5));
        assert_eq!(t.size(), 17);
        assert_eq!(t.calc_num_nodes(), 17);
        assert_eq!(t.num_leaf_nodes(), 1);
    }

    #[test]
    fn out_of_bounds_point_gives_none() {
        let mut t = RefOcTree::new(0.1);
        assert_eq!(t.update_node_point([1.0e6, 0.0, 0.0], true, false), None);
        assert_eq!(t.search_point([0.0, 0.0, 0.0], 0), None);
    }

    #[test]
    fn clear_empties_and_eq_compares_structure() {
        let mut a = RefOcTree::new(0.1);
        let b = RefOcTree::new(0.1);
        assert!(a == b);
        a.update_node_key(ORIGIN_KEY, 1.0, false);
        assert!(!a.eq(&b));
        a.clear();
        assert!(a.eq(&b));
    }
}
