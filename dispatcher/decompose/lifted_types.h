// Type questions the graph builders ask of a domain (action_graph_builder.cc for sequential
// plans, temporal_graph_builder.cc for temporal ones): which objects are robots, which
// parameter is an action's location (decompose_mapping.h).
#pragma once

#include <string>
#include <vector>

#include "planner/lifted_task.h"

namespace fleetplan::dispatcher {

// Type indices of `names` in the task; names the domain does not declare are skipped (a domain
// without robots simply has no actors).
std::vector<int> type_indices(const planner::LiftedTask& task,
                              const std::vector<std::string>& names);

// Whether `type` is one of `ancestors` or a subtype of one.
bool is_of(const planner::LiftedTask& task, int type, const std::vector<int>& ancestors);

// A parameter is of a location type when every type of its union is.
bool parameter_is_of(const planner::LiftedTask& task, const planner::Variable& parameter,
                     const std::vector<int>& ancestors);

// The index of the parameter named `name` (e.g. "?to"), or -1.
int parameter_named(const std::vector<planner::Variable>& parameters, const std::string& name);

// The first parameter of a location type, or -1.
int first_location_parameter(const planner::LiftedTask& task,
                             const std::vector<planner::Variable>& parameters,
                             const std::vector<int>& location_types);

}  // namespace fleetplan::dispatcher
