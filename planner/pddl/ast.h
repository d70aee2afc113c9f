// The PDDL abstract syntax tree, as the grammar (grammar_def.h) produces it.
//
// It mirrors the text closely: names keep their original spelling, sections keep their order,
// and temporal and numeric constructs (durative actions, numeric fluents, timed initial literals)
// are represented in full even though LiftedTask does not carry them: the temporal planner
// builds its task from this AST directly (build_temporal_task, planner/temporal/temporal_task.h).
//
// Every node that an error message may point at derives from x3::position_tagged; its
// `id_first` indexes SourceText::spans, so a Domain or Problem can report positions long after
// parsing without keeping the parser around. Structs with one logical member carry the keyword as
// spelled (`keyword`): it keeps the original text and spares X3 its single-member-struct rules.
#pragma once

#include <boost/optional.hpp>
#include <boost/spirit/home/x3/support/ast/position_tagged.hpp>
#include <boost/spirit/home/x3/support/ast/variant.hpp>
#include <memory>
#include <string>
#include <vector>

#include "planner/pddl/source_text.h"

namespace fleetplan::planner::pddl::ast {

namespace x3 = boost::spirit::x3;

struct Name : x3::position_tagged {
  std::string text;
};

// A variable with its leading '?'.
struct Variable : x3::position_tagged {
  std::string text;
};

struct Number : x3::position_tagged {
  double value = 0;
};

// A type: `name`, or `(either name...)` (then keyword is "either").
struct Type : x3::position_tagged {
  std::string keyword;  // "either" or empty
  std::vector<Name> names;
};

// `a b c - t`: names sharing one (optional) type.
struct TypedNames : x3::position_tagged {
  std::vector<Name> names;
  boost::optional<Type> type;
};

struct TypedVariables : x3::position_tagged {
  std::vector<Variable> variables;
  boost::optional<Type> type;
};

struct Term : x3::variant<Name, Variable> {
  using base_type::base_type;
  using base_type::operator=;
};

// ---- numeric expressions ----------------------------------------------------------------

// `(f t...)`, also `(total-cost)`; bare `total-time` in a metric.
struct FunctionTerm : x3::position_tagged {
  Name function;
  std::vector<Term> terms;
};

struct ArithmeticExpression;

// A number, a function term, `?duration`, or arithmetic.
struct NumericExpression
    : x3::variant<Number, FunctionTerm, Variable, x3::forward_ast<ArithmeticExpression>> {
  using base_type::base_type;
  using base_type::operator=;
};

// `(+ a b)`, `(- a b)`, `(- a)`, `(* a b)`, `(/ a b)`; + and * may have more operands.
struct ArithmeticExpression : x3::position_tagged {
  std::string op;
  std::vector<NumericExpression> operands;
};

// ---- goal descriptions (formulas) ---------------------------------------------------------

// `(p t...)`; the predicate is "=" for equality.
struct Atom : x3::position_tagged {
  Name predicate;
  std::vector<Term> terms;
};

struct Connective;
struct Quantified;
struct Comparison;
struct TimedFormula;

struct Formula : x3::variant<Atom, x3::forward_ast<Connective>, x3::forward_ast<Quantified>,
                             x3::forward_ast<Comparison>, x3::forward_ast<TimedFormula>> {
  using base_type::base_type;
  using base_type::operator=;
};

// `(and ...)`, `(or ...)`, `(not f)`, `(imply a b)`; `()` parses as an empty "and".
struct Connective : x3::position_tagged {
  std::string keyword;  // as spelled
  std::vector<Formula> children;
};

// `(exists (?x - t) f)`, `(forall (?x - t) f)`.
struct Quantified : x3::position_tagged {
  std::string keyword;
  std::vector<TypedVariables> variables;
  Formula body;
};

// `(< a b)`, `(<= ...)`, `(= ...)`, `(>= ...)`, `(> ...)` over numeric expressions.
struct Comparison : x3::position_tagged {
  std::string op;
  NumericExpression lhs;
  NumericExpression rhs;
};

// `(at start f)`, `(at end f)`, `(over all f)` in durative actions.
struct TimedFormula : x3::position_tagged {
  std::string when;  // "at start", "at end", "over all" (lower-case)
  Formula body;
};

// ---- effects ------------------------------------------------------------------------------

struct NegatedAtom : x3::position_tagged {
  std::string keyword;
  Atom atom;
};

struct AndEffect;
struct ForallEffect;
struct WhenEffect;
struct TimedEffect;

// `(assign|increase|decrease|scale-up|scale-down (f ...) expr)`.
struct NumericEffect : x3::position_tagged {
  std::string op;
  FunctionTerm target;
  NumericExpression value;
};

struct Effect : x3::variant<Atom, NegatedAtom, NumericEffect, x3::forward_ast<AndEffect>,
                            x3::forward_ast<ForallEffect>, x3::forward_ast<WhenEffect>,
                            x3::forward_ast<TimedEffect>> {
  using base_type::base_type;
  using base_type::operator=;
};

// `(and e...)`; `()` parses as an empty "and".
struct AndEffect : x3::position_tagged {
  std::string keyword;
  std::vector<Effect> children;
};

struct ForallEffect : x3::position_tagged {
  std::string keyword;
  std::vector<TypedVariables> variables;
  Effect body;
};

struct WhenEffect : x3::position_tagged {
  std::string keyword;
  Formula condition;
  Effect body;
};

// `(at start e)`, `(at end e)` in durative actions.
struct TimedEffect : x3::position_tagged {
  std::string when;
  Effect body;
};

// ---- domain -------------------------------------------------------------------------------

struct Requirements : x3::position_tagged {
  std::string keyword;
  std::vector<Name> names;  // with the leading ':'
};

struct TypesSection : x3::position_tagged {
  std::string keyword;
  std::vector<TypedNames> types;
};

struct ConstantsSection : x3::position_tagged {
  std::string keyword;
  std::vector<TypedNames> constants;
};

// `(p ?x - t ...)` in :predicates, `(f ?x)` in :functions, the head of :derived.
struct AtomSkeleton : x3::position_tagged {
  Name name;
  std::vector<TypedVariables> parameters;
};

struct PredicatesSection : x3::position_tagged {
  std::string keyword;
  std::vector<AtomSkeleton> predicates;
};

// `(f ?x) (g) - number`: skeletons sharing a result type ("number" when absent).
struct TypedFunctions : x3::position_tagged {
  std::vector<AtomSkeleton> functions;
  boost::optional<Type> type;
};

struct FunctionsSection : x3::position_tagged {
  std::string keyword;
  std::vector<TypedFunctions> functions;
};

struct Action : x3::position_tagged {
  Name name;
  std::vector<TypedVariables> parameters;
  boost::optional<Formula> precondition;
  boost::optional<Effect> effect;
};

struct DurativeAction : x3::position_tagged {
  Name name;
  std::vector<TypedVariables> parameters;
  Formula duration;  // comparisons over ?duration, possibly timed and conjoined
  boost::optional<Formula> condition;
  boost::optional<Effect> effect;
};

struct Derived : x3::position_tagged {
  AtomSkeleton head;
  Formula body;
};

struct DomainSection : x3::variant<Requirements, TypesSection, ConstantsSection, PredicatesSection,
                                   FunctionsSection, Action, DurativeAction, Derived> {
  using base_type::base_type;
  using base_type::operator=;
};

// What the grammar produces for a domain file; parse_domain sorts it into Domain.
struct DomainText : x3::position_tagged {
  Name name;
  std::vector<DomainSection> sections;
};

// ---- problem ------------------------------------------------------------------------------

struct FunctionInit : x3::position_tagged {
  FunctionTerm function;
  NumericExpression value;
};

struct Literal : x3::variant<Atom, NegatedAtom> {
  using base_type::base_type;
  using base_type::operator=;
};

// `(at 10 literal)` in :init.
struct TimedInitialLiteral : x3::position_tagged {
  Number time;
  Literal literal;
};

struct InitElement : x3::variant<Atom, NegatedAtom, FunctionInit, TimedInitialLiteral> {
  using base_type::base_type;
  using base_type::operator=;
};

struct Metric : x3::position_tagged {
  std::string direction;  // "minimize" or "maximize", as spelled
  NumericExpression expression;
};

struct ObjectsSection : x3::position_tagged {
  std::string keyword;
  std::vector<TypedNames> objects;
};

struct InitSection : x3::position_tagged {
  std::string keyword;
  std::vector<InitElement> elements;
};

struct GoalSection : x3::position_tagged {
  std::string keyword;
  Formula goal;
};

struct ProblemSection
    : x3::variant<Requirements, ObjectsSection, InitSection, GoalSection, Metric> {
  using base_type::base_type;
  using base_type::operator=;
};

struct ProblemText : x3::position_tagged {
  Name name;
  Name domain;
  std::vector<ProblemSection> sections;
};

// ---- the parsed files, sorted by section ---------------------------------------------------

struct Domain {
  Name name;
  std::vector<Requirements> requirements;
  std::vector<TypedNames> types;
  std::vector<TypedNames> constants;
  std::vector<AtomSkeleton> predicates;
  std::vector<TypedFunctions> functions;
  std::vector<Action> actions;
  std::vector<DurativeAction> durative_actions;
  std::vector<Derived> derived;
  // The text and the positions of every tagged node.
  std::shared_ptr<const SourceText> source;
};

struct Problem {
  Name name;
  Name domain;
  std::vector<Requirements> requirements;
  std::vector<TypedNames> objects;
  std::vector<InitElement> init;
  boost::optional<GoalSection> goal;
  boost::optional<Metric> metric;
  std::shared_ptr<const SourceText> source;
};

}  // namespace fleetplan::planner::pddl::ast
