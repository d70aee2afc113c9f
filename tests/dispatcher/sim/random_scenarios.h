// Random scenarios for the property tests (random_invariants_test.cc, and the fault injection of
// tests/reliability): a mixed fleet (mobile robots, fixed arms, robots with both), task graphs
// with ordering edges and binding groups, emergencies, deadlines, now and then a capability
// nobody has (weld), a road map or a time limit.
#pragma once

#include <random>
#include <string>
#include <utility>
#include <vector>

#include "tests/dispatcher/sim/builders.h"

namespace fleetplan::dispatcher::testing {

struct RandomScenarioOptions {
  int max_robots = 7;
  int max_tasks = 12;
  double max_duration = 5;   // minutes per action
  int emergency_one_in = 5;  // a task is an emergency with probability 1/emergency_one_in
};

// Draws from `rng` (the caller may go on drawing from it, e.g. for fault events).
// `last_release` gets the release time of the last task.
inline Scenario random_scenario(std::mt19937_64& rng, const std::string& name,
                                const RandomScenarioOptions& options,
                                double* last_release = nullptr) {
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const bool road = integer(0, 4) == 0;
  Scenario scenario;
  scenario.name = name;
  std::vector<Waypoint> waypoints;
  if (road) {
    for (int k = 0; k < 9; ++k)
      waypoints.push_back({"w" + std::to_string(k), {double(k % 3) * 4, double(k / 3) * 4}});
    std::vector<RoadEdge> edges;
    for (int k = 0; k < 9; ++k) {
      if (k % 3 < 2 && integer(0, 5) > 0) edges.push_back({k, k + 1});
      if (k < 6 && integer(0, 5) > 0) edges.push_back({k, k + 3});
    }
    scenario.map = Map(waypoints, edges);
  }
  auto place = [&]() {
    if (!road) return at(uniform(0, 10), uniform(0, 10));
    const int k = integer(0, 8);
    Location location = at(waypoints[k].point.x, waypoints[k].point.y);
    location.name = waypoints[k].name;
    location.waypoint = k;
    return location;
  };
  const int robots = integer(1, options.max_robots);
  for (int r = 0; r < robots; ++r) {
    const std::string robot_name = "r" + std::to_string(r);
    Robot robot;
    switch (integer(0, 2)) {
      case 0:
        robot = mobile(robot_name, 0, 0, uniform(0.5, 3), {{"move", uniform(0.3, 1)}});
        break;
      case 1:
        robot = arm(robot_name, 0, 0, road ? 0.5 : uniform(1, 4), {{"pick", uniform(0.3, 1)}});
        break;
      default:
        robot = mobile(robot_name, 0, 0, uniform(0.5, 3),
                       {{"move", uniform(0.3, 1)}, {"pick", uniform(0.3, 1)}});
    }
    robot.start = place();
    scenario.robots.push_back(robot);
  }
  const int tasks = integer(1, options.max_tasks);
  double release = 0;
  for (int t = 0; t < tasks; ++t) {
    release += uniform(0, 4);
    std::vector<Action> actions;
    const int n = integer(1, 4);
    for (int a = 0; a < n; ++a) {
      const int kind = integer(0, 20);
      const std::string capability = kind == 0 ? "weld" : (kind % 2 ? "move" : "pick");
      Action action =
          act("a" + std::to_string(a), capability, 0, 0, uniform(0, options.max_duration));
      action.location = place();
      if (integer(0, 3) == 0) action.binding_group = "g" + std::to_string(integer(0, 1));
      actions.push_back(action);
    }
    std::vector<std::pair<int, int>> edges;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (integer(0, 2) == 0) edges.emplace_back(a, b);
    const bool emergency = integer(0, options.emergency_one_in - 1) == 0;
    Task spec = task("t" + std::to_string(t), release, actions, edges, emergency, uniform(5, 30));
    if (integer(0, 2) == 0) spec.deadline = release + uniform(2, 30);
    scenario.tasks.push_back(spec);
  }
  if (integer(0, 9) == 0) scenario.time_limit = uniform(5, 40);
  if (last_release) *last_release = release;
  return scenario;
}

}  // namespace fleetplan::dispatcher::testing
