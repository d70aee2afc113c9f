// The ground task: one flat, immutable propositional task, what search and heuristics run on.
//
// The grounder (planner/ground) builds it from a LiftedTask by relaxed reachability; nothing in
// it refers back to the lifted task except names for output.
//
// Design:
// - Facts are ground atoms that can change (fluent) or are derived by axioms. Static atoms (true
//   or false in every reachable state) are evaluated away during grounding and do not appear.
//   A state is the set of true facts; every fact absent from it is false (closed world).
// - Conditions are conjunctions of fact literals: `pos` facts must be true, `neg` facts false.
//   Disjunctions and quantifiers are compiled away before grounding.
// - Effects apply simultaneously, evaluated against the state before the operator; when an
//   operator both adds and deletes a fact, the add wins (as in Fast Downward and VAL).
// - Derived facts (is_derived) never appear in the initial state or in effects: after every
//   state change they are recomputed by applying the axioms layer by layer to a fixpoint, with
//   negation-as-failure on lower layers only (stratification).
// - Index types are 32-bit ints; cost is an integer (unit cost 1 when the task has no costs).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fleetplan::planner {

using FactId = std::int32_t;
using OperatorId = std::int32_t;

struct Condition {
  std::vector<FactId> pos;  // sorted, unique
  std::vector<FactId> neg;  // sorted, unique
  bool empty() const { return pos.empty() && neg.empty(); }
};

struct GroundEffect {
  Condition condition;  // empty for an unconditional effect
  FactId fact = 0;
  bool is_add = true;  // false: delete
};

struct GroundOperator {
  std::string name;  // "(move truck1 depot0 market2)", as a plan prints it
  int action = -1;   // schema index in the LiftedTask, for decomposition later
  std::vector<int> args;  // object indices of the schema parameters
  Condition precondition;
  std::vector<GroundEffect> effects;
  int cost = 1;
};

struct GroundAxiom {
  Condition body;
  FactId head = 0;  // a derived fact
  int layer = 0;    // stratum; axioms of lower layers are evaluated first
};

struct Fact {
  std::string name;  // "(at truck1 depot0)"
  int predicate = -1;
  std::vector<int> args;  // object indices
  bool is_derived = false;
};

struct GroundTask {
  std::vector<Fact> facts;
  std::vector<GroundOperator> operators;
  std::vector<GroundAxiom> axioms;  // sorted by layer
  int num_axiom_layers = 0;
  std::vector<FactId> initial_state;  // true non-derived facts, sorted
  Condition goal;
  bool has_action_costs = false;  // false: every operator costs 1 (unit cost)
  // Names of the lifted task's objects, for printing.
  std::vector<std::string> object_names;
  // Mutex groups (at most one fact of a group is true in any reachable state), each sorted;
  // filled by the grounder (planner/ground/mutex_groups.h), empty when it does not compute them.
  // Used by the landmark factory's interference test.
  std::vector<std::vector<FactId>> mutex_groups;

  int num_facts() const { return static_cast<int>(facts.size()); }
  int num_operators() const { return static_cast<int>(operators.size()); }
};

}  // namespace fleetplan::planner
