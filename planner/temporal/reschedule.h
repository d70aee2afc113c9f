// reschedule: a sequential (classical) plan turned into a partial order of durative steps with
// the minimal makespan that order allows.
//
// Deordering as POPF orders happenings: a step comes after the last step that changed a fact it
// reads (precondition or effect condition), and a step that changes a fact comes after the last
// step that changed it and after every step that read it since. Any two steps that interfere
// are therefore ordered as in the plan, and every linearisation of the order - in particular
// every schedule that keeps it - reaches the same final state through the same values, so the
// goal still holds. Steps that do not interfere may overlap.
//
// Timing: step i lasts durations[i]; it reads its conditions at its start and its effects hold
// from its end (the durative reading of a classical action), so every ordering is end-to-start,
// `separation` apart (OPTIC's epsilon, 0 when the executive needs none). Each step starts as
// early as its predecessors allow: the critical path of the partial order, which is the least
// makespan of any schedule that keeps it.
//
// A task with axioms is left totally ordered: which base facts a derived fact reads is not
// tracked here.
#pragma once

#include <vector>

#include "planner/ground_task.h"
#include "planner/temporal/temporal_plan.h"

namespace fleetplan::planner::temporal {

struct RescheduleOptions {
  double separation = 0.001;
  // Keep only the orderings not implied by others (the Hasse diagram of the order).
  bool transitive_reduction = true;
};

struct ScheduledStep {
  OperatorId op = -1;
  double start = 0;
  double duration = 0;
  std::vector<int> after;  // indices of the plan steps this one must follow, ascending
};

struct Schedule {
  std::vector<ScheduledStep> steps;  // in plan order
  double makespan = 0;
  double sequential_makespan = 0;  // the steps one after another, for comparison
};

// Throws std::invalid_argument when durations and plan differ in length or a duration is
// negative.
Schedule reschedule(const GroundTask& task, const std::vector<OperatorId>& plan,
                    const std::vector<double>& durations, const RescheduleOptions& options = {});

// The schedule in the IPC temporal format (format_temporal_plan).
TemporalPlan to_temporal_plan(const GroundTask& task, const Schedule& schedule);

}  // namespace fleetplan::planner::temporal
