// One negative test per validation rule of the reader (top level, map, locations, robots):
// each asserts the field path in the message and the exact line and column of the offending
// text (found by a marker in the input).
#include <gtest/gtest.h>

#include "expect_error.h"
#include "planner/errors.h"

namespace fleetplan::dispatcher {
namespace {

using testing_io::expect_error;
using testing_io::kRobots;
using testing_io::kTasks;

TEST(ScenarioErrors, UnknownTopLevelFieldSuggestsTheNearestName) {
  const std::string yaml = kRobots + kTasks + "tiem_limit: 5\n";
  expect_error(yaml, "tiem_limit: unknown field (did you mean 'time_limit'?)", "tiem_limit");
}

TEST(ScenarioErrors, UnknownRobotField) {
  expect_error(kTasks + R"(robots:
  - name: r1
    capabilities: {move: 1}
    position: [0, 0]
    sped: 2
)",
               "robots[0].sped: unknown field (did you mean 'speed'?)", "sped");
}

TEST(ScenarioErrors, SuitabilityOutOfRange) {
  expect_error(kTasks + R"(robots:
  - {name: r1, capabilities: {move: 1}, position: [0, 0]}
  - {name: r2, capabilities: {move: 1}, position: [0, 0]}
  - name: r3
    capabilities:
      move: 0.5
      pick: 1.5
    position: [0, 0]
)",
               "robots[2].capabilities.pick: suitability must be in (0, 1], got 1.5", "1.5");
}

TEST(ScenarioErrors, ZeroSuitability) {
  expect_error(kTasks + "robots:\n  - {name: r, capabilities: {move: 0}, position: [0, 0]}\n",
               "robots[0].capabilities.move: suitability must be in (0, 1], got 0", "0}");
}

TEST(ScenarioErrors, RobotWithoutCapabilities) {
  expect_error(kTasks + "robots:\n  - {name: r, capabilities: {}, position: [0, 0]}\n",
               "robots[0].capabilities: a robot needs at least one capability", "{}");
}

TEST(ScenarioErrors, MissingRequiredField) {
  expect_error(kTasks + "robots:\n  - {name: r, position: [0, 0]}\n",
               "robots[0]: missing field 'capabilities'", "{name");
}

TEST(ScenarioErrors, NegativeSpeed) {
  expect_error(
      kTasks + "robots:\n  - {name: r, capabilities: {a: 1}, position: [0, 0], speed: -1}\n",
      "robots[0].speed: speed must be >= 0, got -1", "-1");
}

TEST(ScenarioErrors, NotANumber) {
  expect_error(
      kTasks + "robots:\n  - {name: r, capabilities: {a: 1}, position: [0, 0], speed: fast}\n",
      "robots[0].speed: expected a number, got 'fast'", "fast");
}

TEST(ScenarioErrors, PositionWithThreeCoordinates) {
  expect_error(kTasks + "robots:\n  - {name: r, capabilities: {a: 1}, position: [0, 0, 1]}\n",
               "robots[0].position: expected [x, y], got 3 values", "[0, 0, 1]");
}

TEST(ScenarioErrors, DuplicateRobotName) {
  expect_error(kTasks + R"(robots:
  - {name: twin, capabilities: {a: 1}, position: [0, 0]}
  - {name: twin, capabilities: {a: 1}, position: [1, 0]}
)",
               "robots[1].name: duplicate robot name 'twin'", "twin", 1);
}

TEST(ScenarioErrors, DuplicateKey) {
  expect_error(kTasks + "robots:\n  - {name: r, name: s, capabilities: {a: 1}, position: [0, 0]}\n",
               "robots[0].name: duplicate field", "name", 1);
}

TEST(ScenarioErrors, LocationOffTheRoadMap) {
  expect_error(R"(map:
  waypoints:
    - {name: a, x: 0, y: 0}
    - {name: b, x: 4, y: 0}
  edges:
    - {from: a, to: b}
robots:
  - {name: r1, capabilities: {move: 0.9}, position: a}
tasks:
  - id: t1
    actions:
      - {capability: move, at: [3.5, 0], duration: 1}
)",
               "tasks[0].actions[0].at: (3.5, 0) is off the road map", "[3.5, 0]");
}

TEST(ScenarioErrors, EdgeNamesUnknownWaypoint) {
  expect_error(kRobots + kTasks + R"(map:
  waypoints:
    - {name: a, x: 0, y: 0}
  edges:
    - {from: a, to: zz}
)",
               "map.edges[0].to: unknown waypoint 'zz'", "zz");
}

TEST(ScenarioErrors, NonPositiveEpsilon) {
  expect_error(kRobots + kTasks + "auction: {epsilon: 0}\n",
               "auction.epsilon: epsilon must be > 0, got 0", "0}");
}

TEST(ScenarioErrors, NoRobots) {
  expect_error(kTasks + "robots: []\n", "robots: a scenario needs at least one robot", "[]");
}

TEST(ScenarioErrors, WrongKindOfNode) {
  expect_error(kTasks + "robots:\n  name: r\n", "robots: expected a list, got a mapping", "name");
}

TEST(ScenarioErrors, YamlSyntaxError) {
  expect_error(kRobots + "tasks:\n  - {id: t1, actions: [}]\n", "invalid YAML: illegal flow end",
               "}]");
}

TEST(ScenarioErrors, NegativeReach) {
  expect_error(
      kTasks + "robots:\n  - {name: r, capabilities: {a: 1}, position: [0, 0], reach: -0.5}\n",
      "robots[0].reach: reach must be >= 0, got -0.5", "-0.5");
}

TEST(ScenarioErrors, NegativeSeed) {
  expect_error(kRobots + kTasks + "seed: -4\n", "seed: seed must be >= 0, got -4", "-4");
}

TEST(ScenarioErrors, NonPositiveTimeLimit) {
  expect_error(kRobots + kTasks + "time_limit: 0\n", "time_limit: time_limit must be > 0", "0\n");
}

TEST(ScenarioErrors, MalformedStartClock) {
  expect_error(kRobots + kTasks + "start: 9am\n",
               "start: expected a clock time \"HH:MM\", got '9am'", "9am");
}

TEST(ScenarioErrors, EmptyDocument) {
  expect_error("# nothing here\n", "the scenario is empty", "# nothing", 0);
}

const std::string kRoadMap = R"(map:
  waypoints:
    - {name: a, x: 0, y: 0}
    - {name: b, x: 4, y: 0}
  edges:
    - {from: a, to: b}
)";

TEST(ScenarioErrors, DuplicateWaypoint) {
  expect_error(kTasks + kRobots + R"(map:
  waypoints:
    - {name: a, x: 0, y: 0}
    - {name: a, x: 1, y: 0}
)",
               "map.waypoints[1].name: duplicate waypoint 'a'", "a,", 1);
}

TEST(ScenarioErrors, EdgeFromAWaypointToItself) {
  expect_error(kTasks + kRobots + R"(map:
  waypoints:
    - {name: a, x: 0, y: 0}
  edges:
    - {from: a, to: a}
)",
               "map.edges[0]: an edge must join two different waypoints", "{from");
}

TEST(ScenarioErrors, NonPositiveEdgeLength) {
  expect_error(kTasks + kRobots + R"(map:
  waypoints:
    - {name: a, x: 0, y: 0}
    - {name: b, x: 0, y: 1}
  edges:
    - {from: a, to: b, length: 0}
)",
               "map.edges[0].length: length must be > 0, got 0", "0}", 1);
}

TEST(ScenarioErrors, RobotOffTheRoadMap) {
  expect_error(kRoadMap + kTasks + R"(robots:
  - {name: r1, capabilities: {move: 0.9}, position: [2, 0]}
)",
               "robots[0].position: (2, 0) is off the road map", "[2, 0]");
}

TEST(ScenarioErrors, LocationNamedAfterAnotherWaypoint) {
  expect_error(kRoadMap + kRobots + kTasks + R"(locations:
  b: a
)",
               "locations.b: location 'b' has the name of another waypoint", "a\n");
}

TEST(ScenarioErrors, LocationWithUnknownWaypoint) {
  expect_error(kRoadMap + kRobots + kTasks + R"(locations:
  dock: zz
)",
               "locations.dock: unknown waypoint 'zz'", "zz");
}

TEST(ScenarioErrors, MissingFileIsAFileError) {
  EXPECT_THROW(read_scenario_file("/nonexistent/scenario.yaml"), planner::FileError);
}

TEST(ScenarioErrors, IsAnInputError) {
  EXPECT_THROW(read_scenario(kTasks, "bad.yaml"), planner::InputError);
}

}  // namespace
}  // namespace fleetplan::dispatcher
