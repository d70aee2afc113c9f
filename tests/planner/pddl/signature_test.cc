// A domain's signature (planner/pddl/signature.h): types with their parents, constants, and
// every schema with its parameters - durative actions included, lower-cased.
#include "planner/pddl/signature.h"

#include <gtest/gtest.h>

#include "planner/pddl/front_end.h"

namespace fleetplan::planner::pddl {
namespace {

const char* kDomain = R"pddl(
(define (domain Hospital)
  (:requirements :typing :durative-actions)
  (:types Mobile Arm - Robot  robot Place - object  Tray - (either item cargo))
  (:constants Dock - Place)
  (:predicates (at ?r - robot ?p - place))
  (:action Drive :parameters (?R - mobile ?From ?To - place)
    :precondition (at ?R ?From) :effect (and (not (at ?R ?From)) (at ?R ?To)))
  (:durative-action Load :parameters (?a - arm ?p - place)
    :duration (= ?duration 2) :condition (at start (at ?a ?p)) :effect (at end (at ?a ?p))))
)pddl";

TEST(DomainSignatureTest, TypesConstantsAndEverySchemaLowerCased) {
  const ast::Domain domain = parse_domain(kDomain, "d.pddl");
  const DomainSignature s = signature(domain);
  EXPECT_EQ(s.name, "hospital");
  ASSERT_EQ(s.types.size(), 5u);
  EXPECT_EQ(s.types[0].name, "mobile");
  EXPECT_EQ(s.types[0].parents, std::vector<std::string>{"robot"});
  EXPECT_EQ(s.types[2].name, "robot");
  EXPECT_EQ(s.types[2].parents, std::vector<std::string>{"object"});
  EXPECT_EQ(s.types[4].name, "tray");
  EXPECT_EQ(s.types[4].parents, (std::vector<std::string>{"item", "cargo"}));
  EXPECT_EQ(s.constants, std::vector<std::string>{"dock"});
  ASSERT_EQ(s.schemas.size(), 2u);
  EXPECT_EQ(s.schemas[0].name, "drive");
  EXPECT_EQ(s.schemas[0].parameters, (std::vector<std::string>{"?r", "?from", "?to"}));
  EXPECT_FALSE(s.schemas[0].durative);
  ASSERT_NE(s.find("load"), nullptr);
  EXPECT_TRUE(s.find("load")->durative);
  EXPECT_EQ(s.find("nope"), nullptr);
  EXPECT_TRUE(s.temporal());
  EXPECT_TRUE(is_temporal(domain));
  EXPECT_EQ(domain_name(domain), "hospital");
}

TEST(DomainSignatureTest, DeclaredObjectsOfAProblem) {
  const ast::Problem problem = parse_problem(
      "(define (problem p) (:domain hospital) (:objects Mobile_1 - mobile W1 w2 - place) "
      "(:init) (:goal (and)))",
      "p.pddl");
  EXPECT_EQ(declared_objects(problem), (std::vector<std::string>{"mobile_1", "w1", "w2"}));
}

}  // namespace
}  // namespace fleetplan::planner::pddl
