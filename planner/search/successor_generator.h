// The successor generator: the operators applicable in a state, without scanning them all.
//
// Like Fast Downward's decision tree, on propositional facts: operators are sorted by their
// (sorted) positive preconditions and arranged in a trie; a node holds the operators whose
// precondition ends there and one child per next precondition fact. A lookup descends only into
// children whose fact is true, so it touches the operators whose precondition holds plus a
// small part of the trie. Negative preconditions are checked at the leaves.
#pragma once

#include <vector>

#include "planner/ground_task.h"
#include "planner/heuristics/state_view.h"

namespace fleetplan::planner {

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const GroundTask& task);

  // Appends the operators applicable in `state` to `out` (in ascending operator order within a
  // trie node; callers must not rely on any particular order).
  void applicable_operators(const StateView& state, std::vector<OperatorId>& out) const;
  int num_nodes() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Node {
    std::vector<OperatorId> operators;             // precondition complete here
    std::vector<std::pair<FactId, int>> children;  // next precondition fact -> node
  };
  int build(std::vector<OperatorId>::const_iterator begin,
            std::vector<OperatorId>::const_iterator end, std::size_t depth);

  const GroundTask& task_;
  std::vector<Node> nodes_;
  mutable std::vector<int> stack_;
};

}  // namespace fleetplan::planner
