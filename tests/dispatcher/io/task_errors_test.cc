// One negative test per validation rule of the reader's `tasks` section (times, priorities,
// actions, places, dependencies and their cycles), asserting field path, line and column.
#include <gtest/gtest.h>

#include "expect_error.h"

namespace fleetplan::dispatcher {
namespace {

using testing_io::expect_error;
using testing_io::kRobots;
using testing_io::kTasks;

TEST(ScenarioErrors, NegativeDuration) {
  expect_error(kRobots + R"(tasks:
  - id: t1
    actions:
      - {capability: move, at: [1, 1], duration: -2}
)",
               "tasks[0].actions[0].duration: a duration must be >= 0 minutes, got -2", "-2");
}

TEST(ScenarioErrors, UnknownLocation) {
  expect_error(kRobots + R"(locations:
  dock: [1, 1]
tasks:
  - id: t1
    actions:
      - {capability: move, at: dokc, duration: 1}
)",
               "tasks[0].actions[0].at: unknown location 'dokc' (known: dock)", "dokc");
}

TEST(ScenarioErrors, AfterNamesUnknownAction) {
  expect_error(kRobots + R"(tasks:
  - id: t1
    actions:
      - {name: pick, capability: pick, at: [1, 1], duration: 1}
      - {name: move, capability: move, at: [1, 1], duration: 1, after: [pik]}
)",
               "tasks[0].actions[1].after[0]: unknown action 'pik' in task t1", "pik");
}

TEST(ScenarioErrors, ActionAfterItself) {
  expect_error(kRobots + R"(tasks:
  - id: t1
    actions:
      - {name: move, capability: move, at: [1, 1], duration: 1, after: move}
)",
               "tasks[0].actions[0].after: an action cannot come after itself", "move}");
}

TEST(ScenarioErrors, CycleInATasksActions) {
  expect_error(kRobots + R"(tasks:
  - id: t1
    actions:
      - {name: a, capability: move, at: [1, 1], duration: 1, after: c}
      - {name: b, capability: move, at: [1, 1], duration: 1, after: a}
      - {name: c, capability: move, at: [1, 1], duration: 1, after: b}
)",
               "tasks[0].actions: task t1: ", "- {name: a");
}

TEST(ScenarioErrors, DuplicateTaskId) {
  expect_error(kRobots + R"(tasks:
  - {id: 4, actions: [{capability: move, at: [1, 1], duration: 1}]}
  - {id: 4, actions: [{capability: move, at: [1, 1], duration: 1}]}
)",
               "tasks[1].id: duplicate task id '4'", "4,", 1);
}

TEST(ScenarioErrors, DuplicateActionName) {
  expect_error(kRobots + R"(tasks:
  - id: t1
    actions:
      - {capability: move, at: [1, 1], duration: 1}
      - {capability: move, at: [2, 2], duration: 1}
)",
               "tasks[0].actions[1]: duplicate action name 'move' in task t1", "{capability", 1);
}

TEST(ScenarioErrors, BadPriority) {
  expect_error(kRobots + R"(tasks:
  - {id: t1, priority: urgent, actions: [{capability: move, at: [1, 1], duration: 1}]}
)",
               "tasks[0].priority: priority must be normal, emergency, 1 or 2, got 'urgent'",
               "urgent");
}

TEST(ScenarioErrors, MalformedClockTime) {
  expect_error(kRobots + R"(tasks:
  - {id: t1, release: "9h01", actions: [{capability: move, at: [1, 1], duration: 1}]}
)",
               "tasks[0].release: expected minutes or a clock time", "\"9h01\"");
}

TEST(ScenarioErrors, ClockTimeBeforeStart) {
  expect_error(kRobots + R"(start: "09:00"
tasks:
  - {id: t1, release: "08:59", actions: [{capability: move, at: [1, 1], duration: 1}]}
)",
               "tasks[0].release: clock time 08:59 is before the scenario's start", "\"08:59\"");
}

TEST(ScenarioErrors, DeadlineBeforeRelease) {
  expect_error(kRobots + R"(tasks:
  - {id: t1, release: 10, deadline: 5, actions: [{capability: move, at: [1, 1], duration: 1}]}
)",
               "tasks[0].deadline: deadline (minute 5) is before the release (minute 10)", "5,");
}

TEST(ScenarioErrors, TaskWithoutActions) {
  expect_error(kRobots + "tasks:\n  - {id: t1, actions: []}\n",
               "tasks[0].actions: a task needs at least one action", "[]");
}

TEST(ScenarioErrors, UnknownActionFieldSuggestsTheNearestName) {
  expect_error(kRobots + R"(tasks:
  - id: t1
    actions:
      - {capability: move, at: [1, 1], duraton: 1}
)",
               "tasks[0].actions[0].duraton: unknown field (did you mean 'duration'?)", "duraton");
}

TEST(ScenarioErrors, UnknownTaskField) {
  expect_error(kRobots + R"(tasks:
  - id: t1
    urgency: high
    actions: [{capability: move, at: [1, 1], duration: 1}]
)",
               "tasks[0].urgency: unknown field", "urgency");
}

TEST(ScenarioErrors, DependencyListedTwice) {
  expect_error(kRobots + R"(tasks:
  - id: t1
    actions:
      - {name: a, capability: move, at: [1, 1], duration: 1}
      - {name: b, capability: move, at: [1, 1], duration: 1, after: [a, a]}
)",
               "tasks[0].actions[1].after[1]: 'a' is listed twice", "a]");
}

TEST(ScenarioErrors, NonPositivePriceBase) {
  expect_error(kRobots + R"(tasks:
  - {id: t1, price_base: -3, actions: [{capability: move, at: [1, 1], duration: 1}]}
)",
               "tasks[0].price_base: price_base must be > 0, got -3", "-3");
}

TEST(ScenarioErrors, NegativeRelease) {
  expect_error(kRobots + R"(tasks:
  - {id: t1, release: -1.5, actions: [{capability: move, at: [1, 1], duration: 1}]}
)",
               "tasks[0].release: a time must be >= 0, got -1.5", "-1.5");
}

}  // namespace
}  // namespace fleetplan::dispatcher
