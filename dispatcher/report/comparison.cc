#include "dispatcher/report/comparison.h"

#include <algorithm>
#include <cmath>

namespace fleetplan::dispatcher {

const SimulationResult* find_policy(const std::vector<SimulationResult>& results,
                                    const std::string& policy) {
  auto it = std::find_if(results.begin(), results.end(),
                         [&](const SimulationResult& r) { return r.policy == policy; });
  return it == results.end() ? nullptr : &*it;
}

std::optional<double> percent_change(double reference, double value) {
  if (std::abs(reference) < 1e-12) return std::nullopt;
  return (value - reference) / reference * 100.0;
}

std::optional<double> wait_change_auction_vs_greedy(const std::vector<SimulationResult>& results) {
  const SimulationResult* auction = find_policy(results, "auction");
  const SimulationResult* greedy = find_policy(results, "greedy");
  if (!auction || !greedy) return std::nullopt;
  return percent_change(greedy->metrics.total_wait, auction->metrics.total_wait);
}

bool has_emergency_tasks(const SimulationResult& result) {
  return std::any_of(result.tasks.begin(), result.tasks.end(),
                     [](const TaskOutcome& t) { return t.emergency; });
}

}  // namespace fleetplan::dispatcher
