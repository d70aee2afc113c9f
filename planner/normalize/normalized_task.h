// The normalised task: what the grounder needs, and nothing harder.
//
// normalize() (normalize.h) compiles a LiftedTask into this shape, as Fast Downward's translator
// does in normalize.py:
// - every precondition, effect condition and axiom body is a conjunction of literals (atoms,
//   equalities, each possibly negated); existential variables are extra parameters;
// - a universal quantifier becomes the negation of a new derived predicate ("new-axiom@N")
//   whose axiom body is the negated, existentially quantified formula;
// - a disjunction splits its action, effect or axiom into several copies (or, past a size
//   limit, becomes a new derived predicate);
// - a goal that is not a conjunction of ground literals becomes the derived atom (new-goal);
// - derived predicates carry their stratum (layer), so that negation only looks down.
// Variables keep the slots of the lifted task (unique within an action or axiom), so a flat
// binding array of size num_variables still evaluates everything of one schema.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/lifted_task.h"

namespace fleetplan::planner {

struct NormalPredicate {
  std::string name;
  int arity = 0;
  bool is_derived = false;
  // True when no effect changes it and no axiom derives it: grounding evaluates it away.
  bool is_static = false;
  int layer = -1;  // stratum of a derived predicate; -1 for the others
};

struct Literal {
  enum class Kind : std::uint8_t { kAtom, kEquals };
  Kind kind = Kind::kAtom;
  bool negated = false;
  int predicate = -1;      // kAtom: index into NormalizedTask::predicates
  std::vector<Term> args;  // kAtom: the arguments; kEquals: the two sides

  static Literal atom(int predicate, std::vector<Term> args, bool negated = false) {
    return {Kind::kAtom, negated, predicate, std::move(args)};
  }
  static Literal equals(Term a, Term b, bool negated = false) {
    return {Kind::kEquals, negated, -1, {a, b}};
  }
  bool operator==(const Literal&) const = default;
};

// One effect: for all `variables`, if `condition` holds before the action, set the atom.
struct NormalEffect {
  std::vector<Variable> variables;
  std::vector<Literal> condition;
  int predicate = -1;
  std::vector<Term> args;
  bool negated = false;
};

// One conjunctive variant of a lifted action; a disjunctive precondition gives several variants
// of the same schema.
struct NormalAction {
  std::string name;
  int schema = -1;  // index into LiftedTask::actions
  // parameters[0..num_schema_parameters) are the schema's own, printed in the operator name;
  // the rest are existential variables of the precondition.
  std::vector<Variable> parameters;
  int num_schema_parameters = 0;
  std::vector<Literal> precondition;
  std::vector<NormalEffect> effects;
  std::optional<NumericExpression> cost;
  int num_variables = 0;
  SourceLocation where;
};

// head(head_args) :- body, for all values of `variables` (the head's and the body's own).
struct NormalAxiom {
  int predicate = -1;
  std::vector<Term> head_args;
  std::vector<Variable> variables;
  std::vector<Literal> body;
  int num_variables = 0;
  SourceLocation where;
};

struct NormalizedTask {
  // The lifted task's predicates first (same indices), then the ones normalisation introduced.
  std::vector<NormalPredicate> predicates;
  std::vector<NormalAction> actions;
  std::vector<NormalAxiom> axioms;
  std::vector<Literal> goal;  // ground literals (no variables)
  int num_axiom_layers = 0;
};

// PDDL-like rendering, for tests and debugging; variables are named after `scope` (by slot).
std::string to_string(const LiftedTask& lifted, const NormalizedTask& task, const Literal& literal,
                      const std::vector<Variable>& scope = {});
std::string to_string(const LiftedTask& lifted, const NormalizedTask& task);

}  // namespace fleetplan::planner
