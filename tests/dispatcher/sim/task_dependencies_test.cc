// Orderings across tasks (Task::after, the world's dependencies, docs/world.md): an action that
// waits for a step of an earlier task starts only once that step is done; a task whose goal
// counts on such a step (TaskDependency::kTaskCompletion) is done only then, even with no
// actions of its own; and a step that can never be done is reported in the tasks waiting for it.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace fleetplan::dispatcher
