// What every search algorithm shares: its inputs (heuristics, cost type, bound, limits), its
// statistics and its result, and the interface the named configurations drive.
#pragma once

#include <chrono>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "planner/ground/variable_order.h"
#include "planner/ground_task.h"
#include "planner/heuristics/heuristic.h"

namespace fleetplan::planner {

using SearchClock = std::chrono::steady_clock;

struct SearchLimits {
  SearchClock::time_point deadline = SearchClock::time_point::max();
  std::size_t memory_limit_bytes = 0;  // resident set size; 0: no limit
  double progress_interval_s = 5;      // a progress line on stderr this often

  static SearchLimits from(double time_limit_s, std::size_t memory_limit_mb);
};

struct SearchStatistics {
  long long expanded = 0;
  long long evaluated = 0;  // heuristic evaluations of states (all heuristics count once)
  long long generated = 0;  // successor states produced
  long long reopened = 0;
  long long dead_ends = 0;
  int registered_states = 0;
  double seconds = 0;
};

// Options every algorithm takes. Heuristics are not owned: the configuration owns them, so
// that the iterations of an anytime search share heuristics (and their caches).
struct SearchOptions {
  std::vector<Heuristic*> heuristics;  // one open list (and one preferred one) per heuristic
  std::vector<Heuristic*> preferred;   // whose preferred operators are used; subset of the above
  CostType cost_type = CostType::kNormal;  // costs as g sees them (open list keys)
  // Prune every path whose real cost reaches this (anytime search: beat the best plan so far).
  int bound = std::numeric_limits<int>::max();
  int boost = 1000;  // priority bonus of the preferred open lists on progress (LAMA)
  bool reopen_closed = false;
  // Lazy search: the order in which a state's successors are inserted. Ties are broken
  // first-in first-out, so this decides which equally good successor is tried first.
  // - kFastDownward (default): Fast Downward's successor generator order, precondition
  //   variables in its causal-graph order, then names (planner/ground/variable_order.h). With
  //   it (and the relaxation in the same orders) lama-first expands what Fast Downward's does.
  // - kOperatorId: ascending operator id, the grounder's schema order (config lama-first-id).
  // - kTrie: as our successor generator returns them (config lama-first-trie).
  // - kName: operator names (config lama-first-name).
  // Measured: in childsnack (IPC 2014) the trie order tries the plain make/serve actions before
  // the gluten-free ones and wastes gluten-free ingredients, dead ends h^FF cannot see; name order
  // sorts make_sandwich before make_sandwich_no_gluten and times out on p05 as well; id order and
  // Fast Downward's solve it. Parcprinter p26/p30 and pegsol p30 need Fast Downward's.
  enum class SuccessorOrder { kFastDownward, kOperatorId, kTrie, kName };
  SuccessorOrder successor_order = SuccessorOrder::kFastDownward;
  // Fast Downward's orders for kFastDownward / kName, if the caller has them (computed if not).
  const TieBreakingOrder* order = nullptr;
  // Open list key: greedy orders by h alone; otherwise by g + weight * h, ties by h.
  bool greedy = true;
  int weight = 1;
  SearchLimits limits;
};

struct SearchResult {
  bool solved = false;  // false: search space exhausted under the bound
  std::vector<OperatorId> plan;
  long long cost = 0;  // real cost (the task's costs)
  SearchStatistics statistics;
};

class SearchAlgorithm {
 public:
  virtual ~SearchAlgorithm() = default;
  // Throws LimitReached when a limit is hit; returns solved == false when it proves that no
  // plan cheaper than the bound exists.
  virtual SearchResult search() = 0;
};

// Sum of the task's costs of a plan.
long long plan_cost(const GroundTask& task, const std::vector<OperatorId>& plan);

}  // namespace fleetplan::planner
