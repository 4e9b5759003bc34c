// A monotone priority queue over unsigned 64-bit keys (Ahuja, Mehlhorn, Orlin and Tarjan's
// radix heap): the queue of the reverse searches (cost_to_go_field.h), whose keys, f rounded to
// fixed point (search_key.h's FixedSearchKey), never drop below the last one taken out, as in
// every Dijkstra or A* with a consistent heuristic. (A non-negative double's IEEE-754 bit
// pattern would serve as a key too, as it orders like the double; sessions 11 to 22 used it.)
//
// An entry lives in the bucket of the highest bit in which its key differs from the last key
// taken out (bucket 0: equal to it). Taking out the minimum first empties the lowest non-empty
// bucket into lower ones around its smallest key, so each entry moves down at most 64 times;
// there is no sift-down with its unpredictable comparisons, which was 40 to 50 % of the
// reverse searches' time with a binary heap (BENCHMARKS.md, session 10).
// Each bucket's smallest key is kept as entries arrive, so the smallest key can be read without
// moving anything: a caller may look at it and still push a key between the last one taken
// out and it (the reverse search's re-queued seeds do).
//
// Keys below the last one taken out (a consistent heuristic's rounding, a quantum below it)
// are raised to it, so the order is exact up to such rounding. Equal keys come out first
// in, first out: entries with one key always share a bucket and move in order. For the reverse
// searches, whose keys are rounded so that a plateau of optimal paths has one key
// (search_key.h), this expands a plateau breadth-first: the cells settled form a band rather
// than a line, so more of the product search's questions find exact values. Against last in,
// first out, the bench suite's search time fell 10 % (BENCHMARKS.md, session 16).
//
// Complexity: Push and TopKey O(1); Top and Pop O(1) amortised over the entries' moves between
// buckets; memory: the entries plus 65 vectors.
#pragma once

#include <array>
#include <bit>
#include <cassert>
#include <cstdint>
#include <limits>
#include <vector>

namespace ltlcg::plan {

template <typename Item>
class RadixHeap {
 public:
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  void Push(std::uint64_t key, const Item& item) {
    if (key < last_) key = last_;
    Place({key, item});
    ++size_;
  }

  // The smallest key; the queue must not be empty.
  std::uint64_t TopKey() const {
    assert(size_ > 0);
    if (head_ < buckets_[0].size()) return last_;
    return smallest_[LowestNonEmpty()];
  }
  // An entry with the smallest key; the queue must not be empty.
  const Item& Top() {
    Refill();
    return buckets_[0][head_].item;
  }
  void Pop() {
    Refill();
    if (++head_ == buckets_[0].size()) {
      buckets_[0].clear();
      head_ = 0;
    }
    --size_;
  }

  // Calls f(key, item) on every entry, in no particular order.
  template <typename F>
  void ForEach(F&& f) const {
    for (std::size_t i = head_; i < buckets_[0].size(); ++i) {
      f(buckets_[0][i].bits, buckets_[0][i].item);
    }
    for (std::size_t b = 1; b < buckets_.size(); ++b) {
      for (const Entry& e : buckets_[b]) f(e.bits, e.item);
    }
  }

 private:
  static constexpr std::uint64_t kNone = std::numeric_limits<std::uint64_t>::max();
  struct Entry {
    std::uint64_t bits;
    Item item;
  };

  // Inlined and flattened: left to itself, -O2 calls Place and vector::push_back out of line,
  // which was 14 % of a plan on big (perf).
  [[gnu::always_inline, gnu::flatten]] inline void Place(const Entry& e) {
    if (e.bits == last_) {
      buckets_[0].push_back(e);
      return;
    }
    const int b = 64 - std::countl_zero(e.bits ^ last_);
    buckets_[b].push_back(e);
    if (e.bits < smallest_[b]) smallest_[b] = e.bits;
    non_empty_ |= std::uint64_t{1} << (b - 1);
  }
  // The lowest non-empty bucket above 0; some bucket above 0 must hold an entry.
  int LowestNonEmpty() const { return 1 + std::countr_zero(non_empty_); }

  // Makes bucket 0 hold the smallest entries: empties the lowest non-empty bucket into lower
  // ones around its smallest key. Every key in bucket i > 0 agrees with last_ above bit i - 1
  // and has bit i - 1 set, as has the new, larger last_, so each lands in a bucket below i;
  // the buckets above i keep their entries, whose highest differing bit stays the same.
  void Refill() {
    assert(size_ > 0);
    if (head_ < buckets_[0].size()) return;
    const int i = LowestNonEmpty();
    std::vector<Entry>& from = buckets_[i];
    last_ = smallest_[i];
    smallest_[i] = kNone;
    non_empty_ &= ~(std::uint64_t{1} << (i - 1));
    for (const Entry& e : from) Place(e);
    from.clear();
  }

  std::array<std::vector<Entry>, 65> buckets_;
  std::array<std::uint64_t, 65> smallest_ = FilledWithNone();  // per bucket above 0
  std::uint64_t non_empty_ = 0;  // bit b - 1: bucket b > 0 holds an entry
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
  // Bucket 0's next entry (equal keys come out first in, first out). The entries before it
  // are freed when bucket 0 runs empty, so it holds at most what went in since then.
  std::size_t head_ = 0;

  static constexpr std::array<std::uint64_t, 65> FilledWithNone() {
    std::array<std::uint64_t, 65> a{};
    a.fill(kNone);
    return a;
  }
};

}  // namespace ltlcg::plan
