// The temporal branch of plan_task (task_planner.h): a task whose domain declares durative
// actions is planned by the temporal planner (planner/temporal), its plan checked by the
// temporal validator on the lifted task, and its graph built by build_temporal_action_graph.
// Same PlannedTask, same failure reasons as the classical branch.
#pragma once

#include <string>

#include "dispatcher/decompose/task_planner.h"
#include "planner/pddl/ast.h"

namespace fleetplan::dispatcher {

// Fills `out` (plan, graph, statistics; ok, or failure kInternal when the plan does not
// validate) for a task of a domain that declares durative actions, from the parsed files.
// Throws the planner's typed exceptions, which plan_task maps to failure reasons.
void plan_temporal_task(const TaskPlanRequest& request, const DecomposeMapping& mapping,
                        const planner::pddl::ast::Domain& domain,
                        const planner::pddl::ast::Problem& problem, PlannedTask& out);

}  // namespace fleetplan::dispatcher
