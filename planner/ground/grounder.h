// ground(): LiftedTask -> GroundTask (planner/ground_task.h), the planner's grounding stage.
//
// normalize (planner/normalize) -> relaxed exploration (relaxed_exploration.h) -> instantiation
// of the reachable operators and axioms (instantiate.h) -> mutex groups from invariant synthesis
// (invariants.h, mutex_groups.h) and removal of operators with mutex preconditions -> removal of
// the facts true in every reachable state (constant_facts.h) -> removal of
// what cannot help reach the goal (relevance.h), over Fast Downward's finite-domain variables.
// Static atoms are evaluated away; only facts that can change, or that axioms derive, remain.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "planner/errors.h"
#include "planner/ground_task.h"
#include "planner/lifted_task.h"

namespace fleetplan::planner {

struct GroundOptions {
  // Drop operators and axioms that cannot contribute to reaching the goal (backwards relevance
  // from the goal, as Fast Downward drops variables that are not ancestors of the goal).
  bool remove_irrelevant = true;
  // With remove_irrelevant: also tell apart the facts that must become true from those that
  // must become false, which removes more operators than Fast Downward does (see relevance.h).
  bool polarity_relevance = false;
  // Fast Downward drops an effect that cannot change the state (adding a fact the precondition
  // requires) and then an operator left without effects. Keep them when true.
  bool keep_noop_effects = false;
  // Remove the facts true in every reachable state (true initially, never deleted), and what
  // needs them false, as Fast Downward's translator drops a variable with one reachable value
  // (constant_facts.h).
  bool remove_constant_facts = true;
  // Remove operators whose precondition needs two facts that are never true together (h^2), on
  // tasks small enough for it (see h2_pruning.h). Off by default: h^2 proves more operators
  // useless than Fast Downward's mutex invariants, and the operator counts are meant to match
  // Fast Downward's; search may want it on.
  bool h2_pruning = false;
  // Remove operators whose precondition needs two facts of one mutex group, the groups coming
  // from Fast Downward-style invariant synthesis (invariants.h, mutex_groups.h), as Fast
  // Downward's translator does.
  bool mutex_pruning = true;
  // With mutex_pruning and remove_irrelevant (causal): decide relevance on Fast Downward's
  // finite-domain variables (the chosen mutex groups, see relevance.h), as its translator does,
  // rather than fact by fact with every effect of a relevant operator relevant too.
  bool variable_relevance = true;
  // See NormalizeOptions::max_clauses.
  std::size_t max_clauses = 1024;
};

struct GroundStatistics {
  double normalize_seconds = 0, ground_seconds = 0;
  std::size_t reachable_atoms = 0;    // fluent and derived atoms reached in the relaxation
  std::size_t reachable_actions = 0;  // action instances reached in the relaxation
  std::size_t reachable_axioms = 0;   // axiom instances reached in the relaxation
  std::size_t datalog_rules = 0;
  std::size_t queue_pushes = 0;
  std::size_t operators_dropped_contradictory = 0;  // p and not p in the precondition
  std::size_t operators_dropped_noop = 0;           // no effect left
  std::size_t operators_dropped_duplicate = 0;
  std::size_t operators_dropped_irrelevant = 0;
  std::size_t operators_dropped_h2 = 0;     // never applicable (h^2), see h2_pruning.h
  std::size_t operators_dropped_mutex = 0;  // mutex precondition, see mutex_groups.h
  std::size_t facts_constant = 0;              // true in every reachable state, removed
  std::size_t operators_dropped_constant = 0;  // needed a constant fact false, or only added one
  std::size_t invariant_candidates = 0;
  std::size_t invariants = 0;  // proved
  // Mutex groups of the returned task (fact ids of the result): at most one fact of a group is
  // true in any reachable state. Empty when mutex_pruning is off.
  std::vector<std::vector<FactId>> mutex_groups;
  std::size_t axioms_dropped_irrelevant = 0;
  bool goal_relaxed_reachable = true;
  std::vector<Diagnostic> warnings;  // e.g. non-integer action costs (rounded)
};

// Throws SemanticError / UnsupportedFeature for tasks it cannot ground (see normalize()).
// A goal that is not reachable even in the relaxation still gives a valid task: its goal
// mentions a fact no operator achieves (stats->goal_relaxed_reachable is false).
GroundTask ground(const LiftedTask& task, GroundStatistics* stats = nullptr,
                  const GroundOptions& options = {});

}  // namespace fleetplan::planner
