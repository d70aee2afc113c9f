// A monotone priority queue of (cost, value) pairs for Dijkstra-like relaxed explorations.
//
// Costs popped never decrease as long as nothing cheaper than the last pop is pushed (the case
// of h^add/h^max: an operator fires at its preconditions' cost plus a non-negative cost). With
// unit or small integral costs one bucket per cost is much cheaper than a binary heap: a push is
// an append, a pop takes the back of the lowest non-empty bucket (last in, first out within a
// cost, as Fast Downward's bucket queue). Costs from kBucketLimit up go to a binary heap
// (ordered by cost, then value), so that large action costs do not allocate huge bucket arrays.
// The buckets keep their capacity across clear(): an exploration allocates only while warming up.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace fleetplan::planner {

class BucketQueue {
 public:
  static constexpr int kBucketLimit = 1 << 16;

  // Precondition: cost >= 0 and not below the cost of the last pop since clear().
  void push(int cost, int value) {
    if (cost < kBucketLimit) {
      if (cost >= static_cast<int>(buckets_.size())) buckets_.resize(cost + 1);
      buckets_[cost].push_back(value);
      current_ = std::min(current_, cost);
      top_ = std::max(top_, cost);
      ++queued_;
    } else {
      heap_.emplace_back(cost, value);
      std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
    }
  }

  // Takes an entry of the lowest cost; false if the queue is empty.
  bool pop(int& cost, int& value) {
    if (queued_ > 0) {
      while (buckets_[current_].empty()) ++current_;
      cost = current_;
      value = buckets_[current_].back();
      buckets_[current_].pop_back();
      --queued_;
      return true;
    }
    if (heap_.empty()) return false;
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    cost = heap_.back().first;
    value = heap_.back().second;
    heap_.pop_back();
    return true;
  }

  bool empty() const { return queued_ == 0 && heap_.empty(); }
  std::size_t size() const { return queued_ + heap_.size(); }

  // Drops every entry (an exploration that stopped early leaves some behind).
  void clear() {
    if (queued_ > 0) {
      for (int c = current_; c <= top_; ++c) buckets_[c].clear();
    }
    queued_ = 0;
    current_ = 0;
    top_ = 0;
    heap_.clear();
  }

 private:
  std::vector<std::vector<int>> buckets_;
  int current_ = 0;  // lowest bucket that may be non-empty
  int top_ = 0;      // highest bucket pushed to since clear()
  std::size_t queued_ = 0;
  std::vector<std::pair<int, int>> heap_;
};

}  // namespace fleetplan::planner
