// Open lists: one best-first queue per (heuristic, preferred-only) pair, alternated as in LAMA.
//
// Each sublist orders entries by a two-int key (e.g. [h] for greedy search, [g + w*h, h] for
// weighted A*), ties first-in first-out: a map from key to a FIFO bucket, since searches
// produce few distinct keys and many entries (cheaper than a binary heap of entries). With one
// heuristic and no preferred operators this is a plain tie-breaking open list. With several, pop()
// takes from the non-empty sublist of lowest priority and raises that priority by one;
// boost_preferred() lowers the priority of the preferred-only sublists, so that they are used for a
// while after progress (Fast Downward's alternation open list with boosting). An entry lives in
// several sublists and can therefore be popped more than once: callers skip entries they have
// already handled.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <utility>
#include <vector>

#include "planner/heuristics/heuristic.h"

namespace fleetplan::planner {

struct OpenKey {
  long long primary = 0;
  long long secondary = 0;
  bool dead_end = false;  // not inserted into the sublists of this heuristic
};

template <typename Entry>
class AlternationOpenList {
 public:
  // One standard sublist per heuristic, plus a preferred-only sublist per heuristic if
  // `use_preferred`.
  AlternationOpenList(int num_heuristics, bool use_preferred, int boost)
      : num_heuristics_(num_heuristics), boost_(boost) {
    // Interleaved as Fast Downward's lazy_greedy builds them (h0, h0 preferred, h1, ...): pop()
    // breaks priority ties by position.
    for (int i = 0; i < num_heuristics; ++i) {
      sublists_.push_back({i, false, {}, 0, 0, nullptr, {}});
      if (use_preferred) sublists_.push_back({i, true, {}, 0, 0, nullptr, {}});
    }
  }

  // keys[i] is the key for heuristic i.
  void insert(const Entry& entry, const std::vector<OpenKey>& keys, bool preferred) {
    for (Sublist& s : sublists_) {
      if (s.preferred_only && !preferred) continue;
      const OpenKey& k = keys[s.heuristic];
      if (k.dead_end) continue;
      // The successors of one state mostly share their key: skip the map lookup for them.
      const std::pair<long long, long long> key{k.primary, k.secondary};
      if (s.last_bucket == nullptr || s.last_key != key) {
        s.last_bucket = &s.buckets[key];
        s.last_key = key;
      }
      s.last_bucket->push_back(entry);
      ++s.size;
    }
  }

  bool empty() const {
    for (const Sublist& s : sublists_) {
      if (s.size != 0) return false;
    }
    return true;
  }

  // Precondition: !empty().
  Entry pop() {
    Sublist* best = nullptr;
    for (Sublist& s : sublists_) {
      if (s.size == 0) continue;
      if (best == nullptr || s.priority < best->priority) best = &s;
    }
    ++best->priority;
    const auto first = best->buckets.begin();
    Entry e = first->second.front();
    first->second.pop_front();
    if (first->second.empty()) {
      if (best->last_bucket == &first->second) best->last_bucket = nullptr;
      best->buckets.erase(first);
    }
    --best->size;
    return e;
  }

  void boost_preferred() {
    for (Sublist& s : sublists_) {
      if (s.preferred_only) s.priority -= boost_;
    }
  }

  std::size_t size() const {
    std::size_t n = 0;
    for (const Sublist& s : sublists_) n += s.size;
    return n;
  }
  int num_heuristics() const { return num_heuristics_; }

 private:
  struct Sublist {
    int heuristic;
    bool preferred_only;
    std::map<std::pair<long long, long long>, std::deque<Entry>> buckets;
    long long priority = 0;
    std::size_t size = 0;
    std::deque<Entry>* last_bucket = nullptr;  // the bucket of last_key (map nodes are stable)
    std::pair<long long, long long> last_key{};
  };

  int num_heuristics_;
  int boost_;
  std::vector<Sublist> sublists_;
};

// The key of one heuristic value under the search's ordering.
inline OpenKey make_open_key(bool greedy, int weight, long long g, int h) {
  if (h == kDeadEnd) return {0, 0, true};
  if (greedy) return {h, 0, false};
  return {g + static_cast<long long>(weight) * h, h, false};
}

}  // namespace fleetplan::planner
