// Orderings across tasks (Task::after, the world's dependencies, docs/world.md): an action that
// waits for a step of an earlier task starts only once that step is done; a task whose goal
// counts on such a step (TaskDependency::kTaskCompletion) is done only then, even with no
// actions of its own; and a step that can never be done is reported in the tasks waiting for it.
#include <gtest/gtest.h>

#include <algorithm>

#include "dispatcher/sim/simulator.h"
#include "tests/dispatcher/sim/builders.h"

namespace fleetplan::dispatcher {
namespace {

using testing::act;
using testing::mobile;
using testing::outcome;

// Task a carries something for 10 minutes at (5, 0); b (released at 1, another robot free
// beside it) must wait for it; c has no actions, its goal counts on a's carry.
Scenario waiting_scenario() {
  Scenario s;
  s.name = "dependencies";
  s.robots = {mobile("r1", 5, 0), mobile("r2", 6, 0)};
  s.tasks = {testing::task("a", 0, {act("carry", "move", 5, 0, 10)}),
             testing::task("b", 1, {act("fetch", "move", 6, 0, 1)}),
             testing::task("c", 1, {})};
  s.tasks[1].after = {TaskDependency{"a", "carry", 0}};
  s.tasks[2].after = {TaskDependency{"a", "carry", TaskDependency::kTaskCompletion}};
  return s;
}

TEST(TaskDependenciesTest, AnActionWaitsForAStepOfAnEarlierTask) {
  const Scenario scenario = waiting_scenario();
  for (const std::string& policy : policy_names()) {
    SCOPED_TRACE(policy);
    const SimulationResult result = testing::run(scenario, policy);
    const ActionOutcome& carry = outcome(result, "a", "carry");
    const ActionOutcome& fetch = outcome(result, "b", "fetch");
    ASSERT_TRUE(carry.done && fetch.done);
    EXPECT_GE(fetch.start, carry.end - 1e-9);
    ASSERT_TRUE(result.tasks[2].done);
    EXPECT_DOUBLE_EQ(result.tasks[2].completion, carry.end);  // not at its release
    EXPECT_TRUE(check_invariants(scenario, result).empty());
  }
}

TEST(TaskDependenciesTest, AStepThatCannotBeDoneIsReportedInTheTasksWaitingForIt) {
  Scenario scenario = waiting_scenario();
  scenario.tasks[0].graph.actions[0].capability = "weld";  // nobody can
  const SimulationResult result = testing::run(scenario, "auction");
  EXPECT_FALSE(outcome(result, "b", "fetch").done);
  EXPECT_NE(outcome(result, "b", "fetch").reason.find("cannot be done"), std::string::npos)
      << outcome(result, "b", "fetch").reason;
  EXPECT_FALSE(result.tasks[2].done);
  EXPECT_NE(result.tasks[2].reason.find("its goal counts on a/carry"), std::string::npos)
      << result.tasks[2].reason;
  EXPECT_TRUE(check_invariants(scenario, result).empty());
}

TEST(TaskDependenciesTest, AnOrderingOnAnUnknownStepIsRefused) {
  Scenario scenario = waiting_scenario();
  scenario.tasks[1].after = {TaskDependency{"a", "no-such-step", 0}};
  EXPECT_THROW(testing::run(scenario, "auction"), std::invalid_argument);
}

// Action failures (docs/world.md): without a replanner the failed action is offered again and
// started afresh; its first execution is lost work.
Scenario failing_scenario() {
  Scenario s;
  s.name = "failing";
  s.robots = {mobile("r1", 0, 0)};
  s.tasks = {testing::task("a", 0, {act("carry", "move", 0, 0, 10), act("drop", "move", 0, 0, 1)},
                           {{0, 1}})};
  s.action_failures = {ActionFailure{4, "a", "carry", "slipped"}};
  return s;
}

TEST(ActionFailureTest, AFailedActionIsOfferedAgainAndStartedAfresh) {
  const Scenario scenario = failing_scenario();
  for (const std::string& policy : policy_names()) {
    SCOPED_TRACE(policy);
    const SimulationResult result = testing::run(scenario, policy);
    EXPECT_EQ(result.metrics.action_failures, 1);
    EXPECT_EQ(result.metrics.tasks_recovered, 1);
    EXPECT_EQ(result.metrics.replans, 0);
    EXPECT_NEAR(result.metrics.lost_work, 4, 1e-9);
    const ActionOutcome& carry = outcome(result, "a", "carry");
    ASSERT_TRUE(carry.done);
    EXPECT_NEAR(carry.end, 14, 1e-9);  // failed at 4, started afresh: 10 minutes more
    EXPECT_TRUE(result.tasks[0].done);
    EXPECT_TRUE(check_invariants(scenario, result).empty());
    const auto failed = std::find_if(result.events.begin(), result.events.end(), [](const Event& e) {
      return e.kind == EventKind::kActionFailed;
    });
    ASSERT_NE(failed, result.events.end());
    EXPECT_EQ(failed->detail, "slipped");
    EXPECT_DOUBLE_EQ(failed->time, 4);
  }
}

// An action that is not executing at the event's time is not affected.
TEST(ActionFailureTest, AFailureWhenTheActionIsNotExecutingChangesNothing) {
  Scenario scenario = failing_scenario();
  scenario.action_failures = {ActionFailure{12, "a", "carry", ""}};  // done at 10 by then
  const SimulationResult result = testing::run(scenario, "auction");
  EXPECT_EQ(result.metrics.action_failures, 0);
  EXPECT_NEAR(outcome(result, "a", "carry").end, 10, 1e-9);
}

// Failure probabilities are drawn with the scenario's seed: the same seed, the same run; every
// task still done (each failed action is tried again).
TEST(ActionFailureTest, FailureProbabilitiesAreDrawnWithTheSeed) {
  Scenario scenario;
  scenario.robots = {mobile("r1", 0, 0), mobile("r2", 5, 0)};
  for (int k = 0; k < 10; ++k) {
    scenario.tasks.push_back(testing::task("t" + std::to_string(k), k,
                                           {act("go", "move", k, 1, 1)}));
  }
  scenario.failure_probability = {{"move", 0.4}};
  scenario.seed = 7;
  const SimulationResult first = testing::run(scenario, "auction");
  const SimulationResult again = testing::run(scenario, "auction");
  EXPECT_GT(first.metrics.action_failures, 0);
  EXPECT_EQ(first.metrics.action_failures, again.metrics.action_failures);
  EXPECT_DOUBLE_EQ(first.metrics.makespan, again.metrics.makespan);
  EXPECT_EQ(first.metrics.tasks_done, 10);
  EXPECT_TRUE(check_invariants(scenario, first).empty());
  scenario.seed = 8;
  EXPECT_NE(testing::run(scenario, "auction").metrics.makespan, first.metrics.makespan);
}

// A replanner that says the task can no longer be achieved: the task is reported with the reason,
// its other actions are replaced, and the run goes on.
TEST(ActionFailureTest, ATaskThatCanNoLongerBeAchievedIsReported) {
  Scenario scenario = failing_scenario();
  scenario.tasks.push_back(testing::task("b", 0, {act("other", "move", 0, 0, 1)}));
  SimulationOptions options;
  options.replan = [](int, const Task& task, double, const RunProgress&) -> std::optional<PlannedTask> {
    if (task.id != "a") return std::nullopt;
    PlannedTask out;
    out.failure = PlanFailure::kUnsolvable;
    out.error = "the can is gone";
    return out;
  };
  const SimulationResult result = simulate(scenario, options);
  EXPECT_FALSE(result.tasks[0].done);
  EXPECT_NE(result.tasks[0].reason.find("cannot be achieved any more: unsolvable: the can is gone"),
            std::string::npos)
      << result.tasks[0].reason;
  EXPECT_TRUE(outcome(result, "a", "drop").replaced);
  EXPECT_TRUE(result.tasks[1].done);
  EXPECT_EQ(result.metrics.replans, 1);
  EXPECT_TRUE(check_invariants(scenario, result).empty());
}

}  // namespace
}  // namespace fleetplan::dispatcher
