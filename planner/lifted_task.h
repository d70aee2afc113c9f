// The lifted task: a checked, name-resolved PDDL domain + problem.
//
// This is what the PDDL front end (planner/pddl) hands to everything after it: the normaliser and
// grounder (planner/normalize, planner/ground) and the plan validator (planner/validate). It is
// an immutable value: nothing downstream reaches back into the parser's AST.
//
// Design:
// - Every name is lower-cased (PDDL is case-insensitive) and resolved to a small index: types,
//   objects (domain constants and problem objects in one table), predicates, functions, actions.
// - Formulas keep the full PDDL structure (and/or/not/imply/exists/forall, equality); the
//   normaliser compiles it down. Variables are slots: an action's parameters are slots
//   0..k-1, and each quantifier introduces fresh slots after those, so one flat binding array of
//   size `num_variables` evaluates any formula of the action.
// - Effects are already flattened into a list of (forall vars, condition, literal): nested
//   `and`/`forall`/`when` collapse into that shape without loss.
// - Only what classical planning needs is here. Durative actions are the temporal planner's
//   (planner/temporal builds its own task from the AST); numeric fluents and timed initial
//   literals are planned by neither. Building a LiftedTask from a file that uses them throws
//   UnsupportedFeature with their position.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/errors.h"

namespace fleetplan::planner {

// PDDL is case-insensitive: every name is kept in this form (the project's one lower-caser).
std::string lower(std::string_view text);

struct Type {
  std::string name;
  int parent = -1;  // index of the supertype; -1 only for the root type "object"
};

struct Object {
  std::string name;
  int type = 0;            // declared type (index into LiftedTask::types)
  bool is_constant = false;  // declared in the domain's :constants
};

// A typed variable slot. `types` is a union ("either"); an object fits if its type is a subtype
// of any of them.
struct Variable {
  std::string name;  // with the leading '?', lower-cased
  int slot = 0;      // index into the binding array
  std::vector<int> types;
};

struct Predicate {
  std::string name;
  std::vector<Variable> parameters;  // slots 0..arity-1
  bool is_derived = false;           // defined by :derived axioms
};

struct Function {
  std::string name;
  std::vector<Variable> parameters;
};

// An argument of an atom: a variable slot or an object.
struct Term {
  enum class Kind : std::uint8_t { kVariable, kObject };
  Kind kind = Kind::kObject;
  int index = 0;  // slot for a variable, object index for an object

  static Term variable(int slot) { return {Kind::kVariable, slot}; }
  static Term object(int object_index) { return {Kind::kObject, object_index}; }
  bool is_variable() const { return kind == Kind::kVariable; }
  bool operator==(const Term&) const = default;
};

struct Atom {
  int predicate = 0;
  std::vector<Term> args;
};

struct Formula {
  enum class Kind : std::uint8_t {
    kTrue,    // empty conjunction, e.g. no precondition
    kFalse,   // empty disjunction
    kAtom,    // atom
    kEquals,  // (= t1 t2): terms[0], terms[1]
    kNot,     // children[0]
    kAnd,
    kOr,
    kImply,   // children[0] -> children[1]
    kExists,  // variables, children[0]
    kForall,
  };
  Kind kind = Kind::kTrue;
  Atom atom;                        // kAtom
  std::vector<Term> terms;          // kEquals
  std::vector<Formula> children;    // connectives and quantifiers
  std::vector<Variable> variables;  // quantifiers
  SourceLocation where;             // for messages; may be unknown

  static Formula truth() { return {}; }
};

// A numeric expression as it appears in action costs: a number, a function application, or
// arithmetic over those. Function applications must be static (their values come from :init).
struct NumericExpression {
  enum class Kind : std::uint8_t { kConstant, kFunction, kAdd, kSubtract, kMultiply, kDivide, kNegate };
  Kind kind = Kind::kConstant;
  double value = 0;                         // kConstant
  int function = -1;                        // kFunction
  std::vector<Term> args;                   // kFunction
  std::vector<NumericExpression> children;  // arithmetic
};

// One flattened effect: for all `variables`, if `condition` holds (in the state before the
// action), make `atom` true (or false if `negated`).
struct Effect {
  std::vector<Variable> variables;  // universally quantified (forall); may be empty
  Formula condition;                // kTrue for an unconditional effect
  Atom atom;
  bool negated = false;
};

struct Action {
  std::string name;
  std::vector<Variable> parameters;  // slots 0..k-1
  Formula precondition;
  std::vector<Effect> effects;
  // Sum of the action's (increase (total-cost) e) effects; empty if it has none.
  std::optional<NumericExpression> cost;
  int num_variables = 0;  // parameters plus every quantified variable: size of a binding array
  SourceLocation where;
};

// (:derived (p ?x ...) body): the head's parameters are slots 0..k-1 of the body.
struct Axiom {
  int predicate = 0;
  std::vector<Variable> parameters;
  Formula body;
  int num_variables = 0;
  SourceLocation where;
};

struct GroundAtom {
  int predicate = 0;
  std::vector<int> args;  // object indices
  bool operator==(const GroundAtom&) const = default;
};

struct FunctionValue {
  int function = 0;
  std::vector<int> args;
  double value = 0;
};

enum class Metric : std::uint8_t { kNone, kMinimizeTotalCost, kMinimizeTotalTime };

struct LiftedTask {
  std::string domain_name;
  std::string problem_name;
  std::vector<std::string> requirements;  // as declared, lower-case, with the leading ':'

  std::vector<Type> types;  // types[0] is "object"
  std::vector<Object> objects;
  std::vector<Predicate> predicates;
  std::vector<Function> functions;  // includes total-cost when declared
  std::vector<Action> actions;
  std::vector<Axiom> axioms;

  std::vector<GroundAtom> init;  // closed world: every other atom is false
  std::vector<FunctionValue> init_values;
  Formula goal;  // closed formula (no free variables)
  Metric metric = Metric::kNone;
  // True when actions carry costs (the problem minimises total-cost); otherwise every action
  // costs 1 (unit cost), as in Fast Downward.
  bool has_action_costs = false;

  // objects_of_type[t]: every object whose type is t or a subtype of t, ascending index.
  std::vector<std::vector<int>> objects_of_type;

  // Lookups by (lower-case) name; -1 when absent.
  int find_type(const std::string& name) const;
  int find_object(const std::string& name) const;
  int find_predicate(const std::string& name) const;
  int find_function(const std::string& name) const;
  int find_action(const std::string& name) const;

  bool is_subtype(int type, int ancestor) const;
  // Does object `object_index` fit a variable of the given union of types?
  bool fits(int object_index, const std::vector<int>& union_of_types) const;
  // Fills objects_of_type from types and objects (the front end calls this once).
  void index_objects_by_type();
};

// "(move a b)" - the PDDL spelling of a ground atom, for messages and plans.
std::string to_string(const LiftedTask& task, const GroundAtom& atom);

}  // namespace fleetplan::planner
