#include "planner/heuristics/relaxation_heuristic.h"

#include <algorithm>
#include <functional>

namespace fleetplan::planner {

RelaxationExploration::RelaxationExploration(const GroundTask& task, CostType cost_type)
    : relaxed_(task, cost_type),
      prop_cost_(relaxed_.num_props()),
      supporter_(relaxed_.num_props()),
      unsatisfied_(relaxed_.ops().size()),
      op_cost_(relaxed_.ops().size()) {
  for (const RelaxedOperator& op : relaxed_.ops()) initial_unsatisfied_.push_back(op.num_pre());
}

void RelaxationExploration::push(int cost, PropId p) {
  if (cost < kBucketLimit) {
    if (cost >= static_cast<int>(buckets_.size())) buckets_.resize(cost + 1);
    buckets_[cost].push_back(p);
    bucket_ = std::min(bucket_, cost);
    ++queued_;
  } else {
    heap_.emplace_back(cost, p);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  }
}

bool RelaxationExploration::pop(int& cost, PropId& p) {
  if (queued_ > 0) {
    while (buckets_[bucket_].empty()) ++bucket_;
    cost = bucket_;
    p = buckets_[bucket_].back();
    buckets_[bucket_].pop_back();
    --queued_;
    return true;
  }
  if (heap_.empty()) return false;
  std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
  cost = heap_.back().first;
  p = heap_.back().second;
  heap_.pop_back();
  return true;
}

int RelaxationExploration::explore(const StateView& state, Combine combine) {
  const auto& ops = relaxed_.ops();
  std::fill(prop_cost_.begin(), prop_cost_.end(), kRelaxedInfinity);
  std::fill(supporter_.begin(), supporter_.end(), -1);
  std::copy(initial_unsatisfied_.begin(), initial_unsatisfied_.end(), unsatisfied_.begin());
  std::fill(op_cost_.begin(), op_cost_.end(), 0);
  heap_.clear();
  bucket_ = 0;
  const auto fire = [&](int op_index) {
    const RelaxedOperator& op = ops[op_index];
    const int cost = std::min(op_cost_[op_index] + op.cost, kRelaxedInfinity);
    for (const PropId* e = relaxed_.eff_begin(op); e != relaxed_.eff_end(op); ++e) {
      if (cost < prop_cost_[*e]) {
        prop_cost_[*e] = cost;
        supporter_[*e] = op_index;
        push(cost, *e);
      }
    }
  };
  relaxed_.state_props(state, state_props_);
  for (PropId p : state_props_) {
    prop_cost_[p] = 0;
    push(0, p);
  }
  for (int op_index : relaxed_.unconditioned_ops()) fire(op_index);

  int cost = 0;
  PropId p = 0;
  while (pop(cost, p)) {
    if (cost > prop_cost_[p]) continue;  // stale entry
    for (const int* c = relaxed_.consumers_begin(p); c != relaxed_.consumers_end(p); ++c) {
      int& acc = op_cost_[*c];
      acc = combine == Combine::kSum ? std::min(acc + cost, kRelaxedInfinity) : std::max(acc, cost);
      if (--unsatisfied_[*c] == 0) fire(*c);
    }
  }
  int goal_cost = 0;
  for (PropId g : relaxed_.goal()) {
    if (prop_cost_[g] == kRelaxedInfinity) return kRelaxedInfinity;
    goal_cost = combine == Combine::kSum ? std::min(goal_cost + prop_cost_[g], kRelaxedInfinity)
                                         : std::max(goal_cost, prop_cost_[g]);
  }
  return goal_cost;
}

bool RelaxationExploration::goal_reachable(const StateView& state) {
  return explore(state, Combine::kMax) != kRelaxedInfinity;
}

int AdditiveHeuristic::compute(const StateView& state, int, std::vector<OperatorId>*) {
  const int h = exploration_.explore(state, RelaxationExploration::Combine::kSum);
  return h == kRelaxedInfinity ? kDeadEnd : h;
}

int MaxHeuristic::compute(const StateView& state, int, std::vector<OperatorId>*) {
  const int h = exploration_.explore(state, RelaxationExploration::Combine::kMax);
  return h == kRelaxedInfinity ? kDeadEnd : h;
}

FFHeuristic::FFHeuristic(const GroundTask& task, CostType cost_type)
    : exploration_(task, cost_type),
      marked_op_(exploration_.relaxed().ops().size(), 0),
      marked_prop_(exploration_.relaxed().num_props(), 0) {}

int FFHeuristic::compute(const StateView& state, int, std::vector<OperatorId>* preferred) {
  const int h_add = exploration_.explore(state, RelaxationExploration::Combine::kSum);
  if (h_add == kRelaxedInfinity) return kDeadEnd;
  const RelaxedTask& relaxed = exploration_.relaxed();
  const auto& ops = relaxed.ops();

  // Backchain from the goal through the cheapest achievers (h^add supporters).
  std::fill(marked_prop_.begin(), marked_prop_.end(), 0);
  touched_ops_.clear();
  stack_.assign(relaxed.goal().begin(), relaxed.goal().end());
  while (!stack_.empty()) {
    const PropId p = stack_.back();
    stack_.pop_back();
    if (marked_prop_[p]) continue;
    marked_prop_[p] = 1;
    const int s = exploration_.supporter(p);
    if (s < 0 || marked_op_[s]) continue;
    marked_op_[s] = 1;
    touched_ops_.push_back(s);
    const RelaxedOperator& op = ops[s];
    for (const PropId* q = relaxed.pre_begin(op); q != relaxed.pre_end(op); ++q) {
      if (!marked_prop_[*q]) stack_.push_back(*q);
    }
  }
  int h = 0;
  for (int s : touched_ops_) {
    const RelaxedOperator& op = ops[s];
    h = std::min(h + op.cost, kRelaxedInfinity);
    marked_op_[s] = 0;
    if (preferred == nullptr || op.op < 0 || op.is_conditional) continue;
    // Preferred: a relaxed-plan operator whose (relaxed) precondition holds in the state.
    bool applicable = true;
    for (const PropId* q = relaxed.pre_begin(op); q != relaxed.pre_end(op) && applicable; ++q) {
      applicable = exploration_.prop_cost(*q) == 0;
    }
    if (applicable && state.satisfies(relaxed.task().operators[op.op].precondition)) {
      preferred->push_back(op.op);
    }
  }
  return h;
}

}  // namespace fleetplan::planner
