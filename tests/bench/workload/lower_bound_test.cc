// The completion lower bound of bench_workload: hand-computed values on small tasks, and
// soundness - no done task of any family finishes sooner under any policy - together with the
// simulator's invariants on the same runs.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "bench/workload/lower_bound.h"
#include "bench/workload/workload.h"
#include "dispatcher/policies/policy.h"
#include "dispatcher/sim/simulator.h"
#include "tests/dispatcher/sim/builders.h"
#include "tests/bench/workload/family_param.h"

namespace fleetplan::dispatcher::bench {
namespace {

using testing::at;
using testing::mobile;

// A robot of any kind: the simulator tests' builder (tests/dispatcher/sim/builders.h), with a
// reach for fixed ones.
Robot robot(const std::string& name, double x, double y, double speed,
            std::map<std::string, double> capabilities, double reach = 0) {
  Robot r = mobile(name, x, y, speed, std::move(capabilities));
  r.reach = reach;
  return r;
}

Action action(const std::string& name, const std::string& capability, Location where,
              double duration, const std::string& group = "") {
  Action a;
  a.name = name;
  a.capability = capability;
  a.location = std::move(where);
  a.duration = duration;
  a.binding_group = group;
  return a;
}

// pick (2) at the origin -> load (1) there -> unload (1.5) 50 units away, load and unload one
// carrier's.
Task pick_and_carry() {
  Task task;
  task.id = "t";
  task.release = 7;
  task.graph.actions = {action("pick", "pick", at(0, 0), 2),
                        action("load", "carry", at(0, 0), 1, "carrier"),
                        action("unload", "carry", at(30, 40), 1.5, "carrier")};
  task.graph.edges = {{0, 1}, {1, 2}};
  return task;
}

TEST(LowerBound, HandComputedPickAndCarry) {
  Scenario s;
  s.robots = {robot("arm", 0, 0, 0, {{"pick", 1}}, 1), robot("slow", 90, 90, 5, {{"carry", 1}}),
              robot("fast", 50, 0, 10, {{"carry", 0.5}}),
              robot("fastest-no-carry", 0, 0, 25, {{"pick", 1}})};
  s.tasks = {pick_and_carry()};
  // 2 + 1 + 50 / 10 (the fastest carrier) + 1.5; the fastest robot cannot carry.
  EXPECT_DOUBLE_EQ(completion_lower_bound(s, s.tasks[0]), 9.5);
  EXPECT_EQ(completion_lower_bounds(s), std::vector<double>{9.5});

  // A fixed robot that can do both carrier actions within its reach does not travel.
  s.robots.push_back(robot("gantry", 15, 20, 0, {{"carry", 0.3}}, 26));
  EXPECT_DOUBLE_EQ(completion_lower_bound(s, s.tasks[0]), 4.5);
}

TEST(LowerBound, LongestBranchAndGroupsAcrossBranches) {
  Scenario s;
  s.robots = {robot("r", 0, 0, 2, {{"a", 1}, {"b", 1}})};
  Task task;
  task.id = "t";
  // 0 (a, 1 min) -> 1 (b, 4 min) -> 3 (a, 1 min, same group as 0, 20 units from it)
  // 0 -> 2 (b, 2 min)
  task.graph.actions = {action("first", "a", at(0, 0), 1, "g"), action("long", "b", at(5, 5), 4),
                        action("short", "b", at(0, 0), 2), action("last", "a", at(20, 0), 1, "g")};
  task.graph.edges = {{0, 1}, {0, 2}, {1, 3}};
  // Path: 1 + 4 + 1 = 6; group trip: 1 + 20 / 2 + 1 = 12.
  EXPECT_DOUBLE_EQ(completion_lower_bound(s, task), 12);
  s.robots[0].speed = 20;  // now the chain is longer: 1 + 4 + 1
  EXPECT_DOUBLE_EQ(completion_lower_bound(s, task), 6);
}

TEST(LowerBound, RoadMapDistanceAndInfeasible) {
  Scenario s;
  // Three waypoints: a - b - c, 10 + 10; a and c are 10 apart as the crow flies.
  s.map = Map({{"a", {0, 0}}, {"b", {10, 5}}, {"c", {10, 0}}}, {{0, 1, 10}, {1, 2, 10}});
  Robot carrier = robot("m", 0, 0, 4, {{"carry", 1}});
  carrier.start = {"a", {0, 0}, 0};
  s.robots = {carrier};
  Task task;
  task.id = "t";
  Action load = action("load", "carry", {"a", {0, 0}, 0}, 1, "g");
  Action unload = action("unload", "carry", {"c", {10, 0}, 2}, 1, "g");
  task.graph.actions = {load, unload};
  task.graph.edges = {{0, 1}};
  EXPECT_DOUBLE_EQ(completion_lower_bound(s, task), 1 + 20.0 / 4 + 1);
  task.graph.actions[1].capability = "weld";
  EXPECT_TRUE(std::isinf(completion_lower_bound(s, task)));
  EXPECT_NE(infeasibility(s, task), "");
}

class Soundness : public ::testing::TestWithParam<WorkloadFamily> {};

// Seeds 1 and 2 of every family under every policy: each done task's completion - release is
// at least its bound, and the runs keep the simulator's invariants.
TEST_P(Soundness, BoundHoldsAndInvariantsKeepUnderEveryPolicy) {
  const WorkloadFamily& family = GetParam();
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const Scenario s = make_workload(family, seed);
    const std::vector<double> bounds = completion_lower_bounds(s);
    std::map<std::string, double> bound_of;
    for (std::size_t t = 0; t < s.tasks.size(); ++t) {
      ASSERT_TRUE(std::isfinite(bounds[t])) << s.tasks[t].id;
      ASSERT_GT(bounds[t], 0) << s.tasks[t].id;
      bound_of[s.tasks[t].id] = bounds[t];
    }
    for (const std::string& policy : policy_names()) {
      SCOPED_TRACE(fmt::format("{} seed {} {}", family.name, seed, policy));
      SimulationOptions options;
      options.policy = policy;
      const SimulationResult result = simulate(s, options);
      // Not every task needs to be done: eq. 9 with price_base 10 leaves far tasks to nobody.
      for (const TaskOutcome& task : result.tasks) {
        if (!task.done) continue;
        const double bound = bound_of.at(task.id);
        EXPECT_GE(task.completion - task.release, bound * (1 - 1e-9)) << task.id;
      }
      const std::vector<std::string> violations = check_invariants(s, result);
      EXPECT_TRUE(violations.empty())
          << violations.size()
          << " violations, the first: " << (violations.empty() ? "" : violations.front());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Workload, Soundness, ::testing::ValuesIn(workload_families()),
                         family_name);

}  // namespace
}  // namespace fleetplan::dispatcher::bench
