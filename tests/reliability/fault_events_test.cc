// Robot faults as scenario events (dispatcher/sim/faults.cc): a robot fails travelling,
// executing, waiting or holding a preempted action; its work goes back to the auction (binding
// groups whole); partly done work resumes only if the same robot comes back and wins it; a task
// nobody can do any more is reported with the reason.
#include <gtest/gtest.h>

#include <cmath>

#include "dispatcher/io/scenario_reader.h"
#include "dispatcher/report/gantt_svg.h"
#include "dispatcher/report/json_report.h"
#include "dispatcher/report/metrics_table.h"
#include "tests/dispatcher/sim/builders.h"

namespace fleetplan::dispatcher {
namespace {

using namespace testing;

FleetEvent fleet_event(double time, const std::string& robot, FleetEventKind kind,
                       const std::string& reason = "") {
  return FleetEvent{time, robot, kind, reason};
}

double executed(const SimulationResult& result, const std::string& robot, SegmentKind kind) {
  double total = 0;
  for (const Segment& s : result.segments) {
    if (s.robot == robot && s.kind == kind) total += s.end - s.start;
  }
  return total;
}

// Runs under every policy and checks the invariants; returns the paper's auction's run (the
// timelines below are worked out by hand on eq. 9's decisions).
SimulationResult run_checked(const Scenario& scenario) {
  SimulationResult auction;
  for (const char* policy : {"auction", "auction-paper", "greedy", "optimal-round"}) {
    SimulationResult result = run(scenario, policy);
    const auto problems = check_invariants(scenario, result);
    EXPECT_TRUE(problems.empty()) << policy << ": " << problems.front();
    if (std::string(policy) == "auction-paper") auction = std::move(result);
  }
  return auction;
}

TEST(FaultEvents, ExecutingRobotThatRecoversResumesItsAction) {
  Scenario s;
  s.robots = {mobile("r0", 0, 0)};
  s.tasks = {task("t", 0, {act("a", "move", 0, 0, 10)})};
  s.events = {fleet_event(4, "r0", FleetEventKind::kFail, "battery"),
              fleet_event(6, "r0", FleetEventKind::kRecover)};
  const SimulationResult result = run_checked(s);
  const ActionOutcome& a = outcome(result, "t", "a");
  ASSERT_TRUE(a.done) << a.reason;
  EXPECT_DOUBLE_EQ(a.end, 12);  // 4 min before the fault, 6 after the recovery
  EXPECT_DOUBLE_EQ(executed(result, "r0", SegmentKind::kExecute), 10);
  EXPECT_DOUBLE_EQ(executed(result, "r0", SegmentKind::kDown), 2);
  EXPECT_EQ(count_events(result, EventKind::kRobotFailed), 1);
  EXPECT_EQ(count_events(result, EventKind::kRobotRecovered), 1);
  EXPECT_EQ(count_events(result, EventKind::kResumed), 1);
  EXPECT_EQ(count_events(result, EventKind::kUnassigned), 1);
  EXPECT_EQ(result.metrics.robot_faults, 1);
  EXPECT_DOUBLE_EQ(result.metrics.lost_work, 0);
  EXPECT_DOUBLE_EQ(robot_metrics(result, "r0").down, 2);
}

TEST(FaultEvents, AnotherRobotRestartsFromScratchAndTheWorkIsLost) {
  Scenario s;
  s.robots = {mobile("r0", 0, 0), mobile("r1", 3, 0)};
  s.tasks = {task("t", 0, {act("a", "move", 0, 0, 10)})};
  s.events = {fleet_event(4, "r0", FleetEventKind::kFail)};
  const SimulationResult result = run_checked(s);
  const ActionOutcome& a = outcome(result, "t", "a");
  ASSERT_TRUE(a.done) << a.reason;
  EXPECT_EQ(a.robot, "r1");
  EXPECT_DOUBLE_EQ(a.end, 4 + 3 + 10);  // r1 travels 3, then all 10 minutes
  EXPECT_DOUBLE_EQ(executed(result, "r0", SegmentKind::kAborted), 4);
  EXPECT_DOUBLE_EQ(result.metrics.lost_work, 4);
}

TEST(FaultEvents, TravellingRobotStopsWhereItIsAndGoesOnAfterRecovery) {
  Scenario s;
  s.robots = {mobile("r0", 0, 0)};
  // price_base 100: at 10 units away the value c * price_base - d must stay positive.
  s.tasks = {task("t", 0, {act("a", "move", 10, 0, 1)}, {}, false, 100)};
  s.events = {fleet_event(3, "r0", FleetEventKind::kFail),
              fleet_event(5, "r0", FleetEventKind::kRecover)};
  const SimulationResult result = run_checked(s);
  const ActionOutcome& a = outcome(result, "t", "a");
  ASSERT_TRUE(a.done);
  EXPECT_DOUBLE_EQ(a.start, 5 + 7);  // 3 units done before the fault, 7 to go
  EXPECT_DOUBLE_EQ(executed(result, "r0", SegmentKind::kTravel), 10);
}

TEST(FaultEvents, WaitingRobotGivesItsActionToAnother) {
  Scenario s;
  s.robots = {arm("arm", 0, 0), mobile("r0", 0, 0), mobile("r1", 1, 0)};
  s.tasks = {task("t", 0, {act("pick", "pick", 0, 0, 5), act("move", "move", 0, 0, 2)}, {{0, 1}})};
  s.events = {fleet_event(2, "r0", FleetEventKind::kFail)};  // r0 waits for the pick
  const SimulationResult result = run_checked(s);
  EXPECT_EQ(outcome(result, "t", "move").robot, "r1");
  EXPECT_DOUBLE_EQ(outcome(result, "t", "move").start, 5);
  EXPECT_DOUBLE_EQ(executed(result, "r0", SegmentKind::kWait), 2);
}

TEST(FaultEvents, RobotHoldingAPreemptedActionGivesBackBoth) {
  Scenario s;
  s.robots = {mobile("r0", 0, 0), mobile("r1", 0, 0)};
  s.tasks = {task("n", 0, {act("long", "move", 0, 0, 10)}),
             task("e", 2, {act("urgent", "move", 0, 0, 4)}, {}, /*emergency=*/true)};
  // r1 is not in the fleet until minute 5, so r0 preempts its normal action for the emergency.
  s.events = {fleet_event(3, "r0", FleetEventKind::kFail),
              fleet_event(5, "r1", FleetEventKind::kJoin)};
  const SimulationResult result = run_checked(s);
  EXPECT_EQ(count_events(result, EventKind::kPreempted), 1);
  EXPECT_EQ(outcome(result, "n", "long").robot, "r1");
  EXPECT_EQ(outcome(result, "e", "urgent").robot, "r1");
  EXPECT_TRUE(outcome(result, "n", "long").done);
  EXPECT_TRUE(outcome(result, "e", "urgent").done);
  // r0's 2 minutes on "long" and 1 on "urgent" were lost; r1 did both in full, emergency first.
  EXPECT_DOUBLE_EQ(result.metrics.lost_work, 3);
  EXPECT_DOUBLE_EQ(outcome(result, "e", "urgent").end, 9);
  EXPECT_DOUBLE_EQ(outcome(result, "n", "long").end, 19);
}

TEST(FaultEvents, BindingGroupMovesTogether) {
  Scenario s;
  s.robots = {mobile("r0", 0, 0), mobile("r1", 0, 1)};
  s.tasks = {
      task("t", 0, {act("a", "move", 0, 0, 3, "g"), act("b", "move", 0, 2, 3, "g")}, {{0, 1}})};
  s.events = {fleet_event(1, "r0", FleetEventKind::kFail)};
  const SimulationResult result = run_checked(s);
  EXPECT_EQ(outcome(result, "t", "a").robot, "r1");
  EXPECT_EQ(outcome(result, "t", "b").robot, "r1");
  int cancelled = 0;
  for (const Event& e : result.events) cancelled += e.kind == EventKind::kUnassigned;
  EXPECT_EQ(cancelled, 2);
}

TEST(FaultEvents, BindingGroupWithADoneMemberMovesOnWithTheRest) {
  Scenario s;
  s.robots = {mobile("r0", 0, 0), mobile("r1", 0, 1)};
  s.tasks = {task("t", 0,
                  {act("a", "move", 0, 0, 2, "g"), act("b", "move", 0, 2, 3, "g"),
                   act("c", "move", 0, 4, 1, "g")},
                  {{0, 1}, {1, 2}})};
  s.events = {fleet_event(3, "r0", FleetEventKind::kFail)};  // a done; r0 travels to b
  const SimulationResult result = run_checked(s);
  EXPECT_EQ(outcome(result, "t", "a").robot, "r0");
  EXPECT_EQ(outcome(result, "t", "b").robot, "r1");
  EXPECT_EQ(outcome(result, "t", "c").robot, "r1");
  EXPECT_TRUE(outcome(result, "t", "c").done);
}

TEST(FaultEvents, WorkNobodyCanDoAnyMoreIsReportedWithTheReason) {
  Scenario s;
  s.robots = {mobile("welder", 0, 0, 1, {{"weld", 1.0}}), mobile("r1", 0, 0)};
  s.tasks = {task("t", 0, {act("weld", "weld", 0, 0, 5), act("move", "move", 1, 0, 1)}, {{0, 1}}),
             task("later", 3, {act("weld", "weld", 0, 0, 1)})};
  s.events = {fleet_event(2, "welder", FleetEventKind::kFail, "arc fault")};
  const SimulationResult result = run_checked(s);
  EXPECT_FALSE(outcome(result, "t", "weld").done);
  EXPECT_EQ(outcome(result, "t", "weld").reason,
            "no robot in service has capability weld (out of service: welder)");
  EXPECT_EQ(outcome(result, "t", "move").reason, "depends on an action that cannot be done (weld)");
  EXPECT_EQ(outcome(result, "later", "weld").reason,
            "no robot in service has capability weld (out of service: welder)");
  EXPECT_TRUE(outcome(result, "t", "move").robot.empty());  // r1 no longer holds it
  EXPECT_EQ(result.metrics.actions_not_done, 3);
}

TEST(FaultEvents, WorkWaitsForACapableRobotThatComesBack) {
  Scenario s;
  s.robots = {mobile("welder", 0, 0, 1, {{"weld", 1.0}}), mobile("r1", 0, 0)};
  s.tasks = {task("t", 0, {act("weld", "weld", 0, 0, 5)})};
  s.events = {fleet_event(0, "welder", FleetEventKind::kJoin)};
  s.events.push_back(fleet_event(1, "welder", FleetEventKind::kLeave));
  s.events.push_back(fleet_event(10, "welder", FleetEventKind::kJoin));
  const SimulationResult result = run_checked(s);
  const ActionOutcome& weld = outcome(result, "t", "weld");
  ASSERT_TRUE(weld.done) << weld.reason;
  EXPECT_DOUBLE_EQ(weld.start, 10);  // a leave keeps nothing: the weld starts afresh
  EXPECT_DOUBLE_EQ(weld.end, 15);
  EXPECT_DOUBLE_EQ(result.metrics.lost_work, 1);
}

TEST(FaultEvents, RobotThatJoinsLaterDoesNothingBefore) {
  Scenario s;
  s.robots = {mobile("late", 0, 0)};
  s.tasks = {task("t", 0, {act("a", "move", 0, 0, 1)})};
  s.events = {fleet_event(7, "late", FleetEventKind::kJoin)};
  const SimulationResult result = run_checked(s);
  EXPECT_DOUBLE_EQ(outcome(result, "t", "a").start, 7);
  EXPECT_DOUBLE_EQ(executed(result, "late", SegmentKind::kDown), 7);
  EXPECT_EQ(count_events(result, EventKind::kRobotJoined), 1);
}

TEST(FaultEvents, InvariantsCatchARobotWorkingWhileOutOfService) {
  Scenario s;
  s.robots = {mobile("r0", 0, 0)};
  s.tasks = {task("t", 0, {act("a", "move", 0, 0, 10)})};
  s.events = {fleet_event(4, "r0", FleetEventKind::kFail)};
  SimulationResult result = run(s, "auction");
  ASSERT_TRUE(check_invariants(s, result).empty());
  Event forged;
  forged.time = 5;
  forged.kind = EventKind::kStarted;
  forged.robot = "r0";
  forged.task = "t";
  forged.action = "a";
  result.events.push_back(forged);
  const auto problems = check_invariants(s, result);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems.front().find("r0 out of service"), std::string::npos) << problems.front();
}

TEST(FaultEvents, ReportsShowTheFault) {
  Scenario s;
  s.name = "faulty";
  s.robots = {mobile("r0", 0, 0), mobile("r1", 3, 0)};
  s.tasks = {task("t", 0, {act("a", "move", 0, 0, 10)})};
  s.events = {fleet_event(4, "r0", FleetEventKind::kFail, "battery")};
  const SimulationResult result = run(s, "auction");
  const std::string svg = render_gantt_svg(s, {result});
  EXPECT_NE(svg.find("class=\"fault robot_failed\" data-robot=\"r0\""), std::string::npos);
  EXPECT_NE(svg.find("segment down"), std::string::npos);
  EXPECT_NE(svg.find("segment aborted"), std::string::npos);
  EXPECT_NE(svg.find("robot_failed 4.00 min: battery"), std::string::npos);
  const auto json = policy_json(result);
  EXPECT_EQ(json["robot_faults"], 1);
  EXPECT_DOUBLE_EQ(json["lost_work"].get<double>(), 4);
  ASSERT_EQ(json["fleet_events"].size(), 1u);
  EXPECT_EQ(json["fleet_events"][0]["reason"], "battery");
  const std::string table = format_metrics_table(s, {result});
  EXPECT_NE(table.find("robot faults"), std::string::npos);
  EXPECT_NE(table.find("down"), std::string::npos);
}

// The bundled example: TurtleBot #1 fails mid-carry while TurtleBot #2 is out of service too, so
// the carry waits; TurtleBot #1 recovers, wins it back and resumes with the time that was left.
TEST(FaultEvents, PaperExperimentOneWithFaultsResumesTheCarry) {
  const Scenario s = read_scenario_file(std::string(FLEETPLAN_SOURCE_DIR) +
                                        "/problems/reliability/paper-exp1-faults.yaml");
  ASSERT_EQ(s.events.size(), 5u);
  const SimulationResult result = run_checked(s);
  const ActionOutcome& carry = outcome(result, "1", "carry");
  ASSERT_TRUE(carry.done) << carry.reason;
  EXPECT_EQ(carry.robot, "turtlebot1");
  EXPECT_EQ(result.metrics.tasks_done, 2);
  EXPECT_DOUBLE_EQ(result.metrics.lost_work, 0);
  EXPECT_EQ(result.metrics.robot_faults, 2);
  bool resumed_after_recovery = false;
  for (const Event& e : result.events) {
    if (e.kind == EventKind::kResumed && e.action == "carry") resumed_after_recovery = e.time == 3;
  }
  EXPECT_TRUE(resumed_after_recovery);
}

}  // namespace
}  // namespace fleetplan::dispatcher
