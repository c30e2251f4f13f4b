// A bounded, stamp-ordered buffer of sensor readings with bracketing look-ups: the stamp
// matching of the ROS wrapper (the same rules as `octoslam run`: interpolate between the two
// readings around a scan stamp, else take the nearest one within a tolerance).
//
// Entry points: StampBuffer<T> (push, bracket, nearest, forEachIn, newest, clear), PushResult.
// ROS-free, so it is unit-tested without a master (test/test_sensor_sync.cpp).
#pragma once

#include <Eigen/Core>  // aligned_allocator: readings may hold fixed-size Eigen types
#include <cmath>
#include <cstddef>
#include <deque>

namespace octoslam_ros {

/// What push() did with a reading.
enum class PushResult {
  Stored,      ///< appended (the oldest reading may have been dropped to stay bounded)
  OutOfOrder,  ///< older than the newest reading by less than the jump threshold: dropped
  JumpedBack,  ///< older by more than the jump threshold: the buffer was cleared, then stored
  NonFinite,   ///< the stamp is NaN/inf: dropped
};

/// Readings sorted by stamp (s), at most `capacity` of them.
template <typename T>
class StampBuffer {
 public:
  struct Entry {
    double stamp;
    T value;
  };

  /// `capacity` ≥ 2 readings; a reading older than the newest by more than `jump_back_s`
  /// means the clock jumped back (bag restarted, stamp jump): the old readings are dropped.
  explicit StampBuffer(std::size_t capacity = 400, double jump_back_s = 1.0)
      : capacity_(capacity < 2 ? 2 : capacity), jump_back_s_(jump_back_s) {}

  PushResult push(double stamp, const T& value) {
    if (!std::isfinite(stamp)) return PushResult::NonFinite;
    PushResult result = PushResult::Stored;
    if (!entries_.empty() && stamp < entries_.back().stamp) {
      if (entries_.back().stamp - stamp <= jump_back_s_) return PushResult::OutOfOrder;
      entries_.clear();
      result = PushResult::JumpedBack;
    }
    entries_.push_back(Entry{stamp, value});
    while (entries_.size() > capacity_) entries_.pop_front();
    return result;
  }

  bool empty() const { return entries_.empty(); }
  std::size_t size() const { return entries_.size(); }
  void clear() { entries_.clear(); }
  /// Stamp of the newest reading (−inf when empty).
  double newest() const { return entries_.empty() ? -INFINITY : entries_.back().stamp; }
  /// Stamp of the oldest reading (+inf when empty).
  double oldest() const { return entries_.empty() ? INFINITY : entries_.front().stamp; }

  /// The readings a and b around t with t = a + f·(b − a), f ∈ [0, 1]; a == b when t hits a
  /// stamp or the newest reading. False when t lies outside [oldest, newest] (no extrapolation).
  bool bracket(double t, const Entry** a, const Entry** b, double* f) const {
    if (entries_.empty() || !std::isfinite(t) || t < oldest() || t > newest()) return false;
    std::size_t hi = 0;  // first index with stamp > t (≥ 1 since t ≥ oldest)
    while (hi < entries_.size() && entries_[hi].stamp <= t) ++hi;
    const Entry& lo = entries_[hi - 1];
    *a = *b = &lo;
    *f = 0.0;
    if (hi == entries_.size() || t == lo.stamp) return true;
    *b = &entries_[hi];
    const double dt = (*b)->stamp - lo.stamp;
    *f = dt > 0.0 ? std::min(1.0, std::max(0.0, (t - lo.stamp) / dt)) : 0.0;
    return true;
  }

  /// Calls `f(entry)` for every reading with a stamp in [lo, hi], oldest first.
  template <typename F>
  void forEachIn(double lo, double hi, F f) const {
    for (const Entry& e : entries_) {
      if (e.stamp >= lo && e.stamp <= hi) f(e);
    }
  }

  /// The reading nearest to t if it is at most `tolerance_s` away.
  const Entry* nearest(double t, double tolerance_s) const {
    const Entry* best = nullptr;
    for (const Entry& e : entries_) {
      if (best == nullptr || std::abs(e.stamp - t) < std::abs(best->stamp - t)) best = &e;
    }
    return best != nullptr && std::abs(best->stamp - t) <= tolerance_s ? best : nullptr;
  }

 private:
  std::size_t capacity_;
  double jump_back_s_;
  std::deque<Entry, Eigen::aligned_allocator<Entry>> entries_;
};

}  // namespace octoslam_ros
