// Lazy best-first search (Fast Downward's lazy_search, the search of LAMA): successors go into
// the open list with their parent's heuristic values, as (parent, operator) pairs, and a state
// is generated and evaluated only when its entry is popped. Saves most evaluations when the
// heuristic is expensive and informative (h^FF, landmarks). Greedy (lazy GBFS) or weighted A*
// keys; preferred operators feed preferred-only open lists that are boosted on progress.
#pragma once

#include <vector>

#include "planner/ground_task.h"
#include "planner/search/heuristic_set.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/search_space.h"
#include "planner/search/state_model.h"
#include "planner/search/state_registry.h"

namespace fleetplan::planner {

class LazySearch : public SearchAlgorithm {
 public:
  LazySearch(const GroundTask& task, SearchOptions options);
  SearchResult search() override;

 private:
  struct Entry {
    StateId parent;
    OperatorId op;
  };

  const GroundTask& task_;
  SearchOptions options_;
  StateModel model_;
  StateRegistry registry_;
  SearchSpace space_;
  HeuristicSet heuristics_;
  // Per operator: its real cost and its cost under options_.cost_type, in flat arrays (a
  // GroundOperator is large: reading its cost for every applicable operator misses the cache).
  std::vector<int> real_cost_, search_cost_;
  // operator -> position in the successor order, when it is not by id or trie
  std::vector<int> successor_rank_;
};

}  // namespace fleetplan::planner
