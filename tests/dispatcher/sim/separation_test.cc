// Separation (sim/separation.h): the two halves of required concurrency never on one robot,
// under every policy, with binding groups and faults; and check_invariants' separation rule.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "builders.h"
#include "dispatcher/sim/separation.h"

namespace fleetplan::dispatcher {
namespace {

using namespace testing;

class Separated : public ::testing::TestWithParam<std::string> {};

// hold and load at (2,0) must overlap: load starts after hold starts, hold ends after load ends.
Task concurrent_pair(const std::string& id, double release) {
  Task t = task(id, release, {act("hold", "hold", 2, 0, 1), act("load", "load", 2, 0, 5)});
  t.price_base = 100;
  t.graph.timed_orderings = {{0, false, 1, false}, {1, true, 0, true}};
  return t;
}

// Runs the scenario under `policy`: the invariants hold, and the pair of task t is done, the
// hold on `hold_robot` and the load on `load_robot`, the hold ending after the load.
SimulationResult expect_pair_done(const Scenario& scenario, const std::string& policy,
                                  const std::string& hold_robot, const std::string& load_robot) {
  const SimulationResult result = run(scenario, policy);
  const std::vector<std::string> problems = check_invariants(scenario, result);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  const ActionOutcome& hold = outcome(result, "t", "hold");
  const ActionOutcome& load = outcome(result, "t", "load");
  EXPECT_TRUE(hold.done) << hold.reason;
  EXPECT_TRUE(load.done) << load.reason;
  EXPECT_EQ(hold.robot, hold_robot);
  EXPECT_EQ(load.robot, load_robot);
  EXPECT_GE(hold.end, load.end);
  return result;
}

// "both" could do either half and values the load more; "loader" can only load and is busy with
// a warm-up (0..3) when the pair is released. Without separation the auction gives "both" the
// load (it waits for the hold to start), then the hold too: it would wait for ever.
Scenario one_could_do_both() {
  Scenario scenario;
  scenario.robots = {mobile("both", 0, 0, 1, {{"hold", 0.5}, {"load", 1.0}}),
                     mobile("loader", 6, 0, 1, {{"load", 1.0}})};
  Task warmup = task("warmup", 0, {act("warm", "load", 6, 0, 3)});
  warmup.price_base = 100;
  scenario.tasks = {warmup, concurrent_pair("t", 0)};
  return scenario;
}

TEST_P(Separated, OneRobotCouldDoBothAnotherOnlyOne) {
  const SimulationResult result =
      expect_pair_done(one_could_do_both(), GetParam(), "both", "loader");
  EXPECT_LE(outcome(result, "t", "hold").start, outcome(result, "t", "load").start);
  EXPECT_EQ(result.metrics.tasks_done, 2);
}

// Only one robot can do either half: both are reported at release, the reason names the
// orderings; the other task is not affected.
TEST_P(Separated, NoSecondRobotIsReportedAtRelease) {
  Scenario scenario;
  scenario.robots = {mobile("both", 0, 0, 1, {{"hold", 1.0}, {"load", 1.0}, {"move", 1.0}})};
  Task other = task("other", 0, {act("go", "move", 1, 0, 1)});
  other.price_base = 100;
  scenario.tasks = {concurrent_pair("t", 0), other};
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  for (const char* name : {"hold", "load"}) {
    const ActionOutcome& a = outcome(result, "t", name);
    EXPECT_FALSE(a.done);
    EXPECT_TRUE(a.robot.empty()) << name << " was given to " << a.robot;
    EXPECT_NE(a.reason.find("timed orderings hold start -> load start, load end -> hold end"),
              std::string::npos)
        << a.reason;
    EXPECT_NE(a.reason.find("only both can do either"), std::string::npos) << a.reason;
  }
  EXPECT_TRUE(outcome(result, "other", "go").done);
  EXPECT_EQ(count_events(result, EventKind::kActionUnassignable), 2);
}

// A binding group that holds both halves can never run: reported, naming the group.
TEST_P(Separated, BindingGroupWithBothHalvesIsReported) {
  Scenario scenario = one_could_do_both();
  scenario.tasks[1].graph.actions[0].binding_group = "r";
  scenario.tasks[1].graph.actions[1].binding_group = "r";
  const SimulationResult result = run(scenario, GetParam());
  EXPECT_TRUE(check_invariants(scenario, result).empty());
  EXPECT_FALSE(outcome(result, "t", "hold").done);
  EXPECT_NE(outcome(result, "t", "hold").reason.find("binding group r puts both on one"),
            std::string::npos)
      << outcome(result, "t", "hold").reason;
  EXPECT_TRUE(outcome(result, "warmup", "warm").done);
}

// A group and its separated partner: "both" is bound to the hold and a later step of the same
// abstract robot; it still cannot take the load, which waits for "loader".
TEST_P(Separated, GroupAndItsSeparatedPartner) {
  Scenario scenario = one_could_do_both();
  Task& t = scenario.tasks[1];
  t.graph.actions.push_back(act("after", "hold", 3, 0, 1, "r"));
  t.graph.actions[0].binding_group = "r";
  t.graph.edges = {{0, 2}};
  const SimulationResult result = run(scenario, GetParam());
  const std::vector<std::string> problems = check_invariants(scenario, result);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  EXPECT_EQ(outcome(result, "t", "hold").robot, "both");
  EXPECT_EQ(outcome(result, "t", "after").robot, "both");
  EXPECT_EQ(outcome(result, "t", "load").robot, "loader");
  EXPECT_EQ(result.metrics.tasks_done, 2);
}

// The robot holding the hold fails for good at 2 (executing it); the hold goes back to the
// auction, and "spare" - not "loader", which holds the load - takes it. Nothing is lost.
TEST_P(Separated, FaultGivesTheHalfBackToAnotherRobot) {
  Scenario scenario;
  scenario.robots = {mobile("holder", 2, 0, 1, {{"hold", 1.0}}),
                     mobile("loader", 12, 0, 1, {{"load", 1.0}, {"hold", 1.0}}),
                     mobile("spare", 8, 0, 1, {{"hold", 0.5}})};
  scenario.tasks = {concurrent_pair("t", 0)};
  FleetEvent fail;
  fail.time = 2;
  fail.robot = "holder";
  scenario.events = {fail};
  expect_pair_done(scenario, GetParam(), "spare", "loader");
}

// "both" executes the hold (0..10) and is preempted at 2 for an emergency only it can do; when
// that is done (4) the load is on offer and "loader" still busy: "both", whose hold is paused
// but unfinished, may not take the load. (Greedy does not preempt: the emergency waits.)
TEST_P(Separated, PreemptedHalfStillBlocks) {
  Scenario scenario;
  scenario.robots = {mobile("both", 2, 0, 1, {{"hold", 1.0}, {"load", 1.0}, {"move", 1.0}}),
                     mobile("loader", 6, 0, 1, {{"load", 1.0}})};
  Task warmup = task("warmup", 0, {act("warm", "load", 6, 0, 6)});
  warmup.price_base = 100;
  Task pair = concurrent_pair("t", 0);
  pair.graph.actions[0].duration = 10;
  Task emergency = task("e", 2, {act("go", "move", 3, 0, 1)}, {}, /*emergency=*/true, 100);
  scenario.tasks = {warmup, pair, emergency};
  const SimulationResult result = run(scenario, GetParam());
  const std::vector<std::string> problems = check_invariants(scenario, result);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  EXPECT_EQ(outcome(result, "t", "hold").robot, "both");
  EXPECT_EQ(outcome(result, "t", "load").robot, "loader");
  if (GetParam() != "greedy") {
    EXPECT_EQ(count_events(result, EventKind::kPreempted), 1);
  }
  EXPECT_EQ(result.metrics.tasks_done, 3);
}

INSTANTIATE_TEST_SUITE_P(Policies, Separated,
                         ::testing::Values("auction", "auction-paper", "greedy", "optimal-round"), policy_test_name);

// Which pairs are separated: required concurrency (also through a third action), not a plain
// sequence, not a single start -> start ordering.
TEST(SeparationTest, PairsFromTheOrderings) {
  ActionGraph graph;
  graph.actions = {act("x", "a", 0, 0, 1), act("y", "a", 0, 0, 1), act("z", "a", 0, 0, 1),
                   act("w", "a", 0, 0, 1)};
  // x.start -> y.start -> z.start, z.end -> x.end: x overlaps y (through z) and z; w after x.
  graph.timed_orderings = {{0, false, 1, false}, {1, false, 2, false}, {2, true, 0, true}};
  graph.edges = {{0, 3}};
  const PointOrder order(graph);
  const std::vector<Separation> pairs = separations(graph, order);
  const auto separated = [&](int a, int b) {
    for (const Separation& s : pairs) {
      if ((s.first == a && s.second == b) || (s.first == b && s.second == a)) return true;
    }
    return false;
  };
  EXPECT_TRUE(separated(0, 2));
  EXPECT_TRUE(separated(0, 1));   // y starts after x starts, and before z ends, before x ends
  EXPECT_FALSE(separated(1, 2));  // y may end before z starts
  EXPECT_FALSE(separated(0, 3));
  EXPECT_TRUE(order.before(0, true, 3, false));
  EXPECT_FALSE(order.before(3, false, 0, true));
}

// check_invariants sees two separated actions held by one robot at once.
TEST(SeparationTest, InvariantCatchesBothHalvesOnOneRobot) {
  Scenario scenario;
  scenario.robots = {mobile("both", 0, 0, 1, {{"hold", 1.0}, {"load", 1.0}})};
  scenario.tasks = {concurrent_pair("t", 0)};
  SimulationResult result;
  for (const char* name : {"hold", "load"}) {
    Event assigned;
    assigned.kind = EventKind::kAssigned;
    assigned.robot = "both";
    assigned.task = "t";
    assigned.action = name;
    result.events.push_back(assigned);
    ActionOutcome o;
    o.task = "t";
    o.action = name;
    o.robot = "both";
    o.reason = "stuck";
    result.actions.push_back(o);
  }
  TaskOutcome t;
  t.id = "t";
  result.tasks = {t};
  const std::vector<std::string> problems = check_invariants(scenario, result);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.front().find("t/hold and t/load both held by both"), std::string::npos)
      << problems.front();
}

}  // namespace
}  // namespace fleetplan::dispatcher
