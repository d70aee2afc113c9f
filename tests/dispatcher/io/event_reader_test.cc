// The scenario's `events` section (dispatcher/io/event_reader.cc): times, kinds, reasons, and
// the lists that do not fit a robot's state.
#include <gtest/gtest.h>

#include "dispatcher/io/scenario_reader.h"
#include "planner/errors.h"

namespace fleetplan::dispatcher {
namespace {

constexpr const char* kHead = R"(start: "09:00"
robots:
  - {name: turtlebot1, capabilities: {move: 1}, position: [0, 0]}
  - {name: ur5_1, capabilities: {pick: 1}, position: [1, 0], speed: 0, reach: 1}
tasks:
  - {id: t1, actions: [{capability: move, at: [2, 0], duration: 3}]}
)";

Scenario read(const std::string& events) {
  return read_scenario(std::string(kHead) + events, "faults.yaml");
}

// The message of the ScenarioError the events give, or "" if they read.
std::string error_of(const std::string& events) {
  try {
    read(events);
  } catch (const planner::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(EventReader, ReadsKindsTimesAndReasonsInTimeOrder) {
  const Scenario s = read(R"(events:
  - {time: "09:20", robot: turtlebot1, kind: recover}
  - {time: "09:05", robot: turtlebot1, kind: fail, reason: lidar fault}
  - {time: 2, robot: ur5_1, kind: leave}
  - {time: 30, robot: ur5_1, kind: join}
)");
  ASSERT_EQ(s.events.size(), 4u);
  EXPECT_EQ(s.events[0].robot, "ur5_1");
  EXPECT_EQ(s.events[0].kind, FleetEventKind::kLeave);
  EXPECT_DOUBLE_EQ(s.events[1].time, 5);
  EXPECT_EQ(s.events[1].kind, FleetEventKind::kFail);
  EXPECT_EQ(s.events[1].reason, "lidar fault");
  EXPECT_DOUBLE_EQ(s.events[2].time, 20);
  EXPECT_EQ(s.events[2].kind, FleetEventKind::kRecover);
  EXPECT_EQ(s.events[3].kind, FleetEventKind::kJoin);
}

TEST(EventReader, NoEventsSectionMeansNoEvents) {
  EXPECT_TRUE(read("").events.empty());
  EXPECT_TRUE(read("events: []\n").events.empty());
}

TEST(EventReader, RefusesBadEventsWithTheirPosition) {
  EXPECT_EQ(error_of("events:\n  - {time: 1, robot: turtlebot9, kind: fail}\n"),
            "faults.yaml:8:22: error: events[0].robot: unknown robot 'turtlebot9' (robots: "
            "turtlebot1, ur5_1)\n"
            "    - {time: 1, robot: turtlebot9, kind: fail}\n"
            "                       ^");
  EXPECT_NE(
      error_of("events:\n  - {time: 1, robot: turtlebot1, kind: explode}\n")
          .find("faults.yaml:8:40: error: events[0].kind: kind must be fail, recover, join, leave "
                "or action_failed, got 'explode'"),
      std::string::npos);
  EXPECT_NE(error_of("events:\n  - {robot: turtlebot1, kind: fail}\n")
                .find("faults.yaml:8:5: error: events[0]: missing field 'time'"),
            std::string::npos);
  EXPECT_NE(error_of("events:\n  - {time: -1, robot: turtlebot1, kind: fail}\n")
                .find("events[0].time: a time must be >= 0, got -1"),
            std::string::npos);
  EXPECT_NE(error_of("events:\n  - {time: 1, robot: turtlebot1, kind: fail, when: now}\n")
                .find("events[0]"),
            std::string::npos);
}

TEST(EventReader, RefusesListsThatDoNotFitTheRobotsState) {
  EXPECT_NE(error_of("events:\n  - {time: 1, robot: turtlebot1, kind: recover}\n")
                .find("events[0].kind: recover turtlebot1 at minute 1: it is in service then (only "
                      "a failed robot can recover)"),
            std::string::npos);
  EXPECT_NE(error_of("events:\n  - {time: 1, robot: turtlebot1, kind: fail}\n"
                     "  - {time: 2, robot: turtlebot1, kind: fail}\n")
                .find("events[1].kind: fail turtlebot1 at minute 2: it is failed then"),
            std::string::npos);
  EXPECT_NE(error_of("events:\n  - {time: 1, robot: turtlebot1, kind: fail}\n"
                     "  - {time: 2, robot: turtlebot1, kind: join}\n")
                .find("a join is the robot's first event, or comes after a leave"),
            std::string::npos);
  EXPECT_NE(error_of("events:\n  - {time: 1, robot: ur5_1, kind: leave}\n"
                     "  - {time: 2, robot: ur5_1, kind: leave}\n")
                .find("it has left already"),
            std::string::npos);
  // Fail, leave, join again is a valid life.
  EXPECT_EQ(error_of("events:\n  - {time: 1, robot: ur5_1, kind: fail}\n"
                     "  - {time: 2, robot: ur5_1, kind: leave}\n"
                     "  - {time: 3, robot: ur5_1, kind: join}\n"),
            "");
}

// Action failures (docs/world.md): kind action_failed names a task and one of its actions; the
// `failures` section gives per-capability probabilities in [0, 1).
TEST(EventReader, ReadsActionFailuresAndFailureProbabilities) {
  const Scenario s = read(R"(events:
  - {time: "09:02", task: t1, action: move, kind: action_failed, reason: wheel slip}
  - {time: 1, robot: turtlebot1, kind: fail}
failures: {move: 0.25}
)");
  ASSERT_EQ(s.action_failures.size(), 1u);
  EXPECT_DOUBLE_EQ(s.action_failures[0].time, 2);
  EXPECT_EQ(s.action_failures[0].task, "t1");
  EXPECT_EQ(s.action_failures[0].action, "move");
  EXPECT_EQ(s.action_failures[0].reason, "wheel slip");
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_DOUBLE_EQ(s.failure_probability.at("move"), 0.25);
  EXPECT_NE(error_of("events:\n  - {time: 1, task: t9, action: move, kind: action_failed}\n")
                .find("events[0].task: unknown task 't9'"),
            std::string::npos);
  EXPECT_NE(error_of("events:\n  - {time: 1, task: t1, action: fly, kind: action_failed}\n")
                .find("events[0].action: task t1 has no action 'fly'"),
            std::string::npos);
  EXPECT_NE(error_of("events:\n  - {time: 1, task: t1, kind: action_failed}\n").find("action"),
            std::string::npos);
  EXPECT_NE(error_of("failures: {move: 1.5}\n").find("failures.move: a failure probability is in "
                                                    "[0, 1), got 1.5"),
            std::string::npos);
}

}  // namespace
}  // namespace fleetplan::dispatcher
