#include "planner/normalize/stratify.h"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

#include "planner/errors.h"

namespace fleetplan::planner {

namespace {

struct Dependency {
  int from = 0;  // the predicate used in a body
  int to = 0;    // the head
  bool negative = false;
  const NormalAxiom* axiom = nullptr;
};

}  // namespace

void stratify(NormalizedTask& task) {
  const int n = static_cast<int>(task.predicates.size());
  std::vector<Dependency> deps;
  for (const auto& ax : task.axioms) {
    for (const auto& l : ax.body) {
      if (l.kind != Literal::Kind::kAtom || !task.predicates[l.predicate].is_derived) continue;
      deps.push_back({l.predicate, ax.predicate, l.negated, &ax});
    }
  }

  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  Graph graph(n);
  for (const auto& d : deps) boost::add_edge(d.from, d.to, graph);
  std::vector<int> component(n);
  boost::strong_components(graph, component.data());
  for (const auto& d : deps) {
    if (d.negative && component[d.from] == component[d.to]) {
      throw SemanticError(d.axiom->where,
                          "derived predicates are not stratified: '" + task.predicates[d.to].name +
                              "' depends on the negation of '" + task.predicates[d.from].name +
                              "', which depends on it in turn (a cycle through negation)");
    }
  }

  // Longest path with weight 1 on negative edges; no cycle has positive weight (checked above),
  // so n rounds of relaxation reach the fixpoint.
  std::vector<int> layer(n, 0);
  for (int round = 0; round <= n; ++round) {
    bool changed = false;
    for (const auto& d : deps) {
      const int need = layer[d.from] + (d.negative ? 1 : 0);
      if (layer[d.to] < need) {
        layer[d.to] = need;
        changed = true;
      }
    }
    if (!changed) break;
  }
  task.num_axiom_layers = 0;
  for (int p = 0; p < n; ++p) {
    if (task.predicates[p].is_derived) {
      task.predicates[p].layer = layer[p];
      task.num_axiom_layers = std::max(task.num_axiom_layers, layer[p] + 1);
    } else {
      task.predicates[p].layer = -1;
    }
  }
}

}  // namespace fleetplan::planner
