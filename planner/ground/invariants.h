// Monotonicity invariants over the lifted task, as Fast Downward's translator synthesises them
// (Helmert 2009, "Concise finite-domain representations for PDDL planning tasks", section 5).
//
// An invariant is a set of parts, each a fluent predicate with some of its argument positions
// bound to the invariant's parameters and at most one position left free (the "counted" one).
// It claims: for every assignment of objects to the parameters, at most one atom it covers is
// true in every reachable state - provided the initial state has at most one, which
// instantiation (mutex_groups.h) checks per assignment.
//
// Synthesis is a guess-and-check loop. The first candidates are the single predicates, with
// every choice of counted position. A candidate is proved when no action can make two of its
// atoms true at once: every add effect on it is balanced by a delete effect on an atom of the
// same instance that the action requires true, and no two add effects can hit the same instance.
// A candidate that fails because add effects are unbalanced is refined: each delete effect of
// that action that could balance one of them, were its predicate part of the invariant, gives a
// larger candidate. Terms are compared by unification (same slot or object, or variables bound
// equal), and a binding is ruled out by an inequality in the precondition or by a precondition
// that needs two atoms of one instance (the invariant holds before the action, by induction).
// Sound, and it proves the invariants Fast Downward finds on the suite's domains.
#pragma once

#include <compare>
#include <cstddef>
#include <string>
#include <vector>

#include "planner/lifted_task.h"
#include "planner/normalize/normalized_task.h"

namespace fleetplan::planner {

struct InvariantPart {
  int predicate = -1;
  // order[i]: the argument position that holds invariant parameter i.
  std::vector<int> order;
  int counted = -1;  // the one free argument position, or -1 when every position is bound
  auto operator<=>(const InvariantPart&) const = default;
};

struct Invariant {
  int num_parameters = 0;
  std::vector<InvariantPart> parts;  // sorted by predicate, one part per predicate
  auto operator<=>(const Invariant&) const = default;
};

struct InvariantOptions {
  // Stop refining after this many candidates (Fast Downward: 100000, and a time limit). The
  // invariants proved until then are kept; they are sound on their own.
  std::size_t max_candidates = 20000;
};

struct InvariantStatistics {
  std::size_t candidates = 0;
  std::size_t proved = 0;
  bool candidate_limit_reached = false;
};

std::vector<Invariant> find_invariants(const NormalizedTask& task,
                                       const InvariantOptions& options = {},
                                       InvariantStatistics* stats = nullptr);

// "{(on * ?0) (clear ?0) (holding ?0)}" with the counted position as '*', for tests and logs.
std::string to_string(const NormalizedTask& task, const Invariant& invariant);

}  // namespace fleetplan::planner
