// Named planner configurations (as Fast Downward's aliases) and the entry point that runs one on
// a ground task.
//
//   lama-first   lazy GBFS, h^FF + landmark count, preferred operators, unit costs (default)
//   lama         anytime: lama-first, then lazy weighted A* w=5,3,2,1 on cost+1, bounded by the
//                best plan so far, until the time limit or until w=1 proves the plan optimal
//   gbfs-ff      eager GBFS, h^FF with preferred operators
//   astar-lmcut  A* with LM-cut (optimal)
//   astar-blind  A* with the blind heuristic (optimal, for small tasks and tests)
// plus smaller ones useful for tests and comparisons (see config_help()).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "planner/ground_task.h"
#include "planner/search/search_algorithm.h"

namespace fleetplan::planner {

struct PlannerOptions {
  std::string config = "lama-first";
  double time_limit_s = 0;          // 0: none
  std::size_t memory_limit_mb = 0;  // 0: none
  double progress_interval_s = 5;
  // Called with every plan found, better than the previous one (anytime configurations call it
  // several times). May be empty.
  std::function<void(const std::vector<OperatorId>& plan, long long cost)> on_plan;
};

struct PlannerResult {
  std::vector<OperatorId> plan;  // the best plan found
  long long cost = 0;
  int plans_found = 0;
  bool proved_optimal = false;  // an optimal configuration, or an anytime one that exhausted
  SearchStatistics statistics;  // summed over the iterations
};

// The names of the configurations, the default first.
std::vector<std::string> config_names();
// One line per configuration: "name  description", for --help.
std::string config_help();
bool is_config(const std::string& name);

// Runs configuration `options.config` on `task`. Throws InputError for an unknown name,
// Unsolvable when the task is proved unsolvable (also when its goal is unreachable in the
// delete relaxation, detected before search), LimitReached when a limit is hit before any plan
// is found. An anytime configuration that hits the limit after a plan returns its best plan.
PlannerResult run_planner(const GroundTask& task, const PlannerOptions& options);

}  // namespace fleetplan::planner
