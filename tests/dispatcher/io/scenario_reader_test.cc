// The reader on valid input: the bundled scenarios and each feature of the format.
#include "dispatcher/io/scenario_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace fleetplan::dispatcher {
namespace {

const std::string kProblems = std::string(FLEETPLAN_SOURCE_DIR) + "/problems/dispatch/";

const Robot& robot(const Scenario& s, const std::string& name) {
  auto it = std::find_if(s.robots.begin(), s.robots.end(),
                         [&](const Robot& r) { return r.name == name; });
  if (it == s.robots.end()) throw std::runtime_error("no robot " + name);
  return *it;
}

const Task& task(const Scenario& s, const std::string& id) {
  auto it = std::find_if(s.tasks.begin(), s.tasks.end(), [&](const Task& t) { return t.id == id; });
  if (it == s.tasks.end()) throw std::runtime_error("no task " + id);
  return *it;
}

TEST(ScenarioReader, LoadsPaperExperiment2AsTable2) {
  const Scenario s = read_scenario_file(kProblems + "paper-exp2.yaml");
  EXPECT_EQ(s.name, "paper-exp2");
  ASSERT_EQ(s.robots.size(), 5u);
  ASSERT_EQ(s.tasks.size(), 10u);
  EXPECT_EQ(robot(s, "turtlebot1").start.point, (Point{7, 5}));
  EXPECT_EQ(robot(s, "turtlebot2").start.point, (Point{4, 2}));
  EXPECT_EQ(robot(s, "ur5_1").start.point, (Point{6, 10}));
  EXPECT_EQ(robot(s, "ur5_2").start.point, (Point{3, 1}));
  EXPECT_EQ(robot(s, "fetch").start.point, (Point{1, 8}));
  EXPECT_TRUE(robot(s, "ur5_1").is_fixed());
  EXPECT_TRUE(robot(s, "fetch").can("move") && robot(s, "fetch").can("pick"));
  EXPECT_FALSE(s.map.is_road_map());
  EXPECT_DOUBLE_EQ(s.auction.epsilon, 0.1);

  // "09:01" with start 09:00 is minute 1; the deliver task is a pick then a dependent move.
  const Task& deliver = task(s, "1");
  EXPECT_DOUBLE_EQ(deliver.release, 1);
  ASSERT_EQ(deliver.graph.actions.size(), 2u);
  EXPECT_EQ(deliver.graph.actions[0].capability, "pick");
  EXPECT_EQ(deliver.graph.actions[0].location.point, (Point{5, 10}));
  EXPECT_DOUBLE_EQ(deliver.graph.actions[0].duration, 7);
  EXPECT_EQ(deliver.graph.actions[1].capability, "move");
  ASSERT_EQ(deliver.graph.edges.size(), 1u);
  EXPECT_EQ(deliver.graph.edges[0], (std::pair<int, int>{0, 1}));
  EXPECT_DOUBLE_EQ(task(s, "10").release, 12);
  for (std::size_t i = 1; i < s.tasks.size(); ++i) {
    EXPECT_LE(s.tasks[i - 1].release, s.tasks[i].release);
  }
}

TEST(ScenarioReader, LoadsPaperExperiment1WithNamedLocations) {
  const Scenario s = read_scenario_file(kProblems + "paper-exp1.yaml");
  ASSERT_EQ(s.robots.size(), 4u);
  ASSERT_EQ(s.tasks.size(), 2u);
  EXPECT_EQ(robot(s, "turtlebot2").start.point, (Point{-6, 1}));
  EXPECT_EQ(robot(s, "ur5_2").start.point, (Point{-7.8, -1.5}));
  const Task& carry = task(s, "1");
  ASSERT_EQ(carry.graph.actions.size(), 3u);
  EXPECT_EQ(carry.graph.actions[0].location.name, "conveyor");
  EXPECT_EQ(carry.graph.actions[1].location.point, (Point{1.2, 1.8}));
  EXPECT_EQ(carry.graph.actions[0].binding_group, "carrier");
  EXPECT_EQ(carry.graph.actions[2].binding_group, "carrier");
  EXPECT_EQ(carry.graph.topological_order(), (std::vector<int>{0, 1, 2}));
  const Task& errand = task(s, "2");
  EXPECT_TRUE(errand.is_emergency());
  EXPECT_FALSE(carry.is_emergency());
  EXPECT_GT(errand.release, carry.release);
}

TEST(ScenarioReader, AppliesDefaultsAndSortsTasksByRelease) {
  const Scenario s = read_scenario(R"(robots:
  - {name: r, capabilities: {move: 1}, position: [0, 0]}
tasks:
  - {id: late, release: 5, actions: [{capability: move, at: [1, 1], duration: 1}]}
  - {id: early, actions: [{capability: move, at: [2, 2], duration: 0}]}
)",
                                   "dir/my-run.yaml");
  EXPECT_EQ(s.name, "my-run");  // the file's stem
  EXPECT_EQ(s.source_file, "dir/my-run.yaml");
  EXPECT_DOUBLE_EQ(s.robots[0].speed, 1);
  EXPECT_DOUBLE_EQ(s.robots[0].reach, 0);
  ASSERT_EQ(s.tasks.size(), 2u);
  EXPECT_EQ(s.tasks[0].id, "early");
  EXPECT_DOUBLE_EQ(s.tasks[0].release, 0);
  EXPECT_EQ(s.tasks[0].deadline, kNoDeadline);
  EXPECT_EQ(s.tasks[0].priority, Priority::kNormal);
  EXPECT_DOUBLE_EQ(s.tasks[0].price_base, 10);
  EXPECT_EQ(s.tasks[0].graph.actions[0].name, "move");  // named after its capability
}

TEST(ScenarioReader, ResolvesPlacesOnARoadMap) {
  const Scenario s = read_scenario(R"(map:
  waypoints:
    - {name: a, x: 0, y: 0}
    - {name: b, x: 3, y: 0}
    - {name: c, x: 3, y: 4}
  edges:
    - {from: a, to: b}
    - {from: b, to: c, length: 10}
locations:
  dock: b
  corner: [3, 4]
robots:
  - {name: r, capabilities: {move: 0.5}, position: a}
tasks:
  - id: t
    deadline: 30
    priority: 2
    actions:
      - {name: first, capability: move, at: dock, duration: 1}
      - {name: second, capability: move, at: corner, duration: 1, after: first}
      - {name: third, capability: move, at: [0, 0], duration: 1, after: [first, second]}
)",
                                   "roads.yaml");
  ASSERT_TRUE(s.map.is_road_map());
  EXPECT_EQ(s.robots[0].start.waypoint, 0);
  const auto& actions = s.tasks[0].graph.actions;
  EXPECT_EQ(actions[0].location.name, "dock");
  EXPECT_EQ(actions[0].location.waypoint, 1);
  EXPECT_EQ(actions[1].location.waypoint, 2);
  EXPECT_EQ(actions[2].location.waypoint, 0);
  EXPECT_EQ(actions[2].location.name, "a");
  EXPECT_DOUBLE_EQ(s.map.distance(s.robots[0].start, actions[1].location), 13);
  EXPECT_EQ(s.tasks[0].graph.edges.size(), 3u);
  EXPECT_TRUE(s.tasks[0].is_emergency());
  EXPECT_DOUBLE_EQ(s.tasks[0].deadline, 30);
}

TEST(ScenarioReader, ReadsSettings) {
  const Scenario s = read_scenario(R"(name: custom
description: a test
seed: 42
start: "08:00"
time_limit: 120
auction: {epsilon: 0.05}
robots:
  - {name: arm, type: manipulator, capabilities: {pick: 0.3, place: 1}, position: [1, 2],
     speed: 0, reach: 2}
tasks:
  - {id: 7, release: "08:30", deadline: "09:15", price_base: 3.5, description: d,
     actions: [{capability: pick, at: [1, 3], duration: 2, group: g, robot_type: arm}]}
)",
                                   "s.yaml");
  EXPECT_EQ(s.name, "custom");
  EXPECT_EQ(s.description, "a test");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_DOUBLE_EQ(s.time_limit, 120);
  EXPECT_DOUBLE_EQ(s.auction.epsilon, 0.05);
  EXPECT_DOUBLE_EQ(s.robots[0].suitability("pick"), 0.3);
  EXPECT_EQ(s.robots[0].type, "manipulator");
  EXPECT_DOUBLE_EQ(s.robots[0].reach, 2);
  EXPECT_EQ(s.tasks[0].id, "7");
  EXPECT_DOUBLE_EQ(s.tasks[0].release, 30);
  EXPECT_DOUBLE_EQ(s.tasks[0].deadline, 75);
  EXPECT_DOUBLE_EQ(s.tasks[0].price_base, 3.5);
  EXPECT_EQ(s.tasks[0].graph.actions[0].binding_group, "g");
  EXPECT_EQ(s.tasks[0].graph.actions[0].robot_type, "arm");
}

}  // namespace
}  // namespace fleetplan::dispatcher
