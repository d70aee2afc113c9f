// A simple temporal network of difference constraints over time points, kept consistent
// incrementally (POPF / OPTIC check one at every search state).
//
// Node 0 is the origin, time 0. Every constraint is `x_to >= x_from + min_gap` (an upper bound
// `x_to - x_from <= hi` is `x_from >= x_to - hi`). propagate() computes the earliest time of every
// node by Bellman-Ford relaxation of those lower bounds from the current ones - adding
// constraints only raises them, so a child network starts from its parent's times - and reports
// an inconsistency (a positive cycle, or the origin pushed after 0) as false.
#pragma once

#include <vector>

namespace fleetplan::planner::temporal {

class SimpleTemporalNetwork {
 public:
  SimpleTemporalNetwork() : earliest_(1, 0.0) {}

  int add_node() {
    earliest_.push_back(0.0);
    return static_cast<int>(earliest_.size()) - 1;
  }
  int num_nodes() const { return static_cast<int>(earliest_.size()); }

  // x_to >= x_from + min_gap
  void add_min_gap(int from, int to, double min_gap) { edges_.push_back({from, to, min_gap}); }
  // lo <= x_to - x_from <= hi (hi may be infinite)
  void add_bounds(int from, int to, double lo, double hi);

  bool propagate();
  double earliest(int node) const { return earliest_[node]; }

 private:
  struct Edge {
    int from, to;
    double weight;
  };
  std::vector<Edge> edges_;
  std::vector<double> earliest_;
};

}  // namespace fleetplan::planner::temporal
