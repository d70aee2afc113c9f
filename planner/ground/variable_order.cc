#include "planner/ground/variable_order.h"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>
#include <deque>
#include <map>
#include <numeric>
#include <string_view>
#include <unordered_map>
#include <utility>


namespace fleetplan::planner {
namespace {

// The translator's choice of variables among the mutex groups (its GroupCoverQueue): groups
// sorted by their facts' names; repeatedly the group with the most facts not yet covered, the
// last one among equals (a stack per size, where a group that shrank is pushed again); its facts
// leave every other group. Unlike choose_variables (the grounder's, lowest index first), the
// tie-breaking matters here: where groups overlap (depot's lifting(h, c) is in the hoist's group
// and the crate's) it decides which variable a fact belongs to.
std::vector<std::vector<FactId>> translator_variables(const GroundTask& task) {
  const auto by_name = [&](FactId a, FactId b) { return task.facts[a].name < task.facts[b].name; };
  std::vector<std::vector<FactId>> groups = task.mutex_groups;
  for (auto& g : groups) std::sort(g.begin(), g.end(), by_name);
  std::sort(groups.begin(), groups.end(), [&](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), by_name);
  });
  std::vector<std::vector<int>> groups_of_fact(task.num_facts());
  std::vector<int> size(groups.size());
  std::size_t max_size = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (FactId f : groups[g]) groups_of_fact[f].push_back(static_cast<int>(g));
    size[g] = static_cast<int>(groups[g].size());
    max_size = std::max(max_size, groups[g].size());
  }
  std::vector<std::vector<int>> by_size(max_size + 1);
  for (std::size_t g = 0; g < groups.size(); ++g) by_size[size[g]].push_back(static_cast<int>(g));
  std::vector<char> covered(task.num_facts(), 0);
  std::vector<std::vector<FactId>> chosen;
  while (max_size > 1) {
    std::vector<int>& stack = by_size[max_size];
    if (stack.empty()) {
      --max_size;
      continue;
    }
    const int g = stack.back();
    stack.pop_back();
    if (static_cast<std::size_t>(size[g]) != max_size) {
      by_size[size[g]].push_back(g);  // shrank since it was filed
      continue;
    }
    std::vector<FactId> variable;
    for (FactId f : groups[g]) {
      if (covered[f]) continue;
      covered[f] = 1;
      variable.push_back(f);
      for (int other : groups_of_fact[f]) --size[other];
    }
    chosen.push_back(std::move(variable));
  }
  return chosen;
}

// Variables in the translator's initial order: the chosen mutex groups and one binary variable
// per other fluent fact, sorted by their facts' names; derived facts last.
std::vector<int> initial_variables(const GroundTask& task, int& num_vars) {
  const int n = task.num_facts();
  std::vector<std::vector<FactId>> vars = translator_variables(task);
  std::vector<char> covered(n, 0);
  for (const auto& v : vars) {
    for (FactId f : v) covered[f] = 1;
  }
  for (FactId f = 0; f < n; ++f) {
    if (!covered[f] && !task.facts[f].is_derived) vars.push_back({f});
  }
  std::vector<std::vector<std::string_view>> names(vars.size());
  for (std::size_t v = 0; v < vars.size(); ++v) {
    for (FactId f : vars[v]) names[v].push_back(task.facts[f].name);
    std::sort(names[v].begin(), names[v].end());
  }
  std::vector<int> order(vars.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return names[a] < names[b]; });
  std::vector<int> var_of(n, -1);
  num_vars = 0;
  for (int v : order) {
    for (FactId f : vars[v]) var_of[f] = num_vars;
    ++num_vars;
  }
  for (FactId f = 0; f < n; ++f) {
    if (task.facts[f].is_derived) var_of[f] = num_vars++;
  }
  return var_of;
}

// Edge weights of the causal graph: one per (source variable, effect) pair, as
// variable_order.py counts them; per source, its targets in ascending order.
using WeightedGraph = std::vector<std::vector<std::pair<int, int>>>;

WeightedGraph causal_graph(const GroundTask& task, const std::vector<int>& var_of, int num_vars) {
  // Counted in a dense matrix when it is small (the common case, and much faster than a map per
  // variable on tasks with 100,000 operators), else in one hash map.
  constexpr long long kDenseLimit = 1LL << 22;
  const bool dense = static_cast<long long>(num_vars) * num_vars <= kDenseLimit;
  std::vector<int> matrix(dense ? static_cast<std::size_t>(num_vars) * num_vars : 0, 0);
  std::unordered_map<long long, int> sparse;
  std::vector<int> sources, targets;
  const auto vars_of = [&](const Condition& c, std::vector<int>& out) {
    for (FactId f : c.pos) out.push_back(var_of[f]);
    for (FactId f : c.neg) out.push_back(var_of[f]);
  };
  const auto add_edges = [&](const std::vector<int>& from, int to) {
    for (int s : from) {
      if (s == to) continue;
      if (dense) {
        ++matrix[static_cast<std::size_t>(s) * num_vars + to];
      } else {
        ++sparse[static_cast<long long>(s) * num_vars + to];
      }
    }
  };
  for (const GroundOperator& op : task.operators) {
    sources.clear();
    vars_of(op.precondition, sources);
    std::sort(sources.begin(), sources.end());
    sources.erase(std::unique(sources.begin(), sources.end()), sources.end());
    // Unconditional effects: one per variable (an add and a delete on one variable are one
    // effect in the finite-domain task).
    targets.clear();
    for (const GroundEffect& e : op.effects) {
      if (e.condition.empty()) targets.push_back(var_of[e.fact]);
    }
    std::sort(targets.begin(), targets.end());
    targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
    for (int t : targets) add_edges(sources, t);
    // Conditional effects: one per (variable, condition).
    std::vector<std::pair<int, const Condition*>> seen;
    for (const GroundEffect& e : op.effects) {
      if (e.condition.empty()) continue;
      const int t = var_of[e.fact];
      const bool repeated = std::any_of(seen.begin(), seen.end(), [&](const auto& s) {
        return s.first == t && s.second->pos == e.condition.pos && s.second->neg == e.condition.neg;
      });
      if (repeated) continue;
      seen.emplace_back(t, &e.condition);
      std::vector<int> from = sources;
      vars_of(e.condition, from);
      add_edges(from, t);
    }
  }
  for (const GroundAxiom& ax : task.axioms) {
    std::vector<int> from;
    vars_of(ax.body, from);
    add_edges(from, var_of[ax.head]);
  }
  WeightedGraph graph(num_vars);
  if (dense) {
    for (int s = 0; s < num_vars; ++s) {
      for (int t = 0; t < num_vars; ++t) {
        const int w = matrix[static_cast<std::size_t>(s) * num_vars + t];
        if (w != 0) graph[s].emplace_back(t, w);
      }
    }
  } else {
    for (const auto& [key, w] : sparse) {
      graph[key / num_vars].emplace_back(static_cast<int>(key % num_vars), w);
    }
    for (auto& edges : graph) std::sort(edges.begin(), edges.end());
  }
  return graph;
}

// variable_order.py's MaxDAG on one strongly connected component: repeatedly the variable with
// the least incoming weight from variables not yet placed (first come, first served among
// equals); an edge into a goal variable counts twice, once with 100000 more, which is never
// taken off again (so goal variables come last).
std::vector<int> order_component(const std::vector<int>& members,
                                 const WeightedGraph& weights,
                                 const std::vector<char>& is_goal_var,
                                 const std::vector<int>& component, int c) {
  std::map<int, long long> incoming;
  for (int v : members) {
    for (const auto& [t, w] : weights[v]) {
      if (component[t] != c) continue;
      incoming[t] += is_goal_var[t] ? 100000LL + 2LL * w : w;
    }
  }
  std::map<long long, std::deque<int>> by_weight;
  for (int v : members) by_weight[incoming[v]].push_back(v);
  std::map<int, char> done;
  std::vector<int> result;
  while (!by_weight.empty()) {
    const auto first = by_weight.begin();
    const long long key = first->first;
    std::deque<int>& entries = first->second;
    int chosen = -1;
    while (!entries.empty() && (chosen < 0 || done[chosen] || key > incoming[chosen])) {
      chosen = entries.front();
      entries.pop_front();
    }
    if (entries.empty()) by_weight.erase(first);
    if (chosen < 0 || done[chosen]) continue;
    done[chosen] = 1;
    result.push_back(chosen);
    for (const auto& [t, w] : weights[chosen]) {
      if (component[t] != c || done[t] || w == 0) continue;
      // A goal variable has two edges from here (w and 100000 + w): each gives back w.
      for (int k = 0; k < (is_goal_var[t] ? 2 : 1); ++k) {
        incoming[t] -= w;
        by_weight[incoming[t]].push_back(t);
      }
    }
  }
  return result;
}

}  // namespace

TieBreakingOrder fast_downward_order(const GroundTask& task) {
  TieBreakingOrder order;
  int num_vars = 0;
  const std::vector<int> var_of = initial_variables(task, num_vars);
  const WeightedGraph weights = causal_graph(task, var_of, num_vars);

  // Strongly connected components, visited from variable 0 up with targets in ascending order
  // (as the translator's Tarjan): Boost numbers them sinks first, so the topological order is
  // by falling number, and inside a component by discovery time.
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  Graph graph(num_vars);
  for (int v = 0; v < num_vars; ++v) {
    for (const auto& [t, w] : weights[v]) boost::add_edge(v, t, graph);
  }
  std::vector<int> component(num_vars), discover(num_vars), root(num_vars);
  std::vector<boost::default_color_type> color(num_vars);
  const int num_components = static_cast<int>(boost::strong_components(
      graph, component.data(), boost::root_map(root.data()).discover_time_map(discover.data())
                                   .color_map(color.data())));
  std::vector<std::vector<int>> members(num_components);
  for (int v = 0; v < num_vars; ++v) members[component[v]].push_back(v);
  std::vector<char> is_goal_var(num_vars, 0);
  for (FactId f : task.goal.pos) is_goal_var[var_of[f]] = 1;
  for (FactId f : task.goal.neg) is_goal_var[var_of[f]] = 1;

  std::vector<int> var_rank(num_vars, 0);
  int next = 0;
  for (int c = num_components - 1; c >= 0; --c) {
    std::vector<int>& m = members[c];
    if (m.size() == 1) {
      var_rank[m[0]] = next++;
      continue;
    }
    std::sort(m.begin(), m.end(), [&](int a, int b) { return discover[a] < discover[b]; });
    for (int v : order_component(m, weights, is_goal_var, component, c)) var_rank[v] = next++;
  }
  order.fact_rank.resize(task.num_facts());
  for (FactId f = 0; f < task.num_facts(); ++f) order.fact_rank[f] = var_rank[var_of[f]];

  // Operators: names first, then precondition variable sequences (stable: names break ties).
  const int num_ops = task.num_operators();
  std::vector<OperatorId> ops(num_ops);
  std::iota(ops.begin(), ops.end(), 0);
  std::stable_sort(ops.begin(), ops.end(), [&](OperatorId a, OperatorId b) {
    return task.operators[a].name < task.operators[b].name;
  });
  order.name_rank.resize(num_ops);
  for (int i = 0; i < num_ops; ++i) order.name_rank[ops[i]] = i;
  std::vector<std::vector<int>> pre_vars(num_ops);
  for (OperatorId o = 0; o < num_ops; ++o) {
    const Condition& pre = task.operators[o].precondition;
    for (FactId f : pre.pos) pre_vars[o].push_back(var_rank[var_of[f]]);
    for (FactId f : pre.neg) pre_vars[o].push_back(var_rank[var_of[f]]);
    std::sort(pre_vars[o].begin(), pre_vars[o].end());
    pre_vars[o].erase(std::unique(pre_vars[o].begin(), pre_vars[o].end()), pre_vars[o].end());
  }
  std::stable_sort(ops.begin(), ops.end(),
                   [&](OperatorId a, OperatorId b) { return pre_vars[a] < pre_vars[b]; });
  order.operator_rank.resize(num_ops);
  for (int i = 0; i < num_ops; ++i) order.operator_rank[ops[i]] = i;
  return order;
}

}  // namespace fleetplan::planner
