// The delete relaxation over literals that RHW landmarks are computed on.
//
// Fast Downward's landmark factories see a finite-domain task, where "f is false" is a value of
// f's variable like any other, so they find landmarks such as "the robot is not parked" or "the
// cell is free" (a precondition (not (gripper-obstacle x y)) of every put). Here that is done by
// giving every basic fact f two propositions: f itself (id f) and "not f" (id num_facts + f),
// reached initially when f is false and added by every operator that deletes f. Negative
// conditions on basic facts become "not f" preconditions; negative conditions on derived facts
// are relaxed away (dropped: reachability only grows, so the landmarks stay sound).
// As in RelaxedTask, an operator is one relaxed operator for its precondition and its
// unconditional effects, and each conditional effect one more, whose precondition is the effect
// condition plus a "fired" proposition of the operator; axioms are relaxed operators too.
#pragma once

#include <vector>

#include "planner/ground_task.h"

namespace fleetplan::planner {

struct LiteralOperator {
  int pre_begin = 0, pre_end = 0;
  int eff_begin = 0, eff_end = 0;
  OperatorId op = -1;  // -1 for an axiom
  bool is_conditional = false;
  int num_pre() const { return pre_end - pre_begin; }
};

class LiteralTask {
 public:
  // init: the facts true initially, derived ones included.
  LiteralTask(const GroundTask& task, const std::vector<FactId>& init);

  int num_facts() const { return num_facts_; }
  int num_props() const { return num_props_; }
  // The proposition "not f", and back.
  int negation(FactId f) const { return num_facts_ + f; }
  bool is_literal(int p) const { return p < 2 * num_facts_; }
  // FactId encoding of a literal proposition for Landmark::facts: f, or ~f for "not f".
  FactId encode(int p) const { return p < num_facts_ ? p : ~(p - num_facts_); }

  const std::vector<LiteralOperator>& ops() const { return ops_; }
  const int* pre_begin(const LiteralOperator& op) const { return pre_.data() + op.pre_begin; }
  const int* pre_end(const LiteralOperator& op) const { return pre_.data() + op.pre_end; }
  const int* eff_begin(const LiteralOperator& op) const { return eff_.data() + op.eff_begin; }
  const int* eff_end(const LiteralOperator& op) const { return eff_.data() + op.eff_end; }
  const int* consumers_begin(int p) const { return consumers_.data() + consumer_offsets_[p]; }
  const int* consumers_end(int p) const { return consumers_.data() + consumer_offsets_[p + 1]; }
  const std::vector<int>& unconditioned_ops() const { return unconditioned_; }
  const std::vector<int>& achievers(int p) const { return achievers_[p]; }
  const std::vector<int>& initial() const { return initial_; }
  // The relaxed operator of ground operator o's precondition and unconditional effects.
  const LiteralOperator& main_op(OperatorId o) const { return ops_[main_op_[o]]; }

 private:
  void add_op(std::vector<int> pre, std::vector<int> eff, OperatorId op, bool conditional);
  std::vector<int> literals(const Condition& c) const;

  const GroundTask* task_;
  int num_facts_ = 0;
  int num_props_ = 0;
  std::vector<LiteralOperator> ops_;
  std::vector<int> pre_, eff_;
  std::vector<int> consumer_offsets_, consumers_, unconditioned_;
  std::vector<std::vector<int>> achievers_;
  std::vector<int> initial_;
  std::vector<int> main_op_;
};

}  // namespace fleetplan::planner
