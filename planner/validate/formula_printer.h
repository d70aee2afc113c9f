// PDDL spelling of lifted formulas under a binding, for the validator's messages: a person
// reads "(clear b)" rather than "precondition 2 of pick-up".
#pragma once

#include <string>
#include <vector>

#include "planner/lifted_task.h"
#include "planner/validate/formula_evaluator.h"

namespace fleetplan::planner {

// `f` with bound variables replaced by object names; variables that a quantifier inside `f`
// binds, or that are unbound (-1), keep their names. `names[slot]`, when given, names a slot.
std::string to_pddl(const LiftedTask& task, const Formula& f, const std::vector<int>& binding,
                    const std::vector<std::string>& names = {});

// Why `f` is false: each false conjunct of a conjunction (nested `and`s flattened), printed;
// a disjunction, quantifier or negated compound is printed whole. Empty when `f` holds.
std::vector<std::string> explain_false(const LiftedTask& task, FormulaEvaluator& eval,
                                       const Formula& f, std::vector<int>& binding,
                                       const AtomSet& state,
                                       const std::vector<std::string>& names = {});

}  // namespace fleetplan::planner
