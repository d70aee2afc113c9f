// check_invariants on a few hundred random scenarios per policy: mixed fleets (mobile robots,
// fixed arms, robots with both), task graphs with ordering edges and binding groups,
// emergencies, deadlines, now and then a capability nobody has or a road map.
#include <gtest/gtest.h>

#include <random>

#include "builders.h"

namespace fleetplan::dispatcher {
namespace {

using namespace testing;

Scenario random_scenario(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const bool road = integer(0, 4) == 0;
  Scenario scenario;
  scenario.name = "random-" + std::to_string(seed);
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
  const int robots = integer(1, 7);
  for (int r = 0; r < robots; ++r) {
    const std::string name = "r" + std::to_string(r);
    Robot robot;
    switch (integer(0, 2)) {
      case 0:
        robot = mobile(name, 0, 0, uniform(0.5, 3), {{"move", uniform(0.3, 1)}});
        break;
      case 1:
        robot = arm(name, 0, 0, road ? 0.5 : uniform(1, 4), {{"pick", uniform(0.3, 1)}});
        break;
      default:
        robot = mobile(name, 0, 0, uniform(0.5, 3),
                       {{"move", uniform(0.3, 1)}, {"pick", uniform(0.3, 1)}});
    }
    robot.start = place();
    scenario.robots.push_back(robot);
  }
  const int tasks = integer(1, 12);
  double release = 0;
  for (int t = 0; t < tasks; ++t) {
    release += uniform(0, 4);
    std::vector<Action> actions;
    const int n = integer(1, 4);
    for (int a = 0; a < n; ++a) {
      const int kind = integer(0, 20);
      const std::string capability = kind == 0 ? "weld" : (kind % 2 ? "move" : "pick");
      Action action = act("a" + std::to_string(a), capability, 0, 0, uniform(0, 5));
      action.location = place();
      if (integer(0, 3) == 0) action.binding_group = "g" + std::to_string(integer(0, 1));
      actions.push_back(action);
    }
    std::vector<std::pair<int, int>> edges;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (integer(0, 2) == 0) edges.emplace_back(a, b);
    Task spec =
        task("t" + std::to_string(t), release, actions, edges, integer(0, 4) == 0, uniform(5, 30));
    if (integer(0, 2) == 0) spec.deadline = release + uniform(2, 30);
    scenario.tasks.push_back(spec);
  }
  if (integer(0, 9) == 0) scenario.time_limit = uniform(5, 40);
  return scenario;
}

class RandomInvariants : public ::testing::TestWithParam<std::string> {};

TEST_P(RandomInvariants, HoldOnRandomScenarios) {
  int done = 0, total = 0, preemptions = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Scenario scenario = random_scenario(seed);
    const SimulationResult result = run(scenario, GetParam());
    const std::vector<std::string> problems = check_invariants(scenario, result);
    EXPECT_TRUE(problems.empty()) << scenario.name << ": " << problems.front();
    EXPECT_GE(result.metrics.total_wait, 0);
    EXPECT_EQ(result.actions.size(), [&] {
      std::size_t n = 0;
      for (const Task& t : scenario.tasks) n += t.graph.actions.size();
      return n;
    }());
    for (const ActionOutcome& a : result.actions) {
      done += a.done;
      ++total;
    }
    preemptions += count_events(result, EventKind::kPreempted);
  }
  // Most actions are feasible: the fleet must get nearly all of them done.
  EXPECT_GT(done, total * 6 / 10) << done << " of " << total;
  std::printf("[ %s ] %d of %d actions done, %d preemptions\n", GetParam().c_str(), done, total,
              preemptions);
}

INSTANTIATE_TEST_SUITE_P(Policies, RandomInvariants,
                         ::testing::Values("auction", "greedy", "optimal-round"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

}  // namespace
}  // namespace fleetplan::dispatcher
