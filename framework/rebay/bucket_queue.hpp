// The front of method 2 with quantised keys (MesherOptions::front_key_levels): one bucket per key
// level, each a doubly linked list of triangle slots, instead of a binary heap over the whole front.
// The front is not a thin line: on ellipse_uniform it holds up to 40% of the final triangles (the
// largest keys are refined first, everywhere), 2e5 entries at 1e6 triangles, so a heap's sift paths
// left the cache and grew with log N; here push, erase and pop are O(1) (docs/benchmarks.md).
//
// The order is exactly FrontQueue's: larger level first, then larger stamp, then smaller slot. A
// bucket's list runs in pop order; with stamps that never decrease from push to push (the mesher's
// insertion count) a push goes to the front of its bucket or after the last entry of the front
// group of equal stamps (remembered per bucket), so it is O(1) except when slots of one stamp
// arrive out of order (a walk over that group, which is a few triangles of one insertion).
// Levels at or above the bucket count (huge keys, e.g. the first slivers of a boundary
// triangulation) go to a FrontQueue heap, which always comes first.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"
#include "rebay/front_queue.hpp"

namespace rebay {

class BucketQueue {
 public:
  explicit BucketQueue(Index num_levels = Index{1} << 14)
      : first_(static_cast<std::size_t>(num_levels), kNone),
        group_last_(static_cast<std::size_t>(num_levels), kNone),
        words_((static_cast<std::size_t>(num_levels) + 63) / 64, 0) {}

  bool empty() const { return count_ == 0 && overflow_.empty(); }
  std::size_t size() const { return count_ + overflow_.size(); }
  bool contains(Index t) const { return t < static_cast<Index>(node_.size()) && node_[t].level != kNone; }

  // Reserves the per-slot table for slots below n.
  void reserve_slots(std::size_t n) { node_.reserve(n); }

  // Inserts t (not queued yet) at `level` = floor(levels * key) >= 0, with `stamp`.
  void push(Index t, double level, Index stamp) {
    REBAY_CHECK(level >= 0, "front queue: key level " << level << " of triangle " << t
                                                      << " (a circumradius or size that is not finite?)");
    if (t >= static_cast<Index>(node_.size())) {  // within a reservation, take all of it
      const std::size_t want = static_cast<std::size_t>(t) + 1;
      node_.resize(want <= node_.capacity() ? node_.capacity() : want * 3 / 2 + 64, Node{});
    }
    if (level >= static_cast<double>(first_.size())) {
      node_[t].level = kOverflow;
      overflow_.push(t, level, stamp);
      return;
    }
    const Index b = static_cast<Index>(level);
    Node& n = node_[t];
    n.level = b;
    n.stamp = stamp;
    ++count_;
    const Index head = first_[b];
    if (head == kNone || before(t, head)) {
      link_after(kNone, t, b);
      // A new front group, or t joins the front group at its start (its last entry stays).
      if (head == kNone || node_[head].stamp != stamp) group_last_[b] = t;
    } else if (group_last_[b] != kNone && node_[group_last_[b]].stamp == stamp && group_last_[b] < t) {
      link_after(group_last_[b], t, b);
      group_last_[b] = t;
    } else {
      Index prev = head;  // before(t, head) is false
      while (node_[prev].next != kNone && !before(t, node_[prev].next)) prev = node_[prev].next;
      link_after(prev, t, b);
      if (node_[t].next == kNone || node_[node_[t].next].stamp != node_[head].stamp) {
        if (node_[t].stamp == node_[head].stamp) group_last_[b] = t;
      }
    }
    words_[static_cast<std::size_t>(b) >> 6] |= std::uint64_t{1} << (b & 63);
    if (b > top_) top_ = b;
  }

  void erase(Index t) {
    if (!contains(t)) return;
    Node& n = node_[t];
    if (n.level == kOverflow) {
      n.level = kNone;
      overflow_.erase(t);
      return;
    }
    const Index b = n.level;
    if (group_last_[b] == t) group_last_[b] = n.prev;  // the front group's entries precede it
    if (n.prev != kNone) {
      node_[n.prev].next = n.next;
    } else {
      first_[b] = n.next;
      if (n.next == kNone) words_[static_cast<std::size_t>(b) >> 6] &= ~(std::uint64_t{1} << (b & 63));
    }
    if (n.next != kNone) node_[n.next].prev = n.prev;
    n.level = kNone;
    --count_;
  }

  Index top() {
    if (!overflow_.empty()) return overflow_.top();
    return first_[top_level()];
  }

  Index pop() {
    const Index t = top();
    erase(t);
    return t;
  }

 private:
  static constexpr Index kOverflow = -2;
  struct Node {
    Index level = kNone;  // bucket, kOverflow, or kNone (not queued)
    Index stamp = 0;
    Index prev = kNone, next = kNone;
  };

  // FrontQueue's order within one level: larger stamp first, then smaller slot.
  bool before(Index a, Index b) const {
    const Index sa = node_[a].stamp, sb = node_[b].stamp;
    return sa != sb ? sa > sb : a < b;
  }
  void link_after(Index prev, Index t, Index b) {
    Node& n = node_[t];
    n.prev = prev;
    n.next = prev == kNone ? first_[b] : node_[prev].next;
    if (n.next != kNone) node_[n.next].prev = t;
    if (prev == kNone) {
      first_[b] = t;
    } else {
      node_[prev].next = t;
    }
  }
  // The highest non-empty bucket (count_ > 0).
  Index top_level() {
    std::size_t w = static_cast<std::size_t>(top_) >> 6;
    std::uint64_t bits = words_[w] & (~std::uint64_t{0} >> (63 - (top_ & 63)));
    while (bits == 0) bits = words_[--w];
    top_ = static_cast<Index>(w * 64 + 63 - static_cast<std::size_t>(std::countl_zero(bits)));
    return top_;
  }

  std::vector<Node> node_;          // per slot
  std::vector<Index> first_;        // per level: the entry popped first
  std::vector<Index> group_last_;   // per level: the last entry of the front group of equal stamps, or kNone
  std::vector<std::uint64_t> words_;  // per level: non-empty bit
  Index top_ = 0;                   // no non-empty bucket above it
  std::size_t count_ = 0;           // entries in buckets
  FrontQueue overflow_;
};

}  // namespace rebay
