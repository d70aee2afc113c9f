// bench_workload's runs and what its tables compare (README.md here): one simulated run per
// seed and policy, a family's runs, and the metrics of the win rates.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "workload.h"

namespace fleetplan::dispatcher::bench {

inline const std::string kReference = "auction";  // the policy whose win rates are reported

// One simulated run: a seed of a family under a policy.
struct Run {
  std::uint64_t seed = 0;
  std::string policy;
  int robots = 0;
  int tasks = 0;
  int tasks_done = 0;
  double total_wait = 0;
  double mean_completion = 0;    // over done tasks (Metrics::mean_completion)
  double summed_completion = 0;  // sum over done tasks of completion - release
  double summed_bound = 0;       // sum over the same tasks of their lower bounds
  int deadline_misses = 0;
  double makespan = 0;
  double mean_response = 0;
  double emergency_response = 0;
  int actions_not_done = 0;
  double cpu_seconds = 0;
  std::vector<std::string> violations;
  std::vector<std::string> not_done;  // "task: reason" of the first actions not done
  // Mean completion / mean lower bound over the done tasks; -1 when none is done.
  double bound_ratio() const { return summed_bound > 0 ? summed_completion / summed_bound : -1; }
  // Small instances (kOptimumRobots, kOptimumTasks, no emergencies): the clairvoyant optimum of
  // the seed's scenario (bench/optimum), the same for every policy; -1 when not computed.
  // optimum_mean: robots may set off towards a task before its release (they know it is
  // coming); online_optimum_mean: only once it is released, as any dispatcher's robots.
  double optimum_mean = -1;
  double online_optimum_mean = -1;
  bool optimum_proven = false;
  // Mean completion / that optimum's, when every task was done; -1 otherwise.
  double optimum_ratio(bool online = false) const {
    const double optimum = online ? online_optimum_mean : optimum_mean;
    return optimum > 0 && tasks_done == tasks ? mean_completion / optimum : -1;
  }
};

// A metric the win rates compare.
struct MetricSpec {
  std::string key;
  std::string heading;
  bool higher_is_better = false;
  double (*get)(const Run&) = nullptr;
};

inline const std::vector<MetricSpec>& win_metrics() {
  static const std::vector<MetricSpec> metrics{
      {"tasks_done", "done", true, [](const Run& r) { return double(r.tasks_done); }},
      {"total_wait", "wait", false, [](const Run& r) { return r.total_wait; }},
      {"mean_completion", "mean compl", false, [](const Run& r) { return r.mean_completion; }},
      {"summed_completion", "sum compl", false, [](const Run& r) { return r.summed_completion; }},
      {"deadline_misses", "misses", false, [](const Run& r) { return double(r.deadline_misses); }},
      {"makespan", "makespan", false, [](const Run& r) { return r.makespan; }},
  };
  return metrics;
}

// "No worse" allows a relative tolerance, so that equal figures computed in another order still
// tie.
inline bool no_worse(double ours, double theirs, bool higher_is_better) {
  constexpr double kTolerance = 1e-9;
  const double slack = kTolerance * std::max(std::abs(ours), std::abs(theirs));
  return higher_is_better ? ours >= theirs - slack : ours <= theirs + slack;
}

// All runs of one family: runs[seed index][policy index].
struct FamilyResult {
  WorkloadFamily family;
  std::vector<std::vector<Run>> runs;
  std::vector<std::string> infeasible;  // generator bugs: tasks no robot can do
  double wall_seconds = 0;
};

}  // namespace fleetplan::dispatcher::bench
