#include "planner/heuristics/lm_cut.h"

#include <algorithm>
#include <functional>

#include "planner/heuristics/relaxation_heuristic.h"

namespace fleetplan::planner {

LmCutHeuristic::LmCutHeuristic(const GroundTask& task, CostType cost_type)
    : relaxed_(task, cost_type) {
  const RelaxedTask& relaxed = relaxed_;
  num_facts_ = relaxed.num_facts();
  init_prop_ = relaxed.num_props();
  goal_prop_ = relaxed.num_props() + 1;
  num_props_ = relaxed.num_props() + 2;
  for (const RelaxedOperator& r : relaxed.ops()) {
    Op op;
    op.pre.assign(relaxed.pre_begin(r), relaxed.pre_end(r));
    if (op.pre.empty()) op.pre.push_back(init_prop_);
    op.eff.assign(relaxed.eff_begin(r), relaxed.eff_end(r));
    op.base_cost = r.cost;
    ops_.push_back(std::move(op));
  }
  Op goal_op;
  goal_op.pre = relaxed.goal();
  if (goal_op.pre.empty()) goal_op.pre.push_back(init_prop_);
  goal_op.eff = {goal_prop_};
  ops_.push_back(std::move(goal_op));

  consumers_.assign(num_props_, {});
  achievers_.assign(num_props_, {});
  for (int i = 0; i < static_cast<int>(ops_.size()); ++i) {
    for (PropId p : ops_[i].pre) consumers_[p].push_back(i);
    for (PropId p : ops_[i].eff) achievers_[p].push_back(i);
  }
  cost_.resize(ops_.size());
  pcf_.resize(ops_.size());
  unsatisfied_.resize(ops_.size());
  hmax_.resize(num_props_);
  in_zone_.resize(num_props_);
  reached_.resize(num_props_);
}

int LmCutHeuristic::compute_hmax(const StateView& state) {
  std::fill(hmax_.begin(), hmax_.end(), kRelaxedInfinity);
  std::fill(pcf_.begin(), pcf_.end(), -1);
  for (std::size_t i = 0; i < ops_.size(); ++i) {
    unsatisfied_[i] = static_cast<int>(ops_[i].pre.size());
  }
  heap_.clear();
  const auto push = [&](int cost, PropId p) {
    heap_.emplace_back(cost, p);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  };
  hmax_[init_prop_] = 0;
  push(0, init_prop_);
  relaxed_.state_props(state, state_props_);
  for (PropId p : state_props_) {
    hmax_[p] = 0;
    push(0, p);
  }
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    const auto [c, p] = heap_.back();
    heap_.pop_back();
    if (c > hmax_[p]) continue;
    for (int o : consumers_[p]) {
      if (--unsatisfied_[o] != 0) continue;
      // Popped in order of h^max: the last precondition reached is a maximal one.
      pcf_[o] = p;
      const int reach = std::min(c + cost_[o], kRelaxedInfinity);
      for (PropId e : ops_[o].eff) {
        if (reach < hmax_[e]) {
          hmax_[e] = reach;
          push(reach, e);
        }
      }
    }
  }
  return hmax_[goal_prop_];
}

int LmCutHeuristic::compute(const StateView& state, int, std::vector<OperatorId>*) {
  for (std::size_t i = 0; i < ops_.size(); ++i) cost_[i] = ops_[i].base_cost;
  if (compute_hmax(state) == kRelaxedInfinity) return kDeadEnd;
  int h = 0;
  while (hmax_[goal_prop_] != 0) {
    // Goal zone: backwards from the goal through zero-cost operators, along choice functions.
    std::fill(in_zone_.begin(), in_zone_.end(), 0);
    in_zone_[goal_prop_] = 1;
    queue_.assign(1, goal_prop_);
    while (!queue_.empty()) {
      const PropId p = queue_.back();
      queue_.pop_back();
      for (int o : achievers_[p]) {
        if (cost_[o] != 0 || pcf_[o] < 0 || in_zone_[pcf_[o]]) continue;
        in_zone_[pcf_[o]] = 1;
        queue_.push_back(pcf_[o]);
      }
    }
    // Forward from the state, never entering the zone; operators into the zone form the cut.
    std::fill(reached_.begin(), reached_.end(), 0);
    queue_.clear();
    reached_[init_prop_] = 1;
    queue_.push_back(init_prop_);
    for (PropId p : state_props_) {
      reached_[p] = 1;
      queue_.push_back(p);
    }
    cut_.clear();
    while (!queue_.empty()) {
      const PropId p = queue_.back();
      queue_.pop_back();
      for (int o : consumers_[p]) {
        if (pcf_[o] != p) continue;
        bool into_zone = false;
        for (PropId e : ops_[o].eff) into_zone = into_zone || in_zone_[e];
        if (into_zone) {
          cut_.push_back(o);
          continue;
        }
        for (PropId e : ops_[o].eff) {
          if (!reached_[e]) {
            reached_[e] = 1;
            queue_.push_back(e);
          }
        }
      }
    }
    int cut_cost = kRelaxedInfinity;
    for (int o : cut_) cut_cost = std::min(cut_cost, cost_[o]);
    if (cut_.empty() || cut_cost <= 0) break;  // cannot happen with a correct h^max
    h += cut_cost;
    for (int o : cut_) cost_[o] -= cut_cost;
    update_hmax();
  }
  return h;
}

// After the cut operators got cheaper, h^max values can only fall: propagate the decreases
// from their effects in Dijkstra order instead of recomputing everything.
void LmCutHeuristic::update_hmax() {
  heap_.clear();
  const auto relax_op = [&](int o) {
    int max_pre = 0;
    PropId arg = -1;
    for (PropId p : ops_[o].pre) {
      if (hmax_[p] > max_pre || arg < 0) {
        max_pre = hmax_[p];
        arg = p;
      }
    }
    if (max_pre == kRelaxedInfinity) return;
    pcf_[o] = arg;
    const int reach = std::min(max_pre + cost_[o], kRelaxedInfinity);
    for (PropId e : ops_[o].eff) {
      if (reach < hmax_[e]) {
        hmax_[e] = reach;
        heap_.emplace_back(reach, e);
        std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
      }
    }
  };
  for (int o : cut_) relax_op(o);
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    const auto [c, p] = heap_.back();
    heap_.pop_back();
    if (c > hmax_[p]) continue;
    for (int o : consumers_[p]) {
      // Only operators whose maximal precondition may have fallen need a look.
      if (pcf_[o] == p || pcf_[o] < 0) relax_op(o);
    }
  }
}

}  // namespace fleetplan::planner
