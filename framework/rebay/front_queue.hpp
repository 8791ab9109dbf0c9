// An indexed binary max-heap of triangle slots (paper sections 5 and 6: "an efficient method is
// obtained by regarding the triangles as a heap list"). Unlike a heap with lazy deletion it removes
// a triangle the moment it leaves the front (deleted by a cavity, accepted, or waiting), so the heap
// holds only the current front and stays small and in cache.
// Each entry has a key (larger first) and a stamp (among equal keys, larger first): with keys
// quantised by the caller and the stamp the insertion count, equal-key triangles are taken
// newest-first, so consecutive insertions stay next to each other (docs/benchmarks.md).
#pragma once

#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace rebay {

class FrontQueue {
 public:
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  bool contains(Index t) const { return t < static_cast<Index>(pos_.size()) && pos_[t] != kNone; }
  Index top() const { return heap_.front().t; }
  double top_key() const { return heap_.front().key; }

  // Inserts t with `key` and `stamp`, or changes them if it is already queued.
  void push(Index t, double key, Index stamp = 0) {
    if (t >= static_cast<Index>(pos_.size())) pos_.resize(static_cast<std::size_t>(t) * 2 + 64, kNone);
    if (pos_[t] != kNone) {
      const Index i = pos_[t];
      heap_[i].key = key;
      heap_[i].stamp = stamp;
      sift_up(i);
      sift_down(pos_[t]);
      return;
    }
    heap_.push_back({key, stamp, t});
    pos_[t] = static_cast<Index>(heap_.size()) - 1;
    sift_up(pos_[t]);
  }

  void erase(Index t) {
    if (!contains(t)) return;
    const Index i = pos_[t];
    pos_[t] = kNone;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (i == static_cast<Index>(heap_.size())) return;
    heap_[i] = last;
    pos_[last.t] = i;
    sift_up(i);
    sift_down(pos_[last.t]);
  }

  Index pop() {
    const Index t = top();
    erase(t);
    return t;
  }

 private:
  struct Entry {  // 16 bytes: four entries per cache line
    double key;
    Index stamp;
    Index t;
  };
  // Larger key first, then larger stamp, then smaller slot, so the order is deterministic.
  static bool before(const Entry& a, const Entry& b) {
    if (a.key != b.key) return a.key > b.key;
    if (a.stamp != b.stamp) return a.stamp > b.stamp;
    return a.t < b.t;
  }
  void place(Index i, const Entry& e) {
    heap_[i] = e;
    pos_[e.t] = i;
  }
  void sift_up(Index i) {
    const Entry e = heap_[i];
    while (i > 0) {
      const Index parent = (i - 1) / 2;
      if (!before(e, heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, e);
  }
  void sift_down(Index i) {
    const Entry e = heap_[i];
    const Index n = static_cast<Index>(heap_.size());
    while (true) {
      Index child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
      if (!before(heap_[child], e)) break;
      place(i, heap_[child]);
      i = child;
    }
    place(i, e);
  }

  std::vector<Entry> heap_;
  std::vector<Index> pos_;  // slot -> index in heap_, kNone if absent
};

}  // namespace rebay
