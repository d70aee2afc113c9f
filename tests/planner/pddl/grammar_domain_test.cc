// One test per domain-level grammar rule (requirements, types, constants, predicates,
// functions, actions, derived), each with its negative cases: exact message and position.
#include <gtest/gtest.h>

#include "planner/pddl/front_end.h"
#include "tests/planner/pddl/pddl_test_util.h"

namespace fleetplan::planner::pddl {
namespace {

using test_util::domain_syntax_error;
using test_util::node;

TEST(PddlGrammarDomain, RequirementsKeepEveryName) {
  const ast::Domain d = parse_domain("(define (domain x) (:requirements :strips :ADL))", "d");
  ASSERT_EQ(d.requirements.size(), 1u);
  ASSERT_EQ(d.requirements[0].names.size(), 2u);
  EXPECT_EQ(d.requirements[0].names[1].text, ":ADL");
}

TEST(PddlGrammarDomain, RequirementWithoutColonIsAnError) {
  const SyntaxError e =
      domain_syntax_error("(define (domain x)\n  (:requirements :strips typing))");
  EXPECT_EQ(e.message(), "expected ')' to close (:requirements, found 'typing'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 26);
}

TEST(PddlGrammarDomain, TypesWithParentsAndEither) {
  const ast::Domain d = parse_domain(
      "(define (domain x) (:types truck plane - vehicle place thing - (either a b)))", "d");
  ASSERT_EQ(d.types.size(), 2u);
  EXPECT_EQ(d.types[0].names.size(), 2u);
  ASSERT_TRUE(d.types[0].type);
  EXPECT_EQ(d.types[0].type->names[0].text, "vehicle");
  ASSERT_TRUE(d.types[1].type);
  EXPECT_EQ(d.types[1].type->keyword, "either");
  EXPECT_EQ(d.types[1].type->names.size(), 2u);
}

TEST(PddlGrammarDomain, MissingTypeAfterDash) {
  const SyntaxError e = domain_syntax_error("(define (domain x)\n  (:types truck - ))");
  EXPECT_EQ(e.message(), "expected a type, found ')'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 19);
}

TEST(PddlGrammarDomain, EmptyEither) {
  const SyntaxError e = domain_syntax_error("(define (domain x)\n  (:types a - (either)))");
  EXPECT_EQ(e.message(), "expected a name, found ')'");
  EXPECT_EQ(e.where().column, 22);
}

TEST(PddlGrammarDomain, Constants) {
  const ast::Domain d = parse_domain("(define (domain x) (:constants depot - place c1 c2))", "d");
  ASSERT_EQ(d.constants.size(), 2u);
  EXPECT_EQ(d.constants[0].names[0].text, "depot");
  EXPECT_FALSE(d.constants[1].type);
  EXPECT_EQ(d.constants[1].names.size(), 2u);
}

TEST(PddlGrammarDomain, PredicatesWithTypedParameters) {
  const ast::Domain d =
      parse_domain("(define (domain x) (:predicates (at ?x ?y - place ?z) (handempty)))", "d");
  ASSERT_EQ(d.predicates.size(), 2u);
  EXPECT_EQ(d.predicates[0].name.text, "at");
  ASSERT_EQ(d.predicates[0].parameters.size(), 2u);
  EXPECT_EQ(d.predicates[0].parameters[0].variables.size(), 2u);
  EXPECT_EQ(d.predicates[0].parameters[1].variables[0].text, "?z");
  EXPECT_TRUE(d.predicates[1].parameters.empty());
}

TEST(PddlGrammarDomain, PredicateParameterMustBeAVariable) {
  const SyntaxError e = domain_syntax_error("(define (domain x)\n  (:predicates (at x)))");
  EXPECT_EQ(e.message(), "expected a variable or ')', found 'x'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 20);
}

TEST(PddlGrammarDomain, FunctionsWithResultTypes) {
  const ast::Domain d = parse_domain(
      "(define (domain x) (:functions (total-cost) - number (distance ?a ?b) (load ?t)))", "d");
  ASSERT_EQ(d.functions.size(), 2u);
  EXPECT_EQ(d.functions[0].functions[0].name.text, "total-cost");
  ASSERT_TRUE(d.functions[0].type);
  EXPECT_EQ(d.functions[0].type->names[0].text, "number");
  EXPECT_EQ(d.functions[1].functions.size(), 2u);
  EXPECT_FALSE(d.functions[1].type);
}

TEST(PddlGrammarDomain, ActionParts) {
  const ast::Domain d = parse_domain(
      "(define (domain x) (:action go :parameters (?a - place) :precondition (p ?a)"
      " :effect (not (p ?a))) (:action wait))",
      "d");
  ASSERT_EQ(d.actions.size(), 2u);
  EXPECT_EQ(d.actions[0].name.text, "go");
  EXPECT_EQ(d.actions[0].parameters.size(), 1u);
  ASSERT_TRUE(d.actions[0].precondition);
  ASSERT_TRUE(d.actions[0].effect);
  EXPECT_NE(node<ast::NegatedAtom>(*d.actions[0].effect), nullptr);
  EXPECT_FALSE(d.actions[1].precondition);
  EXPECT_FALSE(d.actions[1].effect);
}

TEST(PddlGrammarDomain, EmptyPreconditionAndEffect) {
  const ast::Domain d = parse_domain(
      "(define (domain x) (:action a :parameters () :precondition () :effect ()))", "d");
  ASSERT_TRUE(d.actions[0].precondition);
  const auto* c = node<ast::Connective>(*d.actions[0].precondition);
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->children.empty());
}

TEST(PddlGrammarDomain, MisspelledActionKeyword) {
  const SyntaxError e = domain_syntax_error(
      "(define (domain x)\n  (:action go :parameters (?a) :precondtion (p ?a)))");
  EXPECT_EQ(e.message(),
            "expected ':parameters', ':precondition', ':effect' or ')', found ':precondtion'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 32);
}

TEST(PddlGrammarDomain, OneEffectPerAction) {
  const SyntaxError e =
      domain_syntax_error("(define (domain x)\n  (:action go :effect (when (p) (q)) (r)))");
  EXPECT_EQ(e.message(), "expected ')' to close (:action go, found '(r'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 38);
}

TEST(PddlGrammarDomain, ActionWithoutName) {
  const SyntaxError e = domain_syntax_error("(define (domain x)\n  (:action :parameters (?a)))");
  EXPECT_EQ(e.message(), "expected a name, found ':parameters'");
  EXPECT_EQ(e.where().column, 12);
}

TEST(PddlGrammarDomain, ParametersNeedParentheses) {
  const SyntaxError e = domain_syntax_error("(define (domain x)\n  (:action go :parameters ?a))");
  EXPECT_EQ(e.message(), "expected '(', found '?a'");
  EXPECT_EQ(e.where().column, 27);
}

TEST(PddlGrammarDomain, Derived) {
  const ast::Domain d = parse_domain(
      "(define (domain x) (:derived (above ?x ?y) (or (on ?x ?y) (exists (?z) (and (on ?x ?z) "
      "(above ?z ?y))))))",
      "d");
  ASSERT_EQ(d.derived.size(), 1u);
  EXPECT_EQ(d.derived[0].head.name.text, "above");
  const auto* body = node<ast::Connective>(d.derived[0].body);
  ASSERT_NE(body, nullptr);
  EXPECT_EQ(body->keyword, "or");
  EXPECT_EQ(body->children.size(), 2u);
}

TEST(PddlGrammarDomain, DerivedWithoutBody) {
  const SyntaxError e = domain_syntax_error("(define (domain x)\n  (:derived (above ?x ?y)))");
  EXPECT_EQ(e.message(), "expected a formula, found ')'");
  EXPECT_EQ(e.where().column, 26);
}

TEST(PddlGrammarDomain, UnknownSection) {
  const SyntaxError e = domain_syntax_error("(define (domain x)\n  (:predicate (p)))");
  EXPECT_EQ(e.message(),
            "expected a domain section (:requirements, :types, :constants, :predicates, "
            ":functions, :action, :durative-action or :derived), found ':predicate'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 4);
}

TEST(PddlGrammarDomain, CaseInsensitiveKeywordsAndComments) {
  const ast::Domain d = parse_domain(
      "; a comment (with parentheses\n(DEFINE (DOMAIN Blocks) ; another\n"
      "  (:PREDICATES (On ?X ?Y)) ;; (:action ignored)\n"
      "  (:Action Stack :Parameters (?X) :Effect (AND (On ?X ?X))))",
      "d");
  EXPECT_EQ(d.name.text, "Blocks");
  ASSERT_EQ(d.actions.size(), 1u);
  EXPECT_EQ(d.actions[0].name.text, "Stack");
}

TEST(PddlGrammarDomain, NodesKnowTheirPosition) {
  const ast::Domain d =
      parse_domain("(define (domain x)\n  (:predicates (p))\n  (:action go))", "d.pddl");
  const SourceLocation where = d.source->location_of(d.actions[0]);
  EXPECT_EQ(where.file, "d.pddl");
  EXPECT_EQ(where.line, 3);
  EXPECT_EQ(where.column, 3);
  EXPECT_EQ(where.line_text, "  (:action go))");
  EXPECT_EQ(d.source->location_of(d.actions[0].name).column, 12);
}

}  // namespace
}  // namespace fleetplan::planner::pddl
