// Warnings (undeclared requirements, a problem for another domain), strict mode, and the
// constructs that parse but that a LiftedTask cannot carry (UnsupportedFeature).
#include <gtest/gtest.h>

#include "planner/pddl/front_end.h"
#include "tests/planner/pddl/pddl_test_util.h"

namespace fleetplan::planner::pddl {
namespace {

using test_util::build;
using test_util::build_error;
using test_util::domain_with;
using test_util::problem_with;

const std::string kUntypedDomain =
    "(define (domain test)\n"
    "  (:predicates (p ?x) (q ?x))\n"
    "  (:action a :parameters (?x) :precondition (not (p ?x)) :effect (q ?x)))\n";
const std::string kUntypedProblem =
    "(define (problem p1) (:domain test) (:objects o) (:init) (:goal (q o)))";

TEST(PddlWarnings, UndeclaredRequirementOncePerRequirement) {
  const std::string domain =
      "(define (domain test)\n"
      "  (:predicates (p ?x) (q ?x))\n"
      "  (:action a :parameters (?x) :precondition (not (p ?x)) :effect (q ?x))\n"
      "  (:action b :parameters (?x) :precondition (not (q ?x)) :effect (p ?x)))\n";
  std::vector<Diagnostic> warnings;
  build(domain, kUntypedProblem, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].message, "requirement ':negative-preconditions' is used but not declared");
  EXPECT_EQ(warnings[0].where.line, 3);
  EXPECT_EQ(warnings[0].where.column, 45);
}

TEST(PddlWarnings, AdlImpliesItsParts) {
  const std::string domain =
      "(define (domain test) (:requirements :adl)\n"
      "  (:predicates (p ?x) (q ?x))\n"
      "  (:action a :parameters (?x) :precondition (or (not (p ?x)) (exists (?y) (p ?y)))\n"
      "   :effect (forall (?y) (when (p ?y) (q ?y)))))\n";
  std::vector<Diagnostic> warnings;
  build(domain, kUntypedProblem, &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front().format();
}

TEST(PddlWarnings, ProblemForAnotherDomain) {
  std::vector<Diagnostic> warnings;
  build(domain_with(""), "(define (problem p1)\n  (:domain domainname) (:goal (free depot)))",
        &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].message,
            "problem is for domain 'domainname' but the domain file defines 'test'");
  EXPECT_EQ(warnings[0].where.file, "p.pddl");
  EXPECT_EQ(warnings[0].where.line, 2);
  EXPECT_EQ(warnings[0].where.column, 12);
}

TEST(PddlWarnings, StrictTurnsAWarningIntoAnError) {
  const auto e = build_error<SemanticError>(kUntypedDomain, kUntypedProblem, /*strict=*/true);
  EXPECT_EQ(e.message(),
            "requirement ':negative-preconditions' is used but not declared (strict mode)");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 45);
}

TEST(PddlWarnings, NoWarningsVectorIsFine) {
  EXPECT_NO_THROW(build(kUntypedDomain, kUntypedProblem, nullptr));
}

TEST(PddlUnsupported, DurativeAction) {
  const auto e = build_error<UnsupportedFeature>(
      "(define (domain test) (:requirements :durative-actions)\n  (:predicates (p))\n"
      "  (:durative-action go :parameters () :duration (= ?duration 1)\n"
      "   :condition (at start (p)) :effect (at end (not (p)))))",
      "(define (problem p1) (:domain test) (:goal (p)))");
  EXPECT_EQ(e.message(),
            "durative actions are planned by the temporal planner (fleetplan plan); this "
            "front end takes classical domains only");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 3);
}

TEST(PddlUnsupported, NumericCondition) {
  const auto e = build_error<UnsupportedFeature>(
      domain_with("  (:action a :parameters (?x ?y - place)\n"
                  "   :precondition (> (distance ?x ?y) 2) :effect (free ?x))"));
  EXPECT_EQ(e.message(), "numeric conditions are not supported yet");
  EXPECT_EQ(e.where().line, test_util::kDomainHeaderLines + 2);
  EXPECT_EQ(e.where().column, 18);
}

TEST(PddlUnsupported, NumericEffect) {
  const auto e = build_error<UnsupportedFeature>(domain_with(
      "  (:action a :parameters (?x ?y - place) :effect (increase (distance ?x ?y) 1))"));
  EXPECT_EQ(e.message(),
            "numeric effects are not supported yet (only (increase (total-cost) ...) is)");
  EXPECT_EQ(e.where().column, 50);
}

TEST(PddlUnsupported, ConditionalCost) {
  const auto e = build_error<UnsupportedFeature>(
      domain_with("  (:action a :effect (when (free depot) (increase (total-cost) 1)))"));
  EXPECT_EQ(e.message(), "conditional or quantified action costs are not supported");
  EXPECT_EQ(e.where().column, 41);
}

TEST(PddlUnsupported, TimedInitialLiteral) {
  const auto e = build_error<UnsupportedFeature>(
      domain_with(""), problem_with("  (:init (at 10 (free a))) (:goal (free a))"));
  EXPECT_EQ(e.message(), "timed initial literals are not supported yet");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().column, 10);
}

TEST(PddlUnsupported, ObjectFluents) {
  const auto e = build_error<UnsupportedFeature>(
      "(define (domain test) (:requirements :object-fluents :typing) (:types place)\n"
      "  (:functions (location ?x) - place))");
  EXPECT_EQ(e.message(), "object fluents are not supported yet");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 31);
}

TEST(PddlUnsupported, MaximizeMetric) {
  const auto e = build_error<UnsupportedFeature>(
      domain_with(""), problem_with("  (:goal (free a)) (:metric maximize (total-cost))"));
  EXPECT_EQ(e.message(), "only (:metric minimize (total-cost)) and (total-time) are supported");
  EXPECT_EQ(e.where().column, 20);
}

}  // namespace
}  // namespace fleetplan::planner::pddl
