// normalize(): LiftedTask -> NormalizedTask (see normalized_task.h for the target shape).
#pragma once

#include <cstddef>

#include "planner/lifted_task.h"
#include "planner/normalize/normalized_task.h"

namespace fleetplan::planner {

struct NormalizeOptions {
  // A condition multiplied out into more clauses than this keeps its widest disjunctions as
  // derived predicates instead (Fast Downward always multiplies out).
  std::size_t max_clauses = 1024;
};

// Throws SemanticError (effect on a derived predicate, unstratifiable axioms) and
// UnsupportedFeature (an action cost that depends on a fluent function).
NormalizedTask normalize(const LiftedTask& task, const NormalizeOptions& options = {});

}  // namespace fleetplan::planner
