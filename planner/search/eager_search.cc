#include "planner/search/eager_search.h"

#include "planner/errors.h"
#include "planner/search/open_list.h"
#include "planner/search/search_control.h"

namespace fleetplan::planner {

EagerSearch::EagerSearch(const GroundTask& task, SearchOptions options)
    : task_(task),
      options_(std::move(options)),
      model_(task),
      registry_(task.num_facts()),
      heuristics_(options_.heuristics, options_.preferred, task.num_operators()),
      preferred_flag_(task.num_operators(), 0) {}

std::vector<OpenKey> EagerSearch::keys(long long g, const std::vector<int>& h) const {
  std::vector<OpenKey> k;
  for (int v : h) k.push_back(make_open_key(options_.greedy, options_.weight, g, v));
  return k;
}

SearchResult EagerSearch::search() {
  SearchResult result;
  SearchStatistics& stats = result.statistics;
  SearchControl control(options_.limits, options_.heuristics, stats);
  const int num_h = heuristics_.size();
  AlternationOpenList<StateId> open(num_h, heuristics_.uses_preferred(), options_.boost);
  std::vector<StateWord> succ_bits(model_.words_per_state());
  std::vector<OperatorId> applicable;
  const auto store_h = [&](StateId id) {
    if (h_values_.size() < static_cast<std::size_t>(id + 1) * num_h) {
      h_values_.resize(std::max<std::size_t>((id + 1) * num_h, h_values_.size() * 3 / 2));
    }
    std::copy(heuristics_.values().begin(), heuristics_.values().end(),
              h_values_.begin() + static_cast<std::size_t>(id) * num_h);
  };
  const auto stored_h = [&](StateId id) {
    const auto begin = h_values_.begin() + static_cast<std::size_t>(id) * num_h;
    return std::vector<int>(begin, begin + num_h);
  };

  const std::vector<StateWord> init_bits = model_.initial_state();
  const StateId init = registry_.insert(init_bits).first;
  heuristics_.notify_initial_state(registry_.get(init), init);
  ++stats.evaluated;
  if (!heuristics_.evaluate(registry_.get(init), init, false)) {
    throw Unsolvable(initial_dead_end_message(heuristics_, registry_.get(init), init));
  }
  control.report(heuristics_.values(), 0);
  store_h(init);
  space_[init].status = NodeStatus::kOpen;
  open.insert(init, keys(0, heuristics_.values()), false);

  while (!open.empty()) {
    control.tick();
    const StateId id = open.pop();
    if (space_[id].status != NodeStatus::kOpen) continue;
    space_[id].status = NodeStatus::kClosed;
    ++stats.expanded;
    const StateView state = registry_.get(id);
    if (model_.is_goal(state)) {
      result.solved = true;
      result.plan = space_.trace_path(id);
      result.cost = plan_cost(task_, result.plan);
      break;
    }
    // Preferred operators of this state; evaluating successors overwrites the set's flags.
    for (OperatorId o : preferred_ops_) preferred_flag_[o] = 0;
    preferred_ops_.clear();
    if (heuristics_.uses_preferred() && heuristics_.evaluate(state, id, true)) {
      preferred_ops_ = heuristics_.preferred_operators();
      for (OperatorId o : preferred_ops_) preferred_flag_[o] = 1;
    }
    applicable.clear();
    model_.applicable_operators(state, applicable);
    const long long g = space_[id].g, real_g = space_[id].real_g;
    for (OperatorId op : applicable) {
      control.tick();  // evaluations can be slow (LM-cut): check limits per successor
      const long long succ_real_g = real_g + task_.operators[op].cost;
      if (succ_real_g >= options_.bound) continue;
      const long long succ_g = g + adjusted_cost(task_, task_.operators[op], options_.cost_type);
      model_.apply(registry_.get(id), op, succ_bits);
      const auto [succ, is_new] = registry_.insert(succ_bits);
      ++stats.generated;
      stats.registered_states = registry_.size();
      const StateView succ_state = registry_.get(succ);
      heuristics_.notify_transition(id, op, succ_state, succ);
      const bool preferred = preferred_flag_[op] != 0;
      SearchNode& node = space_[succ];
      if (is_new) {
        node.g = succ_g;
        node.real_g = succ_real_g;
        node.parent = id;
        node.op = op;
        ++stats.evaluated;
        if (!heuristics_.evaluate(succ_state, succ, false)) {
          space_[succ].status = NodeStatus::kDead;
          ++stats.dead_ends;
          continue;
        }
        space_[succ].status = NodeStatus::kOpen;
        store_h(succ);
        open.insert(succ, keys(succ_g, heuristics_.values()), preferred);
        if (control.report(heuristics_.values(), succ_g)) open.boost_preferred();
      } else if (node.status != NodeStatus::kDead && succ_g < node.g) {
        const bool reopen = node.status == NodeStatus::kClosed && options_.reopen_closed;
        node.g = succ_g;
        node.real_g = succ_real_g;
        node.parent = id;
        node.op = op;
        if (node.status == NodeStatus::kOpen || reopen) {
          if (reopen) ++stats.reopened;
          node.status = NodeStatus::kOpen;
          open.insert(succ, keys(succ_g, stored_h(succ)), preferred);
        }
      }
    }
  }
  stats.registered_states = registry_.size();
  stats.seconds = control.elapsed_seconds();
  control.log_statistics(result.solved ? "Solution found" : "Search space exhausted");
  return result;
}

}  // namespace fleetplan::planner
