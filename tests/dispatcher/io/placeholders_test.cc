// Placeholder robots as PDDL text: the domain's type tree, names per type, init templates with
// the type hierarchy, and the text added to a problem (comments skipped, lines kept).
#include "dispatcher/io/placeholders.h"

#include <gtest/gtest.h>

#include "planner/pddl/front_end.h"

namespace fleetplan::dispatcher {
namespace {

const char* kDomain =
    "(define (domain d) (:requirements :typing)\n"
    "  (:types robot place - object mobile manipulator - robot carrier - mobile)\n"
    "  (:predicates (at ?r - robot ?p - place) (free ?r - robot))\n"
    "  (:action go :parameters (?r - mobile ?p - place) :precondition (and) :effect (at ?r "
    "?p)))\n";

TypeTree tree() {
  return TypeTree(planner::pddl::signature(planner::pddl::parse_domain(kDomain, "d.pddl")));
}

TEST(PlaceholdersTest, TypeTreeKnowsTheHierarchy) {
  const TypeTree types = tree();
  EXPECT_TRUE(types.has("carrier"));
  EXPECT_FALSE(types.has("humanoid"));
  EXPECT_TRUE(types.is_subtype("carrier", "robot"));
  EXPECT_TRUE(types.is_subtype("mobile", "mobile"));
  EXPECT_FALSE(types.is_subtype("robot", "mobile"));
  EXPECT_EQ(types.lineage("carrier"), (std::vector<std::string>{"robot", "mobile", "carrier"}));
  EXPECT_EQ(types.subtypes_of({"robot"}),
            (std::vector<std::string>{"robot", "mobile", "manipulator", "carrier"}));
}

TEST(PlaceholdersTest, NamesPerTypeAndCount) {
  const auto robots = make_placeholders({{"mobile", 2}, {"manipulator", 1}, {"carrier", 0}});
  ASSERT_EQ(robots.size(), 3u);
  EXPECT_EQ(robots[0].name, "mobile_1");
  EXPECT_EQ(robots[1].name, "mobile_2");
  EXPECT_EQ(robots[2].name, "manipulator_1");
  EXPECT_EQ(robots[2].type, "manipulator");
}

TEST(PlaceholdersTest, TextWithInitTemplatesOfTheTypeAndItsAncestors) {
  PlaceholderSet set;
  set.robots = make_placeholders({{"carrier", 1}, {"mobile", 2}, {"manipulator", 1}});
  set.init = {{"robot", "(free {name})"}, {"mobile", "(at {name} dock)"}};
  const PlaceholderText text = placeholder_text(set, tree(), {"mobile_2"});
  EXPECT_EQ(text.objects, "carrier_1 - carrier mobile_1 - mobile manipulator_1 - manipulator");
  EXPECT_EQ(text.init,
            "(free carrier_1) (at carrier_1 dock) (free mobile_1) (at mobile_1 dock) "
            "(free manipulator_1)");
  EXPECT_EQ(expand_template("(a {name}) (b {name})", "x_1"), "(a x_1) (b x_1)");
}

TEST(PlaceholdersTest, AddedToTheProblemsSections) {
  PlaceholderText text{"mobile_1 - mobile", "(free mobile_1)"};
  const std::string problem =
      "; (:init in a comment\n(define (problem p) (:domain d)\n  (:OBJECTS a - place)\n"
      "  (:init (at x a))\n  (:goal (at mobile_1 a)))\n";
  const std::string out = add_to_problem(problem, text);
  EXPECT_EQ(out,
            "; (:init in a comment\n(define (problem p) (:domain d)\n  (:OBJECTS mobile_1 - "
            "mobile a - place)\n  (:init (free mobile_1) (at x a))\n  (:goal (at mobile_1 a)))\n");
  // Without an objects section one is added before the init.
  EXPECT_EQ(add_to_problem("(define (problem p) (:domain d) (:init) (:goal (and)))", text),
            "(define (problem p) (:domain d) (:objects mobile_1 - mobile) (:init (free "
            "mobile_1)) (:goal (and)))");
  EXPECT_EQ(add_to_problem("(define (problem p) (:domain d))", text),
            "(define (problem p) (:domain d))");
  EXPECT_EQ(add_to_problem(problem, PlaceholderText{}), problem);
  EXPECT_EQ(declared_objects(out), (std::set<std::string>{"mobile_1", "a"}));
  EXPECT_TRUE(declared_objects("(define (problem").empty());
}

}  // namespace
}  // namespace fleetplan::dispatcher
