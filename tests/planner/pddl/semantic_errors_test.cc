// Semantic errors of the front end: each with its exact message and position.
#include <gtest/gtest.h>

#include "planner/pddl/front_end.h"
#include "tests/planner/pddl/pddl_test_util.h"

namespace fleetplan::planner::pddl {
namespace {

using test_util::build_error;
using test_util::domain_with;
using test_util::problem_with;

constexpr int kLine = test_util::kDomainHeaderLines + 1;  // first line of a test's domain text

TEST(PddlSemanticErrors, UndefinedType) {
  const auto e = build_error<SemanticError>(
      domain_with("  (:action a :parameters (?x - cart) :effect (free depot))"));
  EXPECT_EQ(e.message(), "undefined type 'cart'");
  EXPECT_EQ(e.where().file, "d.pddl");
  EXPECT_EQ(e.where().line, kLine);
  EXPECT_EQ(e.where().column, 32);
}

TEST(PddlSemanticErrors, UndefinedPredicate) {
  const auto e = build_error<SemanticError>(domain_with("  (:action a :effect (fly depot))"));
  EXPECT_EQ(e.message(), "undefined predicate 'fly'");
  EXPECT_EQ(e.where().line, kLine);
  EXPECT_EQ(e.where().column, 23);
}

TEST(PddlSemanticErrors, UndefinedConstantInDomain) {
  const auto e = build_error<SemanticError>(domain_with("  (:action a :effect (free home))"));
  EXPECT_EQ(e.message(), "undefined constant 'home'");
  EXPECT_EQ(e.where().column, 28);
}

TEST(PddlSemanticErrors, UndefinedObjectInGoal) {
  const auto e = build_error<SemanticError>(domain_with(""), problem_with("  (:goal (free c))"));
  EXPECT_EQ(e.message(), "undefined object 'c'");
  EXPECT_EQ(e.where().file, "p.pddl");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().column, 16);
}

TEST(PddlSemanticErrors, ImplicitObjectInInit) {
  const auto e = build_error<SemanticError>(domain_with(""),
                                            problem_with("  (:init (free c)) (:goal (free a))"));
  EXPECT_EQ(e.message(), "undefined object 'c'");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().column, 16);
}

TEST(PddlSemanticErrors, UndefinedFunction) {
  const auto e = build_error<SemanticError>(
      domain_with("  (:action a :effect (increase (total-cost) (length depot)))"));
  EXPECT_EQ(e.message(), "undefined function 'length'");
  EXPECT_EQ(e.where().column, 46);
}

TEST(PddlSemanticErrors, WrongArity) {
  const auto e =
      build_error<SemanticError>(domain_with("  (:action a :effect (free depot depot))"));
  EXPECT_EQ(e.message(), "predicate 'free' takes 1 arguments, got 2");
  EXPECT_EQ(e.where().column, 22);
}

TEST(PddlSemanticErrors, WrongFunctionArity) {
  const auto e = build_error<SemanticError>(
      domain_with("  (:action a :effect (increase (total-cost) (distance depot)))"));
  EXPECT_EQ(e.message(), "function 'distance' takes 2 arguments, got 1");
  EXPECT_EQ(e.where().column, 45);
}

TEST(PddlSemanticErrors, ObjectOfTheWrongType) {
  const auto e = build_error<SemanticError>(domain_with(""),
                                            problem_with("  (:init (at a b)) (:goal (free a))"));
  EXPECT_EQ(e.message(),
            "object 'a' of type 'place' does not fit argument 1 of 'at' (type 'vehicle')");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().column, 14);
}

TEST(PddlSemanticErrors, ConstantOfTheWrongTypeInAnAction) {
  const auto e =
      build_error<SemanticError>(domain_with("  (:action a :parameters (?t - truck)\n"
                                             "   :effect (and (at ?t depot) (at depot depot)))"));
  EXPECT_EQ(e.message(),
            "object 'depot' of type 'place' does not fit argument 1 of 'at' (type 'vehicle')");
  EXPECT_EQ(e.where().column, 35);
  EXPECT_EQ(e.where().line, test_util::kDomainHeaderLines + 2);
}

TEST(PddlSemanticErrors, VariableNotInScope) {
  const auto e = build_error<SemanticError>(
      domain_with("  (:action a :parameters (?p - place) :effect (free ?q))"));
  EXPECT_EQ(e.message(), "variable '?q' is not in scope");
  EXPECT_EQ(e.where().column, 53);
}

TEST(PddlSemanticErrors, QuantifiedVariableOutOfItsScope) {
  const auto e = build_error<SemanticError>(
      domain_with("  (:action a :precondition (and (exists (?p) (free ?p)) (free ?p)))"));
  EXPECT_EQ(e.message(), "variable '?p' is not in scope");
  EXPECT_EQ(e.where().column, 63);
}

TEST(PddlSemanticErrors, DuplicateType) {
  const auto e = build_error<SemanticError>(
      "(define (domain test) (:requirements :typing)\n  (:types a b - object a))",
      test_util::kSimpleProblem);
  EXPECT_EQ(e.message(), "duplicate type 'a'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 24);
}

TEST(PddlSemanticErrors, DuplicatePredicate) {
  const auto e = build_error<SemanticError>(
      "(define (domain test)\n  (:predicates (p) (q) (P ?x)))", test_util::kSimpleProblem);
  EXPECT_EQ(e.message(), "duplicate predicate 'p'");
  EXPECT_EQ(e.where().column, 25);
}

TEST(PddlSemanticErrors, DuplicateAction) {
  const auto e = build_error<SemanticError>(
      domain_with("  (:action go :effect (free depot))\n  (:action Go :effect (free depot))"));
  EXPECT_EQ(e.message(), "duplicate action 'go'");
  EXPECT_EQ(e.where().line, kLine + 1);
  EXPECT_EQ(e.where().column, 12);
}

TEST(PddlSemanticErrors, DuplicateParameter) {
  const auto e = build_error<SemanticError>(
      domain_with("  (:action go :parameters (?a - place ?a - truck) :effect (free ?a))"));
  EXPECT_EQ(e.message(), "duplicate variable '?a'");
  EXPECT_EQ(e.where().column, 39);
}

TEST(PddlSemanticErrors, DuplicateObject) {
  const auto e = build_error<SemanticError>(
      domain_with(""),
      "(define (problem p) (:domain test)\n  (:objects a b - place a - truck)"
      " (:goal (free a)))");
  EXPECT_EQ(e.message(), "duplicate object 'a'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 25);
}

TEST(PddlSemanticErrors, ObjectWithTheNameOfAConstant) {
  const auto e =
      build_error<SemanticError>(domain_with(""),
                                 "(define (problem p) (:domain test)\n  (:objects depot - place)"
                                 " (:goal (free depot)))");
  EXPECT_EQ(e.message(), "duplicate object 'depot' (declared as a constant)");
  EXPECT_EQ(e.where().column, 13);
}

TEST(PddlSemanticErrors, UnknownRequirement) {
  const auto e = build_error<SemanticError>(
      "(define (domain test)\n  (:requirements :strips :magic))", test_util::kSimpleProblem);
  EXPECT_EQ(e.message(), "unknown requirement ':magic'");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 26);
}

TEST(PddlSemanticErrors, EffectOnADerivedPredicate) {
  const auto e = build_error<SemanticError>(domain_with(
      "  (:derived (free ?p - place) (road ?p ?p))\n  (:action a :effect (free depot))"));
  EXPECT_EQ(e.message(), "derived predicate 'free' cannot be an effect");
  EXPECT_EQ(e.where().line, kLine + 1);
  EXPECT_EQ(e.where().column, 22);
}

TEST(PddlSemanticErrors, TypeCycle) {
  const auto e = build_error<SemanticError>(
      "(define (domain test) (:requirements :typing)\n  (:types a - b b - a))",
      test_util::kSimpleProblem);
  EXPECT_EQ(e.message(), "type hierarchy has a cycle through 'a'");
  EXPECT_EQ(e.where().column, 11);
}

TEST(PddlSemanticErrors, ProblemWithoutGoal) {
  const auto e =
      build_error<SemanticError>(domain_with(""), "(define (problem p) (:domain test) (:init))");
  EXPECT_EQ(e.message(), "problem 'p' has no :goal");
  EXPECT_EQ(e.where().column, 18);
}

}  // namespace
}  // namespace fleetplan::planner::pddl
