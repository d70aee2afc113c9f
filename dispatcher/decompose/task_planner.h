// Per-task plan instances: one task's PDDL problem -> parse, ground, search, validate,
// decompose -> the task's action graph over abstract robots.
//
// Each call is an isolated instance: it reads its own files (or texts), builds its own lifted
// and ground task and search state, and shares nothing mutable with any other call, so that
// several tasks can be planned at once on a thread pool (task_plan_pool.h). It never throws for
// a bad task: an unsolvable, failing or malformed one comes back with ok == false and the
// reason, so that the other tasks carry on.
#pragma once

#include <string>
#include <vector>

#include "dispatcher/model/decompose_mapping.h"
#include "dispatcher/model/task_plan.h"

namespace fleetplan::dispatcher {

PlannedTask plan_task(const TaskPlanRequest& request, const DecomposeMapping& mapping);

}  // namespace fleetplan::dispatcher
