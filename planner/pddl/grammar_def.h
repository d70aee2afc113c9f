// The PDDL grammar (PDDL 3.1 as Fast Downward and POPF read it), in Boost.Spirit X3.
//
// Conventions:
// - `'(' >> keyword > ...`: after the keyword that commits to a construct, `>` makes every
//   later failure an expectation failure naming what was expected at that exact position,
//   instead of a silent backtrack that would report the error far away.
// - Alternatives that share a prefix (an atom `(at ?x ?y)` and a timed formula `(at start f)`,
//   equality `(= ?x ?y)` and a comparison `(= (f) 1)`) are tried most specific first, and the
//   specific ones only commit once the prefix is unambiguous.
// - Rule names are what an error message says was expected.
// - Only the top rules have on_error: they record the failure in the ParseState and the caller
//   turns it into a SyntaxError with the source line (parser.cc).
#pragma once

#include <boost/spirit/home/x3.hpp>
#include <type_traits>

#include "planner/pddl/ast.h"
#include "planner/pddl/ast_adapted.h"
#include "planner/pddl/grammar.h"

namespace fleetplan::planner::pddl::grammar {

using x3::attr;
using x3::char_;
using x3::lexeme;
using x3::lit;
using x3::no_case;
using x3::repeat;

// Records the byte range of every position-tagged node.
struct Annotate {
  template <typename It, typename Ctx, typename T>
  void on_success(const It& first, const It& last, T& node, const Ctx& context) const {
    if constexpr (std::is_base_of_v<x3::position_tagged, T>) {
      ParseState& state = x3::get<ParseStateTag>(context);
      node.id_first = state.source->add_span(static_cast<std::size_t>(first - state.begin),
                                             static_cast<std::size_t>(last - state.begin));
      node.id_last = node.id_first;
    }
  }
};

struct TopRule : Annotate {
  template <typename It, typename Exception, typename Ctx>
  x3::error_handler_result on_error(It&, const It&, const Exception& failure,
                                    const Ctx& context) const {
    ParseState& state = x3::get<ParseStateTag>(context);
    if (!state.failed) {
      state.failed = true;
      state.error_at = failure.where();
      state.expected = failure.which();
    }
    return x3::error_handler_result::fail;
  }
};

struct DomainClass : TopRule {};
struct ProblemClass : TopRule {};

// Plain numbers only: X3's default policies would read "inf" and "nan".
struct NumberPolicies : x3::real_policies<double> {
  template <typename It, typename Attribute>
  static bool parse_nan(It&, const It&, Attribute&) {
    return false;
  }
  template <typename It, typename Attribute>
  static bool parse_inf(It&, const It&, Attribute&) {
    return false;
  }
};
inline const x3::real_parser<double, NumberPolicies> number_value;

inline const auto name_char = x3::alnum | char_('-') | char_('_');
// The same without an attribute: x3::raw takes the whole name in one copy.
inline const auto name_char_skip = x3::omit[name_char];

// A case-insensitive keyword that is not the prefix of a longer name.
inline auto kw(const char* text) {
  return lexeme[no_case[lit(text)] >> !name_char];
}
// The same, keeping the spelling as the attribute.
inline auto kw_string(const char* text) {
  return lexeme[no_case[x3::string(text)] >> !name_char];
}
// A keyword that must come: its label is what the error message says was expected.
struct ExpectedKeywordClass {};
inline auto expect_kw(const char* text, const char* label) {
  return x3::rule<ExpectedKeywordClass>{label} = kw(text);
}
struct AlwaysFailsClass {};
// Fails with `label` as the expectation: reports a misplaced or misspelled keyword.
inline auto fail_expecting(const char* label) {
  return x3::rule<AlwaysFailsClass>{label} = x3::eps(false);
}

struct NameTextClass {};
struct VariableTextClass {};
struct RequirementTextClass {};
struct NumberTextClass {};
struct VariablesEndClass {};
struct ActionEndClass {};
struct DomainEndClass {};
struct ProblemEndClass {};
struct EndOfFileClass {};

#define FLEETPLAN_PDDL_RULE(id, type, label) \
  struct id##_class : Annotate {};           \
  inline const x3::rule<id##_class, type> id = label;

// Lexical.
FLEETPLAN_PDDL_RULE(name, ast::Name, "a name")
FLEETPLAN_PDDL_RULE(equals_name, ast::Name, "'='")
FLEETPLAN_PDDL_RULE(variable, ast::Variable, "a variable")
FLEETPLAN_PDDL_RULE(requirement_name, ast::Name, "a requirement such as :strips")
FLEETPLAN_PDDL_RULE(number, ast::Number, "a number")
FLEETPLAN_PDDL_RULE(term, ast::Term, "a name or a variable")
FLEETPLAN_PDDL_RULE(names, std::vector<ast::Name>, "a name")
// Types and typed lists.
FLEETPLAN_PDDL_RULE(either_type, ast::Type, "a type")
FLEETPLAN_PDDL_RULE(simple_type, ast::Type, "a type")
FLEETPLAN_PDDL_RULE(type, ast::Type, "a type")
FLEETPLAN_PDDL_RULE(typed_names, ast::TypedNames, "a list of names")
FLEETPLAN_PDDL_RULE(typed_variables, ast::TypedVariables, "a list of variables")
// Numeric expressions.
FLEETPLAN_PDDL_RULE(function_term, ast::FunctionTerm, "a function term such as (total-cost)")
FLEETPLAN_PDDL_RULE(bare_function, ast::FunctionTerm, "a function term such as (total-cost)")
FLEETPLAN_PDDL_RULE(function_target, ast::FunctionTerm, "a function term such as (total-cost)")
FLEETPLAN_PDDL_RULE(arithmetic_op, std::string, "an arithmetic operator")
FLEETPLAN_PDDL_RULE(arithmetic, ast::ArithmeticExpression, "a numeric expression")
FLEETPLAN_PDDL_RULE(numeric_expression, ast::NumericExpression, "a numeric expression")
FLEETPLAN_PDDL_RULE(numeric_operands, std::vector<ast::NumericExpression>, "a numeric expression")
FLEETPLAN_PDDL_RULE(metric_expression, ast::NumericExpression, "a numeric expression")
// Formulas.
FLEETPLAN_PDDL_RULE(atom, ast::Atom, "an atom")
FLEETPLAN_PDDL_RULE(equality, ast::Atom, "an equality")
FLEETPLAN_PDDL_RULE(and_formula, ast::Connective, "a formula")
FLEETPLAN_PDDL_RULE(or_formula, ast::Connective, "a formula")
FLEETPLAN_PDDL_RULE(not_formula, ast::Connective, "a formula")
FLEETPLAN_PDDL_RULE(imply_formula, ast::Connective, "a formula")
FLEETPLAN_PDDL_RULE(empty_formula, ast::Connective, "a formula")
FLEETPLAN_PDDL_RULE(one_formula, std::vector<ast::Formula>, "a formula")
FLEETPLAN_PDDL_RULE(two_formulas, std::vector<ast::Formula>, "two formulas")
FLEETPLAN_PDDL_RULE(quantified, ast::Quantified, "a formula")
FLEETPLAN_PDDL_RULE(comparison_op, std::string, "a comparison")
FLEETPLAN_PDDL_RULE(comparison, ast::Comparison, "a comparison")
FLEETPLAN_PDDL_RULE(time_specifier, std::string, "'at start', 'at end' or 'over all'")
FLEETPLAN_PDDL_RULE(timed_formula, ast::TimedFormula, "a formula")
FLEETPLAN_PDDL_RULE(formula, ast::Formula, "a formula")
// Effects.
FLEETPLAN_PDDL_RULE(negated_atom, ast::NegatedAtom, "an effect")
FLEETPLAN_PDDL_RULE(assign_op, std::string, "an assignment")
FLEETPLAN_PDDL_RULE(numeric_effect, ast::NumericEffect, "an effect")
FLEETPLAN_PDDL_RULE(and_effect, ast::AndEffect, "an effect")
FLEETPLAN_PDDL_RULE(forall_effect, ast::ForallEffect, "an effect")
FLEETPLAN_PDDL_RULE(when_effect, ast::WhenEffect, "an effect")
FLEETPLAN_PDDL_RULE(timed_effect, ast::TimedEffect, "an effect")
FLEETPLAN_PDDL_RULE(empty_effect, ast::AndEffect, "an effect")
FLEETPLAN_PDDL_RULE(effect, ast::Effect, "an effect")
// Domain.
FLEETPLAN_PDDL_RULE(requirements, ast::Requirements, "(:requirements")
FLEETPLAN_PDDL_RULE(types_section, ast::TypesSection, "(:types")
FLEETPLAN_PDDL_RULE(constants_section, ast::ConstantsSection, "(:constants")
FLEETPLAN_PDDL_RULE(atom_skeleton, ast::AtomSkeleton, "a predicate declaration such as (p ?x)")
FLEETPLAN_PDDL_RULE(predicates_section, ast::PredicatesSection, "(:predicates")
FLEETPLAN_PDDL_RULE(typed_functions, ast::TypedFunctions, "a list of function declarations")
FLEETPLAN_PDDL_RULE(functions_section, ast::FunctionsSection, "(:functions")
FLEETPLAN_PDDL_RULE(parameters, std::vector<ast::TypedVariables>, "':parameters'")
FLEETPLAN_PDDL_RULE(action, ast::Action, "(:action")
FLEETPLAN_PDDL_RULE(durative_action, ast::DurativeAction, "(:durative-action")
FLEETPLAN_PDDL_RULE(derived, ast::Derived, "(:derived")
FLEETPLAN_PDDL_RULE(domain_section, ast::DomainSection, "a domain section")
// Problem.
FLEETPLAN_PDDL_RULE(literal, ast::Literal, "a literal")
FLEETPLAN_PDDL_RULE(timed_literal, ast::TimedInitialLiteral, "a timed initial literal")
FLEETPLAN_PDDL_RULE(function_init, ast::FunctionInit, "a function value")
FLEETPLAN_PDDL_RULE(init_element, ast::InitElement, "an initial fact")
FLEETPLAN_PDDL_RULE(objects_section, ast::ObjectsSection, "(:objects")
FLEETPLAN_PDDL_RULE(init_section, ast::InitSection, "(:init")
FLEETPLAN_PDDL_RULE(goal_section, ast::GoalSection, "(:goal")
FLEETPLAN_PDDL_RULE(optimization, std::string, "'minimize' or 'maximize'")
FLEETPLAN_PDDL_RULE(metric, ast::Metric, "(:metric")
FLEETPLAN_PDDL_RULE(problem_section, ast::ProblemSection, "a problem section")

#undef FLEETPLAN_PDDL_RULE

inline const DomainRule domain_rule = "a domain";
inline const ProblemRule problem_rule = "a problem";

// ---- lexical ------------------------------------------------------------------------------
// Names as in the benchmarks: a letter or '_', then letters, digits, '-', '_'. A name ends at
// '?', so `(aircraft?a)` reads as a predicate and a variable, as Fast Downward reads it.
// The single-member structs get their text from a string rule: X3 cannot spread a sequence
// over a one-member struct.
inline const auto name_text = x3::rule<NameTextClass, std::string>{"a name"} =
    x3::raw[lexeme[(x3::alpha | lit('_')) >> *name_char_skip]];
inline const auto variable_text = x3::rule<VariableTextClass, std::string>{"a variable"} =
    x3::raw[lexeme[lit('?') >> (x3::alpha | lit('_')) >> *name_char_skip]];
inline const auto requirement_text = x3::rule<RequirementTextClass, std::string>{"a requirement"} =
    lexeme[char_(':') >> +name_char];
inline const auto number_text = x3::rule<NumberTextClass, double>{"a number"} =
    lexeme[number_value >> !name_char];
inline const auto name_def = name_text;
inline const auto equals_name_def = x3::string("=");
inline const auto variable_def = variable_text;
inline const auto requirement_name_def = requirement_text;
inline const auto number_def = number_text;
inline const auto term_def = name | variable;

// ---- types --------------------------------------------------------------------------------
inline const auto names_def = +name;
inline const auto either_type_def = '(' >> kw_string("either") > names > ')';
inline const auto simple_type_def = attr(std::string()) >> repeat(1)[name];
inline const auto type_def = either_type | simple_type;
inline const auto typed_names_def = +name >> -('-' > type);
inline const auto typed_variables_def = +variable >> -('-' > type);
// Ends a list of typed variables: a stray name there is reported as such, not as a missing ')'.
inline const auto variables_end = x3::rule<VariablesEndClass>{"a variable or ')'"} = lit(')');

// ---- numeric expressions --------------------------------------------------------------------
inline const auto function_term_def = '(' >> name >> *term > ')';
inline const auto bare_function_def = name >> attr(std::vector<ast::Term>());
inline const auto function_target_def = function_term | bare_function;
inline const auto arithmetic_op_def =
    x3::string("+") | x3::string("-") | x3::string("*") | x3::string("/");
inline const auto arithmetic_def = '(' >> arithmetic_op > numeric_operands > ')';
inline const auto numeric_expression_def = number | arithmetic | function_term | variable;
inline const auto numeric_operands_def = +numeric_expression;
inline const auto metric_expression_def = numeric_expression | bare_function;

// ---- formulas -------------------------------------------------------------------------------
// A connective's keyword is not a predicate name, so `(not (and ...))` in an effect reports
// "expected an atom" at `(and` instead of reading `and` as a predicate.
inline const auto reserved =
    kw("and") | kw("or") | kw("not") | kw("imply") | kw("exists") | kw("forall") | kw("when");
inline const auto atom_def = '(' >> !reserved >> name >> *term > ')';
inline const auto equality_def = '(' >> equals_name >> repeat(2)[term] >> ')';
inline const auto and_formula_def = '(' >> kw_string("and") > *formula > ')';
inline const auto or_formula_def = '(' >> kw_string("or") > *formula > ')';
inline const auto not_formula_def = '(' >> kw_string("not") > one_formula > ')';
inline const auto imply_formula_def = '(' >> kw_string("imply") > two_formulas > ')';
inline const auto empty_formula_def = lit('(') >> lit(')') >> attr(std::string()) >>
                                      attr(std::vector<ast::Formula>());
inline const auto one_formula_def = repeat(1)[formula];
inline const auto two_formulas_def = repeat(2)[formula];
inline const auto quantified_def = '(' >> (kw_string("exists") | kw_string("forall")) > '(' >
                                   *typed_variables > variables_end > formula > ')';
inline const auto comparison_op_def =
    x3::string("<=") | x3::string(">=") | x3::string("<") | x3::string(">") | x3::string("=");
inline const auto comparison_def =
    '(' >> comparison_op > numeric_expression > numeric_expression > ')';
inline const auto time_specifier_def = (kw("at") >> kw("start") >> attr(std::string("at start"))) |
                                       (kw("at") >> kw("end") >> attr(std::string("at end"))) |
                                       (kw("over") >> kw("all") >> attr(std::string("over all")));
inline const auto timed_formula_def = '(' >> time_specifier > formula > ')';
inline const auto formula_def = and_formula | or_formula | not_formula | imply_formula |
                                quantified | timed_formula | equality | comparison | atom |
                                empty_formula;

// ---- effects --------------------------------------------------------------------------------
inline const auto negated_atom_def = '(' >> kw_string("not") > atom > ')';
inline const auto assign_op_def = kw_string("assign") | kw_string("increase") |
                                  kw_string("decrease") | kw_string("scale-up") |
                                  kw_string("scale-down");
inline const auto numeric_effect_def =
    '(' >> assign_op > function_target > numeric_expression > ')';
inline const auto and_effect_def = '(' >> kw_string("and") > *effect > ')';
inline const auto forall_effect_def = '(' >> kw_string("forall") > '(' > *typed_variables
                                      > variables_end > effect > ')';
inline const auto when_effect_def = '(' >> kw_string("when") > formula > effect > ')';
inline const auto timed_effect_def = '(' >> time_specifier > effect > ')';
inline const auto empty_effect_def = lit('(') >> lit(')') >> attr(std::string()) >>
                                     attr(std::vector<ast::Effect>());
inline const auto effect_def = and_effect | forall_effect | when_effect | timed_effect |
                               negated_atom | numeric_effect | atom | empty_effect;

// ---- domain ---------------------------------------------------------------------------------
inline const auto requirements_def = '(' >> kw_string(":requirements") > *requirement_name > ')';
inline const auto types_section_def = '(' >> kw_string(":types") > *typed_names > ')';
inline const auto constants_section_def = '(' >> kw_string(":constants") > *typed_names > ')';
inline const auto atom_skeleton_def = '(' >> name > *typed_variables > variables_end;
inline const auto predicates_section_def = '(' >> kw_string(":predicates") > *atom_skeleton > ')';
inline const auto typed_functions_def = +atom_skeleton >> -('-' > type);
inline const auto functions_section_def = '(' >> kw_string(":functions") > *typed_functions > ')';
inline const auto parameters_def = kw(":parameters") > '(' > *typed_variables > variables_end;
inline const auto action_end = x3::rule<ActionEndClass>{"')'"} =
    lit(')') | (&lit(':') > fail_expecting("':parameters', ':precondition', ':effect' or ')'"));
inline const auto action_def = '(' >> kw(":action") > name > -parameters >
                               -(kw(":precondition") > formula) >
                               -(kw(":effect") > effect) > action_end;
inline const auto durative_action_end = x3::rule<ActionEndClass>{"')'"} =
    lit(')') |
    (&lit(':') > fail_expecting("':parameters', ':duration', ':condition', ':effect' or ')'"));
inline const auto durative_action_def = '(' >> kw(":durative-action") > name > -parameters >
                                        expect_kw(":duration", "':duration'") > formula >
                                        -(kw(":condition") > formula) >
                                        -(kw(":effect") > effect) > durative_action_end;
inline const auto derived_def = '(' >> kw(":derived") > atom_skeleton > formula > ')';
inline const auto domain_section_def = requirements | types_section | constants_section |
                                       predicates_section | functions_section | action |
                                       durative_action | derived;
inline const auto domain_end = x3::rule<DomainEndClass>{"')'"} =
    lit(')') |
    (lit('(') >> &lit(':') > fail_expecting("a domain section (:requirements, :types, :constants, "
                                            ":predicates, :functions, :action, :durative-action or "
                                            ":derived)"));
inline const auto end_of_file = x3::rule<EndOfFileClass>{"end of file"} = x3::eoi;
inline const auto domain_rule_def = x3::eps > lit('(') > expect_kw("define", "'define'") >
                                    lit('(') > expect_kw("domain", "'domain'") > name > lit(')') >
                                    *domain_section > domain_end > end_of_file;

// ---- problem --------------------------------------------------------------------------------
inline const auto literal_def = negated_atom | atom;
inline const auto timed_literal_def = '(' >> kw("at") >> number > literal > ')';
inline const auto function_init_def = '(' >> lit('=') > function_target > numeric_expression > ')';
inline const auto init_element_def = timed_literal | function_init | negated_atom | atom;
inline const auto objects_section_def = '(' >> kw_string(":objects") > *typed_names > ')';
inline const auto init_section_def = '(' >> kw_string(":init") > *init_element > ')';
inline const auto goal_section_def = '(' >> kw_string(":goal") > formula > ')';
inline const auto optimization_def = kw_string("minimize") | kw_string("maximize");
inline const auto metric_def = '(' >> kw(":metric") > optimization > metric_expression > ')';
inline const auto problem_section_def =
    requirements | objects_section | init_section | goal_section | metric;
inline const auto problem_end = x3::rule<ProblemEndClass>{"')'"} =
    lit(')') | (lit('(') >> &lit(':') >
                fail_expecting("a problem section (:requirements, :objects, :init, :goal "
                               "or :metric)"));
inline const auto problem_rule_def = x3::eps > lit('(') > expect_kw("define", "'define'") >
                                     lit('(') > expect_kw("problem", "'problem'") > name >
                                     lit(')') > lit('(') > expect_kw(":domain", "'(:domain'") > name
                                     > lit(')') > *problem_section > problem_end > end_of_file;

BOOST_SPIRIT_DEFINE(name, equals_name, variable, requirement_name, number, term, names, either_type,
                    simple_type, type, typed_names, typed_variables)
BOOST_SPIRIT_DEFINE(function_term, bare_function, function_target, arithmetic_op, arithmetic,
                    numeric_expression, numeric_operands, metric_expression)
BOOST_SPIRIT_DEFINE(atom, equality, and_formula, or_formula, not_formula, imply_formula,
                    empty_formula, one_formula, two_formulas, quantified, comparison_op, comparison,
                    time_specifier, timed_formula, formula)
BOOST_SPIRIT_DEFINE(negated_atom, assign_op, numeric_effect, and_effect, forall_effect, when_effect,
                    timed_effect, empty_effect, effect)
BOOST_SPIRIT_DEFINE(requirements, types_section, constants_section, atom_skeleton,
                    predicates_section, typed_functions, functions_section, parameters, action,
                    durative_action, derived, domain_section, domain_rule)
BOOST_SPIRIT_DEFINE(literal, timed_literal, function_init, init_element, objects_section,
                    init_section, goal_section, optimization, metric, problem_section, problem_rule)

}  // namespace fleetplan::planner::pddl::grammar
