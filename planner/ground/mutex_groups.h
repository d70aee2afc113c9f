// Mutex groups: the invariants of invariants.h instantiated on the ground task, and the removal
// of operators whose precondition needs two facts of one group (Fast Downward's translator does
// the same; it leaves axioms alone, and so do we).
//
// A group is every fact one invariant covers for one assignment of its parameters. As in Fast
// Downward only groups with exactly one fact true in the initial state are kept: the invariant
// says "at most one", and the initial state must agree (with none true, Fast Downward does
// not use the group either).
#pragma once

#include <cstddef>
#include <vector>

#include "planner/ground/invariants.h"
#include "planner/ground_task.h"

namespace fleetplan::planner {

// Groups of at least two facts, each sorted; facts of derived predicates are never in a group.
std::vector<std::vector<FactId>> instantiate_mutex_groups(const std::vector<Invariant>& invariants,
                                                          const GroundTask& task);

// Fast Downward's choice of finite-domain variables: greedily the group with the most facts not
// yet covered, until no group covers two new facts; each chosen group loses the facts that
// earlier ones took. Facts in no chosen group are left out (they are binary variables).
std::vector<std::vector<FactId>> choose_variables(const std::vector<std::vector<FactId>>& groups,
                                                  int num_facts);

struct MutexPruningStatistics {
  std::size_t operators_removed = 0;
};

// Removes operators with two facts of one group in their precondition.
MutexPruningStatistics remove_mutex_operators(GroundTask& task,
                                              const std::vector<std::vector<FactId>>& groups);

}  // namespace fleetplan::planner
