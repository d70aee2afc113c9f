// The delete relaxation of a GroundTask, in flat arrays shared by every relaxation heuristic.
//
// - Propositions are the task's facts, plus one artificial "operator fired" proposition per
//   operator with conditional effects.
// - One relaxed operator per ground operator: its positive precondition, its unconditional adds,
//   its cost. A conditional add effect becomes its own relaxed operator of cost 0 whose
//   precondition is the effect condition plus the "fired" proposition of its operator. Paying
//   the operator once for all its effects keeps h^max and LM-cut admissible (a real application
//   fires all its conditional effects for one cost), unlike one full-cost copy per effect.
// - Axioms are relaxed operators of cost 0 (operator id -1).
// - Deletes are dropped: the relaxation only gains facts. A negative condition "not f" on a basic
//   fact gets its own proposition (as Fast Downward's binary SAS+ variables): true where f is
//   false, added by every operator that deletes f (unless it also adds f unconditionally).
// - A negative condition on a derived fact d (how the grounder compiles universal conditions:
//   forall x P(x) becomes "not d" with d <- not P(x)) would make the relaxation blind if dropped.
//   As Fast Downward's translator does, "not d" gets its own proposition, true in a state where
//   d is false and derived by the negated axioms of d (the DNF of the conjunction of its negated
//   bodies; given up, i.e. relaxed to true, when the DNF grows too large).
// - Orders follow Fast Downward's (planner/ground/variable_order.h): relaxed operators by operator
//   name, each one's effects and a state's propositions by variable. Explorations break ties
//   among equally cheap supporters by the order they meet them, and h^FF's relaxed plan - hence
//   its value and preferred operators - follows the supporters: with the same orders, lama-first
//   expands what Fast Downward's does (transport p19: 32,492 vs 32,491).
#pragma once

#include <vector>

#include "planner/ground/variable_order.h"
#include "planner/ground_task.h"
#include "planner/heuristics/heuristic.h"

namespace fleetplan::planner {

using PropId = int;

struct RelaxedOperator {
  int pre_begin = 0, pre_end = 0;  // into RelaxedTask::pre_props
  int eff_begin = 0, eff_end = 0;  // into RelaxedTask::eff_props
  int cost = 0;                    // adjusted cost (CostType)
  OperatorId op = -1;              // ground operator, -1 for axioms
  bool is_conditional = false;     // a conditional-effect part of `op` (cost 0)
  int num_pre() const { return pre_end - pre_begin; }
};
static_assert(sizeof(RelaxedOperator) == 28, "keep relaxed operators small");

// The order of relaxed operators and state propositions, which decides ties between equally
// cheap supporters: Fast Downward's (the default; computed here unless the caller passes the
// one it has already, as a LAMA phase shares one between its heuristics and its search), or the
// task's own (operator id, fact id; the temporal planner's, whose search was tuned with it, and
// any caller that only asks what is reachable).
struct RelaxedOrder {
  bool fast_downward = true;
  const TieBreakingOrder* precomputed = nullptr;  // with fast_downward: this one, if given

  static RelaxedOrder task() { return {false, nullptr}; }
  static RelaxedOrder of(const TieBreakingOrder& order) { return {true, &order}; }
};

class RelaxedTask {
 public:
  RelaxedTask(const GroundTask& task, CostType cost_type,
              RelaxedOrder order = {});

  int num_props() const { return num_props_; }
  int num_facts() const { return num_facts_; }
  const std::vector<RelaxedOperator>& ops() const { return ops_; }
  const std::vector<PropId>& goal() const { return goal_; }

  const PropId* pre_begin(const RelaxedOperator& op) const {
    return pre_props_.data() + op.pre_begin;
  }
  const PropId* pre_end(const RelaxedOperator& op) const { return pre_props_.data() + op.pre_end; }
  const PropId* eff_begin(const RelaxedOperator& op) const {
    return eff_props_.data() + op.eff_begin;
  }
  const PropId* eff_end(const RelaxedOperator& op) const { return eff_props_.data() + op.eff_end; }

  // Relaxed operators having `p` in their precondition.
  const int* consumers_begin(PropId p) const { return consumers_.data() + consumer_offsets_[p]; }
  const int* consumers_end(PropId p) const { return consumers_.data() + consumer_offsets_[p + 1]; }
  // Relaxed operators with an empty precondition (applicable in every state).
  const std::vector<int>& unconditioned_ops() const { return unconditioned_; }
  // Relaxed operators that add `p`.
  const std::vector<int>& achievers(PropId p) const { return achievers_[p]; }

  const GroundTask& task() const { return *task_; }

  // The propositions true in `state`: its facts, plus "not d" for every false derived d that
  // has such a proposition.
  void state_props(const StateView& state, std::vector<PropId>& out) const;
  // The same for the task's initial state (derived facts evaluated here, naively).
  std::vector<PropId> initial_props() const;
  // The "not d" proposition of derived fact d, or -1.
  PropId negation_of(FactId d) const { return negation_[d]; }

 private:
  void add_op(std::vector<PropId> pre, std::vector<PropId> eff, int cost, OperatorId op,
              bool conditional);
  void build_negated_axioms(const GroundTask& task);
  // pos, plus the "not d" propositions of the negative derived literals of `c`.
  std::vector<PropId> relaxed_condition(const Condition& c) const;

  const GroundTask* task_;
  int num_facts_ = 0;
  int num_props_ = 0;
  std::vector<RelaxedOperator> ops_;
  std::vector<PropId> pre_props_, eff_props_;
  std::vector<int> consumer_offsets_, consumers_;
  std::vector<int> unconditioned_;
  std::vector<std::vector<int>> achievers_;
  std::vector<PropId> goal_;
  std::vector<PropId> negation_;                            // per fact
  std::vector<std::pair<FactId, PropId>> negated_derived_;  // (d, "not d")
  std::vector<std::vector<PropId>> negated_bodies_;         // per "not d": DNF, built first
  std::vector<PropId> negated_heads_;
  std::vector<int> prop_rank_;  // per proposition: its variable's rank (fact props and "not f")
  bool sort_state_props_ = false;
};

// Fast Downward's simplification of its relaxation heuristics' unary operators (one per operator
// and effect): an effect of a relaxed operator is dominated when another relaxed operator adds
// the same proposition for no more cost from a subset of its precondition (a strict subset, or
// the same precondition and a cheaper cost or an earlier place in the order of operators). A
// dominated effect never makes a proposition cheaper, so h^add and h^max are unchanged without
// it; but it never becomes a supporter either, which decides h^FF's relaxed plan when achievers
// tie (parcprinter: a sheet leaves the merger by the move that keeps its side up, not by the
// one that turns it over as well). As there, strict subsets are tried only for preconditions of
// at most five propositions. Returns a flag per entry of the effect arrays (indexed by
// RelaxedOperator::eff_begin onwards).
std::vector<char> dominated_effects(const RelaxedTask& relaxed);

}  // namespace fleetplan::planner
