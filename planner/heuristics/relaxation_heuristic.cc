#include "planner/heuristics/relaxation_heuristic.h"

#include <algorithm>

namespace fleetplan::planner {

RelaxationExploration::RelaxationExploration(const GroundTask& task, CostType cost_type,
                                             RelaxedOrder order)
    : relaxed_(task, cost_type, order),
      props_(relaxed_.num_props()),
      op_state_(relaxed_.ops().size()),
      is_goal_(relaxed_.num_props(), 0) {
  // With Fast Downward's orders, its simplification too: they decide the same ties.
  const std::vector<char> dominated =
      order.fast_downward ? dominated_effects(relaxed_) : std::vector<char>{};
  effect_offsets_.push_back(0);
  for (const RelaxedOperator& op : relaxed_.ops()) {
    initial_sum_state_.push_back({op.num_pre(), op.cost});
    initial_max_state_.push_back({op.num_pre(), 0});
    op_cost_.push_back(op.cost);
    for (int k = op.eff_begin; k < op.eff_end; ++k) {
      if (dominated.empty() || !dominated[k]) {
        effects_.push_back(relaxed_.eff_begin(op)[k - op.eff_begin]);
      }
    }
    effect_offsets_.push_back(static_cast<int>(effects_.size()));
  }
  for (PropId g : relaxed_.goal()) {
    if (!is_goal_[g]) ++num_goal_props_;
    is_goal_[g] = 1;
  }
}

int RelaxationExploration::explore(const StateView& state, Combine combine, bool stop_at_goals) {
  return combine == Combine::kSum ? explore_impl<Combine::kSum>(state, stop_at_goals)
                                  : explore_impl<Combine::kMax>(state, stop_at_goals);
}

template <RelaxationExploration::Combine kCombine>
int RelaxationExploration::explore_impl(const StateView& state, bool stop_at_goals) {
  std::fill(props_.begin(), props_.end(), PropState{kRelaxedInfinity, -1});
  const auto& initial = kCombine == Combine::kSum ? initial_sum_state_ : initial_max_state_;
  std::copy(initial.begin(), initial.end(), op_state_.begin());
  queue_.clear();
  PropState* const props = props_.data();
  OpState* const op_state = op_state_.data();
  const int* const offsets = effect_offsets_.data();
  const PropId* const effects = effects_.data();
  const auto fire = [&](int op_index) {
    int cost = op_state[op_index].cost;  // h^add: the operator's cost is in already
    if constexpr (kCombine == Combine::kMax) {
      cost = std::min(cost + op_cost_[op_index], kRelaxedInfinity);
    }
    for (const PropId* e = effects + offsets[op_index]; e != effects + offsets[op_index + 1]; ++e) {
      PropState& target = props[*e];
      if (cost < target.cost) {
        target.cost = cost;
        target.supporter = op_index;
        queue_.push(cost, *e);
      }
    }
  };
  relaxed_.state_props(state, state_props_);
  for (PropId p : state_props_) {
    props[p].cost = 0;
    queue_.push(0, p);
  }
  for (int op_index : relaxed_.unconditioned_ops()) fire(op_index);

  int goals_left = num_goal_props_;
  if (stop_at_goals && goals_left == 0) return 0;
  int cost = 0;
  PropId p = 0;
  while (queue_.pop(cost, p)) {
    if (cost > props[p].cost) continue;  // stale entry
    if (stop_at_goals && is_goal_[p] && --goals_left == 0) break;
    for (const int* c = relaxed_.consumers_begin(p); c != relaxed_.consumers_end(p); ++c) {
      OpState& o = op_state[*c];
      if constexpr (kCombine == Combine::kSum) {
        o.cost = std::min(o.cost + cost, kRelaxedInfinity);
      } else {
        o.cost = std::max(o.cost, cost);
      }
      if (--o.unsatisfied == 0) fire(*c);
    }
  }
  int goal_cost = 0;
  for (PropId g : relaxed_.goal()) {
    if (props[g].cost == kRelaxedInfinity) return kRelaxedInfinity;
    if constexpr (kCombine == Combine::kSum) {
      goal_cost = std::min(goal_cost + props[g].cost, kRelaxedInfinity);
    } else {
      goal_cost = std::max(goal_cost, props[g].cost);
    }
  }
  return goal_cost;
}

bool RelaxationExploration::goal_reachable(const StateView& state) {
  return explore(state, Combine::kMax, true) != kRelaxedInfinity;
}

int AdditiveHeuristic::compute(const StateView& state, int, std::vector<OperatorId>*) {
  const int h = exploration_.explore(state, RelaxationExploration::Combine::kSum, true);
  return h == kRelaxedInfinity ? kDeadEnd : h;
}

int MaxHeuristic::compute(const StateView& state, int, std::vector<OperatorId>*) {
  const int h = exploration_.explore(state, RelaxationExploration::Combine::kMax, true);
  return h == kRelaxedInfinity ? kDeadEnd : h;
}

FFHeuristic::FFHeuristic(const GroundTask& task, CostType cost_type, RelaxedOrder order)
    : exploration_(task, cost_type, order),
      marked_op_(exploration_.relaxed().ops().size(), 0),
      marked_prop_(exploration_.relaxed().num_props(), 0) {}

int FFHeuristic::compute(const StateView& state, int, std::vector<OperatorId>* preferred) {
  const int h_add = exploration_.explore(state, RelaxationExploration::Combine::kSum, true);
  if (h_add == kRelaxedInfinity) return kDeadEnd;
  const RelaxedTask& relaxed = exploration_.relaxed();
  const auto& ops = relaxed.ops();

  // Backchain from the goal through the cheapest achievers (h^add supporters), iteratively.
  touched_ops_.clear();
  touched_props_.clear();
  stack_.assign(relaxed.goal().begin(), relaxed.goal().end());
  while (!stack_.empty()) {
    const PropId p = stack_.back();
    stack_.pop_back();
    if (marked_prop_[p]) continue;
    marked_prop_[p] = 1;
    touched_props_.push_back(p);
    const int s = exploration_.supporter(p);
    if (s < 0 || marked_op_[s]) continue;
    marked_op_[s] = 1;
    touched_ops_.push_back(s);
    const RelaxedOperator& op = ops[s];
    for (const PropId* q = relaxed.pre_begin(op); q != relaxed.pre_end(op); ++q) {
      if (!marked_prop_[*q]) stack_.push_back(*q);
    }
  }
  for (PropId p : touched_props_) marked_prop_[p] = 0;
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
