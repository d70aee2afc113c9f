// The temporal plan validator: PDDL 2.1 level 3 semantics as VAL checks them.
//
// Each durative step becomes two happenings (its start at t, its end at t + duration), each
// instantaneous step one, each timed initial literal one at its time. Happenings closer than
// `tolerance` are simultaneous. In time order, at each happening: every event's condition
// (at-start, at-end, instantaneous precondition) must hold in the state before it; no two
// simultaneous events may interfere (one changing a fact the other reads or changes - an
// over-all condition counts as read at both of its action's ends, as POPF orders threats: the
// epsilon separation of mutex happenings); then all effects apply (deletes, then adds). After
// each happening the over-all invariant of every action open across the next interval must
// hold (over all covers the open interval, not the end point). Durations are evaluated from the
// static functions of :init. Finally the goal. The first failure is the report, a typed record
// as in the classical validator.
//
// It runs on the lifted task, as planner/validate/validator.h does: step names and objects are
// resolved by name, formulas are evaluated as written (quantifiers, disjunctions, derived
// predicates) by the classical validator's FormulaEvaluator, effects instantiated by hand. It
// shares nothing with the grounder or the search it checks; only the front end's parse, and the
// split of each durative action into its at-start / over-all / at-end parts (build_temporal.cc).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner/temporal/temporal_plan.h"
#include "planner/temporal/temporal_task.h"

namespace fleetplan::planner::temporal {

struct TemporalViolation {
  enum class Kind {
    kUnknownAction,     // no action of that name, or wrong arguments (count, object, type)
    kMissingDuration,   // a durative action written without [duration]
    kBadDuration,       // outside the duration constraint
    kStartCondition,    // at-start condition false at the start
    kEndCondition,      // at-end condition false at the end
    kInstantCondition,  // precondition of an instantaneous action
    kInvariant,         // over-all condition false inside the interval
    kMutexHappening,    // interfering events closer than the tolerance
    kSelfOverlap,       // the same ground action started while running
    kUnmetGoal,
  };
  Kind kind = Kind::kUnmetGoal;
  int step = -1;    // 0-based plan step; -1 for the goal
  double time = 0;  // of the happening
  // The literals that fail ("(undocked kenny)", "(not (p))"), or for kBadDuration the bounds,
  // for kMutexHappening the other step and the fact they contend for.
  std::vector<std::string> details;
  std::string step_text;
  SourceLocation where;
};

const char* to_string(TemporalViolation::Kind kind);

struct TemporalValidationReport {
  bool valid = false;
  double makespan = 0;
  int happenings = 0;  // executed
  std::optional<TemporalViolation> failure;

  // "VALID: 7 steps, makespan 370.006" or "INVALID: ..." with the plan line.
  std::string format() const;
};

struct TemporalValidateOptions {
  double tolerance = 0.001;  // OPTIC's epsilon; VAL's -t
  bool check_goal = true;
};

TemporalValidationReport validate_temporal_plan(const LiftedTemporalTask& task,
                                                const TemporalPlan& plan,
                                                const TemporalValidateOptions& options = {});

}  // namespace fleetplan::planner::temporal
