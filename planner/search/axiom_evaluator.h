// Derived facts: the stratified fixpoint of the task's axioms over a state.
//
// Layer by layer (GroundTask::axioms is sorted by layer), every derived fact starts false and
// axioms fire until nothing changes. Negative body literals may only refer to facts of lower
// layers or basic facts, which are final by then (negation as failure). Counter-based
// propagation keeps one layer linear in the size of its axioms.
#pragma once

#include <span>
#include <vector>

#include "planner/ground_task.h"
#include "planner/heuristics/state_view.h"

namespace fleetplan::planner {

class AxiomEvaluator {
 public:
  explicit AxiomEvaluator(const GroundTask& task);

  // Recomputes every derived fact of `bits` from its basic facts.
  void evaluate(std::span<StateWord> bits);
  bool has_axioms() const { return !axioms_.empty(); }

 private:
  const std::vector<GroundAxiom>& axioms_;
  std::vector<FactId> derived_facts_;
  std::vector<int> layer_begin_;                  // axiom index where each layer starts
  std::vector<std::vector<int>> body_consumers_;  // per fact: axioms with it in body.pos
  std::vector<int> unsatisfied_;
  std::vector<FactId> queue_;
};

}  // namespace fleetplan::planner
