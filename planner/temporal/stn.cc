#include "planner/temporal/stn.h"

#include <cmath>

namespace fleetplan::planner::temporal {

namespace {
// Times are sums of durations and epsilons; compare with a margin far below the epsilon.
constexpr double kSlack = 1e-9;
}  // namespace

void SimpleTemporalNetwork::add_bounds(int from, int to, double lo, double hi) {
  add_min_gap(from, to, lo);
  if (std::isfinite(hi)) add_min_gap(to, from, -hi);
}

bool SimpleTemporalNetwork::propagate() {
  const int n = num_nodes();
  for (int pass = 0; pass <= n; ++pass) {
    bool changed = false;
    for (const Edge& e : edges_) {
      const double candidate = earliest_[e.from] + e.weight;
      if (candidate > earliest_[e.to] + kSlack) {
        earliest_[e.to] = candidate;
        changed = true;
      }
    }
    if (earliest_[0] > kSlack) return false;  // something must happen before time 0
    if (!changed) return true;
  }
  return false;  // still rising after n passes: a positive cycle
}

}  // namespace fleetplan::planner::temporal
