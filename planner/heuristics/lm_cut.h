// LM-cut (Helmert & Domshlak 2009): an admissible heuristic for optimal planning.
//
// Repeatedly: compute h^max under the residual costs, pick for each relaxed operator the
// precondition with the largest h^max (its precondition choice function), find the "goal zone"
// (propositions that reach the goal through zero-cost operators along those choices), cut the
// operators leading from the part reachable from the state into the goal zone, add the cheapest
// cut cost to h and subtract it from every cut operator; stop when h^max of the goal is 0.
// Axioms (cost 0) and conditional effects (cost 0 parts behind a "fired" proposition, see
// relaxed_task.h) keep the estimate admissible.
#pragma once

#include <string>
#include <vector>

#include "planner/heuristics/heuristic.h"
#include "planner/heuristics/relaxed_task.h"

namespace fleetplan::planner {

class LmCutHeuristic : public Heuristic {
 public:
  LmCutHeuristic(const GroundTask& task, CostType cost_type);
  int compute(const StateView& state, int state_id, std::vector<OperatorId>* preferred) override;
  std::string name() const override { return "lmcut"; }

 private:
  struct Op {
    std::vector<PropId> pre;  // never empty: the artificial init proposition stands in
    std::vector<PropId> eff;
    int base_cost = 0;
  };
  // h^max with the residual costs; fills hmax_ and pcf_. Returns h^max of the goal.
  int compute_hmax(const StateView& state);
  void update_hmax();

  RelaxedTask relaxed_;  // kept for state_props()
  std::vector<PropId> state_props_;
  std::vector<Op> ops_;
  std::vector<std::vector<int>> consumers_;  // per proposition
  std::vector<std::vector<int>> achievers_;  // per proposition
  int num_facts_ = 0;
  PropId init_prop_ = 0, goal_prop_ = 0;
  int num_props_ = 0;

  std::vector<int> cost_, hmax_, pcf_, unsatisfied_;
  std::vector<char> in_zone_, reached_;
  std::vector<std::pair<int, PropId>> heap_;
  std::vector<PropId> queue_;
  std::vector<int> cut_;
};

}  // namespace fleetplan::planner
