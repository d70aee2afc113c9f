// Writing plans in the IPC format, as Fast Downward writes them:
//   (move truck1 depot0 market2)
//   ...
//   ; cost = 12 (unit cost)        or  ; cost = 40 (general cost)
#pragma once

#include <string>
#include <vector>

#include "planner/ground_task.h"

namespace fleetplan::planner {

std::string format_plan(const GroundTask& task, const std::vector<OperatorId>& plan);

// Writes atomically (a temporary file renamed over `path`), so that a reader never sees half a
// plan; throws FileError if the file cannot be written.
void write_plan_file(const std::string& path, const GroundTask& task,
                     const std::vector<OperatorId>& plan);

}  // namespace fleetplan::planner
