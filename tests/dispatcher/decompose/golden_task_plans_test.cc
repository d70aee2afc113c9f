// Golden plans of the bundled PDDL tasks (problems/e2e/): each task of each bundled scenario is
// planned through the scenario's own mapping; the plan must be the expected one and validate
// on the lifted task, and the action graph must have the expected actions (capability, place,
// duration, binding group, robot type) and ordering edges.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "dispatcher/decompose/task_planner.h"
#include "dispatcher/io/planning_scenario.h"
#include "planner/pddl/front_end.h"
#include "planner/validate/plan_reader.h"
#include "planner/validate/validator.h"

namespace fleetplan::dispatcher {
namespace {

const std::string kE2e = std::string(FLEETPLAN_SOURCE_DIR) + "/problems/e2e/";

struct GoldenAction {
  std::string name, capability, location;
  double duration = 0;
  std::string group, robot_type;
};

struct Golden {
  std::string scenario;
  std::string task;
  std::vector<std::string> plan;
  std::vector<GoldenAction> actions;
  std::vector<std::pair<int, int>> edges;
};

void PrintTo(const Golden& g, std::ostream* os) {
  *os << g.scenario << " task " << g.task;
}

const std::vector<Golden>& goldens() {
  static const std::vector<Golden> kGoldens = {
      // Experiment 2 (service domain): pick -> mobile step, or one mobile step.
      {"paper-exp2-pddl.yaml",
       "1",
       {"(pick manipulator_1 can1 shelf-1 dock-1)", "(carry mobile_1 can1 dock-1 drop-1)"},
       {{"pick", "pick", "shelf-1", 7, "", "manipulator"},
        {"carry", "move", "dock-1", 4, "", "mobile"}},
       {{0, 1}}},
      {"paper-exp2-pddl.yaml",
       "2",
       {"(goto mobile_1 nav-2)"},
       {{"goto", "move", "nav-2", 5, "", "mobile"}},
       {}},
      {"paper-exp2-pddl.yaml",
       "3",
       {"(pick manipulator_1 cup3 table-3 table-3)", "(place mobile_1 cup3 table-3 spot-3)"},
       {{"pick", "pick", "table-3", 4, "", "manipulator"},
        {"place", "move", "table-3", 4, "", "mobile"}},
       {{0, 1}}},
      {"paper-exp2-pddl.yaml",
       "4",
       {"(inspect mobile_1 patrol-4)"},
       {{"inspect", "move", "patrol-4", 4, "", "mobile"}},
       {}},
      {"paper-exp2-pddl.yaml",
       "5",
       {"(pick manipulator_1 toy5 floor-5 floor-5)", "(stow mobile_1 toy5 floor-5 bin-5)"},
       {{"pick", "pick", "floor-5", 5, "", "manipulator"},
        {"stow", "move", "floor-5", 5, "", "mobile"}},
       {{0, 1}}},
      {"paper-exp2-pddl.yaml",
       "6",
       {"(carry mobile_1 crate6 cart-6 bay-6)"},
       {{"carry", "move", "cart-6", 4, "", "mobile"}},
       {}},
      {"paper-exp2-pddl.yaml",
       "7",
       {"(goto mobile_1 nav-7)"},
       {{"goto", "move", "nav-7", 5, "", "mobile"}},
       {}},
      {"paper-exp2-pddl.yaml",
       "8",
       {"(pick manipulator_1 box8 shelf-8 dock-8)", "(carry mobile_1 box8 dock-8 drop-8)"},
       {{"pick", "pick", "shelf-8", 7, "", "manipulator"},
        {"carry", "move", "dock-8", 4, "", "mobile"}},
       {{0, 1}}},
      {"paper-exp2-pddl.yaml",
       "9",
       {"(inspect mobile_1 patrol-9)"},
       {{"inspect", "move", "patrol-9", 7, "", "mobile"}},
       {}},
      {"paper-exp2-pddl.yaml",
       "10",
       {"(carry mobile_1 crate10 cart-10 bay-10)"},
       {{"carry", "move", "cart-10", 3, "", "mobile"}},
       {}},
      // Experiment 1 (factory domain): both mobile steps name mobile_1 -> one binding group.
      {"paper-exp1-pddl.yaml",
       "1",
       {"(drive mobile_1 parked conveyor)", "(load manipulator_1 can can-spot mobile_1 conveyor)",
        "(deliver mobile_1 can conveyor destination)"},
       {{"drive", "move", "conveyor", 0.25, "mobile_1", "mobile"},
        {"load", "pick", "can-spot", 1, "", "manipulator"},
        {"deliver", "move", "conveyor", 1.5, "mobile_1", "mobile"}},
       {{0, 1}, {1, 2}}},
      {"paper-exp1-pddl.yaml",
       "2",
       {"(drive mobile_1 parked service_point)"},
       {{"drive", "move", "service_point", 0.5, "", "mobile"}},
       {}},
      // Waypoints (ROSPlan style): a patrol of seven steps, all one robot's, in a chain ...
      {"waypoints-patrol.yaml",
       "patrol",
       {"(undock mobile_1 wp0)", "(localise mobile_1 wp0)", "(goto_waypoint mobile_1 wp0 wp3)",
        "(inspect_waypoint mobile_1 wp3)", "(goto_waypoint mobile_1 wp3 wp5)",
        "(goto_waypoint mobile_1 wp5 wp0)", "(dock mobile_1 wp0)"},
       {{"undock", "move", "wp0", 0.5, "mobile_1", "mobile"},
        {"localise", "move", "wp0", 0.5, "mobile_1", "mobile"},
        {"goto_waypoint", "move", "wp3", 0, "mobile_1", "mobile"},
        {"inspect_waypoint", "move", "wp3", 1, "mobile_1", "mobile"},
        {"goto_waypoint-2", "move", "wp5", 0, "mobile_1", "mobile"},
        {"goto_waypoint-3", "move", "wp0", 0, "mobile_1", "mobile"},
        {"dock", "move", "wp0", 1, "mobile_1", "mobile"}},
       {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 6}}},
      // ... and two independent steps of two robots: no edge, no group.
      {"waypoints-patrol.yaml",
       "pick",
       {"(pick_object manipulator_1 box wp4)", "(inspect_waypoint mobile_1 wp2)"},
       {{"pick_object", "pick", "wp4", 2, "", "manipulator"},
        {"inspect_waypoint", "move", "wp2", 1, "", "mobile"}},
       {}},
  };
  return kGoldens;
}

class GoldenPlanTest : public ::testing::TestWithParam<Golden> {};

TEST_P(GoldenPlanTest, PlanValidatesAndGraphIsTheExpectedOne) {
  const Golden& golden = GetParam();
  const PlanningScenario input = read_planning_scenario_file(kE2e + golden.scenario);
  const TaskPlanRequest* request = nullptr;
  for (const auto& r : input.requests) {
    if (r.task_id == golden.task) request = &r;
  }
  ASSERT_NE(request, nullptr) << "no PDDL task " << golden.task;

  const PlannedTask planned = plan_task(*request, input.mapping);
  ASSERT_TRUE(planned.ok) << planned.error;
  EXPECT_EQ(planned.plan, golden.plan);
  EXPECT_GE(planned.planning_seconds, 0.0);

  // The plan validates on the lifted task, read back as a plan file would be.
  const std::string problem_text = request->problem_text.empty()
                                       ? planner::read_text_file(request->problem_file)
                                       : request->problem_text;
  const planner::LiftedTask lifted =
      planner::pddl::build_task(planner::read_text_file(request->domain_file), request->domain_file,
                                problem_text, "problem", {}, nullptr);
  std::string plan_text;
  for (const auto& step : planned.plan) plan_text += step + "\n";
  const planner::ValidationReport report =
      planner::validate_plan(lifted, planner::read_plan(plan_text, "plan"));
  EXPECT_TRUE(report.valid) << report.format(lifted);

  ASSERT_EQ(planned.graph.actions.size(), golden.actions.size());
  for (std::size_t i = 0; i < golden.actions.size(); ++i) {
    const Action& got = planned.graph.actions[i];
    const GoldenAction& want = golden.actions[i];
    SCOPED_TRACE("action " + std::to_string(i));
    EXPECT_EQ(got.name, want.name);
    EXPECT_EQ(got.capability, want.capability);
    EXPECT_EQ(got.location.name, want.location);
    EXPECT_DOUBLE_EQ(got.duration, want.duration);
    EXPECT_EQ(got.binding_group, want.group);
    EXPECT_EQ(got.robot_type, want.robot_type);
    // Every place is a coordinate of the scenario's `locations`.
    EXPECT_TRUE(input.mapping.places.count(want.location));
  }
  EXPECT_EQ(planned.graph.edges, golden.edges);
}

INSTANTIATE_TEST_SUITE_P(BundledTasks, GoldenPlanTest, ::testing::ValuesIn(goldens()),
                         [](const auto& param_info) {
                           std::string name = param_info.param.scenario.substr(
                                                  0, param_info.param.scenario.find('.')) +
                                              "_task" + param_info.param.task;
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

// Every PDDL task of the bundled scenarios has a golden entry above.
TEST(GoldenPlanTest, EveryBundledTaskIsCovered) {
  for (const std::string scenario :
       {"paper-exp2-pddl.yaml", "paper-exp1-pddl.yaml", "waypoints-patrol.yaml"}) {
    const PlanningScenario input = read_planning_scenario_file(kE2e + scenario);
    EXPECT_FALSE(input.requests.empty());
    for (const auto& r : input.requests) {
      bool found = false;
      for (const Golden& g : goldens())
        found = found || (g.scenario == scenario && g.task == r.task_id);
      EXPECT_TRUE(found) << scenario << " task " << r.task_id << " has no golden plan";
    }
  }
}

}  // namespace
}  // namespace fleetplan::dispatcher
