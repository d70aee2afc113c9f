// One test per formula and effect rule: connectives, quantifiers, equality, comparisons,
// when/forall effects, numeric effects, action costs and durative actions.
#include <gtest/gtest.h>

#include "planner/pddl/front_end.h"
#include "tests/planner/pddl/pddl_test_util.h"

namespace fleetplan::planner::pddl {
namespace {

using test_util::domain_syntax_error;
using test_util::node;

// The text under test starts at line 3, column 1.
std::string with_precondition(const std::string& formula) {
  return "(define (domain x)\n  (:action a :precondition\n" + formula + "))";
}
std::string with_effect(const std::string& effect) {
  return "(define (domain x)\n  (:action a :effect\n" + effect + "))";
}
ast::Formula precondition(const std::string& formula) {
  return *parse_domain(with_precondition(formula), "d").actions.at(0).precondition;
}
ast::Effect effect(const std::string& text) {
  return *parse_domain(with_effect(text), "d").actions.at(0).effect;
}

TEST(PddlGrammarFormula, Atom) {
  const ast::Formula parsed = precondition("(at ?x depot)");
  const auto* a = node<ast::Atom>(parsed);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->predicate.text, "at");
  ASSERT_EQ(a->terms.size(), 2u);
  EXPECT_NE(node<ast::Variable>(a->terms[0]), nullptr);
  EXPECT_NE(node<ast::Name>(a->terms[1]), nullptr);
}

TEST(PddlGrammarFormula, AtomMissingCloseParenthesis) {
  const SyntaxError e = domain_syntax_error(with_precondition("(and (at ?x (p))"));
  EXPECT_EQ(e.message(), "expected ')' to close (at, found '(p'");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 13);
}

TEST(PddlGrammarFormula, AndOrImplyNot) {
  const ast::Formula parsed = precondition("(and (p) (or (q) (r)) (imply (p) (q)) (not (p)))");
  const auto* c = node<ast::Connective>(parsed);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->keyword, "and");
  ASSERT_EQ(c->children.size(), 4u);
  EXPECT_EQ(node<ast::Connective>(c->children[1])->keyword, "or");
  EXPECT_EQ(node<ast::Connective>(c->children[2])->children.size(), 2u);
  EXPECT_EQ(node<ast::Connective>(c->children[3])->keyword, "not");
}

TEST(PddlGrammarFormula, NotNeedsExactlyOneFormula) {
  const SyntaxError empty = domain_syntax_error(with_precondition("(not)"));
  EXPECT_EQ(empty.message(), "expected a formula, found ')'");
  EXPECT_EQ(empty.where().column, 5);
  const SyntaxError two = domain_syntax_error(with_precondition("(not (p) (q))"));
  EXPECT_EQ(two.message(), "expected ')' to close (not, found '(q'");
  EXPECT_EQ(two.where().column, 10);
}

TEST(PddlGrammarFormula, ImplyNeedsTwoFormulas) {
  const SyntaxError e = domain_syntax_error(with_precondition("(imply (p))"));
  EXPECT_EQ(e.message(), "expected two formulas, found '(p'");
  EXPECT_EQ(e.where().column, 8);
}

TEST(PddlGrammarFormula, Quantifiers) {
  const ast::Formula parsed = precondition("(forall (?x - t ?y) (exists (?z) (p ?x ?z)))");
  const auto* q = node<ast::Quantified>(parsed);
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->keyword, "forall");
  ASSERT_EQ(q->variables.size(), 2u);
  const auto* inner = node<ast::Quantified>(q->body);
  ASSERT_NE(inner, nullptr);
  EXPECT_EQ(inner->keyword, "exists");
}

TEST(PddlGrammarFormula, QuantifierNeedsVariableList) {
  const SyntaxError e = domain_syntax_error(with_precondition("(exists ?x (p ?x))"));
  EXPECT_EQ(e.message(), "expected '(', found '?x'");
  EXPECT_EQ(e.where().column, 9);
}

TEST(PddlGrammarFormula, EqualityIsAnAtomNamedEquals) {
  const ast::Formula parsed = precondition("(= ?x depot)");
  const auto* a = node<ast::Atom>(parsed);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->predicate.text, "=");
  EXPECT_EQ(a->terms.size(), 2u);
}

TEST(PddlGrammarFormula, NumericComparison) {
  const ast::Formula parsed = precondition("(<= (fuel ?t) (+ 3 (* 2 (load ?t))))");
  const auto* c = node<ast::Comparison>(parsed);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->op, "<=");
  EXPECT_NE(node<ast::FunctionTerm>(c->lhs), nullptr);
  const auto* sum = node<ast::ArithmeticExpression>(c->rhs);
  ASSERT_NE(sum, nullptr);
  EXPECT_EQ(sum->op, "+");
  EXPECT_EQ(sum->operands.size(), 2u);
}

TEST(PddlGrammarFormula, ComparisonNeedsTwoOperands) {
  const SyntaxError e = domain_syntax_error(with_precondition("(> (fuel ?t))"));
  EXPECT_EQ(e.message(), "expected a numeric expression, found ')'");
  EXPECT_EQ(e.where().column, 13);
}

TEST(PddlGrammarEffect, AndNotAtom) {
  const ast::Effect parsed = effect("(and (p) (not (q)))");
  const auto* a = node<ast::AndEffect>(parsed);
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->children.size(), 2u);
  EXPECT_NE(node<ast::Atom>(a->children[0]), nullptr);
  EXPECT_NE(node<ast::NegatedAtom>(a->children[1]), nullptr);
}

TEST(PddlGrammarEffect, NotOfAFormulaIsNotAnEffect) {
  const SyntaxError e = domain_syntax_error(with_effect("(not (and (p)))"));
  EXPECT_EQ(e.message(), "expected an atom, found '(and'");
  EXPECT_EQ(e.where().column, 6);
}

TEST(PddlGrammarEffect, ForallAndWhen) {
  const ast::Effect parsed = effect("(forall (?x) (when (p ?x) (and (q ?x))))");
  const auto* f = node<ast::ForallEffect>(parsed);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->variables.size(), 1u);
  const auto* w = node<ast::WhenEffect>(f->body);
  ASSERT_NE(w, nullptr);
  EXPECT_NE(node<ast::Atom>(w->condition), nullptr);
  EXPECT_NE(node<ast::AndEffect>(w->body), nullptr);
}

TEST(PddlGrammarEffect, WhenWithoutEffect) {
  const SyntaxError e = domain_syntax_error(with_effect("(when (p))"));
  EXPECT_EQ(e.message(), "expected an effect, found ')'");
  EXPECT_EQ(e.where().column, 10);
}

TEST(PddlGrammarEffect, ActionCostIncrease) {
  const ast::Effect parsed = effect("(increase (total-cost) (distance ?a ?b))");
  const auto* n = node<ast::NumericEffect>(parsed);
  ASSERT_NE(n, nullptr);
  EXPECT_EQ(n->op, "increase");
  EXPECT_EQ(n->target.function.text, "total-cost");
  EXPECT_NE(node<ast::FunctionTerm>(n->value), nullptr);
}

TEST(PddlGrammarEffect, NumericAssignments) {
  const ast::Effect parsed =
      effect("(and (assign (f) 1) (decrease (f) 2.5) (scale-up (f) 2) (scale-down (f) (- 4)))");
  const auto* a = node<ast::AndEffect>(parsed);
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->children.size(), 4u);
  EXPECT_EQ(node<ast::NumericEffect>(a->children[2])->op, "scale-up");
  const auto* neg =
      node<ast::ArithmeticExpression>(node<ast::NumericEffect>(a->children[3])->value);
  ASSERT_NE(neg, nullptr);
  EXPECT_EQ(neg->operands.size(), 1u);
  EXPECT_DOUBLE_EQ(node<ast::Number>(node<ast::NumericEffect>(a->children[1])->value)->value, 2.5);
}

TEST(PddlGrammarEffect, IncreaseNeedsAFunction) {
  const SyntaxError e = domain_syntax_error(with_effect("(increase 5 1)"));
  EXPECT_EQ(e.message(), "expected a function term such as (total-cost), found '5'");
  EXPECT_EQ(e.where().column, 11);
}

TEST(PddlGrammarDurative, DurativeAction) {
  const ast::Domain d = parse_domain(
      "(define (domain x) (:durative-action go :parameters (?r)\n"
      " :duration (= ?duration (dist ?r))\n"
      " :condition (and (at start (p ?r)) (over all (q)))\n"
      " :effect (and (at start (not (p ?r))) (at end (increase (moved) 1)))))",
      "d");
  ASSERT_EQ(d.durative_actions.size(), 1u);
  const ast::DurativeAction& a = d.durative_actions[0];
  const auto* duration = node<ast::Comparison>(a.duration);
  ASSERT_NE(duration, nullptr);
  EXPECT_NE(node<ast::Variable>(duration->lhs), nullptr);
  const auto* condition = node<ast::Connective>(*a.condition);
  ASSERT_NE(condition, nullptr);
  EXPECT_EQ(node<ast::TimedFormula>(condition->children[0])->when, "at start");
  EXPECT_EQ(node<ast::TimedFormula>(condition->children[1])->when, "over all");
  const auto* effects = node<ast::AndEffect>(*a.effect);
  ASSERT_NE(effects, nullptr);
  EXPECT_EQ(node<ast::TimedEffect>(effects->children[1])->when, "at end");
}

TEST(PddlGrammarDurative, DurationInequalities) {
  const ast::Domain d = parse_domain(
      "(define (domain x) (:durative-action go :parameters ()\n"
      " :duration (and (>= ?duration 1) (<= ?duration (limit))) :condition () :effect ()))",
      "d");
  const auto* c = node<ast::Connective>(d.durative_actions.at(0).duration);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(node<ast::Comparison>(c->children[1])->op, "<=");
}

TEST(PddlGrammarDurative, DurationIsRequired) {
  const SyntaxError e = domain_syntax_error(
      "(define (domain x)\n  (:durative-action go :parameters () :condition (p)))");
  EXPECT_EQ(e.message(), "expected ':duration', found ':condition'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 39);
}

TEST(PddlGrammarDurative, AtNeedsStartOrEndInATimedFormula) {
  // `(at start` commits; `(at ?x ...)` stays an atom.
  const SyntaxError e = domain_syntax_error(
      "(define (domain x)\n  (:durative-action go :duration (= ?duration 1)\n"
      "    :condition (at start)))");
  EXPECT_EQ(e.message(), "expected a formula, found ')'");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 25);
  const ast::Formula atom = precondition("(at ?x ?y)");
  EXPECT_NE(node<ast::Atom>(atom), nullptr);
}

}  // namespace
}  // namespace fleetplan::planner::pddl
