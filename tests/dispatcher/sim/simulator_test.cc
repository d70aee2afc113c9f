// The simulator on tiny hand-made scenarios whose timelines are worked out by hand.
#include <gtest/gtest.h>

#include <stdexcept>

#include "builders.h"

namespace fleetplan::dispatcher {
namespace {

using namespace testing;

class EveryPolicy : public ::testing::TestWithParam<std::string> {};

// One robot at (0,0), speed 1; one action at (3,4), 2 min, released at 1: departs 1, arrives 6,
// executes 6..8.
TEST_P(EveryPolicy, TravelThenExecute) {
  Scenario scenario;
  scenario.robots = {mobile("r", 0, 0)};
  scenario.tasks = {task("t", 1, {act("go", "move", 3, 4, 2)})};
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  const ActionOutcome& go = outcome(result, "t", "go");
  EXPECT_TRUE(go.done);
  EXPECT_EQ(go.robot, "r");
  EXPECT_DOUBLE_EQ(go.start, 6);
  EXPECT_DOUBLE_EQ(go.end, 8);
  EXPECT_DOUBLE_EQ(result.metrics.makespan, 8);
  EXPECT_DOUBLE_EQ(result.metrics.total_travel, 5);
  EXPECT_DOUBLE_EQ(result.metrics.total_busy, 2);
  EXPECT_DOUBLE_EQ(result.metrics.total_wait, 0);
  EXPECT_DOUBLE_EQ(result.metrics.total_idle, 1);  // before the release
  EXPECT_DOUBLE_EQ(result.metrics.mean_response, 5);
  EXPECT_DOUBLE_EQ(result.metrics.mean_completion, 7);
  EXPECT_EQ(result.metrics.tasks_done, 1);
  ASSERT_EQ(result.segments.size(), 2u);
  EXPECT_EQ(result.segments[0].kind, SegmentKind::kTravel);
  EXPECT_EQ(result.segments[1].kind, SegmentKind::kExecute);
}

// pick (arm at (0,0), 6 min) then move at (2,0) (1 min). The mobile robot goes there at once
// (0..2) and waits for the pick (2..6): waiting time 4. Then it executes 6..7.
TEST_P(EveryPolicy, WaitingForAPredecessorIsWaitingTime) {
  Scenario scenario;
  scenario.robots = {mobile("mover", 0, 0), arm("arm", 0, 0, 1)};
  scenario.tasks = {
      task("t", 0, {act("pick", "pick", 0, 0, 6), act("move", "move", 2, 0, 1)}, {{0, 1}})};
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_EQ(outcome(result, "t", "pick").robot, "arm");
  EXPECT_EQ(outcome(result, "t", "move").robot, "mover");
  EXPECT_DOUBLE_EQ(outcome(result, "t", "move").start, 6);
  EXPECT_DOUBLE_EQ(robot_metrics(result, "mover").wait, 4);
  EXPECT_DOUBLE_EQ(robot_metrics(result, "arm").wait, 0);
  EXPECT_DOUBLE_EQ(result.metrics.total_wait, 4);
  EXPECT_DOUBLE_EQ(result.metrics.makespan, 7);
}

// Road map: a -- b -- c along the x axis plus a far detour; the robot goes a->c along the
// road (length 4), not in a straight line - the only edge between a and c is 10 long.
TEST_P(EveryPolicy, RoadMapTravelFollowsShortestPath) {
  Scenario scenario;
  scenario.map =
      Map({{"a", {0, 0}}, {"b", {2, 1}}, {"c", {4, 0}}}, {{0, 1, 2}, {1, 2, 2}, {0, 2, 10}});
  Robot robot = mobile("r", 0, 0, 2);
  robot.start.name = "a";
  robot.start.waypoint = 0;
  scenario.robots = {robot};
  Action go = act("go", "move", 4, 0, 1);
  go.location.name = "c";
  go.location.waypoint = 2;
  scenario.tasks = {task("t", 0, {go})};
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_DOUBLE_EQ(outcome(result, "t", "go").start, 2);  // 4 units at speed 2
  EXPECT_DOUBLE_EQ(result.metrics.total_travel, 2);
}

TEST_P(EveryPolicy, UnassignableActionsAreReportedWithReasons) {
  Scenario scenario;
  scenario.robots = {mobile("r", 0, 0), arm("arm", 0, 0, 1)};
  // weld: nobody can; after_weld depends on it; far_pick: out of the only arm's reach.
  scenario.tasks = {
      task("t", 0, {act("weld", "weld", 0, 0, 1), act("after_weld", "move", 1, 1, 1)}, {{0, 1}}),
      task("u", 0, {act("far_pick", "pick", 5, 5, 1)}),
      task("v", 0, {act("fine", "move", 1, 0, 1)})};
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_EQ(outcome(result, "t", "weld").reason, "no robot has capability weld");
  EXPECT_NE(
      outcome(result, "t", "after_weld").reason.find("depends on an action that cannot be done"),
      std::string::npos);
  EXPECT_NE(outcome(result, "u", "far_pick").reason.find("out of reach"), std::string::npos);
  EXPECT_TRUE(outcome(result, "v", "fine").done);
  EXPECT_EQ(count_events(result, EventKind::kActionUnassignable), 3);
  EXPECT_EQ(result.metrics.actions_not_done, 3);
  EXPECT_EQ(result.metrics.tasks_done, 1);
}

TEST_P(EveryPolicy, UnreachableOnTheRoadMap) {
  Scenario scenario;
  scenario.map = Map({{"a", {0, 0}}, {"island", {9, 9}}}, {});
  Robot robot = mobile("r", 0, 0);
  robot.start.name = "a";
  scenario.robots = {robot};
  Action go = act("go", "move", 9, 9, 1);
  go.location.name = "island";
  scenario.tasks = {task("t", 0, {go})};
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_NE(outcome(result, "t", "go").reason.find("road map"), std::string::npos);
}

TEST_P(EveryPolicy, LateTaskIsADeadlineMissButDone) {
  Scenario scenario;
  scenario.robots = {mobile("r", 0, 0)};
  scenario.tasks = {task("late", 0, {act("go", "move", 3, 4, 2)}),
                    task("on_time", 0, {act("here", "move", 0, 0, 1)})};
  scenario.tasks[0].deadline = 6;  // finishes at 8 at best
  scenario.tasks[1].deadline = 100;
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_EQ(result.metrics.deadline_misses, 1);
  EXPECT_TRUE(result.tasks[0].done);
  EXPECT_TRUE(result.tasks[0].deadline_missed);
  EXPECT_FALSE(result.tasks[1].deadline_missed);
  EXPECT_EQ(count_events(result, EventKind::kDeadlineMissed), 1);
}

// A task that can never finish misses its deadline even when the run ends before it.
TEST_P(EveryPolicy, TaskThatCanNeverFinishMissesALaterDeadline) {
  Scenario scenario;
  scenario.robots = {mobile("r", 0, 0)};
  scenario.tasks = {task("stuck", 0, {act("weld", "weld", 1, 1, 1)}),
                    task("fine", 0, {act("go", "move", 0, 1, 1)})};
  scenario.tasks[0].deadline = 500;  // far after the run ends (about minute 2)
  scenario.tasks[1].deadline = 500;
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_FALSE(result.tasks[0].done);
  EXPECT_TRUE(result.tasks[0].deadline_missed);
  EXPECT_FALSE(result.tasks[1].deadline_missed);
  EXPECT_EQ(result.metrics.deadline_misses, 1);
  EXPECT_EQ(count_events(result, EventKind::kDeadlineMissed), 1);
}

TEST_P(EveryPolicy, TimeLimitStopsTheRunWithReasons) {
  Scenario scenario;
  scenario.robots = {mobile("r", 0, 0)};
  scenario.tasks = {task("t", 0, {act("go", "move", 3, 4, 2)}),
                    task("later", 50, {act("x", "move", 0, 0, 1)})};
  scenario.time_limit = 6;
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_FALSE(outcome(result, "t", "go").done);
  EXPECT_NE(outcome(result, "t", "go").reason.find("time limit"), std::string::npos);
  EXPECT_NE(outcome(result, "later", "x").reason.find("not released"), std::string::npos);
  EXPECT_EQ(result.metrics.actions_not_done, 2);
}

TEST_P(EveryPolicy, Deterministic) {
  Scenario scenario;
  scenario.robots = {mobile("a", 0, 0), mobile("b", 2, 0), arm("arm", 1, 0, 2)};
  scenario.tasks = {task("t1", 0, {act("p", "pick", 1, 1, 3), act("m", "move", 1, 1, 2)}, {{0, 1}}),
                    task("t2", 1, {act("m", "move", 1, 0, 2)}),
                    task("t3", 1, {act("m", "move", 1, 0, 2)}, {}, true)};
  const SimulationResult first = run(scenario, GetParam());
  const SimulationResult second = run(scenario, GetParam());
  ASSERT_EQ(first.events.size(), second.events.size());
  for (std::size_t k = 0; k < first.events.size(); ++k) {
    EXPECT_EQ(first.events[k].time, second.events[k].time);
    EXPECT_EQ(first.events[k].robot, second.events[k].robot);
    EXPECT_EQ(first.events[k].action, second.events[k].action);
  }
  EXPECT_TRUE(check_invariants(scenario, first).empty());
}

INSTANTIATE_TEST_SUITE_P(Policies, EveryPolicy,
                         ::testing::Values("auction", "auction-paper", "greedy", "optimal-round"), policy_test_name);

TEST(SimulatorTest, UnknownPolicyThrows) {
  Scenario scenario;
  SimulationOptions options;
  options.policy = "coin-toss";
  EXPECT_THROW(simulate(scenario, options), std::invalid_argument);
}

TEST(SimulatorTest, CyclicTaskIsRejected) {
  Scenario scenario;
  scenario.robots = {mobile("r", 0, 0)};
  scenario.tasks = {
      task("t", 0, {act("a", "move", 0, 0, 1), act("b", "move", 0, 0, 1)}, {{0, 1}, {1, 0}})};
  EXPECT_THROW(run(scenario, "auction"), std::invalid_argument);
}

}  // namespace
}  // namespace fleetplan::dispatcher
