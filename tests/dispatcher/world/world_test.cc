// The world (dispatcher/world): facts changed by plan steps, placeholder facts kept per task,
// the access sets behind cross-task orderings, planning from the world at release
// (ReleasePlanner) and the execution check that replays a run on it.
#include "dispatcher/world/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "dispatcher/pipeline/release_planner.h"
#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/sim/simulator.h"
#include "dispatcher/world/execution_check.h"
#include "planner/pddl/front_end.h"

namespace fleetplan::dispatcher {
namespace {

const std::string kSource = FLEETPLAN_SOURCE_DIR;
const std::string kDomainFile = kSource + "/domains/hospital/domain.pddl";
const std::string kHospital = kSource + "/problems/e2e/hospital-world.yaml";

World hospital_world() {
  return World(planner::read_text_file(kDomainFile), kDomainFile,
               "pharmacy ward-a ward-b parked - location tray gauze - item mobile_1 - mobile "
               "arm_1 - arm",
               "(item-at tray pharmacy) (item-at gauze pharmacy) (robot-at mobile_1 parked)",
               {"mobile_1", "arm_1"});
}

std::string testing_robot(const SimulationResult& run, const std::string& task,
                          const std::string& action) {
  for (const ActionOutcome& a : run.actions) {
    if (a.task == task && a.action == action) return a.robot;
  }
  return "?";
}

bool has(const std::vector<std::string>& facts, const std::string& fact) {
  return std::find(facts.begin(), facts.end(), fact) != facts.end();
}

TEST(WorldTest, StepsChangeTheSharedFactsAndEachTaskHasItsOwnPlaceholders) {
  World world = hospital_world();
  WorldState state = world.initial_state();
  EXPECT_EQ(world.facts(state),
            (std::vector<std::string>{"(item-at gauze pharmacy)", "(item-at tray pharmacy)"}));
  for (const char* step : {"(drive mobile_1 parked pharmacy)", "(load arm_1 tray pharmacy mobile_1)",
                           "(drive mobile_1 pharmacy ward-a)", "(unload mobile_1 tray ward-a)"}) {
    const WorldStep resolved = world.resolve(step);
    EXPECT_TRUE(world.unmet_precondition(state, 0, resolved).empty()) << step;
    world.apply(state, 0, resolved);
  }
  EXPECT_TRUE(has(world.facts(state), "(item-at tray ward-a)"));
  EXPECT_TRUE(has(world.facts(state), "(delivered tray ward-a)"));
  EXPECT_FALSE(has(world.facts(state), "(item-at tray pharmacy)"));
  // Task 0's mobile_1 is in ward A; task 1's mobile_1 is a new role, still parked.
  const WorldStep from_ward = world.resolve("(drive mobile_1 ward-a pharmacy)");
  EXPECT_TRUE(world.unmet_precondition(state, 0, from_ward).empty());
  EXPECT_EQ(world.unmet_precondition(state, 1, from_ward),
            std::vector<std::string>{"(robot-at mobile_1 ward-a)"});
  // A new task's problem starts from the shared facts and the placeholders' initial ones.
  const std::string init = world.init_text(state);
  EXPECT_NE(init.find("(item-at tray ward-a)"), std::string::npos) << init;
  EXPECT_NE(init.find("(robot-at mobile_1 parked)"), std::string::npos) << init;
  EXPECT_EQ(init.find("(robot-at mobile_1 ward-a)"), std::string::npos) << init;
  // A goal over the world's objects, checked in the state.
  const planner::Formula goal = world.parse_goal("(and (delivered tray ward-a) (item-at gauze ward-b))");
  EXPECT_EQ(world.unmet_goal(state, 5, goal), std::vector<std::string>{"(item-at gauze ward-b)"});
}

TEST(WorldTest, AStepThatDoesNotFitTheWorldIsAWorldError) {
  const World world = hospital_world();
  EXPECT_THROW(world.resolve("(fly mobile_1 parked ward-a)"), WorldError);
  EXPECT_THROW(world.resolve("(drive mobile_1 parked)"), WorldError);
  EXPECT_THROW(world.resolve("(drive mobile_1 parked attic)"), WorldError);
  EXPECT_THROW(world.resolve("(drive tray parked ward-a)"), WorldError);  // not a mobile
}

// A step must follow an earlier one that adds a fact it needs, that needs a fact it deletes, or
// that writes a fact the other way; placeholder facts never order two tasks.
TEST(WorldTest, AccessSetsOrderOnlyStepsThatShareFacts) {
  const World world = hospital_world();
  const StepAccess unload_a = world.access(world.resolve("(unload mobile_1 tray ward-a)"));
  const StepAccess load_a = world.access(world.resolve("(load arm_1 tray ward-a mobile_1)"));
  const StepAccess load_gauze = world.access(world.resolve("(load arm_1 gauze pharmacy mobile_1)"));
  const StepAccess drive = world.access(world.resolve("(drive mobile_1 parked ward-a)"));
  EXPECT_TRUE(must_follow(unload_a, load_a));      // needs (item-at tray ward-a)
  EXPECT_TRUE(must_follow(load_a, unload_a));      // deletes what the other adds
  EXPECT_FALSE(must_follow(unload_a, load_gauze));  // another item
  EXPECT_FALSE(must_follow(unload_a, drive));       // only its own robot's facts
  EXPECT_FALSE(must_follow(drive, drive));
}

// The case: the later task is planned from the world the earlier one leaves - the tray
// in ward A - and loads it there only once the earlier task has unloaded it; every policy's run
// passes the execution check.
TEST(WorldTest, ALaterTaskIsPlannedFromTheWorldTheEarlierOneLeaves) {
  const PlanningScenario input = read_planning_scenario_file(kHospital);
  ReleasePlanner planner(input.scenario, input.requests, input.mapping,
                         {1, input.latency, world_of(input)});
  ASSERT_TRUE(planner.has_world());
  std::vector<SimulationResult> runs;
  for (const std::string& policy : policy_names()) {
    SimulationOptions options;
    options.policy = policy;
    options.task_source = planner.source();
    runs.push_back(simulate(input.scenario, options));
  }
  std::vector<WorldTask> worlds = planner.world_tasks(input.scenario);
  for (int r = 0; r < static_cast<int>(runs.size()); ++r) {
    SCOPED_TRACE(runs[r].policy);
    const Scenario dispatched = planner.planned_scenario(input.scenario, r);
    const Task& tray_b = dispatched.tasks[1];
    ASSERT_EQ(tray_b.id, "tray-b");
    std::vector<std::string> steps;
    for (const Action& action : tray_b.graph.actions) steps.push_back(action.step);
    EXPECT_TRUE(has(steps, "(load arm_1 tray ward-a mobile_1)")) << testing::PrintToString(steps);
    // tray-b's load waits for tray-a's unload (released at 3, tray-a is still under way).
    const auto load = std::find(steps.begin(), steps.end(), "(load arm_1 tray ward-a mobile_1)");
    const int load_index = static_cast<int>(load - steps.begin());
    EXPECT_TRUE(std::any_of(tray_b.after.begin(), tray_b.after.end(), [&](const TaskDependency& d) {
      return d.before_task == "tray-a" && d.before_action == "unload" && d.action == load_index;
    }));
    EXPECT_TRUE(dispatched.tasks[2].after.empty());  // the gauze shares nothing
    EXPECT_EQ(runs[r].metrics.tasks_done, 3);
    EXPECT_TRUE(check_invariants(dispatched, runs[r]).empty());
    const ExecutionReport check = check_execution(dispatched, worlds, runs[r]);
    EXPECT_TRUE(check.ok()) << testing::PrintToString(check.violations);
    EXPECT_EQ(check.steps, 12);
    EXPECT_EQ(check.goals, 3);
  }
  EXPECT_EQ(planner.replanned(), 0);  // every step done: the prediction was the world
}

// Without the world (every goal planned from the fixed init, as before), tray-b loads the tray
// at the pharmacy, where it no longer is: the execution check names the step, the robot and the
// condition.
TEST(WorldTest, TheExecutionCheckCatchesAPlanMadeForAWorldThatNoLongerExists) {
  const PlanningScenario input = read_planning_scenario_file(kHospital);
  ReleasePlanner stale(input.scenario, input.requests, input.mapping, {1, input.latency, {}});
  ASSERT_FALSE(stale.has_world());  // no world given: goals planned from the fixed init
  SimulationOptions options;
  options.task_source = stale.source();
  const SimulationResult run = simulate(input.scenario, options);
  ReleasePlanner with_world(input.scenario, input.requests, input.mapping,
                            {1, input.latency, world_of(input)});
  const ExecutionReport check = check_execution(stale.planned_scenario(input.scenario),
                                                with_world.world_tasks(input.scenario), run);
  ASSERT_FALSE(check.ok());
  const std::string& first = check.violations.front();
  EXPECT_NE(first.find("tray-b/load"), std::string::npos) << first;
  EXPECT_NE(first.find("by arm-pharmacy"), std::string::npos) << first;
  EXPECT_NE(first.find("(item-at tray pharmacy) is false"), std::string::npos) << first;
}

// At its release a goal task is checked against the run's own projection: when the steps the
// prediction counted on are neither done nor in flight (they could not be done), it is planned
// again from the world as it is.
TEST(WorldTest, AGoalTaskIsPlannedAgainWhenTheWorldIsNotThePredictedOne) {
  const PlanningScenario input = read_planning_scenario_file(kHospital);
  ReleasePlanner planner(input.scenario, input.requests, input.mapping,
                         {1, input.latency, world_of(input)});
  TaskSource source = planner.source();
  RunProgress progress;
  const std::optional<PlannedTask> a = source(0, input.scenario.tasks[0], 0, progress);
  ASSERT_TRUE(a && a->ok);
  // tray-a's steps vanished (neither done nor in flight): the tray is still at the pharmacy.
  const std::optional<PlannedTask> b = source(1, input.scenario.tasks[1], 3, progress);
  ASSERT_TRUE(b && b->ok);
  EXPECT_EQ(planner.replanned(), 1);
  EXPECT_NE(b->detail.find("planned again"), std::string::npos) << b->detail;
  std::vector<std::string> steps;
  for (const Action& action : b->graph.actions) steps.push_back(action.step);
  EXPECT_TRUE(has(steps, "(load arm_1 tray pharmacy mobile_1)")) << testing::PrintToString(steps);
  EXPECT_TRUE(b->after.empty());
}

// A failed step (problems/e2e/hospital-failure.yaml: tray-a's load slips at 4.5): its effects do
// not happen; tray-a is planned again from the world (the tray still at the pharmacy; its cart,
// already there, goes on with the new steps), tray-b - whose plan counted on tray-a's unload - is
// planned again too, and every policy's run passes the execution check.
TEST(WorldTest, AFailedStepIsReplannedFromTheWorldAndSoAreTheTasksThatCountedOnIt) {
  const PlanningScenario input =
      read_planning_scenario_file(kSource + "/problems/e2e/hospital-failure.yaml");
  ASSERT_EQ(input.scenario.action_failures.size(), 1u);
  ReleasePlanner planner(input.scenario, input.requests, input.mapping,
                         {1, input.latency, world_of(input)});
  std::vector<SimulationResult> runs;
  for (const std::string& policy : policy_names()) {
    SimulationOptions options;
    options.policy = policy;
    options.task_source = planner.source();
    options.replan = planner.replanner();
    runs.push_back(simulate(input.scenario, options));
  }
  const std::vector<WorldTask> worlds = planner.world_tasks(input.scenario);
  for (int r = 0; r < static_cast<int>(runs.size()); ++r) {
    const SimulationResult& run = runs[r];
    SCOPED_TRACE(run.policy);
    EXPECT_EQ(run.metrics.action_failures, 1);
    EXPECT_EQ(run.metrics.replans, 2);  // tray-a, and tray-b that counted on it
    EXPECT_EQ(run.metrics.tasks_recovered, 1);
    EXPECT_EQ(run.metrics.tasks_done, 3);
    EXPECT_EQ(run.metrics.actions_not_done, 0);  // the replaced ones are not counted
    const Scenario dispatched = planner.planned_scenario(input.scenario, r);
    std::vector<std::string> steps;
    for (const Action& action : dispatched.tasks[0].graph.actions) {
      if (action.plan == 2) steps.push_back(action.step);
    }
    // Its cart stands at the pharmacy already: the new plan loads there, then drives.
    ASSERT_FALSE(steps.empty());
    EXPECT_EQ(steps.front(), "(load arm_1 tray pharmacy mobile_1)") << testing::PrintToString(steps);
    EXPECT_EQ(testing_robot(run, "tray-a", "drive"), testing_robot(run, "tray-a", "unload@2"));
    EXPECT_TRUE(check_invariants(dispatched, run).empty())
        << testing::PrintToString(check_invariants(dispatched, run));
    const ExecutionReport check = check_execution(dispatched, worlds, run);
    EXPECT_TRUE(check.ok()) << testing::PrintToString(check.violations);
  }
  EXPECT_EQ(planner.failure_replan_seconds().size(), 2 * runs.size());
}

}  // namespace
}  // namespace fleetplan::dispatcher
