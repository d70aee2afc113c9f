// The plan validator: executes a plan on the lifted semantics of a LiftedTask.
//
// After VAL: one short loop over the plan's steps. Each step is resolved (action name, arity,
// objects, parameter types), its precondition evaluated on the current state (derived
// predicates included), and its effects applied - every condition evaluated in the old state,
// then deletes, then adds, so that an add wins. After the last step the goal is checked, and the
// cost the plan file states, if any, is compared with the computed one. The first failure stops
// the loop and becomes a typed record that says what to fix.
//
// It works on the lifted task, not the grounder's output, so that it checks the planner
// independently.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner/lifted_task.h"
#include "planner/validate/formula_evaluator.h"
#include "planner/validate/plan_reader.h"
#include "planner/validate/world_state.h"

namespace fleetplan::planner {

struct ValidationFailure {
  enum class Kind {
    kUnknownAction,
    kWrongArity,
    kUnknownObject,
    kWrongType,
    kUnsatisfiedPrecondition,
    kUndefinedCost,  // the action's cost uses a function value that :init does not give
    kUnmetGoal,
    kCostMismatch,  // the plan's `; cost = N` line disagrees with the computed cost
  };
  Kind kind = Kind::kUnmetGoal;
  int step = -1;  // 0-based index of the failing step; -1 for the goal and the stated cost
  // What is wrong, in PDDL: each unsatisfied precondition or goal literal ("(clear b)"), the
  // unknown name, or for kWrongType "argument N", the object, its type, the expected type(s);
  // for kWrongArity the expected and given counts; for kCostMismatch stated and computed cost.
  std::vector<std::string> details;
  std::string step_text;  // "(pick-up b a)" as in the plan (empty for the goal)
  SourceLocation where;   // the step in the plan file (or the cost line)
};

const char* to_string(ValidationFailure::Kind kind);

struct ValidationReport {
  bool valid = false;
  double cost = 0;                           // of the steps executed (all of them when valid)
  int steps = 0;                             // steps executed successfully
  std::optional<ValidationFailure> failure;  // the first one

  // "VALID: 12 steps, cost 12", or "INVALID: ..." with the plan position on a second line.
  // Steps are numbered from 1 there, as a person counts lines of a plan.
  std::string format(const LiftedTask& task) const;
};

struct ValidateOptions {
  bool check_goal = true;         // false: only check that the steps are executable
  bool check_stated_cost = true;  // compare with Plan::stated_cost when there is one
};

ValidationReport validate_plan(const LiftedTask& task, const Plan& plan,
                               const ValidateOptions& options = {});

// One step of the lifted semantics: applies `action`, its parameters bound in `binding`, to
// `state` (basic atoms). Every effect condition is evaluated in `current` (the state before the
// step with its derived atoms); deletes apply before adds, so an add wins. The validator's own
// step, shared with the differential check (planner/check).
void apply_action(const Action& action, std::vector<int>& binding, const AtomSet& current,
                  FormulaEvaluator& eval, AtomSet& state);

}  // namespace fleetplan::planner
