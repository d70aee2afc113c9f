// Present robots (Action::present): a second robot argument of a step is held at the step's
// location while it runs - hand-made graphs in the shape of IROS wait_load_at_machine, under
// every policy.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "builders.h"

namespace fleetplan::dispatcher {
namespace {

using namespace testing;

class PresentRobot : public ::testing::TestWithParam<std::string> {};

// Abstract robot h drives to the machine at (5,0) (arrive, 0 min); then r's load there (10 min)
// needs h present. Robots a at (4,0) and b at (0,0): one of them arrives at 1, the other at 5;
// the load runs 5..15 on one robot while the other waits there, reserved. A task released at 6
// next to the machine would go to the waiting robot if it were free: it is not, until 15.
Scenario machine_load() {
  Scenario scenario;
  scenario.robots = {mobile("a", 4, 0), mobile("b", 0, 0)};
  Task t = task("t", 0, {act("arrive", "move", 5, 0, 0), act("load", "move", 5, 0, 10)}, {{0, 1}});
  t.price_base = 100;
  t.graph.actions[0].actor = "h";
  t.graph.actions[1].actor = "r";
  t.graph.actions[1].present = {"h"};
  Task other = task("other", 6, {act("fetch", "move", 5, 1, 1)});
  other.price_base = 100;
  scenario.tasks = {t, other};
  return scenario;
}

TEST_P(PresentRobot, HeldAtTheMachineUntilTheLoadEnds) {
  const Scenario scenario = machine_load();
  const SimulationResult result = run(scenario, GetParam());
  const std::vector<std::string> problems = check_invariants(scenario, result);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  const ActionOutcome& arrive = outcome(result, "t", "arrive");
  const ActionOutcome& load = outcome(result, "t", "load");
  ASSERT_TRUE(arrive.done);
  ASSERT_TRUE(load.done);
  EXPECT_NE(arrive.robot, load.robot);  // the present robot is another robot
  EXPECT_DOUBLE_EQ(load.start, 5);
  EXPECT_DOUBLE_EQ(load.end, 15);
  // The robot that did `arrive` waits at the machine, as a wait segment of the load, to 15.
  double held = 0;
  for (const Segment& s : result.segments) {
    if (s.robot == arrive.robot && s.kind == SegmentKind::kWait && s.action == "load") {
      EXPECT_GE(s.start, arrive.end - 1e-9);
      EXPECT_LE(s.end, 15 + 1e-9);
      held += s.end - s.start;
    }
  }
  EXPECT_DOUBLE_EQ(held, 15 - arrive.end);
  EXPECT_DOUBLE_EQ(robot_metrics(result, arrive.robot).wait, 15 - arrive.end);
  // Nobody took other work in between: the fetch waits for a robot free at 15.
  const ActionOutcome& fetch = outcome(result, "other", "fetch");
  ASSERT_TRUE(fetch.done);
  EXPECT_GE(fetch.start, 15);
  EXPECT_EQ(result.metrics.tasks_done, 2);
}

// Without `present` the waiting robot serves the other task at once: the figures differ.
TEST_P(PresentRobot, WithoutPresentTheRobotWandersOff) {
  Scenario scenario = machine_load();
  scenario.tasks[0].graph.actions[1].present.clear();
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_LT(outcome(result, "other", "fetch").start, 15);
}

// h's step is elsewhere, at (3,0): done at 3, its robot is reserved and drives on to the
// machine (5); the load, whose robot waits there from 1, starts only when it stands there.
TEST_P(PresentRobot, LoadWaitsForThePresentRobot) {
  Scenario scenario = machine_load();
  scenario.robots = {mobile("a", 4, 0, 1, {{"move", 1.0}, {"load", 1.0}}),
                     mobile("b", 0, 0, 1, {{"move", 1.0}})};
  scenario.tasks[0].graph.actions[1].capability = "load";
  scenario.tasks[0].graph.actions[0].location = at(3, 0);
  const SimulationResult result = run(scenario, GetParam());
  const std::vector<std::string> problems = check_invariants(scenario, result);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  EXPECT_EQ(outcome(result, "t", "load").robot, "a");
  EXPECT_EQ(outcome(result, "t", "arrive").robot, "b");
  EXPECT_DOUBLE_EQ(outcome(result, "t", "arrive").end, 3);
  EXPECT_DOUBLE_EQ(outcome(result, "t", "load").start, 5);
  EXPECT_DOUBLE_EQ(robot_metrics(result, "a").wait, 4);  // at the machine from 1 to 5
  EXPECT_DOUBLE_EQ(robot_metrics(result, "b").wait, 10);
}

// One robot only: the present robot must be another one - reported at release, not lost.
TEST_P(PresentRobot, OneRobotIsReported) {
  Scenario scenario = machine_load();
  scenario.robots = {mobile("a", 4, 0)};
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  const ActionOutcome& load = outcome(result, "t", "load");
  EXPECT_FALSE(load.done);
  EXPECT_NE(load.reason.find("load needs h present"), std::string::npos) << load.reason;
  EXPECT_TRUE(outcome(result, "other", "fetch").done);
}

// The reserved robot fails at 8 and recovers at 9: it goes back to the machine and waits on;
// the load, already running, finishes at 15.
TEST_P(PresentRobot, ReservedRobotFailsAndRecovers) {
  Scenario scenario = machine_load();
  const SimulationResult first = run(scenario, GetParam());
  const std::string reserved = outcome(first, "t", "arrive").robot;
  FleetEvent fail;
  fail.time = 8;
  fail.robot = reserved;
  FleetEvent recover = fail;
  recover.time = 9;
  recover.kind = FleetEventKind::kRecover;
  scenario.events = {fail, recover};
  const SimulationResult result = run(scenario, GetParam());
  const std::vector<std::string> problems = check_invariants(scenario, result);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  EXPECT_TRUE(outcome(result, "t", "load").done);
  EXPECT_DOUBLE_EQ(outcome(result, "t", "load").end, 15);
  bool back = false;  // waiting at the load again after the recovery
  for (const Segment& s : result.segments) {
    back |= s.robot == reserved && s.kind == SegmentKind::kWait && s.action == "load" &&
            s.start >= 9 && s.end == 15;
  }
  EXPECT_TRUE(back);
  EXPECT_GE(outcome(result, "other", "fetch").start, 15);
}

// The reserved robot leaves for good before the load can start: a (move only) did the arrive at
// 1 and leaves at 2; b (load only) reaches the machine at 5 - the load can never start, and is
// reported with the reason.
TEST_P(PresentRobot, ReservedRobotLeavesBeforeTheLoad) {
  Scenario scenario = machine_load();
  scenario.robots = {mobile("a", 4, 0), mobile("b", 0, 0, 1, {{"load", 1.0}})};
  scenario.tasks[0].graph.actions[1].capability = "load";
  scenario.tasks.pop_back();
  FleetEvent leave;
  leave.time = 2;
  leave.robot = "a";
  leave.kind = FleetEventKind::kLeave;
  scenario.events = {leave};
  const SimulationResult result = run(scenario, GetParam());
  const std::vector<std::string> problems = check_invariants(scenario, result);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  EXPECT_TRUE(outcome(result, "t", "arrive").done);
  const ActionOutcome& load = outcome(result, "t", "load");
  EXPECT_FALSE(load.done);
  EXPECT_NE(load.reason.find("it needs h present, and a, reserved for it, left the fleet"),
            std::string::npos)
      << load.reason;
}

INSTANTIATE_TEST_SUITE_P(Policies, PresentRobot,
                         ::testing::Values("auction", "auction-paper", "greedy", "optimal-round"), policy_test_name);

}  // namespace
}  // namespace fleetplan::dispatcher
