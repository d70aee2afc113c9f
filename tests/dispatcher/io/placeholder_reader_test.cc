// The reader's placeholder rules (docs/end-to-end.md, "Placeholder robots"): one per domain
// robot type the fleet has, pddl.placeholders counts, pddl.fleet_types, init templates, problem
// files that opt in, the planning latency fields, and a positioned error for each.
#include <gtest/gtest.h>

#include "dispatcher/decompose/task_planner.h"
#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/io/scenario_error.h"
#include "tests/dispatcher/io/expect_error.h"

namespace fleetplan::dispatcher {
namespace {

const std::string kFile = std::string(FLEETPLAN_SOURCE_DIR) + "/problems/e2e/inline.yaml";

// Lines: 1 pddl, 2 domain, 3 actions, 4.. `extra`, then locations, robots (one line each), tasks.
std::string scenario(const std::string& extra, const std::string& robots,
                     const std::string& tasks =
                         "  - {id: go, release: 0, goal: '(visited "
                         "nav-2)'}\n") {
  return "pddl:\n  domain: ../../domains/service/domain.pddl\n"
         "  actions: {goto: {capability: move}, pick: {capability: pick}}\n" +
         extra +
         "locations: {shelf-1: [5, 10], dock-1: [6, 9], drop-1: [1, 1], nav-2: [8, 10]}\n"
         "robots:\n" +
         robots + "tasks:\n" + tasks;
}

const std::string kFleet =
    "  - {name: t1, type: mobile, capabilities: {move: 1}, position: [0, 0]}\n"
    "  - {name: t2, type: Mobile, capabilities: {move: 1}, position: [1, 0]}\n"
    "  - {name: arm, type: manipulator, capabilities: {pick: 1}, position: [5, 9], speed: 0}\n"
    "  - {name: plain, capabilities: {move: 1}, position: [2, 0]}\n";

// The error's message, expecting a ScenarioError at `line`.
std::string error_at(const std::string& text, int line) {
  return testing_io::error_at(text, kFile, line);
}

TEST(PlaceholderReaderTest, OnePerDomainRobotTypeOfTheFleet) {
  const auto input =
      read_planning_scenario(scenario("  objects: 'nav-2 - location'\n", kFleet), kFile);
  ASSERT_EQ(input.placeholders.robots.size(), 2u);
  EXPECT_EQ(input.placeholders.robots[0].name, "mobile_1");
  EXPECT_EQ(input.placeholders.robots[1].name, "manipulator_1");
  EXPECT_EQ(input.world_objects, "nav-2 - location mobile_1 - mobile manipulator_1 - manipulator");
  ASSERT_EQ(input.requests.size(), 1u);
  EXPECT_NE(input.requests[0].problem_text.find("mobile_1 - mobile"), std::string::npos);
  const PlannedTask planned = plan_task(input.requests[0], input.mapping);
  ASSERT_TRUE(planned.ok) << planned.error;
  EXPECT_EQ(planned.plan, (std::vector<std::string>{"(goto mobile_1 nav-2)"}));
}

TEST(PlaceholderReaderTest, DeclaredObjectsWinAndCountsChange) {
  const auto input =
      read_planning_scenario(scenario("  objects: 'mobile_1 - mobile nav-2 - location'\n"
                                      "  placeholders: {mobile: 3, manipulator: 0, robot: 1}\n",
                                      kFleet),
                             kFile);
  ASSERT_EQ(input.placeholders.robots.size(), 4u);
  EXPECT_EQ(input.world_objects,
            "mobile_1 - mobile nav-2 - location mobile_2 mobile_3 - mobile robot_1 - robot");
}

TEST(PlaceholderReaderTest, NoGenerationWithoutGoalsOrOptIn) {
  const std::string problem = "  - {id: d, release: 0, problem: paper-exp2/task01-deliver.pddl}\n";
  // An unknown fleet type is no error when nothing is generated.
  const std::string fleet =
      "  - {name: f, type: mobile-manipulator, capabilities: {move: 1}, position: [0, 0]}\n";
  const auto input = read_planning_scenario(scenario("", fleet, problem), kFile);
  EXPECT_TRUE(input.placeholders.robots.empty());
  EXPECT_TRUE(input.requests[0].problem_text.empty());  // the file as it is
}

TEST(PlaceholderReaderTest, ProblemFilesOptInWithInitTemplates) {
  const std::string problem = "  - {id: d, release: 0, problem: paper-exp2/task01-deliver.pddl}\n";
  const auto input = read_planning_scenario(
      scenario("  placeholder_problems: true\n  placeholders: {mobile: 2}\n"
               "  placeholder_init: {robot: '(visited drop-1) (ready {name}_box dock-1)'}\n",
               kFleet, problem),
      kFile);
  const std::string& text = input.requests[0].problem_text;
  // The file declares mobile_1 and manipulator_1: only mobile_2 is added, with its facts.
  EXPECT_NE(text.find("(:objects mobile_2 - mobile"), std::string::npos) << text;
  EXPECT_NE(text.find("(:init (visited drop-1) (ready mobile_2_box dock-1)"), std::string::npos)
      << text;
  EXPECT_EQ(text.find("manipulator_1 - manipulator manipulator_1"), std::string::npos) << text;
  EXPECT_FALSE(input.requests[0].problem_file.empty());  // still names the file in messages
}

TEST(PlaceholderReaderTest, FleetTypesMapScenarioTypesToTheDomain) {
  const std::string fleet =
      "  - {name: fetch, type: mobile-manipulator, capabilities: {move: 1}, position: [0, 0]}\n";
  const auto input = read_planning_scenario(
      scenario("  fleet_types: {mobile-manipulator: humanoid}\n  objects: 'nav-2 - location'\n",
               fleet),
      kFile);
  ASSERT_EQ(input.placeholders.robots.size(), 1u);
  EXPECT_EQ(input.placeholders.robots[0].name, "humanoid_1");
  EXPECT_EQ(input.placeholders.robots[0].type, "humanoid");
}

TEST(PlaceholderReaderTest, PositionedErrors) {
  const std::string fetch =
      "  - {name: fetch, type: mobile-manipulator, capabilities: {move: 1}, position: [0, 0]}\n";
  // The fleet's type (robots[0].type, line 6) is not a type of the domain.
  std::string e = error_at(scenario("", fetch), 6);
  EXPECT_NE(e.find("robots[0].type"), std::string::npos) << e;
  EXPECT_NE(e.find("'mobile-manipulator' is not a robot type of domain 'service'"),
            std::string::npos)
      << e;
  // A type of the domain that is no robot type.
  e = error_at(
      scenario("", "  - {name: x, type: location, capabilities: {move: 1}, position: [0, 0]}\n"),
      6);
  EXPECT_NE(e.find("not a robot type"), std::string::npos) << e;
  e = error_at(scenario("  fleet_types: {mobile-manipulator: arm}\n", fetch), 4);
  EXPECT_NE(e.find("pddl.fleet_types.mobile-manipulator"), std::string::npos) << e;
  e = error_at(scenario("  fleet_types: {drone: mobile}\n", kFleet), 4);
  EXPECT_NE(e.find("no robot of the fleet has type 'drone'"), std::string::npos) << e;
  e = error_at(scenario("  placeholders: {drone: 1}\n", kFleet), 4);
  EXPECT_NE(e.find("'drone' is not a robot type"), std::string::npos) << e;
  e = error_at(scenario("  placeholders: {humanoid: 1}\n", kFleet), 4);
  EXPECT_NE(e.find("no robot of the fleet is a 'humanoid'"), std::string::npos) << e;
  e = error_at(scenario("  placeholders: {mobile: -1}\n", kFleet), 4);
  EXPECT_NE(e.find("0..100"), std::string::npos) << e;
  e = error_at(scenario("  placeholder_init: {mobile: '(visited nav-2)'}\n", kFleet), 4);
  EXPECT_NE(e.find("{name}"), std::string::npos) << e;
  e = error_at(scenario("  placeholder_init: {mobile: '(visited {name}'}\n", kFleet), 4);
  EXPECT_NE(e.find("not PDDL init facts"), std::string::npos) << e;
  e = error_at(scenario("  placeholder_problems: yes please\n", kFleet), 4);
  EXPECT_NE(e.find("true or false"), std::string::npos) << e;
  e = error_at(scenario("  planning_latency: soon\n", kFleet), 4);
  EXPECT_NE(e.find("none, measured or a number"), std::string::npos) << e;
  e = error_at(scenario("  planning_latency: -2\n", kFleet), 4);
  EXPECT_NE(e.find(">= 0"), std::string::npos) << e;
  e = error_at(scenario("  planning_latency: 2\n  planning_latency_scale: 10\n", kFleet), 5);
  EXPECT_NE(e.find("measured only"), std::string::npos) << e;
  e = error_at(scenario("  planning_latency: measured\n  planning_latency_scale: 0\n", kFleet), 5);
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
  e = error_at(scenario("  planning_latency_scale: 2\n", kFleet), 4);
  EXPECT_NE(e.find("needs planning_latency: measured"), std::string::npos) << e;
}

TEST(PlaceholderReaderTest, LatencyFields) {
  auto input = read_planning_scenario(scenario("  planning_latency: 1.5\n", kFleet), kFile);
  EXPECT_EQ(input.latency.kind, PlanningLatency::Kind::kFixed);
  EXPECT_DOUBLE_EQ(input.latency.minutes, 1.5);
  input = read_planning_scenario(
      scenario("  planning_latency: Measured\n  planning_latency_scale: 60\n", kFleet), kFile);
  EXPECT_EQ(input.latency.kind, PlanningLatency::Kind::kMeasured);
  EXPECT_DOUBLE_EQ(input.latency.scale, 60);
  input = read_planning_scenario(scenario("", kFleet), kFile);
  EXPECT_EQ(input.latency.kind, PlanningLatency::Kind::kNone);
}

}  // namespace
}  // namespace fleetplan::dispatcher
