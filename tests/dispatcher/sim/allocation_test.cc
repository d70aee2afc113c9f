// Who gets what: waiting robots taking other work, preemption and resumption, binding groups.
// Timelines worked out by hand (speed 1, so distance = minutes).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "builders.h"

namespace fleetplan::dispatcher {
namespace {

using namespace testing;

// Task A at 0: the arm picks at (0,0) for 10 min, then a move at (2,0) (1 min). Task B at 3: a
// move at (2,2) (2 min). near at (0,0), far at (10,0).
// The paper's auction (auction-paper): near wins A's move (d 2 vs 8), arrives at 2 and waits. At 3
// it is waiting, so Available: it wins B (v = 10 - 2 against 10 - 8.25), travels 3..5,
// executes 5..7, returns 7..9, waits 9..10 for the pick, executes 10..11. Its waiting time: (2..3)
// + (9..10) = 2. Greedy: near is locked while it waits (2..10: 8 min); far serves B: 3..11.25,
// then 11.25..13.25.
Scenario waiting_robot_scenario() {
  Scenario scenario;
  scenario.robots = {mobile("near", 0, 0), mobile("far", 10, 0), arm("arm", 0, 0, 1)};
  scenario.tasks = {
      task("A", 0, {act("pick", "pick", 0, 0, 10), act("move", "move", 2, 0, 1)}, {{0, 1}}),
      task("B", 3, {act("go", "move", 2, 2, 2)})};
  return scenario;
}

TEST(AllocationTest, PaperAuctionLetsAWaitingRobotTakeOtherWork) {
  const Scenario scenario = waiting_robot_scenario();
  const SimulationResult result = run(scenario, "auction-paper");
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_EQ(outcome(result, "B", "go").robot, "near");
  EXPECT_DOUBLE_EQ(outcome(result, "B", "go").start, 5);
  EXPECT_EQ(outcome(result, "A", "move").robot, "near");
  EXPECT_DOUBLE_EQ(outcome(result, "A", "move").start, 10);
  EXPECT_DOUBLE_EQ(robot_metrics(result, "near").wait, 2);
  EXPECT_DOUBLE_EQ(result.metrics.total_wait, 2);
  EXPECT_DOUBLE_EQ(result.metrics.makespan, 11);
}

TEST(AllocationTest, GreedyLocksTheWaitingRobot) {
  const Scenario scenario = waiting_robot_scenario();
  const SimulationResult result = run(scenario, "greedy");
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_EQ(outcome(result, "B", "go").robot, "far");
  EXPECT_NEAR(outcome(result, "B", "go").start, 3 + std::hypot(8, 2), 1e-9);
  EXPECT_DOUBLE_EQ(robot_metrics(result, "near").wait, 8);
  EXPECT_DOUBLE_EQ(result.metrics.total_wait, 8);
}

// A waiting robot serves only actions it can start on arrival. As above, near waits at A's
// move from 2 to 10; task C at 3 is another pick (arm2, 10 min) then a move at (2,2). C's move
// must wait for its pick, so near does not take it (it would only wait elsewhere): far does.
TEST(AllocationTest, WaitingRobotTakesOnlyReadyActions) {
  Scenario scenario = waiting_robot_scenario();
  scenario.robots.push_back(arm("arm2", 2, 3, 1.5));
  scenario.tasks[1] =
      task("C", 3, {act("pick", "pick", 2, 3, 10), act("go", "move", 2, 2, 2)}, {{0, 1}});
  const SimulationResult result = run(scenario, "auction-paper");
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_EQ(outcome(result, "C", "go").robot, "far");
  EXPECT_EQ(outcome(result, "A", "move").robot, "near");
  EXPECT_DOUBLE_EQ(robot_metrics(result, "near").wait, 8);
}

// worker at (0,0) executes normal N at (0,0) for 10 min from 0. Emergency E at (3,4) (2 min) is
// released at 4; the only other robot is 100 away (value 10 * 2 - 100 < 0, it never bids).
// Auction: worker is InNormal, may bid on the emergency, wins it: N paused at 4 with 6 min left,
// travel 4..9, E 9..11, back 11..16, N resumed 16..22.
Scenario preemption_scenario() {
  Scenario scenario;
  scenario.robots = {mobile("worker", 0, 0), mobile("remote", 100, 0)};
  scenario.tasks = {task("N", 0, {act("n", "move", 0, 0, 10)}),
                    task("E", 4, {act("e", "move", 3, 4, 2)}, {}, /*emergency=*/true)};
  return scenario;
}

TEST(AllocationTest, EmergencyPreemptsAndTheNormalActionResumes) {
  const Scenario scenario = preemption_scenario();
  for (const std::string policy : {"auction", "optimal-round"}) {
    SCOPED_TRACE(policy);
    const SimulationResult result = run(scenario, policy);
    EXPECT_TRUE(check_invariants(scenario, result).empty());
    EXPECT_EQ(outcome(result, "E", "e").robot, "worker");
    EXPECT_DOUBLE_EQ(outcome(result, "E", "e").start, 9);
    EXPECT_DOUBLE_EQ(outcome(result, "E", "e").end, 11);
    EXPECT_DOUBLE_EQ(outcome(result, "N", "n").start, 0);
    EXPECT_DOUBLE_EQ(outcome(result, "N", "n").end, 22);  // remaining 6 min kept
    EXPECT_EQ(count_events(result, EventKind::kPreempted), 1);
    EXPECT_EQ(count_events(result, EventKind::kResumed), 1);
    EXPECT_DOUBLE_EQ(robot_metrics(result, "worker").busy, 12);
    EXPECT_DOUBLE_EQ(result.metrics.emergency_response, 5);
    double executed_n = 0;
    for (const Segment& s : result.segments) {
      if (s.task == "N" && s.kind == SegmentKind::kExecute) executed_n += s.end - s.start;
    }
    EXPECT_DOUBLE_EQ(executed_n, 10);
  }
}

TEST(AllocationTest, GreedyNeverPreempts) {
  const Scenario scenario = preemption_scenario();
  const SimulationResult result = run(scenario, "greedy");
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_EQ(outcome(result, "E", "e").robot, "remote");
  EXPECT_EQ(count_events(result, EventKind::kPreempted), 0);
  EXPECT_DOUBLE_EQ(outcome(result, "N", "n").end, 10);
}

// An InEmergency robot bids on nothing: worker executes emergency E1 (0..10) when emergency E2
// is released at 1; remote (20 away, value 2 * 10 - 20 = 0: not positive) does not bid either,
// so E2 waits for the completion round at 10 and goes to worker then.
TEST(AllocationTest, InEmergencyRobotDoesNotBid) {
  Scenario scenario;
  scenario.robots = {mobile("worker", 0, 0), mobile("remote", 20, 0)};
  scenario.tasks = {task("E1", 0, {act("e", "move", 0, 0, 10)}, {}, true),
                    task("E2", 1, {act("e", "move", 0, 0, 1)}, {}, true)};
  const SimulationResult result = run(scenario, "auction");
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_EQ(outcome(result, "E2", "e").robot, "worker");
  EXPECT_DOUBLE_EQ(outcome(result, "E2", "e").start, 10);
  EXPECT_EQ(count_events(result, EventKind::kPreempted), 0);
}

// Binding group "carrier": load (at (5,0), 0 min) and carry (at (0,1), 2 min) go to one robot.
// The arm picks at (5,0) in between. r2 at (7,0) is nearest to load (the group's first action)
// and so holds carry too, although r1 at (0,0) is nearer to carry itself.
TEST(AllocationTest, BindingGroupGoesToOneRobot) {
  Scenario scenario;
  scenario.robots = {mobile("r1", 0, 0), mobile("r2", 7, 0), arm("arm", 5, 0, 1)};
  scenario.tasks = {task("t", 0,
                         {act("load", "move", 5, 0, 0, "carrier"), act("pick", "pick", 5, 0, 3),
                          act("carry", "move", 0, 1, 2, "carrier")},
                         {{0, 1}, {1, 2}})};
  for (const std::string policy : {"auction", "greedy", "optimal-round"}) {
    SCOPED_TRACE(policy);
    const SimulationResult result = run(scenario, policy);
    EXPECT_TRUE(check_invariants(scenario, result).empty());
    EXPECT_EQ(outcome(result, "t", "load").robot, "r2");
    EXPECT_EQ(outcome(result, "t", "carry").robot, "r2");
    EXPECT_DOUBLE_EQ(outcome(result, "t", "pick").start, 2);
    EXPECT_NEAR(outcome(result, "t", "carry").start, 2 + std::hypot(5, 1),
                1e-9);  // goes ahead, waits
  }
}

TEST(AllocationTest, BindingGroupNeedsOneRobotWithEveryCapability) {
  Scenario scenario;
  scenario.robots = {mobile("mover", 0, 0), arm("arm", 0, 0, 1)};
  scenario.tasks = {task("t", 0, {act("a", "move", 0, 0, 1, "g"), act("b", "pick", 0, 0, 1, "g")})};
  const SimulationResult result = run(scenario, "auction");
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_NE(outcome(result, "t", "a").reason.find("binding group g"), std::string::npos);
  EXPECT_FALSE(outcome(result, "t", "b").done);
  EXPECT_FALSE(outcome(result, "t", "b").reason.empty());
}

}  // namespace
}  // namespace fleetplan::dispatcher

namespace fleetplan::dispatcher {
namespace {

// Starvation (issue 14): a lone robot (move 0.5, speed 1) at (0, 0) and its one task at (30, 40),
// 50 units away - eq. 9's value 0.5 * 10 - 50 is negative. Every policy does it.
TEST(StarvationTest, ALoneRobotFarFromItsTaskDoesIt) {
  Scenario scenario;
  scenario.robots = {mobile("lone", 0, 0, 1, {{"move", 0.5}})};
  scenario.tasks = {task("far", 0, {act("go", "move", 30, 40, 1)})};
  for (const std::string& policy : policy_names()) {
    SCOPED_TRACE(policy);
    const SimulationResult result = run(scenario, policy);
    EXPECT_TRUE(check_invariants(scenario, result).empty());
    EXPECT_EQ(result.metrics.tasks_done, 1);
    EXPECT_NEAR(outcome(result, "far", "go").start, 50, 1e-9);
  }
}

// A 300 x 300 warehouse in metres, default price_base, 60 tasks over two hours: every task is
// done under every policy; the default auction starts each as it comes (its response is its
// travel), while the eq. 9 policies leave far ones until the fleet falls quiet.
TEST(StarvationTest, ALargeMapInMetresGetsEveryTaskDone) {
  Scenario scenario;
  scenario.robots = {mobile("m1", 0, 0, 40), mobile("m2", 300, 300, 40)};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(0, 300);
  for (int t = 0; t < 60; ++t) {
    scenario.tasks.push_back(task("t" + std::to_string(t), 2.0 * t,
                                  {act("go", "move", coordinate(rng), coordinate(rng), 1)}));
  }
  SimulationResult paper;
  for (const std::string& policy : policy_names()) {
    SCOPED_TRACE(policy);
    SimulationResult result = run(scenario, policy);
    EXPECT_TRUE(check_invariants(scenario, result).empty());
    EXPECT_EQ(result.metrics.tasks_done, 60);
    if (policy == "auction-paper") paper = std::move(result);
  }
  const SimulationResult timed = run(scenario, "auction");
  EXPECT_LT(timed.metrics.mean_completion, paper.metrics.mean_completion);
}

}  // namespace
}  // namespace fleetplan::dispatcher
