// The landmark factory of Richter, Helmert & Westphal (2008), LAMA's (Fast Downward's lm_rhw).
//
// Back-chaining from the goals: for a landmark L not true initially, a relaxed exploration
// without L (without L's facts and without the operators that add one of them unconditionally)
// tells which achievers of L can be applied before L first holds, its first achievers. Then
// - every precondition shared by all first achievers is a landmark, greedy-necessary before L;
// - when every first achiever has a precondition of predicate P that is no landmark yet, the
//   set of those facts (2 to max_disjunction_size of them, none true initially) is a
//   disjunctive landmark, greedy-necessary before L. A fact belongs to one landmark at most:
//   a disjunction overlapping an existing one is dropped, and a fact found to be a landmark on
//   its own replaces the disjunction that holds it (whose orderings are dropped: a disjunction
//   ordered before L does not order each of its facts before L);
// - lookahead (RHW's domain transition graph test) with the grounder's mutex groups as
//   variables: a value v of L's group is a landmark, naturally ordered before L, when the
//   group's transition graph has no path from the initial value to L that avoids v and the
//   values the exploration cannot reach before L.
// - forward orderings: L is naturally ordered before every simple landmark that the exploration
//   without L does not reach and that no achiever of L also achieves.
// Every landmark found is back-chained in turn, breadth first. The relaxation is over literals
// (landmark_literal_task.h), so "not f" can be a landmark as in Fast Downward's finite-domain
// view; Landmark::facts encodes it as ~f.
#pragma once

#include <vector>

#include "planner/ground_task.h"
#include "planner/heuristics/landmark_graph.h"

namespace fleetplan::planner {

struct RhwStatistics {
  int simple = 0;
  int disjunctive = 0;
  int greedy_necessary = 0;  // orderings
  int lookahead = 0;         // natural orderings from the transition-graph test
  int explorations = 0;
  bool approximate = false;  // the work budget ran out
  // A landmark has no achiever reachable before it (negative preconditions included, which
  // the delete relaxation of RelaxedTask drops): the task is unsolvable.
  bool unreachable = false;
};

// The landmarks of `task`, all fields but greedy_necessary_children and reasonable_parents set
// (min_cost under cost_type). `init`: the facts true initially, derived ones included. The goal
// must be relaxed-reachable.
std::vector<Landmark> find_rhw_landmarks(const GroundTask& task, const std::vector<FactId>& init,
                                         const RhwOptions& options, CostType cost_type,
                                         RhwStatistics* stats);

}  // namespace fleetplan::planner
