// The two heuristics that need no relaxation: blind and goal count.
#pragma once

#include <string>
#include <vector>

#include "planner/heuristics/heuristic.h"

namespace fleetplan::planner {

// 0 on goal states, otherwise the cheapest operator cost (admissible, as Fast Downward's blind).
class BlindHeuristic : public Heuristic {
 public:
  BlindHeuristic(const GroundTask& task, CostType cost_type);
  int compute(const StateView& state, int state_id, std::vector<OperatorId>* preferred) override;
  std::string name() const override { return "blind"; }

 private:
  const GroundTask* task_;
  int min_cost_ = 0;
};

// The number of goal literals the state does not satisfy.
class GoalCountHeuristic : public Heuristic {
 public:
  explicit GoalCountHeuristic(const GroundTask& task) : task_(&task) {}
  int compute(const StateView& state, int state_id, std::vector<OperatorId>* preferred) override;
  std::string name() const override { return "goalcount"; }

 private:
  const GroundTask* task_;
};

}  // namespace fleetplan::planner
