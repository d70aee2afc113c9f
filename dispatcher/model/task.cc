// Action graphs on Boost.Graph: validation (cycles name their actions), topological order.
#include "dispatcher/model/task.h"

#include <fmt/format.h>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/depth_first_search.hpp>
#include <boost/graph/topological_sort.hpp>

#include <algorithm>
#include <iterator>
#include <optional>
#include <stdexcept>

namespace fleetplan::dispatcher {
namespace {

using Digraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
using Vertex = Digraph::vertex_descriptor;
using Edge = Digraph::edge_descriptor;

Digraph build_graph(const ActionGraph& graph) {
  const int n = static_cast<int>(graph.actions.size());
  Digraph digraph(n);
  for (const auto& [pred, succ] : graph.edges) {
    if (pred < 0 || pred >= n || succ < 0 || succ >= n) {
      throw std::invalid_argument(fmt::format(
          "ordering edge {} -> {}: action index out of range (0..{})", pred, succ, n - 1));
    }
    boost::add_edge(pred, succ, digraph);
  }
  return digraph;
}

// Records the DFS tree (parents) and the first back edge, which closes a cycle.
class CycleFinder : public boost::default_dfs_visitor {
 public:
  CycleFinder(std::vector<Vertex>* parent, std::optional<Edge>* back_edge)
      : parent_(parent), back_edge_(back_edge) {}
  void tree_edge(Edge e, const Digraph& g) {
    (*parent_)[boost::target(e, g)] = boost::source(e, g);
  }
  void back_edge(Edge e, const Digraph&) {
    if (!*back_edge_) *back_edge_ = e;
  }

 private:
  std::vector<Vertex>* parent_;
  std::optional<Edge>* back_edge_;
};

}  // namespace

void ActionGraph::validate() const {
  const Digraph digraph = build_graph(*this);
  std::vector<Vertex> parent(actions.size());
  std::optional<Edge> back;
  boost::depth_first_search(digraph, boost::visitor(CycleFinder(&parent, &back)));
  if (!back) return;
  // The back edge u -> v closes the tree path v -> ... -> u.
  const Vertex u = boost::source(*back, digraph);
  const Vertex v = boost::target(*back, digraph);
  std::vector<std::string> names;
  for (Vertex w = u; w != v; w = parent[w]) names.push_back(actions[w].name);
  names.push_back(actions[v].name);
  std::reverse(names.begin(), names.end());
  names.push_back(actions[v].name);
  throw std::invalid_argument(
      fmt::format("the action graph has a cycle: {}", fmt::join(names, " -> ")));
}

std::vector<int> ActionGraph::topological_order() const {
  validate();
  const Digraph digraph = build_graph(*this);
  std::vector<Vertex> reversed;
  boost::topological_sort(digraph, std::back_inserter(reversed));
  return std::vector<int>(reversed.rbegin(), reversed.rend());
}

std::vector<std::vector<int>> ActionGraph::predecessors() const {
  std::vector<std::vector<int>> result(actions.size());
  for (const auto& [pred, succ] : edges) {
    if (pred < 0 || succ < 0 || pred >= static_cast<int>(actions.size()) ||
        succ >= static_cast<int>(actions.size())) {
      throw std::invalid_argument(
          fmt::format("ordering edge {} -> {}: action index out of range", pred, succ));
    }
    result[succ].push_back(pred);
  }
  return result;
}

}  // namespace fleetplan::dispatcher
