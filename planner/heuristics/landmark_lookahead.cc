#include "planner/heuristics/landmark_lookahead.h"

#include <algorithm>
#include <deque>

namespace fleetplan::planner {
namespace {

// The value of `group` among `facts` (a condition), -1 if none of them is in the group.
int value_in(const std::vector<std::vector<std::pair<int, int>>>& groups_of_fact,
             const std::vector<FactId>& facts, int group) {
  for (FactId f : facts) {
    for (const auto& [g, v] : groups_of_fact[f]) {
      if (g == group) return v;
    }
  }
  return -1;
}

}  // namespace

GroupTransitionGraphs::GroupTransitionGraphs(const GroundTask& task,
                                             const std::vector<char>& in_init)
    : groups_of_fact_(task.num_facts()) {
  for (const std::vector<FactId>& group : task.mutex_groups) {
    const bool usable = group.size() >= 2 && std::all_of(group.begin(), group.end(), [&](FactId f) {
                          return f >= 0 && f < task.num_facts() && !task.facts[f].is_derived;
                        });
    if (!usable) continue;
    Graph g;
    g.facts = group;
    const int n = static_cast<int>(group.size());
    g.successors.assign(n + 1, {});
    g.from_any.assign(n + 1, 0);
    g.init = n;
    for (int v = 0; v < n; ++v) {
      groups_of_fact_[group[v]].emplace_back(static_cast<int>(graphs_.size()), v);
      if (in_init[group[v]]) g.init = v;
    }
    graphs_.push_back(std::move(g));
  }
  std::vector<int> touched;
  for (const GroundOperator& op : task.operators) {
    touched.clear();
    for (const GroundEffect& e : op.effects) {
      for (const auto& [gi, v] : groups_of_fact_[e.fact]) touched.push_back(gi);
    }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (int gi : touched) {
      Graph& g = graphs_[gi];
      const int none = static_cast<int>(g.facts.size());
      const int pre = value_in(groups_of_fact_, op.precondition.pos, gi);
      bool sure_add = false;
      for (const GroundEffect& e : op.effects) {
        if (!e.is_add || !e.condition.empty()) continue;
        for (const auto& [g2, v] : groups_of_fact_[e.fact]) sure_add = sure_add || g2 == gi;
      }
      for (const GroundEffect& e : op.effects) {
        for (const auto& [g2, v] : groups_of_fact_[e.fact]) {
          if (g2 != gi) continue;
          int source = pre >= 0 ? pre : value_in(groups_of_fact_, e.condition.pos, gi);
          if (e.is_add) {
            if (source < 0) {
              g.from_any[v] = 1;
            } else if (source != v) {
              g.successors[source].push_back(v);
            }
          } else if (!sure_add && (source < 0 || source == v)) {
            g.successors[v].push_back(none);  // deletes v, and may add nothing of the group
          }
        }
      }
    }
  }
  for (Graph& g : graphs_) {
    g.size = static_cast<long long>(g.successors.size());
    for (std::vector<int>& s : g.successors) {
      std::sort(s.begin(), s.end());
      s.erase(std::unique(s.begin(), s.end()), s.end());
      g.size += static_cast<long long>(s.size());
    }
  }
}

bool GroupTransitionGraphs::connected(const Graph& g, const std::vector<char>& excluded,
                                      int target) const {
  if (excluded[g.init]) return false;
  std::vector<char> seen = excluded;
  std::deque<int> open{g.init};
  seen[g.init] = 1;
  bool any_done = false;
  const auto visit = [&](int v) {
    if (!seen[v]) {
      seen[v] = 1;
      open.push_back(v);
    }
  };
  while (!open.empty() && !seen[target]) {
    const int c = open.front();
    open.pop_front();
    for (int s : g.successors[c]) visit(s);
    if (!any_done) {
      any_done = true;
      for (std::size_t v = 0; v < g.from_any.size(); ++v) {
        if (g.from_any[v]) visit(static_cast<int>(v));
      }
    }
  }
  return seen[target] && !excluded[target];
}

std::vector<FactId> GroupTransitionGraphs::crucial_values(FactId f,
                                                          const std::vector<char>& reached,
                                                          long long* work) const {
  std::vector<FactId> out;
  for (const auto& [gi, target] : groups_of_fact_[f]) {
    const Graph& g = graphs_[gi];
    const int n = static_cast<int>(g.facts.size());
    if (g.init == target) continue;
    // Values unreachable before f cannot be on a path to it ("none" always can).
    std::vector<char> excluded(n + 1, 0);
    for (int v = 0; v < n; ++v) excluded[v] = v != target && !reached[g.facts[v]];
    for (int v = 0; v < n; ++v) {
      if (v == target || v == g.init || excluded[v]) continue;
      excluded[v] = 1;
      if (!connected(g, excluded, target)) out.push_back(g.facts[v]);
      excluded[v] = 0;
      *work += g.size;
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace fleetplan::planner
