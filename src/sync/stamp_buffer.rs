//! A bounded, stamp-ordered buffer of sensor readings, the online side of the stamp matching
//! (docs/design.md §17.2): readings arrive one by one, the oldest are dropped to stay within a
//! capacity, and a step back in time larger than a threshold (a bag restarted, a clock reset)
//! starts the buffer afresh.
//!
//! Entry points: [`StampBuffer`] ([`StampBuffer::push`], [`StampBuffer::as_slice`] for the
//! interpolation functions, [`StampBuffer::newest`]), [`PushResult`].

use super::Stamped;

/// What [`StampBuffer::push`] did with a reading.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PushResult {
    /// Appended (the oldest reading may have been dropped to stay within the capacity).
    Stored,
    /// Older than the newest reading by at most the jump threshold: dropped.
    OutOfOrder,
    /// Older than the newest reading by more than the jump threshold: the buffer was emptied,
    /// then the reading stored.
    JumpedBack,
    /// The stamp or a value is NaN or infinite: dropped.
    NonFinite,
}

/// Readings sorted by stamp (s), at most `capacity` of them.
#[derive(Debug, Clone)]
pub struct StampBuffer<T> {
    /// The readings; the buffer's view is `items[start..]` (dropped readings are removed in
    /// batches, so a push costs O(1) amortised).
    items: Vec<T>,
    start: usize,
    capacity: usize,
    jump_back_s: f64,
}

impl<T: Stamped> StampBuffer<T> {
    /// An empty buffer keeping at most `capacity` readings (at least 2: smaller values are
    /// raised to 2); a reading older than the newest by more than `jump_back_s` (s) empties it.
    pub fn new(capacity: usize, jump_back_s: f64) -> Self {
        StampBuffer {
            items: Vec::new(),
            start: 0,
            capacity: capacity.max(2),
            jump_back_s,
        }
    }

    /// Adds `reading` after the newest one (an equal stamp is fine), by the rules of
    /// [`PushResult`].
    pub fn push(&mut self, reading: T) -> PushResult {
        if !reading.is_finite() {
            return PushResult::NonFinite;
        }
        let mut result = PushResult::Stored;
        let newest = self.newest();
        if reading.stamp() < newest {
            if newest - reading.stamp() <= self.jump_back_s {
                return PushResult::OutOfOrder;
            }
            self.clear();
            result = PushResult::JumpedBack;
        }
        self.items.push(reading);
        if self.len() > self.capacity {
            self.start += 1;
        }
        if self.start >= self.capacity {
            self.items.drain(..self.start);
            self.start = 0;
        }
        result
    }

    /// The readings, oldest first (sorted by stamp).
    pub fn as_slice(&self) -> &[T] {
        &self.items[self.start..]
    }

    /// Number of readings held.
    pub fn len(&self) -> usize {
        self.items.len() - self.start
    }

    /// Whether no reading is held.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Stamp of the newest reading (s; −∞ when empty).
    pub fn newest(&self) -> f64 {
        self.as_slice().last().map_or(f64::NEG_INFINITY, T::stamp)
    }

    /// Stamp of the oldest reading (s; +∞ when empty).
    pub fn oldest(&self) -> f64 {
        self.as_slice().first().map_or(f64::INFINITY, T::stamp)
    }

    /// Drops every reading.
    pub fn clear(&mut self) {
        self.items.clear();
        self.start = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scan::{Altitude, AltitudeKind};

    fn alt(stamp: f64, value: f64) -> Altitude {
        Altitude {
            stamp,
            value,
            kind: AltitudeKind::DownwardRange,
        }
    }

    fn values(b: &StampBuffer<Altitude>) -> Vec<f64> {
        b.as_slice().iter().map(|a| a.value).collect()
    }

    #[test]
    fn order_jumps_and_non_finite_readings() {
        let mut b = StampBuffer::new(3, 1.0);
        assert_eq!((b.newest(), b.oldest()), (f64::NEG_INFINITY, f64::INFINITY));
        assert_eq!(b.push(alt(1.0, 10.0)), PushResult::Stored);
        assert_eq!(b.push(alt(2.0, 20.0)), PushResult::Stored);
        assert_eq!(b.push(alt(2.0, 21.0)), PushResult::Stored, "equal stamps");
        assert_eq!(b.push(alt(1.5, 15.0)), PushResult::OutOfOrder);
        assert_eq!(b.push(alt(f64::NAN, 0.0)), PushResult::NonFinite);
        assert_eq!(b.push(alt(3.0, f64::INFINITY)), PushResult::NonFinite);
        assert_eq!(values(&b), [10.0, 20.0, 21.0]);
        assert_eq!(b.push(alt(3.0, 30.0)), PushResult::Stored);
        assert_eq!(
            values(&b),
            [20.0, 21.0, 30.0],
            "capacity 3: the oldest dropped"
        );
        assert_eq!((b.oldest(), b.newest()), (2.0, 3.0));
        assert_eq!(b.push(alt(0.5, 5.0)), PushResult::JumpedBack);
        assert_eq!(values(&b), [5.0]);
        b.clear();
        assert!(b.is_empty());
    }

    #[test]
    fn stays_bounded_and_sorted_over_many_pushes() {
        let mut b = StampBuffer::new(0, 1.0);
        assert_eq!(b.push(alt(0.0, 0.0)), PushResult::Stored);
        for k in 1..1000 {
            b.push(alt(k as f64 * 0.01, k as f64));
            assert_eq!(b.len(), 2, "capacity raised to 2");
        }
        assert_eq!(values(&b), [998.0, 999.0]);
        assert!(b.items.len() <= 4, "dropped readings are released");
    }
}
