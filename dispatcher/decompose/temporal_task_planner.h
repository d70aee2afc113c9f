// The temporal branch of plan_task (task_planner.h): a task whose domain declares durative
// actions is planned by the temporal planner (planner/temporal), its plan checked by the
// temporal validator on the lifted task, and its graph built by build_temporal_action_graph.
// Same PlannedTask, same failure reasons as the classical branch.
#pragma once

#include <string>

#include "dispatcher/decompose/task_planner.h"

namespace fleetplan::dispatcher {

// Whether the domain text declares a `:durative-action` (temporal_files.h
// is_temporal_domain, on a text). Throws SyntaxError as the front end does.
bool is_temporal_domain_text(const std::string& domain_text, const std::string& domain_name);

// Fills `out` (plan, graph, statistics; ok, or failure kInternal when the plan does not
// validate). Throws the planner's typed exceptions, which plan_task maps to failure reasons.
void plan_temporal_task(const TaskPlanRequest& request, const DecomposeMapping& mapping,
                        const std::string& domain_text, const std::string& problem_text,
                        const std::string& problem_name, PlannedTask& out);

}  // namespace fleetplan::dispatcher
