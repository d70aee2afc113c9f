// Lookahead landmarks: RHW's domain-transition-graph test, with the grounder's mutex groups
// (GroundTask::mutex_groups) as the finite-domain variables.
//
// A group's transition graph has one node per fact and one for "none of them" (the groups are
// at-most-one). An operator adding group fact w gives an edge from the group fact of its
// precondition (or of the effect's condition) to w, from every node when it has none; one that
// deletes a group fact u without surely adding another gives u -> none. That covers every
// change of the group's value a plan can make. So when, with the facts that are unreachable
// before landmark L removed, removing value v too cuts every path from the initial value to L,
// v holds at some point before L: a landmark, naturally ordered before L.
#pragma once

#include <utility>
#include <vector>

#include "planner/ground_task.h"

namespace fleetplan::planner {

class GroupTransitionGraphs {
 public:
  // in_init: per fact (at least), true initially.
  GroupTransitionGraphs(const GroundTask& task, const std::vector<char>& in_init);

  // The facts of f's groups on every path to f, given reached[p]: p is reachable (relaxed)
  // before f first holds. Adds the work done (graph sizes visited) to *work.
  std::vector<FactId> crucial_values(FactId f, const std::vector<char>& reached,
                                     long long* work) const;

 private:
  struct Graph {
    std::vector<FactId> facts;                 // values 0..n-1; n is "none"
    std::vector<std::vector<int>> successors;  // per value, n+1 values
    std::vector<char> from_any;                // added with no source in the group
    int init = 0;
    long long size = 0;  // values + edges
  };
  // Is value `target` reachable from the initial value without entering an excluded value?
  bool connected(const Graph& g, const std::vector<char>& excluded, int target) const;

  std::vector<Graph> graphs_;
  std::vector<std::vector<std::pair<int, int>>> groups_of_fact_;  // (graph, value)
};

}  // namespace fleetplan::planner
