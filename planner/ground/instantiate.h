// Instantiation: the ground operators, axioms, initial state and goal of the reachable part of
// the task, from the result of relaxed exploration.
//
// Static literals are already decided by the exploration (they pruned it) and disappear;
// negative conditions on atoms that are never reachable are always true and disappear too.
// Each operator is then simplified the way Fast Downward's translator does: effect conditions
// lose what the precondition already says, effects whose condition contradicts the
// precondition go, a delete that an add of the same fact always overrides goes, an effect that
// cannot change the state goes, and so does an operator left without effects.
#pragma once

#include "planner/ground/grounder.h"
#include "planner/ground/join.h"
#include "planner/ground/relaxed_exploration.h"
#include "planner/ground_task.h"
#include "planner/normalize/normalized_task.h"

namespace fleetplan::planner {

GroundTask instantiate(const LiftedTask& lifted, const NormalizedTask& task,
                       ExplorationResult& explored, TypeDomains& domains,
                       const GroundOptions& options, GroundStatistics& stats);

// Fast Downward's effect simplifications on one operator (see above). Returns false when the
// operator has no effect left and should be dropped.
bool simplify_operator(GroundOperator& op, bool keep_noop_effects);

// Sorts and deduplicates a condition; false when it contains a fact and its negation.
bool normalize_condition(Condition& c);

}  // namespace fleetplan::planner
