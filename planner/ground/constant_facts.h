// Facts that hold in every reachable state, removed as Fast Downward's translator removes them.
//
// Its simplification step (simplify.py) keeps only the values of a finite-domain variable that
// its domain-transition graph reaches from the initial value, and drops a variable left with one
// value. Relaxed reachability already removes facts that no operator adds; what it misses, on
// propositional facts, is a fact true initially that no operator deletes: depot's pallets and
// hoists, grid's open places, the holes of a pegsol board that no jump reaches, parcprinter's
// dummy sheet in the finisher tray, or a resource that every step using it takes and frees in one
// effect (the add wins). Such a fact is true in every reachable state: it leaves every condition
// that asks for it, operators, effects and axioms that need it false go, and adding it is a
// no-op. This matters beyond size: an always-true precondition changes the order in which a
// relaxed exploration fires operators (at their last precondition), and so which supporter h^FF
// picks, and it is a variable of its own in the causal-graph order.
#pragma once

#include <cstddef>

#include "planner/ground_task.h"

namespace fleetplan::planner {

struct ConstantFactStatistics {
  std::size_t facts = 0;  // facts found constant
  std::size_t operators_removed = 0;
  std::size_t axioms_removed = 0;
};

// A non-derived fact of the initial state that no operator's effect deletes (under any condition)
// is constant, unless the goal asks for it to be false (the task is then unsolvable and is left as
// it is). The facts stay in task.facts, unused; compact() drops them. (Fast Downward also drops
// the other values of such a variable; relaxed reachability has already removed them: a fact
// mutex with one that is never deleted cannot be added from the initial state.)
ConstantFactStatistics remove_constant_facts(GroundTask& task);

}  // namespace fleetplan::planner
