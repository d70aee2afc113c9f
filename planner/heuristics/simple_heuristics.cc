#include "planner/heuristics/simple_heuristics.h"

#include <algorithm>

namespace fleetplan::planner {

BlindHeuristic::BlindHeuristic(const GroundTask& task, CostType cost_type) : task_(&task) {
  bool first = true;
  for (const GroundOperator& op : task.operators) {
    const int c = adjusted_cost(task, op, cost_type);
    min_cost_ = first ? c : std::min(min_cost_, c);
    first = false;
  }
}

int BlindHeuristic::compute(const StateView& state, int, std::vector<OperatorId>*) {
  return state.satisfies(task_->goal) ? 0 : min_cost_;
}

int GoalCountHeuristic::compute(const StateView& state, int, std::vector<OperatorId>*) {
  int unsatisfied = 0;
  for (FactId f : task_->goal.pos) unsatisfied += state.test(f) ? 0 : 1;
  for (FactId f : task_->goal.neg) unsatisfied += state.test(f) ? 1 : 0;
  return unsatisfied;
}

}  // namespace fleetplan::planner
