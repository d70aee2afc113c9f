// Plan at release: the simulator asks its task source for a task's graph when it releases the
// task (not before), reports a task that could not be planned while the rest carries on, and
// offers a task's actions after its planning latency; ReleasePlanner plans each PDDL task once
// on its pool and serves every run (policy) from the same futures.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dispatcher/pipeline/release_planner.h"
#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/sim/simulator.h"
#include "tests/dispatcher/sim/builders.h"

namespace fleetplan::dispatcher {
namespace {

using testing::act;
using testing::mobile;
using testing::outcome;

// Two robots, three tasks released at 0, 5 and 20 whose graphs are left to the source.
Scenario sourced_scenario() {
  Scenario s;
  s.name = "sourced";
  s.robots = {mobile("r1", 0, 0), mobile("r2", 10, 0)};
  s.tasks = {testing::task("a", 0, {}), testing::task("b", 5, {}), testing::task("c", 20, {})};
  return s;
}

const Event* release_event(const SimulationResult& result, const std::string& task) {
  for (const Event& e : result.events) {
    if (e.kind == EventKind::kTaskReleased && e.task == task) return &e;
  }
  return nullptr;
}

// A source that records which task it was asked for and when (simulated minutes), and gives one
// `go` action per task.
struct RecordingSource {
  std::vector<std::string> calls;
  std::vector<double> times;
  TaskSource source(std::map<std::string, PlannedTask> special = {}) {
    return [this, special](int, const Task& task, double now,
                           const RunProgress&) -> std::optional<PlannedTask> {
      calls.push_back(task.id);
      times.push_back(now);
      if (auto it = special.find(task.id); it != special.end()) return it->second;
      PlannedTask out;
      out.ok = true;
      out.graph.actions = {act("go", "move", 5, 0, 2)};
      return out;
    };
  }
};

TEST(ReleasePlanningTest, SourceAskedAtEachReleaseInReleaseOrderOnce) {
  RecordingSource recorder;
  SimulationOptions options;
  options.task_source = recorder.source();
  const Scenario scenario = sourced_scenario();
  const SimulationResult result = simulate(scenario, options);
  EXPECT_EQ(recorder.calls, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(recorder.times, (std::vector<double>{0, 5, 20}));  // each at its release
  // The graphs came from the source: every task did its one action, after its release.
  EXPECT_EQ(result.metrics.tasks_done, 3);
  for (const char* id : {"a", "b", "c"}) {
    const ActionOutcome& go = outcome(result, id, "go");
    EXPECT_TRUE(go.done) << id;
    ASSERT_NE(release_event(result, id), nullptr) << id;
    EXPECT_GE(go.start, release_event(result, id)->time) << id;
  }
  // Task c is released at 20, after a and b finished (they take 2 min after a 5-min trip): it
  // was asked for when the simulation got there, not before.
  EXPECT_LT(outcome(result, "b", "go").end, 20);
  EXPECT_DOUBLE_EQ(release_event(result, "c")->time, 20);
}

TEST(ReleasePlanningTest, TaskNotPlannedIsReportedAndTheRestCarriesOn) {
  RecordingSource recorder;
  PlannedTask failed;
  failed.failure = PlanFailure::kUnsolvable;
  failed.error = "no plan";
  SimulationOptions options;
  options.task_source = recorder.source({{"b", failed}});
  const Scenario scenario = sourced_scenario();
  const SimulationResult result = simulate(scenario, options);
  ASSERT_EQ(result.tasks.size(), 3u);
  EXPECT_FALSE(result.tasks[1].done);
  EXPECT_EQ(result.tasks[1].reason, "not planned: unsolvable: no plan");
  EXPECT_TRUE(result.tasks[0].done);
  EXPECT_TRUE(result.tasks[2].done);
  EXPECT_EQ(result.metrics.tasks_done, 2);
  EXPECT_EQ(result.metrics.tasks_total, 3);
  const Event* event = release_event(result, "b");
  ASSERT_NE(event, nullptr);
  EXPECT_DOUBLE_EQ(event->time, 5);
  EXPECT_EQ(event->detail, "not planned: unsolvable: no plan");
  Scenario with_graphs = scenario;
  with_graphs.tasks[0].graph.actions = {act("go", "move", 5, 0, 2)};
  with_graphs.tasks[2].graph.actions = {act("go", "move", 5, 0, 2)};
  EXPECT_TRUE(check_invariants(with_graphs, result).empty());
}

TEST(ReleasePlanningTest, LatencyShiftsTheOffer) {
  RecordingSource recorder;
  PlannedTask slow;
  slow.ok = true;
  slow.graph.actions = {act("go", "move", 5, 0, 2)};
  slow.delay = 7.5;
  SimulationOptions options;
  options.task_source = recorder.source({{"b", slow}});
  const SimulationResult result = simulate(sourced_scenario(), options);
  // Whoever did a stands at (5, 0) from 7 on, idle: b's action there starts when it is offered.
  const ActionOutcome& go = outcome(result, "b", "go");
  ASSERT_TRUE(go.done);
  EXPECT_DOUBLE_EQ(go.start, 12.5);
  const Event* event = release_event(result, "b");
  ASSERT_NE(event, nullptr);
  EXPECT_DOUBLE_EQ(event->time, 5);  // released at 5, offered at 12.5
  EXPECT_NE(event->detail.find("offered at 12.500"), std::string::npos) << event->detail;
  // The response time counts from the release: the latency shows in the metrics.
  EXPECT_DOUBLE_EQ(result.tasks[1].first_start - result.tasks[1].release, 7.5);
}

TEST(ReleasePlanningTest, NeverPlannedTaskIsStillReported) {
  RecordingSource recorder;
  SimulationOptions options;
  options.task_source = recorder.source();
  Scenario scenario = sourced_scenario();
  scenario.time_limit = 10;
  const SimulationResult result = simulate(scenario, options);
  EXPECT_EQ(recorder.calls, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(recorder.times, (std::vector<double>{0, 5, 10}));  // c at the end of the run
  const ActionOutcome& go = outcome(result, "c", "go");
  EXPECT_FALSE(go.done);
  EXPECT_NE(go.reason.find("not released"), std::string::npos) << go.reason;
}

// A task without a source entry (nullopt) keeps its own graph.
TEST(ReleasePlanningTest, SourceMayLeaveTasksTheirGraphs) {
  Scenario scenario = sourced_scenario();
  scenario.tasks[0].graph.actions = {act("own", "move", 1, 0, 1)};
  SimulationOptions options;
  options.task_source = [](int, const Task& task, double,
                            const RunProgress&) -> std::optional<PlannedTask> {
    if (task.id == "a") return std::nullopt;
    PlannedTask out;
    out.ok = true;
    out.graph.actions = {act("go", "move", 5, 0, 2)};
    return out;
  };
  const SimulationResult result = simulate(scenario, options);
  EXPECT_TRUE(outcome(result, "a", "own").done);
  EXPECT_EQ(result.metrics.tasks_done, 3);
}

const std::string kFile = std::string(FLEETPLAN_SOURCE_DIR) + "/problems/e2e/inline.yaml";

std::string planning_text(const std::string& extra) {
  return "pddl:\n  domain: ../../domains/service/domain.pddl\n"
         "  actions: {goto: {capability: move, duration: 2}, carry: {capability: move}}\n"
         "  objects: 'crate - item a b - location'\n" +
         extra +
         "locations: {a: [1, 0], b: [2, 0]}\n"
         "robots:\n  - {name: bot, type: mobile, capabilities: {move: 1}, position: [0, 0]}\n"
         "tasks:\n"
         "  - {id: go, release: 0, goal: '(visited a)'}\n"
         "  - {id: never, release: 1, goal: '(delivered crate b)'}\n"
         "  - {id: later, release: 4, goal: '(visited b)'}\n";
}

TEST(ReleasePlannerTest, PlansEachTaskOnceForEveryRun) {
  const PlanningScenario input = read_planning_scenario(planning_text(""), kFile);
  ReleasePlanner planner(input.scenario, input.requests, input.mapping, {1, input.latency, {}});
  std::vector<SimulationResult> runs;
  for (const char* policy : {"auction", "greedy"}) {
    SimulationOptions options;
    options.policy = policy;
    options.task_source = planner.source();
    runs.push_back(simulate(input.scenario, options));
  }
  const std::vector<PlannedTask> planned = planner.results();
  ASSERT_EQ(planned.size(), 3u);
  EXPECT_TRUE(planned[0].ok);
  EXPECT_FALSE(planned[1].ok);
  EXPECT_EQ(planned[1].failure, PlanFailure::kUnsolvable);
  const Scenario dispatched = planner.planned_scenario(input.scenario);
  for (const SimulationResult& run : runs) {
    SCOPED_TRACE(run.policy);
    EXPECT_EQ(run.metrics.tasks_done, 2);
    EXPECT_EQ(run.metrics.tasks_total, 3);
    EXPECT_EQ(run.tasks[1].reason.rfind("not planned: unsolvable", 0), 0u) << run.tasks[1].reason;
    EXPECT_TRUE(outcome(run, "later", "goto").done);
    EXPECT_TRUE(check_invariants(dispatched, run).empty());
  }
  ASSERT_EQ(dispatched.tasks[0].graph.actions.size(), 1u);
  EXPECT_TRUE(dispatched.tasks[1].graph.actions.empty());
}

// Each task may bring its own planner budget (`planner:` in the task, over the section's): a
// task over its budget is reported with the limit, the others are planned and done. The blind
// search generates well over the 32 states between two limit checks.
TEST(ReleasePlannerTest, ATaskOverItsOwnBudgetIsReportedAndTheRunGoesOn) {
  // Visit six places: blind search goes through the 64 subsets of visited places.
  const std::string six =
      "goal: '(and (visited a) (visited b) (visited c) (visited d) "
      "(visited e) (visited f))'";
  const std::string text =
      "pddl:\n  domain: ../../domains/service/domain.pddl\n"
      "  actions: {goto: {capability: move, duration: 2}, carry: {capability: move}}\n"
      "  objects: 'crate - item a b c d e f - location'\n"
      "  planner: {search: astar-blind, time_limit: 60}\n"
      "locations: {a: [1, 0], b: [2, 0], c: [3, 0], d: [4, 0], e: [5, 0], f: [6, 0]}\n"
      "robots:\n  - {name: bot, type: mobile, capabilities: {move: 1}, position: [0, 0]}\n"
      "tasks:\n"
      "  - {id: go, release: 0, " +
      six +
      "}\n"
      "  - {id: no-memory, release: 1, " +
      six +
      ", planner: {memory_limit: 1}}\n"
      "  - {id: no-time, release: 2, " +
      six +
      ", planner: {time_limit: 0.000001}}\n"
      "  - {id: later, release: 4, goal: '(visited b)', planner: {search: lama-first}}\n";
  const PlanningScenario input = read_planning_scenario(text, kFile);
  ASSERT_EQ(input.requests.size(), 4u);
  EXPECT_EQ(input.requests[1].planner.memory_limit_mb, 1u);
  EXPECT_EQ(input.requests[1].planner.config, "astar-blind");  // the section's, not overridden
  EXPECT_DOUBLE_EQ(input.requests[1].planner.time_limit_s, 60);
  EXPECT_EQ(input.requests[3].planner.config, "lama-first");
  ReleasePlanner planner(input.scenario, input.requests, input.mapping, {1, input.latency, {}});
  SimulationOptions options;
  options.task_source = planner.source();
  const SimulationResult run = simulate(input.scenario, options);
  const std::vector<PlannedTask> planned = planner.results();
  ASSERT_EQ(planned.size(), 4u);
  EXPECT_TRUE(planned[0].ok);
  EXPECT_EQ(planned[1].failure, PlanFailure::kLimit) << planned[1].error;
  EXPECT_NE(planned[1].error.find("memory limit"), std::string::npos) << planned[1].error;
  EXPECT_EQ(planned[2].failure, PlanFailure::kLimit) << planned[2].error;
  EXPECT_NE(planned[2].error.find("time limit"), std::string::npos) << planned[2].error;
  EXPECT_TRUE(planned[3].ok);
  EXPECT_EQ(run.metrics.tasks_total, 4);
  EXPECT_EQ(run.metrics.tasks_done, 2);
  EXPECT_EQ(run.tasks[1].reason.rfind("not planned: limit reached", 0), 0u) << run.tasks[1].reason;
  EXPECT_EQ(run.tasks[2].reason.rfind("not planned: limit reached", 0), 0u) << run.tasks[2].reason;
  EXPECT_TRUE(check_invariants(planner.planned_scenario(input.scenario), run).empty());
}

TEST(ReleasePlannerTest, MeasuredLatencyOffersAfterThePlanningTime) {
  // A large scale makes the measured wall time (about a millisecond) minutes of simulated time.
  const PlanningScenario input = read_planning_scenario(
      planning_text("  planning_latency: measured\n  planning_latency_scale: 1000000\n"), kFile);
  ASSERT_EQ(input.latency.kind, PlanningLatency::Kind::kMeasured);
  ReleasePlanner planner(input.scenario, input.requests, input.mapping, {1, input.latency, {}});
  SimulationOptions options;
  options.task_source = planner.source();
  const SimulationResult run = simulate(input.scenario, options);
  const PlannedTask go = planner.results()[0];
  ASSERT_TRUE(go.ok);
  const double delay = go.planning_seconds * 1e6 / 60;
  EXPECT_DOUBLE_EQ(input.latency.delay(go), delay);
  EXPECT_GT(delay, 0);
  const ActionOutcome& done = outcome(run, "go", "goto");
  ASSERT_TRUE(done.done);
  EXPECT_GE(done.start, delay - 1e-9);  // released at 0, offered at the delay

  PlanningLatency fixed;
  fixed.kind = PlanningLatency::Kind::kFixed;
  fixed.minutes = 3;
  EXPECT_DOUBLE_EQ(fixed.delay(go), 3);
  EXPECT_DOUBLE_EQ(PlanningLatency{}.delay(go), 0);
}

}  // namespace
}  // namespace fleetplan::dispatcher
