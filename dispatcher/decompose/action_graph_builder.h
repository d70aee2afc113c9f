// Plan -> action graph: every step of a validated plan becomes one dispatcher Action (capability,
// location, duration, binding group; see decompose_mapping.h), and deorder() gives the ordering
// edges, so that steps that do not depend on each other can run on different robots at once.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "dispatcher/model/decompose_mapping.h"
#include "dispatcher/model/task.h"
#include "planner/errors.h"
#include "planner/ground_task.h"
#include "planner/lifted_task.h"

namespace fleetplan::dispatcher {

// A step that the mapping cannot turn into an action (no location parameter, an object without
// a place). An input error: the scenario's mapping or the problem must change.
class DecomposeError : public planner::InputError {
 public:
  using planner::InputError::InputError;
};

struct GraphBuildOptions {
  // The task's own durations by schema name; they win over the mapping's.
  std::map<std::string, double> durations;
};

// `plan` indexes `ground`'s operators; `ground` was grounded from `lifted`. Action names are the
// schema names, with "-2", "-3", ... for the second and later steps of one schema. Throws
// DecomposeError.
ActionGraph build_action_graph(const planner::LiftedTask& lifted, const planner::GroundTask& ground,
                               const std::vector<planner::OperatorId>& plan,
                               const DecomposeMapping& mapping,
                               const GraphBuildOptions& options = {});

}  // namespace fleetplan::dispatcher
