// The radix heap of radix_heap.h against a sorted reference: the same keys come out in the
// same order under monotone random pushes and pops, TopKey reads the next key without moving
// the heap on, keys below the last one taken out are raised to it, equal keys come out first
// in, first out, and ForEach sees every queued entry once. Keys are the reverse searches'
// fixed-point search keys (search_key.h).
#include "core/plan/radix_heap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "core/plan/search_key.h"
#include "gtest/gtest.h"

namespace ltlcg::plan {
namespace {

std::uint64_t K(double f) { return FixedSearchKey(f); }

TEST(RadixHeapTest, PopsInKeyOrderUnderMonotonePushes) {
  std::mt19937 rng(7);
  for (int round = 0; round < 200; ++round) {
    RadixHeap<int> heap;
    std::multimap<std::uint64_t, int> reference;
    double last = 0;
    int next_id = 0;
    // Keys on a grid of orthogonal and diagonal steps, as the searches make them, so ties and
    // keys that share most of their bits are common.
    std::uniform_int_distribution<int> steps(0, 6);
    std::uniform_int_distribution<int> action(0, 2);
    for (int op = 0; op < 2000; ++op) {
      if (reference.empty() || action(rng) != 0) {
        const double key = last + steps(rng) + std::sqrt(2.0) * steps(rng);
        heap.Push(K(key), next_id);
        reference.emplace(K(key), next_id);
        ++next_id;
      } else {
        ASSERT_FALSE(heap.empty());
        const std::uint64_t smallest = reference.begin()->first;
        ASSERT_EQ(heap.TopKey(), smallest);
        const int id = heap.Top();
        // The first pushed of the entries with the smallest key (a multimap keeps equal keys
        // in insertion order).
        auto first = reference.begin();
        ASSERT_EQ(id, first->second) << "not the first pushed entry with the smallest key";
        reference.erase(first);
        heap.Pop();
        last = FixedKeyValue(smallest);
      }
      ASSERT_EQ(heap.size(), reference.size());
    }
  }
}

TEST(RadixHeapTest, RaisesKeysBelowTheLastTakenOut) {
  RadixHeap<int> heap;
  heap.Push(K(5.0), 1);
  heap.Push(K(9.0), 2);
  EXPECT_EQ(heap.TopKey(), K(5.0));
  heap.Pop();
  // A quantum below 5, as a consistent heuristic's rounding can give.
  heap.Push(K(5.0) - 1, 3);
  EXPECT_EQ(heap.TopKey(), K(5.0));
  EXPECT_EQ(heap.Top(), 3);
  heap.Pop();
  EXPECT_EQ(heap.TopKey(), K(9.0));
  EXPECT_EQ(heap.Top(), 2);
  heap.Pop();
  EXPECT_TRUE(heap.empty());
}

// The reverse search's seed refinement: take an entry out, look at the next key, push the entry
// back with a key between the two; it must come out before the next.
TEST(RadixHeapTest, AKeyBetweenTheLastTakenOutAndTheNextKeepsItsPlace) {
  RadixHeap<int> heap;
  heap.Push(K(10.0), 1);
  heap.Push(K(10.75), 2);
  heap.Push(K(40.0), 3);
  EXPECT_EQ(heap.Top(), 1);
  heap.Pop();
  EXPECT_EQ(heap.TopKey(), K(10.75));
  heap.Push(K(10.5), 4);
  EXPECT_EQ(heap.TopKey(), K(10.5));
  EXPECT_EQ(heap.Top(), 4);
  heap.Pop();
  EXPECT_EQ(heap.TopKey(), K(10.75));
  heap.Pop();
  EXPECT_EQ(heap.TopKey(), K(40.0));
  heap.Pop();
  EXPECT_TRUE(heap.empty());
}

TEST(RadixHeapTest, EqualKeysComeOutFirstInFirstOut) {
  RadixHeap<int> heap;
  // Pushed before and after the heap moved on, and into a bucket above 0 and into bucket 0.
  heap.Push(K(3.0), 0);
  heap.Push(K(1.0), 1);
  heap.Push(K(3.0), 2);
  EXPECT_EQ(heap.Top(), 1);
  heap.Pop();
  heap.Push(K(3.0), 3);
  std::vector<int> order;
  for (int i = 0; i < 2; ++i) {
    order.push_back(heap.Top());
    heap.Pop();
  }
  heap.Push(K(3.0), 4);  // now in bucket 0, behind the one left there
  while (!heap.empty()) {
    EXPECT_EQ(heap.TopKey(), K(3.0));
    order.push_back(heap.Top());
    heap.Pop();
  }
  EXPECT_EQ(order, (std::vector<int>{0, 2, 3, 4}));
}

// Keys from 2^33 cells on are the doubles' bit patterns with the top bit set (search_key.h), so
// they live in the top bucket until the heap reaches them.
TEST(RadixHeapTest, OrdersKeysAcrossTheFixedPointLimit) {
  RadixHeap<int> heap;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::vector<double> keys = {0x1p40, 1.0, kInf, 0x1p33 - 1, 0x1p34, 0x1p33};
  for (int i = 0; i < static_cast<int>(keys.size()); ++i) heap.Push(K(keys[i]), i);
  std::vector<int> order;
  while (!heap.empty()) {
    order.push_back(heap.Top());
    heap.Pop();
  }
  EXPECT_EQ(order, (std::vector<int>{1, 3, 5, 4, 0, 2}));
}

TEST(RadixHeapTest, ForEachSkipsEntriesAlreadyTakenOut) {
  RadixHeap<int> heap;
  for (int i = 0; i < 5; ++i) heap.Push(K(2.0), i);
  heap.Push(K(7.0), 5);
  heap.Pop();
  heap.Pop();
  std::vector<int> seen;
  heap.ForEach([&](std::uint64_t, int id) { seen.push_back(id); });
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, (std::vector<int>{2, 3, 4, 5}));
}

TEST(RadixHeapTest, ForEachSeesEveryQueuedEntry) {
  RadixHeap<int> heap;
  std::vector<double> keys = {0.0, 1.0, 1.5, 1e6, 3.25, 0.5};
  for (int i = 0; i < static_cast<int>(keys.size()); ++i) heap.Push(K(keys[i]), i);
  heap.Pop();  // key 0
  heap.Pop();  // key 0.5, after a refill spread the rest over other buckets
  std::vector<int> seen;
  heap.ForEach([&](std::uint64_t key, int id) {
    EXPECT_EQ(key, K(keys[id]));
    seen.push_back(id);
  });
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, (std::vector<int>{1, 2, 3, 4}));
}

}  // namespace
}  // namespace ltlcg::plan
