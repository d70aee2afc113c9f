// The heuristics of one search, evaluated together on a state: their values, whether the state
// is a dead end, and the union of their preferred operators.
#pragma once

#include <string>
#include <vector>

#include "planner/heuristics/heuristic.h"
#include "planner/search/state_registry.h"

namespace fleetplan::planner {

class HeuristicSet {
 public:
  HeuristicSet(const std::vector<Heuristic*>& heuristics, const std::vector<Heuristic*>& preferred,
               int num_operators);

  // Evaluates every heuristic; false if one of them proves `state` a dead end (the others are
  // then not computed). With `want_preferred`, is_preferred() answers for this state afterwards.
  bool evaluate(const StateView& state, StateId id, bool want_preferred);
  const std::vector<int>& values() const { return values_; }
  bool is_preferred(OperatorId op) const { return preferred_flag_[op] != 0; }
  // The preferred operators of the last evaluation (sorted, unique).
  const std::vector<OperatorId>& preferred_operators() const { return preferred_ops_; }
  bool uses_preferred() const { return !preferred_.empty(); }
  // After evaluate() returned false for `state`: the names of every heuristic that calls it a
  // dead end, ", "-separated. evaluate() stops at the first; the later ones are computed now.
  std::string dead_end_names(const StateView& state, StateId id);
  int size() const { return static_cast<int>(heuristics_.size()); }

  void notify_initial_state(const StateView& state, StateId id);
  void notify_transition(StateId parent, OperatorId op, const StateView& child, StateId child_id);

 private:
  std::vector<Heuristic*> heuristics_;
  std::vector<char> gives_preferred_;  // per heuristic
  std::vector<Heuristic*> preferred_;
  std::vector<int> values_;
  std::vector<char> preferred_flag_;
  std::vector<OperatorId> preferred_ops_;
};

// The message of the Unsolvable a search throws when the heuristics of `set`, whose last
// evaluation (of `state`) failed, call its initial state a dead end: every heuristic that
// declares dead ends (h^FF, h^add, h^max, landmark count, LM-cut) sees them in the delete
// relaxation, so the message says so and names them.
std::string initial_dead_end_message(HeuristicSet& set, const StateView& state, StateId id);

}  // namespace fleetplan::planner
