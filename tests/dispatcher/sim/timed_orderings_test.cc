// Timed orderings of temporal plans (ActionGraph::timed_orderings): required concurrency on
// hand-made graphs whose timelines are worked out by hand, under every policy.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "builders.h"

namespace fleetplan::dispatcher {
namespace {

using namespace testing;

class TimedOrderings : public ::testing::TestWithParam<std::string> {};

// Required concurrency: the holder holds (at (2,0)) while the loader loads there: load's start
// after hold's start, hold's end after load's end.
Scenario hold_while_loading(double holder_x, double loader_x) {
  Scenario scenario;
  scenario.robots = {mobile("holder", holder_x, 0, 1, {{"hold", 1.0}}),
                     mobile("loader", loader_x, 0, 1, {{"load", 1.0}})};
  Task t = task("t", 0, {act("hold", "hold", 2, 0, 1), act("load", "load", 2, 0, 5)});
  t.price_base = 100;  // worth the trip (eq. 9: c * price_base * priority - d > 0)
  t.graph.timed_orderings = {{0, false, 1, false}, {1, true, 0, true}};
  scenario.tasks = {t};
  return scenario;
}

// A run of hold_while_loading (or a variant) in which both actions got done.
struct Run {
  SimulationResult result;
  ActionOutcome hold, load;
};

Run run_to_the_end(const Scenario& scenario, const std::string& policy) {
  Run r;
  r.result = run(scenario, policy);
  const std::vector<std::string> problems = check_invariants(scenario, r.result);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  r.hold = outcome(r.result, "t", "hold");
  r.load = outcome(r.result, "t", "load");
  EXPECT_TRUE(r.hold.done);
  EXPECT_TRUE(r.load.done);
  return r;
}

// Holder arrives at 2 and holds 2..3; the loader arrives at 8 and loads 8..13; the hold goes on
// (a wait at its place) until 13.
TEST_P(TimedOrderings, HoldLastsUntilTheLoadIsDone) {
  const auto [result, hold, load] = run_to_the_end(hold_while_loading(0, 10), GetParam());
  EXPECT_EQ(hold.robot, "holder");
  EXPECT_EQ(load.robot, "loader");
  EXPECT_DOUBLE_EQ(hold.start, 2);
  EXPECT_DOUBLE_EQ(load.start, 8);
  EXPECT_DOUBLE_EQ(load.end, 13);
  EXPECT_DOUBLE_EQ(hold.end, 13);
  EXPECT_DOUBLE_EQ(robot_metrics(result, "holder").busy, 1);   // its duration
  EXPECT_DOUBLE_EQ(robot_metrics(result, "holder").wait, 10);  // the hold, shown as waiting
  EXPECT_EQ(result.metrics.tasks_done, 1);
  EXPECT_DOUBLE_EQ(result.metrics.makespan, 13);
  bool hold_shown = false;  // the hold after its duration: a wait segment of the held action
  for (const Segment& s : result.segments) {
    hold_shown |= s.robot == "holder" && s.kind == SegmentKind::kWait && s.action == "hold" &&
                  s.start == 3 && s.end == 13;
  }
  EXPECT_TRUE(hold_shown);
}

// The holder fails during the hold (5) and recovers (6): the hold goes back on offer, is taken
// again and still ends only after the load (13).
TEST_P(TimedOrderings, FaultDuringTheHold) {
  Scenario scenario = hold_while_loading(0, 10);
  FleetEvent fail;
  fail.time = 5;
  fail.robot = "holder";
  FleetEvent recover = fail;
  recover.time = 6;
  recover.kind = FleetEventKind::kRecover;
  scenario.events = {fail, recover};
  const auto [result, hold, load] = run_to_the_end(scenario, GetParam());
  EXPECT_DOUBLE_EQ(load.end, 13);
  EXPECT_GE(hold.end, load.end);
}

// One robot able to do both parts cannot run them at once: the hold waits for a load its own
// robot would have to do. Nothing is silently lost: both are reported with a reason.
TEST_P(TimedOrderings, OneRobotForBothIsReportedNotLost) {
  Scenario scenario = hold_while_loading(0, 0);
  scenario.robots = {mobile("both", 0, 0, 1, {{"hold", 1.0}, {"load", 1.0}})};
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_FALSE(outcome(result, "t", "hold").done);
  EXPECT_FALSE(outcome(result, "t", "load").done);
  // Whichever it took first, the reason names the timed ordering it waits for.
  const std::string reasons =
      outcome(result, "t", "hold").reason + " | " + outcome(result, "t", "load").reason;
  EXPECT_NE(reasons.find("timed ordering"), std::string::npos) << reasons;
  EXPECT_FALSE(outcome(result, "t", "hold").reason.empty());
  EXPECT_FALSE(outcome(result, "t", "load").reason.empty());
}

// The loader is there first (at 0, from 0) and waits for the hold to start: the holder arrives at
// 10 (from 12), holds 10..11 and on until the load (10..15) is done.
TEST_P(TimedOrderings, LoadWaitsForTheHoldToStart) {
  const auto [result, hold, load] = run_to_the_end(hold_while_loading(12, 2), GetParam());
  EXPECT_DOUBLE_EQ(hold.start, 10);
  EXPECT_DOUBLE_EQ(load.start, 10);
  EXPECT_DOUBLE_EQ(load.end, 15);
  EXPECT_DOUBLE_EQ(hold.end, 15);
  EXPECT_DOUBLE_EQ(robot_metrics(result, "loader").wait, 10);
  EXPECT_DOUBLE_EQ(robot_metrics(result, "holder").wait, 4);
}

// Without the orderings the same graph runs as today: the load does not wait, the hold ends
// after its duration; and check_invariants sees that this breaks the orderings.
TEST_P(TimedOrderings, WithoutThemTheOrderingsBreakAndInvariantsSayIt) {
  const Scenario timed = hold_while_loading(12, 2);
  Scenario classical = timed;
  classical.tasks[0].graph.timed_orderings.clear();
  const SimulationResult result = run(classical, GetParam());
  EXPECT_TRUE(check_invariants(classical, result).empty());
  EXPECT_DOUBLE_EQ(outcome(result, "t", "load").start, 0);
  EXPECT_DOUBLE_EQ(outcome(result, "t", "hold").end, 11);
  // The load started before the hold; the hold (10..11) still ended after the load (0..5).
  const std::vector<std::string> problems = check_invariants(timed, result);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.front().find("t/load started at 0 before t/hold started at 10"),
            std::string::npos)
      << problems.front();
}

// The other kinds: end -> start is a finish-start edge; start -> end holds `to` until `from`
// has started. "early" (near) must end after "late" (far) starts: ends at 10, not 1.
TEST_P(TimedOrderings, StartToEndAndEndToStart) {
  Scenario scenario;
  scenario.robots = {mobile("near", 2, 0, 1, {{"a", 1.0}}), mobile("far", 12, 0, 1, {{"b", 1.0}}),
                     mobile("third", 2, 0, 1, {{"c", 1.0}})};
  Task t = task(
      "t", 0, {act("early", "a", 2, 0, 1), act("late", "b", 2, 0, 2), act("after", "c", 2, 0, 1)});
  t.price_base = 100;
  t.graph.timed_orderings = {{1, false, 0, true}, {1, true, 2, false}};
  scenario.tasks = {t};
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_DOUBLE_EQ(outcome(result, "t", "early").start, 0);
  EXPECT_DOUBLE_EQ(outcome(result, "t", "early").end, 10);
  EXPECT_DOUBLE_EQ(outcome(result, "t", "late").start, 10);
  EXPECT_DOUBLE_EQ(outcome(result, "t", "after").start, 12);
  EXPECT_EQ(result.metrics.tasks_done, 1);
}

// Several tasks of the kind at once, robots able to do either part: nothing is lost, every
// ordering holds (a robot holding one task's action never has to do its partner itself here:
// each capability is on one robot only).
TEST_P(TimedOrderings, SeveralTasksNothingLost) {
  Scenario scenario;
  scenario.robots = {mobile("h1", 0, 0, 1, {{"hold", 1.0}}), mobile("h2", 5, 5, 1, {{"hold", 0.5}}),
                     mobile("l1", 9, 0, 2, {{"load", 1.0}}),
                     mobile("l2", 0, 9, 1, {{"load", 1.0}})};
  for (int k = 0; k < 6; ++k) {
    Task t = task("t" + std::to_string(k), k * 1.5,
                  {act("hold", "hold", k, 3, 1 + k % 3), act("load", "load", k, 3, 2 + k % 2)});
    t.graph.timed_orderings = {{0, false, 1, false}, {1, true, 0, true}};
    scenario.tasks.push_back(t);
  }
  const SimulationResult result = run(scenario, GetParam());
  const std::vector<std::string> problems = check_invariants(scenario, result);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  EXPECT_EQ(result.metrics.tasks_done, 6);
  for (const ActionOutcome& a : result.actions) EXPECT_TRUE(a.done) << a.task << "/" << a.action;
}

TEST(TimedOrderingsTest, OutOfRangeIsRejected) {
  Scenario scenario;
  scenario.robots = {mobile("r", 0, 0)};
  Task t = task("t", 0, {act("a", "move", 0, 0, 1)});
  t.graph.timed_orderings = {{0, false, 3, false}};
  scenario.tasks = {t};
  EXPECT_THROW(run(scenario, "auction"), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Policies, TimedOrderings,
                         ::testing::Values("auction", "auction-paper", "greedy", "optimal-round"), policy_test_name);

}  // namespace
}  // namespace fleetplan::dispatcher
