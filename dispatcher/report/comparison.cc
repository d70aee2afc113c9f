#include "dispatcher/report/comparison.h"

#include <fmt/format.h>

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

std::optional<double> wait_change_vs_greedy(const std::vector<SimulationResult>& results,
                                            const std::string& policy) {
  const SimulationResult* run = find_policy(results, policy);
  const SimulationResult* greedy = find_policy(results, "greedy");
  if (!run || !greedy) return std::nullopt;
  return percent_change(greedy->metrics.total_wait, run->metrics.total_wait);
}

std::string format_wait_changes(const std::vector<SimulationResult>& results) {
  std::string parts;
  for (const char* policy : {"auction", "auction-paper"}) {
    if (const auto change = wait_change_vs_greedy(results, policy)) {
      parts += fmt::format("{}{} {:+.1f}%", parts.empty() ? "" : ", ", policy, *change);
    }
  }
  return parts.empty() ? parts : "total waiting time against greedy: " + parts + "\n";
}

bool has_emergency_tasks(const SimulationResult& result) {
  return std::any_of(result.tasks.begin(), result.tasks.end(),
                     [](const TaskOutcome& t) { return t.emergency; });
}

}  // namespace fleetplan::dispatcher
