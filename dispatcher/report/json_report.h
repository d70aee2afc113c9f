// The machine-readable report: one JSON object for one or several policies on one scenario.
//
//   {"scenario": ..., "robots": N, "tasks": N,
//    "policies": [{"policy", "total_wait", "makespan", "mean_completion", "emergency_response",
//                  "deadline_misses", "busy_cv", ..., "robots": [...], "tasks": [...],
//                  "unfinished": [...]}],
//    "comparison": {"wait_change_auction_vs_greedy_percent": ...,
//                   "wait_change_auction_paper_vs_greedy_percent": ...}}   (those that ran)
//
// Times are minutes; a time that does not exist (no deadline, a task never started) is null.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "dispatcher/model/scenario.h"
#include "dispatcher/sim/result.h"

namespace fleetplan::dispatcher {

// One item of the `policies` array.
nlohmann::ordered_json policy_json(const SimulationResult& result);

nlohmann::ordered_json report_json(const Scenario& scenario,
                                   const std::vector<SimulationResult>& results);

}  // namespace fleetplan::dispatcher
