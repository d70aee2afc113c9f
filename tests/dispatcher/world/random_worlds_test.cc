// The execution check on random multi-task world scenarios (bench/world/world_workload.h):
// shared items, overlapping tasks, loads nobody can do; under every policy, 0 violations and
// every task done or reported with its reason. bench_world runs 200 of them.
#include <gtest/gtest.h>

#include "bench/world/world_workload.h"
#include "dispatcher/io/planning_scenario.h"

namespace fleetplan::bench {
namespace {

const std::string kFile = std::string(FLEETPLAN_SOURCE_DIR) + "/problems/e2e/random-world.yaml";

// No violation, and every task done or reported with its reason.
void expect_true(const WorldRun& run) {
  EXPECT_TRUE(run.violations.empty()) << testing::PrintToString(run.violations);
  EXPECT_EQ(run.unexplained, 0);
  EXPECT_EQ(run.done + run.reported, run.tasks);
}

TEST(RandomWorldsTest, EveryRunPassesTheExecutionCheck) {
  int replanned = 0, dependencies = 0, reported = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE(seed);
    const std::string text = make_world_scenario(seed, "../../domains/hospital/domain.pddl");
    const WorldOutcome outcome = run_world_scenario(text, kFile);
    replanned += outcome.replanned;
    for (const WorldRun& run : outcome.runs) {
      SCOPED_TRACE(run.policy);
      expect_true(run);
      dependencies += run.dependencies;
      reported += run.reported;
    }
  }
  // The scenarios do exercise the world: orderings across tasks, tasks that cannot be done, and
  // goal tasks planned again because an earlier one could not be done.
  EXPECT_GT(dependencies, 0);
  EXPECT_GT(reported, 0);
  EXPECT_GT(replanned, 0);
}

// Random failures (a tenth of the executions): every failed goal task is planned again from the
// world; the execution check still passes, and every task is done or reported.
TEST(RandomWorldsTest, FailedStepsAreReplannedAndTheRunsStayTrue) {
  WorldWorkloadOptions options;
  options.failure_probability = 0.1;
  int failures = 0, replans = 0, recovered = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE(seed);
    const WorldOutcome outcome = run_world_scenario(
        make_world_scenario(seed, "../../domains/hospital/domain.pddl", options), kFile);
    for (const WorldRun& run : outcome.runs) {
      SCOPED_TRACE(run.policy);
      expect_true(run);
      failures += run.failures;
      replans += run.replans;
      recovered += run.recovered;
    }
  }
  EXPECT_GT(failures, 0);
  EXPECT_GT(replans, 0);
  EXPECT_GT(recovered, 0);
}

// Where every step can be done (an arm in every ward, one item per task), the world predicted
// ahead is the one each run projects at every release: no task is planned again, all are done.
// The bundled planning scenarios with goal tasks, every capability failing a tenth of the time
// (what `bench_world --scenario` measures): runs that stay true, goal tasks planned again.
TEST(RandomWorldsTest, BundledScenariosWithRandomFailuresStayTrue) {
  int failures = 0, replans = 0;
  for (const char* name : {"hospital-world.yaml", "hospital-failure.yaml", "paper-exp2-pddl.yaml",
                           "waypoints-goals.yaml"}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(std::string(name) + " seed " + std::to_string(seed));
      dispatcher::PlanningScenario input = dispatcher::read_planning_scenario_file(
          std::string(FLEETPLAN_SOURCE_DIR) + "/problems/e2e/" + name);
      input.scenario.seed = seed;
      fail_every_capability(input.scenario, 0.1);
      const WorldOutcome outcome = run_world_scenario(input);
      for (const WorldRun& run : outcome.runs) {
        SCOPED_TRACE(run.policy);
        expect_true(run);
        failures += run.failures;
        replans += run.replans;
      }
    }
  }
  EXPECT_GT(failures, 0);
  EXPECT_GT(replans, 0);
}

TEST(RandomWorldsTest, ThePredictionIsTheWorldWhenEveryStepIsDone) {
  WorldWorkloadOptions options;
  options.arm_probability = 1;
  options.two_item_goals = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE(seed);
    const WorldOutcome outcome = run_world_scenario(
        make_world_scenario(seed, "../../domains/hospital/domain.pddl", options), kFile);
    EXPECT_EQ(outcome.replanned, 0);
    for (const WorldRun& run : outcome.runs) {
      EXPECT_TRUE(run.violations.empty()) << run.policy;
      EXPECT_EQ(run.done, run.tasks) << run.policy;
    }
  }
}

}  // namespace
}  // namespace fleetplan::bench
