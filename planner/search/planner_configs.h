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
#include <memory>
#include <string>
#include <vector>

#include "planner/ground/variable_order.h"
#include "planner/ground_task.h"
#include "planner/heuristics/heuristic.h"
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

// One search phase of a configuration: the heuristics it owns and how to search with them
// (options.heuristics and options.preferred point into `owned`).
struct SearchPhase {
  // Fast Downward's orders, computed once for the heuristics and the search that share them.
  std::unique_ptr<TieBreakingOrder> order;
  std::vector<std::unique_ptr<Heuristic>> owned;
  SearchOptions options;
  bool lazy = false;
  // The last phase of an anytime configuration: every later phase number gives this one again
  // (run_planner repeats it while it finds better plans).
  bool repeats = false;

  Heuristic* add(std::unique_ptr<Heuristic> h, bool preferred);
  std::unique_ptr<SearchAlgorithm> make(const GroundTask& task) const;
};

// Builds phase `i` (from 0) of configuration `name` for `task` exactly as run_planner() does
// (limits and bound aside); false when the configuration has no such phase. Throws InputError
// for an unknown name. For checks of a configuration's heuristics on known states.
bool config_phase(const GroundTask& task, const std::string& name, int i, SearchPhase& phase);

// Runs configuration `options.config` on `task`. Throws InputError for an unknown name,
// Unsolvable when the task is proved unsolvable (also when its goal is unreachable in the
// delete relaxation, detected before search; the message says when the proof rests on dead
// ends of the delete relaxation, naming the heuristics or counting the states pruned),
// LimitReached when a limit is hit before any plan is found. An anytime configuration that hits
// the limit after a plan returns its best plan.
PlannerResult run_planner(const GroundTask& task, const PlannerOptions& options);

}  // namespace fleetplan::planner
