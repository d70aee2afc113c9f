// Problem-level rules (objects, init, timed initial literals, goal, metric) and the errors that
// concern the whole file: truncation, unbalanced parentheses, trailing text.
#include <gtest/gtest.h>

#include "planner/pddl/front_end.h"
#include "tests/planner/pddl/pddl_test_util.h"

namespace fleetplan::planner::pddl {
namespace {

using test_util::domain_syntax_error;
using test_util::node;
using test_util::problem_syntax_error;

TEST(PddlGrammarProblem, AllSections) {
  const ast::Problem p = parse_problem(
      "(define (problem p1) (:domain Test) (:requirements :typing)\n"
      " (:objects a b - place t)\n"
      " (:init (at t a) (not (at t b)) (= (total-cost) 0) (= (dist a b) 4.5))\n"
      " (:goal (and (at t b)))\n"
      " (:metric minimize (total-cost)))",
      "p");
  EXPECT_EQ(p.name.text, "p1");
  EXPECT_EQ(p.domain.text, "Test");
  EXPECT_EQ(p.requirements.size(), 1u);
  EXPECT_EQ(p.objects.size(), 2u);
  ASSERT_EQ(p.init.size(), 4u);
  EXPECT_NE(node<ast::Atom>(p.init[0]), nullptr);
  EXPECT_NE(node<ast::NegatedAtom>(p.init[1]), nullptr);
  const auto* value = node<ast::FunctionInit>(p.init[3]);
  ASSERT_NE(value, nullptr);
  EXPECT_EQ(value->function.function.text, "dist");
  EXPECT_DOUBLE_EQ(node<ast::Number>(value->value)->value, 4.5);
  ASSERT_TRUE(p.goal);
  ASSERT_TRUE(p.metric);
  EXPECT_EQ(p.metric->direction, "minimize");
}

TEST(PddlGrammarProblem, TimedInitialLiteral) {
  const ast::Problem p = parse_problem(
      "(define (problem p1) (:domain d) (:init (at 10 (open door)) (at 20.5 (not (open door)))"
      " (at robot door)) (:goal (open door)))",
      "p");
  ASSERT_EQ(p.init.size(), 3u);
  const auto* til = node<ast::TimedInitialLiteral>(p.init[1]);
  ASSERT_NE(til, nullptr);
  EXPECT_DOUBLE_EQ(til->time.value, 20.5);
  EXPECT_NE(node<ast::NegatedAtom>(til->literal), nullptr);
  // `(at robot door)` is an ordinary atom of a predicate named "at".
  EXPECT_NE(node<ast::Atom>(p.init[2]), nullptr);
}

TEST(PddlGrammarProblem, TimedInitialLiteralWithoutLiteral) {
  const SyntaxError e = problem_syntax_error("(define (problem p1) (:domain d)\n (:init (at 10)))");
  EXPECT_EQ(e.message(), "expected a literal, found ')'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 15);
}

TEST(PddlGrammarProblem, FunctionValueNeedsANumber) {
  const SyntaxError e =
      problem_syntax_error("(define (problem p1) (:domain d)\n (:init (= (total-cost))))");
  EXPECT_EQ(e.message(), "expected a numeric expression, found ')'");
  EXPECT_EQ(e.where().column, 24);
}

TEST(PddlGrammarProblem, MetricTotalTimeWithoutParentheses) {
  const ast::Problem p = parse_problem(
      "(define (problem p1) (:domain d) (:goal (p)) (:metric minimize total-time))", "p");
  ASSERT_TRUE(p.metric);
  const auto* f = node<ast::FunctionTerm>(p.metric->expression);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->function.text, "total-time");
}

TEST(PddlGrammarProblem, MetricNeedsDirection) {
  const SyntaxError e = problem_syntax_error(
      "(define (problem p1) (:domain d) (:goal (p))\n (:metric smallest (total-cost)))");
  EXPECT_EQ(e.message(), "expected 'minimize' or 'maximize', found 'smallest'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 11);
}

TEST(PddlGrammarProblem, MissingDomain) {
  const SyntaxError e = problem_syntax_error("(define (problem p1)\n (:objects a))");
  EXPECT_EQ(e.message(), "expected '(:domain', found ':objects'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 3);
}

TEST(PddlGrammarProblem, UnknownSection) {
  const SyntaxError e = problem_syntax_error("(define (problem p1) (:domain d)\n (:object a))");
  EXPECT_EQ(e.message(),
            "expected a problem section (:requirements, :objects, :init, :goal or :metric), "
            "found ':object'");
  EXPECT_EQ(e.where().column, 3);
}

TEST(PddlGrammarFile, NotPddl) {
  const SyntaxError e = domain_syntax_error("Number of literals: 12\n");
  EXPECT_EQ(e.message(), "expected '(', found 'Number'");
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 1);
}

TEST(PddlGrammarFile, MisspelledDefine) {
  const SyntaxError e = problem_syntax_error("(defie (problem p)\n (:domain d))");
  EXPECT_EQ(e.message(), "expected 'define', found 'defie'");
  EXPECT_EQ(e.where().column, 2);
}

TEST(PddlGrammarFile, ByteOrderMarkIsSkipped) {
  const ast::Domain d = parse_domain("\xEF\xBB\xBF(define (domain x))", "d");
  EXPECT_EQ(d.name.text, "x");
}

TEST(PddlGrammarFile, EmptyFile) {
  const SyntaxError e = domain_syntax_error("  ; nothing here\n");
  EXPECT_EQ(e.message(), "unexpected end of file: expected '('");
  EXPECT_EQ(e.where().line, 1);
}

TEST(PddlGrammarFile, TruncatedInsideAnAction) {
  const SyntaxError e = domain_syntax_error(
      "(define (domain d)\n  (:predicates (at ?x))\n"
      "  (:action move :parameters (?x) :precondition (at ?x\n\n; the rest is missing\n");
  EXPECT_EQ(e.message(), "unexpected end of file: expected ')' to close (:action move from line 3");
  // Just after the last token, not on the empty lines after it.
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 54);
  EXPECT_EQ(e.where().line_text, "  (:action move :parameters (?x) :precondition (at ?x");
}

TEST(PddlGrammarFile, TruncatedAfterTheLastSection) {
  const SyntaxError e = domain_syntax_error("(define (domain d)\n  (:predicates (at ?x))\n");
  EXPECT_EQ(e.message(), "unexpected end of file: expected ')' to close (define from line 1");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 24);
}

TEST(PddlGrammarFile, MissingParenthesisInTheMiddle) {
  const SyntaxError e = domain_syntax_error(
      "(define (domain d)\n  (:predicates (p ?x) (q)\n  (:action move :effect (q)))");
  EXPECT_EQ(e.message(), "expected ')' to close (:predicates from line 2, found '(:action'");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 3);
}

TEST(PddlGrammarFile, ExtraClosingParenthesis) {
  const SyntaxError e = domain_syntax_error("(define (domain d)\n  (:predicates (p ?x) (q)))\n)\n");
  EXPECT_EQ(e.message(), "unbalanced ')': nothing is left open for it to close");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 1);
}

TEST(PddlGrammarFile, TextAfterTheDefinition) {
  const SyntaxError e = domain_syntax_error("(define (domain d))\n(:action x)");
  EXPECT_EQ(e.message(), "unexpected text after the end of (define ...)");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 1);
}

TEST(PddlGrammarFile, CaretLineInWhat) {
  const SyntaxError e = domain_syntax_error("(define (domain d)\n  (:types truck - ))");
  EXPECT_EQ(std::string(e.what()),
            "d.pddl:2:19: error: expected a type, found ')'\n  "
            "  (:types truck - ))\n"
            "                    ^");
}

}  // namespace
}  // namespace fleetplan::planner::pddl
