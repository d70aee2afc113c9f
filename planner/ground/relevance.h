// Backward relevance: operators and axioms that cannot help reach the goal, and facts nothing
// reads, are removed. Two analyses:
//
// kCausal, the fact-level counterpart of Fast Downward keeping only the variables that are
// ancestors of a goal variable in the causal graph (whose arcs go from an operator's
// precondition and effect variables to its effect variables): the goal's facts are relevant;
// an operator with an effect on a relevant fact is relevant, and then so is every fact it
// mentions; an axiom whose head is relevant is relevant, and so is its body.
//
// kPolarity, stronger: a fact is relevant positively (it may have to be true) if the goal or a
// relevant operator's precondition or a relevant effect's condition asks for it, negatively if they
// ask for its negation; derived facts pass relevance to their axioms' bodies in both polarities. An
// operator is relevant when it adds a positively relevant fact or deletes a negatively relevant
// one; only such effects can bring a plan closer to the goal, so dropping the other operators
// keeps every plan's relevant projection.
#pragma once

#include <cstddef>
#include <vector>

#include "planner/ground_task.h"

namespace fleetplan::planner {

struct RelevanceStatistics {
  std::size_t operators_removed = 0;
  std::size_t axioms_removed = 0;
  std::size_t effects_removed = 0;
};

enum class Relevance { kCausal, kPolarity };

// With `variables` (kCausal only), relevance works on Fast Downward's finite-domain variables
// instead: `variables` partitions facts into groups (choose_variables() in mutex_groups.h; a
// fact in none is a binary variable of its own); a variable is relevant when the goal mentions it
// or a relevant operator's precondition or effect condition does, and an operator when it has an
// effect on a relevant variable. That is Fast Downward's causal graph with pre->eff arcs only:
// unlike plain kCausal, an operator's other effects do not become relevant with it.
RelevanceStatistics remove_irrelevant(GroundTask& task, Relevance kind = Relevance::kCausal,
                                      const std::vector<std::vector<FactId>>* variables = nullptr);

// Drops facts no operator, axiom or goal mentions, sorts the rest by (predicate, arguments)
// and renumbers everything; sorts operators by schema and arguments. Returns each old fact's new
// id, -1 for a dropped fact.
std::vector<FactId> compact(GroundTask& task);

}  // namespace fleetplan::planner
