// The method 2 front: BucketQueue (quantised keys) pops in exactly FrontQueue's order, so the
// mesher's output does not depend on which of the two holds the front.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "rebay/bucket_queue.hpp"
#include "rebay/front_queue.hpp"

namespace rebay {
namespace {

// Random pushes (levels in a narrow band, some above the bucket range), erasures and pops with a
// stamp that never decreases, as in the mesher; both queues must agree at every step.
void run_random_operations(std::uint32_t seed, Index num_levels, int max_level) {
  std::mt19937 rng(seed);
  FrontQueue heap;
  BucketQueue buckets(num_levels);
  std::vector<Index> queued;
  Index stamp = 0;
  Index next_slot = 0;
  std::vector<Index> free_slots;
  for (int step = 0; step < 20000; ++step) {
    const int op = static_cast<int>(rng() % 10);
    if (op < 5) {
      // A group of pushes with one stamp, slots in a random order (reused ones and new ones).
      if (rng() % 3 == 0) ++stamp;
      const int group = 1 + static_cast<int>(rng() % 6);
      for (int g = 0; g < group; ++g) {
        Index t;
        if (!free_slots.empty() && rng() % 2 == 0) {
          const std::size_t i = rng() % free_slots.size();
          t = free_slots[i];
          free_slots[i] = free_slots.back();
          free_slots.pop_back();
        } else {
          t = next_slot++;
        }
        const double level = static_cast<double>(rng() % static_cast<std::uint32_t>(max_level));
        heap.push(t, level, stamp);
        buckets.push(t, level, stamp);
        queued.push_back(t);
      }
    } else if (op < 8 && !queued.empty()) {
      const std::size_t i = rng() % queued.size();
      const Index t = queued[i];
      queued[i] = queued.back();
      queued.pop_back();
      heap.erase(t);
      buckets.erase(t);
      free_slots.push_back(t);
    } else if (!heap.empty()) {
      ASSERT_FALSE(buckets.empty());
      const Index t = heap.pop();
      ASSERT_EQ(buckets.pop(), t) << "step " << step;
      queued.erase(std::find(queued.begin(), queued.end(), t));
      free_slots.push_back(t);
    }
    ASSERT_EQ(heap.size(), buckets.size());
    for (int k = 0; k < 3 && !queued.empty(); ++k) {
      const Index t = queued[rng() % queued.size()];
      ASSERT_TRUE(buckets.contains(t));
    }
  }
  while (!heap.empty()) ASSERT_EQ(buckets.pop(), heap.pop());
  EXPECT_TRUE(buckets.empty());
}

TEST(BucketQueue, PopsInTheHeapsOrder) {
  run_random_operations(1, Index{1} << 14, 40);     // all in buckets, many ties
  run_random_operations(2, 64, 200);                // most levels in the overflow heap
  run_random_operations(3, Index{1} << 14, 3);      // few levels: long stamp groups
}

TEST(BucketQueue, IncreasingSlotsOfOneStampStayInOrder) {
  // The boundary triangulation's classification pushes many slots of one stamp in increasing order.
  BucketQueue buckets;
  FrontQueue heap;
  for (Index t = 0; t < 5000; ++t) {
    buckets.push(t, 7.0, 3);
    heap.push(t, 7.0, 3);
  }
  buckets.push(9000, 7.0, 4);
  heap.push(9000, 7.0, 4);
  buckets.erase(4999);
  heap.erase(4999);
  while (!heap.empty()) ASSERT_EQ(buckets.pop(), heap.pop());
}

TEST(BucketQueue, NonFiniteLevelsAreRefused) {
  BucketQueue buckets;
  EXPECT_THROW(buckets.push(0, std::nan(""), 0), Error);
  EXPECT_THROW(buckets.push(1, -1.0, 0), Error);
  EXPECT_TRUE(buckets.empty());
}

}  // namespace
}  // namespace rebay
