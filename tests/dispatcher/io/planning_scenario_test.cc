// The scenario reader's `pddl` section and PDDL tasks (dispatcher/io/planning_scenario.h):
// requests in release order with resolved paths, the mapping, goals turned into problems, and
// positioned errors for what can be checked before planning.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/io/scenario_error.h"
#include "dispatcher/io/scenario_reader.h"
#include "tests/dispatcher/io/expect_error.h"

namespace fleetplan::dispatcher {
namespace {

// Read as if it were a file in problems/e2e/ (relative paths resolve from there).
const std::string kFile = std::string(FLEETPLAN_SOURCE_DIR) + "/problems/e2e/inline.yaml";

std::string scenario(const std::string& pddl, const std::string& tasks) {
  return "pddl:\n" + pddl +
         "locations: {shelf-1: [5, 10], dock-1: [6, 9], nav-2: [8, 10]}\n"
         "robots:\n  - {name: r, capabilities: {move: 1, pick: 1}, position: [0, 0]}\n"
         "tasks:\n" +
         tasks;
}

const std::string kPddl =
    "  domain: ../../domains/service/domain.pddl\n"
    "  planner: {search: astar-blind, time_limit: 5, threads: 2}\n"
    "  actions: {pick: {capability: grab, duration: 3}, carry: {capability: move, location: "
    "'?from'}}\n"
    "  objects: 'mobile_1 - mobile nav-2 - location'\n";

// The error's message, expecting a ScenarioError at `line`.
std::string error_at(const std::string& text, int line) {
  return testing_io::error_at(text, kFile, line);
}

TEST(PlanningScenarioTest, ReadsRequestsAndMapping) {
  const auto input = read_planning_scenario(
      scenario(kPddl,
               "  - {id: late, release: 5, goal: '(visited nav-2)'}\n"
               "  - {id: early, release: 1, problem: paper-exp2/task01-deliver.pddl, "
               "durations: {pick: 7}}\n"),
      kFile);
  EXPECT_EQ(input.domain_name, "service");
  EXPECT_EQ(input.planner.config, "astar-blind");
  EXPECT_DOUBLE_EQ(input.planner.time_limit_s, 5);
  EXPECT_EQ(input.planner_threads, 2);
  ASSERT_EQ(input.requests.size(), 2u);
  EXPECT_EQ(input.requests[0].task_id, "early");  // release order
  EXPECT_TRUE(std::filesystem::is_regular_file(input.requests[0].problem_file));
  EXPECT_DOUBLE_EQ(input.requests[0].durations.at("pick"), 7);
  EXPECT_NE(input.requests[1].problem_text.find("(:goal (visited nav-2))"), std::string::npos);
  EXPECT_NE(input.requests[1].problem_text.find("(:domain service)"), std::string::npos);
  EXPECT_EQ(input.mapping.schemas.at("pick").capability, "grab");
  EXPECT_EQ(input.mapping.schemas.at("carry").location_parameter, "?from");
  EXPECT_DOUBLE_EQ(input.mapping.places.at("dock-1").point.y, 9);
  EXPECT_TRUE(input.scenario.tasks[0].graph.actions.empty());  // planned later
}

TEST(PlanningScenarioTest, PositionedErrors) {
  EXPECT_NE(
      error_at(scenario("  domain: nowhere.pddl\n", "  - {id: 1, goal: '(visited nav-2)'}\n"), 2)
          .find("cannot read"),
      std::string::npos);
  EXPECT_NE(
      error_at(scenario(kPddl + "  actions: {}\n", "  - {id: 1, goal: x}\n"), 6).find("duplicate"),
      std::string::npos);
  EXPECT_NE(error_at(scenario("  domain: ../../domains/service/domain.pddl\n  actions: {pik: {}}\n",
                              "  - {id: 1, goal: '(visited nav-2)'}\n"),
                     3)
                .find("no action 'pik'"),
            std::string::npos);
  EXPECT_NE(error_at(scenario("  domain: ../../domains/service/domain.pddl\n"
                              "  actions: {carry: {location: '?somewhere'}}\n",
                              "  - {id: 1, goal: '(visited nav-2)'}\n"),
                     3)
                .find("no parameter '?somewhere'"),
            std::string::npos);
  EXPECT_NE(
      error_at(scenario("  domain: ../../domains/service/domain.pddl\n  planner: {search: fast}\n",
                        "  - {id: 1, goal: '(visited nav-2)'}\n"),
               3)
          .find("unknown search configuration"),
      std::string::npos);
  EXPECT_NE(error_at(scenario(kPddl, "  - {id: 1, problem: missing.pddl}\n"), 10)
                .find("cannot read problem"),
            std::string::npos);
  EXPECT_NE(error_at(scenario(kPddl, "  - {id: 1, goal: '(visited nav-2'}\n"), 10)
                .find("not a PDDL goal"),
            std::string::npos);
  EXPECT_NE(
      error_at(scenario(kPddl, "  - {id: 1, goal: '(visited nav-2)', durations: {pik: 1}}\n"), 10)
          .find("no action 'pik'"),
      std::string::npos);
  EXPECT_NE(
      error_at(scenario(kPddl, "  - {id: 1, goal: '(a)', problem: x.pddl}\n"), 10).find("not both"),
      std::string::npos);
  EXPECT_NE(
      error_at(scenario(kPddl, "  - {id: 1, goal: '(a)', actions: []}\n"), 10).find("not both"),
      std::string::npos);
}

TEST(PlanningScenarioTest, TaskPlannerBudgetErrors) {
  struct Case {
    std::string tasks;
    int line;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"  - {id: 1, goal: '(visited nav-2)',\n     planner: {time_limit: -1}}\n", 11,
       "time_limit must be >= 0"},
      {"  - {id: 1, goal: '(visited nav-2)',\n     planner: {threads: 2}}\n", 11, "threads"},
      {"  - {id: 1, planner: {search: lama-first},\n"
       "     actions: [{name: a, capability: move, location: [0, 0]}]}\n",
       10, "`planner` belongs to a task given by `problem` or `goal`"},
  };
  for (const Case& c : cases) {
    EXPECT_NE(error_at(scenario(kPddl, c.tasks), c.line).find(c.expected), std::string::npos)
        << c.tasks;
  }
}

TEST(PlanningScenarioTest, PlainReaderRefusesPddl) {
  const std::string pddl = scenario(kPddl, "  - {id: 1, goal: '(visited nav-2)'}\n");
  const auto plain = testing_io::scenario_error([&] { read_scenario(pddl, kFile); });
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->where().line, 2);
  EXPECT_NE(std::string(plain->what()).find("fleetplan run"), std::string::npos);
  const std::string no_section =
      "robots:\n  - {name: r, capabilities: {move: 1}, position: [0, 0]}\n"
      "tasks:\n  - {id: 1, goal: '(visited x)'}\n";
  EXPECT_NE(error_at(no_section, 4).find("`pddl` section"), std::string::npos);
}

}  // namespace
}  // namespace fleetplan::dispatcher
