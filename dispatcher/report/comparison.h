// Helpers the table and the JSON report share when several policies ran on one scenario.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dispatcher/sim/result.h"

namespace fleetplan::dispatcher {

// The run of `policy`, or nullptr.
const SimulationResult* find_policy(const std::vector<SimulationResult>& results,
                                    const std::string& policy);

// (value - reference) / reference in percent; nullopt when the reference is 0 (no change is
// measurable against nothing).
std::optional<double> percent_change(double reference, double value);

// A policy's total waiting time against greedy's, in percent (the paper's headline: -80% for its
// auction, `auction-paper`, on experiment 2). nullopt unless both ran and greedy waited.
std::optional<double> wait_change_vs_greedy(const std::vector<SimulationResult>& results,
                                            const std::string& policy);

// "total waiting time against greedy: auction -100.0%, auction-paper -81.5%" and a newline, for
// the auctions that ran; empty if none did (or greedy did not run, or never waited).
std::string format_wait_changes(const std::vector<SimulationResult>& results);

// Whether any task of the run is an emergency (emergency_response means nothing otherwise).
bool has_emergency_tasks(const SimulationResult& result);

}  // namespace fleetplan::dispatcher
