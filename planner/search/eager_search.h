// Eager best-first search: A*, weighted A* and greedy best-first search (Fast Downward's
// eager_search). Successors are evaluated when generated; the goal test happens on expansion,
// so A* with an admissible heuristic returns an optimal plan. With reopen_closed, a closed
// state reached by a cheaper path is expanded again (needed for optimality with inconsistent
// heuristics and used by weighted A*); without, only its parent pointer is updated.
#pragma once

#include <vector>

#include "planner/ground_task.h"
#include "planner/search/heuristic_set.h"
#include "planner/search/open_list.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/search_space.h"
#include "planner/search/state_model.h"
#include "planner/search/state_registry.h"

namespace fleetplan::planner {

class EagerSearch : public SearchAlgorithm {
 public:
  EagerSearch(const GroundTask& task, SearchOptions options);
  SearchResult search() override;

 private:
  std::vector<OpenKey> keys(long long g, const std::vector<int>& h) const;

  const GroundTask& task_;
  SearchOptions options_;
  StateModel model_;
  StateRegistry registry_;
  SearchSpace space_;
  HeuristicSet heuristics_;
  std::vector<int> h_values_;         // heuristics_.size() per state, for reinsertion
  std::vector<char> preferred_flag_;  // per operator, for the state being expanded
  std::vector<OperatorId> preferred_ops_;
};

}  // namespace fleetplan::planner
