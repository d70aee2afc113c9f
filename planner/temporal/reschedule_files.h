// `fleetplan validate DOMAIN PROBLEM PLAN --reschedule [--durations F] [--separation S]` and
// `fleetplan plan DOMAIN PROBLEM --reschedule ...`: a sequential (classical) plan turned into its
// minimal-makespan partial-order schedule (reschedule.h), printed in the IPC temporal format
// with its makespan.
//
// Durations file (YAML): a map from schema name to the duration of each of its steps, with
// `default` for the others (1 when absent):
//
//   pick-up: 2
//   put-down: 2
//   default: 0.5
#pragma once

#include <map>
#include <string>
#include <vector>

#include "planner/ground_task.h"
#include "planner/lifted_task.h"
#include "planner/temporal/reschedule.h"

namespace fleetplan::planner::temporal {

struct StepDurations {
  std::map<std::string, double> by_schema;  // lower-case schema names
  double fallback = 1;
};

// Throws FileError (unreadable), SyntaxError (not YAML) or SemanticError (a value that is no
// number >= 0, or a schema the task does not have), with the position in the file.
StepDurations read_step_durations(const std::string& path, const LiftedTask& task);

struct RescheduleResult {
  Schedule schedule;
  TemporalPlan plan;  // the schedule in the IPC temporal format
};

// `plan` indexes `ground`'s operators, grounded from `lifted`.
RescheduleResult reschedule_plan(const LiftedTask& lifted, const GroundTask& ground,
                                 const std::vector<OperatorId>& plan,
                                 const StepDurations& durations,
                                 const RescheduleOptions& options = {});

// The plan's steps as operators of `ground` by their printed names; throws InputError naming the
// first step that is no ground operator (run the validator first for the reason).
std::vector<OperatorId> operators_of(const GroundTask& ground,
                                     const std::vector<std::string>& step_names);

// The schedule as `fleetplan` prints it: the plan, then "; makespan = M (sequential S)".
std::string format_schedule(const RescheduleResult& result);

}  // namespace fleetplan::planner::temporal
