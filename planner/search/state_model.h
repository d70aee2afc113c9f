// The transition system search explores: initial state, applicable operators, successor states,
// goal test, on packed states with derived facts kept up to date.
#pragma once

#include <span>
#include <vector>

#include "planner/ground_task.h"
#include "planner/heuristics/state_view.h"
#include "planner/search/axiom_evaluator.h"
#include "planner/search/successor_generator.h"

namespace fleetplan::planner {

class StateModel {
 public:
  explicit StateModel(const GroundTask& task);

  const GroundTask& task() const { return task_; }
  int words_per_state() const { return words_; }

  std::vector<StateWord> initial_state();
  void applicable_operators(const StateView& state, std::vector<OperatorId>& out) const {
    successors_.applicable_operators(state, out);
  }
  // Writes the successor of `state` under `op` into `out` (words_per_state() words). Effect
  // conditions are evaluated in `state`; an add wins over a delete of the same fact.
  void apply(const StateView& state, OperatorId op, std::span<StateWord> out);
  bool is_goal(const StateView& state) const { return state.satisfies(task_.goal); }

 private:
  const GroundTask& task_;
  int words_;
  SuccessorGenerator successors_;
  AxiomEvaluator axioms_;
  std::vector<FactId> adds_, deletes_;
};

}  // namespace fleetplan::planner
