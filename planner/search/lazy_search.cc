#include "planner/search/lazy_search.h"

#include <algorithm>

#include "planner/errors.h"
#include "planner/ground/variable_order.h"
#include "planner/search/open_list.h"
#include "planner/search/search_control.h"

namespace fleetplan::planner {

LazySearch::LazySearch(const GroundTask& task, SearchOptions options)
    : task_(task),
      options_(std::move(options)),
      model_(task),
      registry_(task.num_facts()),
      heuristics_(options_.heuristics, options_.preferred, task.num_operators()) {
  for (const GroundOperator& op : task.operators) {
    real_cost_.push_back(op.cost);
    search_cost_.push_back(adjusted_cost(task, op, options_.cost_type));
  }
  using Order = SearchOptions::SuccessorOrder;
  if (options_.successor_order == Order::kName ||
      options_.successor_order == Order::kFastDownward) {
    const TieBreakingOrder computed =
        options_.order != nullptr ? TieBreakingOrder{} : fast_downward_order(task);
    const TieBreakingOrder& order = options_.order != nullptr ? *options_.order : computed;
    successor_rank_ =
        options_.successor_order == Order::kName ? order.name_rank : order.operator_rank;
  }
}

SearchResult LazySearch::search() {
  SearchResult result;
  SearchStatistics& stats = result.statistics;
  SearchControl control(options_.limits, options_.heuristics, stats);
  const bool use_preferred = heuristics_.uses_preferred();
  AlternationOpenList<Entry> open(heuristics_.size(), use_preferred, options_.boost);
  std::vector<StateWord> succ_bits(model_.words_per_state());
  std::vector<OperatorId> applicable;
  std::vector<OpenKey> keys(heuristics_.size());
  std::vector<int> current_h;

  const std::vector<StateWord> init_bits = model_.initial_state();
  StateId current = registry_.insert(init_bits).first;
  heuristics_.notify_initial_state(registry_.get(current), current);
  ++stats.evaluated;
  if (!heuristics_.evaluate(registry_.get(current), current, use_preferred)) {
    throw Unsolvable(initial_dead_end_message(heuristics_, registry_.get(current), current));
  }
  control.report(heuristics_.values(), 0);
  space_[current].status = NodeStatus::kOpen;

  while (true) {
    // Expand `current`, whose heuristic values and preferred operators heuristics_ holds.
    space_[current].status = NodeStatus::kClosed;
    ++stats.expanded;
    const StateView state = registry_.get(current);
    if (model_.is_goal(state)) {
      result.solved = true;
      result.plan = space_.trace_path(current);
      result.cost = plan_cost(task_, result.plan);
      break;
    }
    current_h = heuristics_.values();
    applicable.clear();
    model_.applicable_operators(state, applicable);
    if (!successor_rank_.empty()) {
      std::sort(applicable.begin(), applicable.end(), [&](OperatorId a, OperatorId b) {
        return successor_rank_[a] < successor_rank_[b];
      });
    } else if (options_.successor_order == SearchOptions::SuccessorOrder::kOperatorId) {
      std::sort(applicable.begin(), applicable.end());
    }
    const long long g = space_[current].g, real_g = space_[current].real_g;
    for (OperatorId op : applicable) {
      if (real_g + real_cost_[op] >= options_.bound) continue;
      const long long succ_g = g + search_cost_[op];
      for (int i = 0; i < heuristics_.size(); ++i) {
        keys[i] = make_open_key(options_.greedy, options_.weight, succ_g, current_h[i]);
      }
      open.insert({current, op}, keys, use_preferred && heuristics_.is_preferred(op));
    }

    // Fetch the next state worth expanding.
    StateId next = kNoState;
    while (next == kNoState) {
      if (open.empty()) break;
      control.tick();
      const Entry e = open.pop();
      model_.apply(registry_.get(e.parent), e.op, succ_bits);
      const auto [succ, is_new] = registry_.insert(succ_bits);
      ++stats.generated;
      stats.registered_states = registry_.size();
      const StateView succ_state = registry_.get(succ);
      const long long succ_g = space_[e.parent].g + search_cost_[e.op];
      const long long succ_real_g = space_[e.parent].real_g + real_cost_[e.op];
      SearchNode& node = space_[succ];
      const bool reopen =
          !is_new && options_.reopen_closed && node.status != NodeStatus::kDead && succ_g < node.g;
      // A state seen before that is not reopened is never evaluated or expanded again, so
      // path-dependent heuristics need not hear about this path to it.
      if (!is_new && !reopen) continue;
      heuristics_.notify_transition(e.parent, e.op, succ_state, succ);
      if (reopen) ++stats.reopened;
      node.g = succ_g;
      node.real_g = succ_real_g;
      node.parent = e.parent;
      node.op = e.op;
      ++stats.evaluated;
      if (!heuristics_.evaluate(succ_state, succ, use_preferred)) {
        space_[succ].status = NodeStatus::kDead;
        ++stats.dead_ends;
        continue;
      }
      space_[succ].status = NodeStatus::kOpen;
      if (control.report(heuristics_.values(), succ_g)) open.boost_preferred();
      next = succ;
    }
    if (next == kNoState) break;
    current = next;
  }
  stats.registered_states = registry_.size();
  stats.seconds = control.elapsed_seconds();
  control.log_statistics(result.solved ? "Solution found" : "Search space exhausted");
  return result;
}

}  // namespace fleetplan::planner
