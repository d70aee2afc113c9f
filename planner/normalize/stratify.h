// Stratification of derived predicates into axiom layers.
//
// A derived predicate's layer is at least that of every derived predicate its axioms use
// positively, and greater than that of every one they use negatively: evaluating the layers
// bottom up then gives negation-as-failure a settled meaning. A cycle through negation has no
// such meaning and is rejected.
#pragma once

#include "planner/normalize/normalized_task.h"

namespace fleetplan::planner {

// Sets predicates[p].layer for every derived predicate and task.num_axiom_layers.
// Throws SemanticError when derived predicates depend negatively on themselves.
void stratify(NormalizedTask& task);

}  // namespace fleetplan::planner
