// A second robot argument of a temporal step (temporal_graph_builder.h): IROS
// wait_load_at_machine ?r ?h ?m binds to ?r's robot and needs ?h present. The graph says so
// (Action::actor, Action::present), and the dispatcher holds ?h's robot at the machine.
#include <gtest/gtest.h>

#include <string>

#include "dispatcher/decompose/task_planner.h"
#include "dispatcher/sim/simulator.h"

namespace fleetplan::dispatcher {
namespace {

std::string repo(const std::string& relative) {
  return std::string(FLEETPLAN_SOURCE_DIR) + "/" + relative;
}

// The IROS map of problems/e2e/iros-temporal.yaml, on the plane.
DecomposeMapping iros_mapping() {
  DecomposeMapping mapping;
  mapping.places["wp0"] = {"wp0", {0, 0}, -1};
  mapping.places["wp3"] = {"wp3", {12, 0}, -1};
  mapping.places["machine0"] = {"machine0", {12, 13}, -1};
  mapping.schemas["goto_waypoint"].location_parameter = "?to";
  mapping.schemas["goto_waypoint"].duration = 0;  // driving is the dispatcher's travel
  for (const char* schema : {"goto_waypoint", "switch_machine_on", "wait_load_at_machine",
                             "wait_unload", "localise", "dock", "undock", "ditch"}) {
    mapping.schemas[schema].capability = "move";
  }
  return mapping;
}

PlannedTask plan_delivery() {
  TaskPlanRequest r;
  r.task_id = "deliver";
  r.domain_file = repo("domains/rosplan-iros/domain.pddl");
  r.problem_file = repo("problems/e2e/iros/deliver.pddl");
  return plan_task(r, iros_mapping());
}

int index_of(const ActionGraph& graph, const std::string& name) {
  for (int i = 0; i < static_cast<int>(graph.actions.size()); ++i) {
    if (graph.actions[i].name == name) return i;
  }
  return -1;
}

TEST(PresentRobots, WaitLoadNeedsTheSecondRobot) {
  const PlannedTask planned = plan_delivery();
  ASSERT_TRUE(planned.ok) << planned.error;
  const ActionGraph& g = planned.graph;
  const int load = index_of(g, "wait_load_at_machine");
  ASSERT_GE(load, 0);
  EXPECT_EQ(g.actions[load].actor, "robot_1");
  ASSERT_EQ(g.actions[load].present.size(), 1u);
  EXPECT_EQ(g.actions[load].present.front(), "robot_2");
  for (const Action& a : g.actions) {
    EXPECT_FALSE(a.actor.empty()) << a.name;
    if (a.name != "wait_load_at_machine") {
      EXPECT_TRUE(a.present.empty()) << a.name;
    }
  }
}

class PresentRobotsRun : public ::testing::TestWithParam<std::string> {};

// Dispatched: robot_2's robot drives to the machine and stays there, reserved, until the load is
// done; the task completes and the run keeps every invariant.
TEST_P(PresentRobotsRun, SecondRobotStaysAtTheMachine) {
  const PlannedTask planned = plan_delivery();
  ASSERT_TRUE(planned.ok) << planned.error;
  Scenario scenario;
  for (const char* name : {"turtlebot1", "turtlebot2", "turtlebot3"}) {
    Robot robot;
    robot.name = name;
    robot.type = "mobile";
    robot.capabilities = {{"move", 0.9}};
    robot.speed = 1;
    scenario.robots.push_back(robot);
  }
  scenario.robots[2].start.point = {12, 0};
  Task task;
  task.id = "deliver";
  task.price_base = 60;
  task.graph = planned.graph;
  scenario.tasks = {task};
  SimulationOptions options;
  options.policy = GetParam();
  const SimulationResult result = simulate(scenario, options);
  const std::vector<std::string> problems = check_invariants(scenario, result);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  ASSERT_EQ(result.metrics.tasks_done, 1);
  // The companion: robot_2's last step before the load (its drive to the machine).
  const ActionOutcome* load = nullptr;
  const ActionOutcome* companion = nullptr;
  for (const ActionOutcome& a : result.actions) {
    const Action& action = planned.graph.actions[index_of(planned.graph, a.action)];
    if (a.action == "wait_load_at_machine") load = &a;
    if (action.actor == "robot_2" && action.location.name == "machine0") companion = &a;
  }
  ASSERT_NE(load, nullptr);
  ASSERT_NE(companion, nullptr);
  EXPECT_NE(load->robot, companion->robot);
  double held = 0;
  for (const Segment& s : result.segments) {
    if (s.robot == companion->robot && s.kind == SegmentKind::kWait &&
        s.action == "wait_load_at_machine")
      held += std::min(s.end, load->end) - std::max(s.start, load->start);
  }
  EXPECT_NEAR(held, load->end - load->start, 1e-9);  // there the whole load
}

INSTANTIATE_TEST_SUITE_P(Policies, PresentRobotsRun,
                         ::testing::Values("auction", "auction-paper", "greedy", "optimal-round"),
                         [](const auto& param) {
                           std::string name = param.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

}  // namespace
}  // namespace fleetplan::dispatcher
