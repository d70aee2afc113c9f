// LiveDispatcher: the simulator's rules with the robots in the loop - the paper's experiment 1
// driven by hand under both policies, robots leaving and joining, failed actions.
#include "dispatcher/live/live_dispatcher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace fleetplan::dispatcher {
namespace {

Robot mobile(const std::string& name, Point at) {
  Robot robot;
  robot.name = name;
  robot.type = "mobile";
  robot.capabilities = {{"move", 0.9}};
  robot.start = Location{"", at, -1};
  robot.speed = 10;
  return robot;
}

Robot arm(const std::string& name, Point at) {
  Robot robot;
  robot.name = name;
  robot.type = "manipulator";
  robot.capabilities = {{"pick", 0.9}};
  robot.start = Location{"", at, -1};
  robot.speed = 0;
  robot.reach = 0.85;
  return robot;
}

Action action(const std::string& name, const std::string& capability, Point at, double duration,
              const std::string& group = {}) {
  Action a;
  a.name = name;
  a.capability = capability;
  a.location = Location{"", at, -1};
  a.duration = duration;
  a.binding_group = group;
  return a;
}

// The paper's experiment 1 (problems/dispatch/paper-exp1.yaml).
Scenario exp1_fleet() {
  Scenario fleet;
  fleet.auction.epsilon = 0.1;
  fleet.robots = {mobile("turtlebot1", {-4, 0}), mobile("turtlebot2", {-6, 1}),
                  arm("ur5_1", {0.5, 1.8}), arm("ur5_2", {-7.8, -1.5})};
  return fleet;
}

Task delivery() {
  Task task;
  task.id = "1";
  task.graph.actions = {action("approach", "move", {0.5, 1.0}, 0.25, "carrier"),
                        action("pick", "pick", {1.2, 1.8}, 1),
                        action("carry", "move", {0.5, 1.0}, 1.5, "carrier")};
  task.graph.edges = {{0, 1}, {1, 2}};
  return task;
}

Task errand() {
  Task task;
  task.id = "2";
  task.priority = Priority::kEmergency;
  task.graph.actions = {action("go", "move", {3.0, -1.0}, 0.5)};
  return task;
}

// "command robot action" per command, for compact expectations.
std::vector<std::string> lines(const std::vector<Command>& commands) {
  std::vector<std::string> out;
  for (const Command& c : commands) {
    const std::string kind = to_string(c.kind);
    out.push_back(c.robot.empty() ? kind + " " + c.task
                                  : kind + " " + c.robot + " " + c.task + "/" + c.action);
  }
  return out;
}

// Up to the emergency release: task 1 assigned, TurtleBot #1 docked and waiting.
std::vector<Command> run_until_emergency(LiveDispatcher& live) {
  live.release_task(delivery());
  live.advance_to(0.461);
  live.arrived("turtlebot1");
  live.advance_to(0.711);
  live.finished("turtlebot1", "1", "approach");
  live.take_commands();
  live.advance_to(1.0);
  live.release_task(errand());
  return live.take_commands();
}

TEST(LiveDispatcherTest, AuctionGivesTheEmergencyToTheWaitingTurtleBot) {
  LiveDispatcher live(exp1_fleet());
  live.release_task(delivery());
  // The pick is not ready before the approach is done: the arm is given it then, not sent to
  // wait (the default auction's deferral, docs/allocation.md).
  EXPECT_EQ(lines(live.take_commands()),
            (std::vector<std::string>{"assign turtlebot1 1/approach", "assign turtlebot1 1/carry",
                                      "goto turtlebot1 1/approach"}));
  live.advance_to(0.461);
  live.arrived("turtlebot1");
  live.advance_to(0.711);
  live.finished("turtlebot1");
  EXPECT_EQ(lines(live.take_commands()),
            (std::vector<std::string>{"start turtlebot1 1/approach", "assign ur5_1 1/pick",
                                      "start ur5_1 1/pick"}));
  live.advance_to(1.0);
  live.release_task(errand());
  EXPECT_EQ(lines(live.take_commands()),
            (std::vector<std::string>{"assign turtlebot1 2/go", "goto turtlebot1 2/go"}));
  live.advance_to(1.32);
  live.arrived("turtlebot1");
  live.advance_to(1.711);
  live.finished("ur5_1");
  live.advance_to(1.82);
  live.finished("turtlebot1");
  EXPECT_EQ(lines(live.take_commands()),
            (std::vector<std::string>{"start turtlebot1 2/go", "task_done 2",
                                      "goto turtlebot1 1/carry"}));
  live.advance_to(2.14);
  live.arrived("turtlebot1");
  live.advance_to(3.64);
  live.finished("turtlebot1");
  EXPECT_EQ(lines(live.take_commands()),
            (std::vector<std::string>{"start turtlebot1 1/carry", "task_done 1"}));
  const SimulationResult result = live.finish();
  EXPECT_EQ(result.metrics.tasks_done, 2);
  EXPECT_NEAR(result.metrics.total_wait, 0.289, 1e-3);  // TurtleBot #1; UR5 #1 never waits
  // The result moved out at the end: a second finish is refused, not a second (empty) report.
  EXPECT_THROW(live.finish(), LiveError);
}

TEST(LiveDispatcherTest, GreedySendsTheIdleTurtleBotBecauseTheWaitingOneIsLocked) {
  LiveOptions options;
  options.policy = "greedy";
  LiveDispatcher live(exp1_fleet(), options);
  EXPECT_EQ(lines(run_until_emergency(live)),
            (std::vector<std::string>{"assign turtlebot2 2/go", "goto turtlebot2 2/go"}));
}

TEST(LiveDispatcherTest, ARobotThatLeavesGivesItsActionsBack) {
  LiveDispatcher live(exp1_fleet());
  run_until_emergency(live);
  live.robot_left("turtlebot1", "battery low");
  const std::vector<Command> commands = live.take_commands();
  ASSERT_GE(commands.size(), 3u);
  EXPECT_EQ(commands[0].kind, CommandKind::kCancel);
  EXPECT_EQ(commands[0].reason, "battery low");
  // The errand goes to TurtleBot #2 at once; the carry is back on offer and TurtleBot #2 takes
  // it in the round after its errand (one action per robot and round).
  auto got = lines(commands);
  EXPECT_NE(std::find(got.begin(), got.end(), "cancel turtlebot1 1/carry"), got.end());
  EXPECT_EQ(got.back(), "goto turtlebot2 2/go");
  EXPECT_NE(std::find(got.begin(), got.end(), "assign turtlebot2 2/go"), got.end());
  live.advance_to(2.0);
  live.arrived("turtlebot2");
  live.advance_to(2.5);
  live.finished("turtlebot2", "2", "go");
  got = lines(live.take_commands());
  EXPECT_NE(std::find(got.begin(), got.end(), "assign turtlebot2 1/carry"), got.end());
  EXPECT_THROW(live.arrived("turtlebot1"), LiveError);
}

TEST(LiveDispatcherTest, AFailedActionGoesBackOnOffer) {
  LiveDispatcher live(exp1_fleet());
  live.release_task(errand());
  EXPECT_EQ(lines(live.take_commands()),
            (std::vector<std::string>{"assign turtlebot1 2/go", "goto turtlebot1 2/go"}));
  live.advance_to(0.5);
  live.failed("turtlebot1", "path blocked");
  const auto got = lines(live.take_commands());
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got.front(), "cancel turtlebot1 2/go");
  // Re-offered at once: a robot takes it again (the bridge decides whether the robot is fit).
  EXPECT_EQ(got.back().rfind("goto ", 0), 0u);
}

TEST(LiveDispatcherTest, AJoinedRobotTakesPartInTheNextRound) {
  Scenario fleet;
  fleet.robots = {arm("ur5_1", {0.5, 1.8})};
  LiveDispatcher live(fleet);
  live.robot_joined(mobile("turtlebot1", {0, 0}));
  live.release_task(errand());
  EXPECT_EQ(lines(live.take_commands()),
            (std::vector<std::string>{"assign turtlebot1 2/go", "goto turtlebot1 2/go"}));
  EXPECT_THROW(live.robot_joined(mobile("turtlebot1", {0, 0})), LiveError);
}

TEST(LiveDispatcherTest, ImpossibleActionsAreReportedAndInputsChecked) {
  Scenario fleet;
  fleet.robots = {arm("ur5_1", {0.5, 1.8})};
  LiveDispatcher live(fleet);
  live.release_task(errand());
  const std::vector<Command> commands = live.take_commands();
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].kind, CommandKind::kUnassignable);
  EXPECT_EQ(commands[0].reason, "no robot has capability move");
  EXPECT_THROW(live.release_task(errand()), LiveError);  // same id twice
  EXPECT_THROW(live.finished("ur5_1"), LiveError);       // holds nothing
  live.advance_to(5);
  try {
    live.advance_to(4);
    FAIL() << "the clock went back";
  } catch (const LiveError& e) {
    EXPECT_EQ(e.field(), "time");
  }
}

}  // namespace
}  // namespace fleetplan::dispatcher
