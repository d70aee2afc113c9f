// End to end: `fleetplan run` and `fleetplan demo` - the built executable plans the bundled PDDL
// tasks and dispatches them. Checks who does what and the waiting totals of the policies, that
// the PDDL-planned experiments dispatch exactly like their hand-written action graphs
// (problems/dispatch/), and that an unsolvable task is reported while the rest carries on.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include "tests/app/cli_run.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string kRoot = FLEETPLAN_SOURCE_DIR;

using fleetplan::test::CliRun;
using fleetplan::test::fleetplan;
using fleetplan::test::slurp;
using fleetplan::test::test_temp_dir;

nlohmann::json run_json(const std::string& args) {
  const CliRun run = fleetplan(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return nlohmann::json::parse(run.out);
}

const nlohmann::json& policy(const nlohmann::json& report, const std::string& name) {
  for (const auto& p : report["policies"]) {
    if (p["policy"] == name) return p;
  }
  throw std::runtime_error("no policy " + name + " in the report");
}

// Who did `action` of `task` under the policy.
std::string robot_of(const nlohmann::json& run, const std::string& task,
                     const std::string& action) {
  for (const auto& t : run["tasks"]) {
    if (t["id"] != task) continue;
    for (const auto& a : t["actions"]) {
      if (a["action"] == action) return a["robot"].get<std::string>();
    }
  }
  return "<no such action>";
}

TEST(EndToEndTest, Experiment2PlannedFromPddl) {
  const auto report = run_json("run '" + kRoot + "/problems/e2e/paper-exp2-pddl.yaml' --json");
  const auto& planning = report["planning"];
  EXPECT_EQ(planning["failed"], 0);
  ASSERT_EQ(planning["tasks"].size(), 10u);
  for (const auto& t : planning["tasks"]) {
    EXPECT_TRUE(t["ok"].get<bool>()) << t["id"];
    EXPECT_GE(t["planning_seconds"].get<double>(), 0.0);
  }

  // The paper's method reproduces the paper's figures (-81.5% against greedy; the paper: -80%).
  const auto& auction = policy(report, "auction-paper");
  const auto& greedy = policy(report, "greedy");
  EXPECT_NEAR(auction["total_wait"].get<double>(), 5.98, 0.01);
  EXPECT_NEAR(greedy["total_wait"].get<double>(), 32.40, 0.01);
  EXPECT_NEAR(auction["makespan"].get<double>(), 56.71, 0.01);
  EXPECT_NEAR(greedy["makespan"].get<double>(), 58.40, 0.01);
  EXPECT_NEAR(report["comparison"]["wait_change_auction_paper_vs_greedy_percent"].get<double>(),
              -81.5, 0.1);
  EXPECT_EQ(auction["tasks_done"], 10);
  EXPECT_EQ(greedy["tasks_done"], 10);
  // The default auction (issue 14's targets): at most a fifth of greedy's waiting, a makespan
  // no longer than greedy's, every task done.
  const auto& timed = policy(report, "auction");
  EXPECT_LE(timed["total_wait"].get<double>(), 0.2 * greedy["total_wait"].get<double>());
  EXPECT_LE(timed["makespan"].get<double>(), greedy["makespan"].get<double>());
  EXPECT_EQ(timed["tasks_done"], 10);

  // Who does what: the arms pick where they reach; only the Fetch reaches tasks 3 and 5.
  EXPECT_EQ(robot_of(auction, "1", "pick"), "ur5_1");
  EXPECT_EQ(robot_of(auction, "8", "pick"), "ur5_2");
  EXPECT_EQ(robot_of(auction, "3", "pick"), "fetch");
  EXPECT_EQ(robot_of(auction, "5", "pick"), "fetch");
  EXPECT_EQ(robot_of(auction, "1", "carry"), "turtlebot1");
  EXPECT_EQ(robot_of(auction, "8", "carry"), "turtlebot1");
  EXPECT_EQ(robot_of(auction, "7", "goto"), "turtlebot2");
  EXPECT_EQ(robot_of(auction, "5", "stow"), "turtlebot2");
  EXPECT_EQ(robot_of(greedy, "8", "carry"), "fetch");
  EXPECT_EQ(robot_of(greedy, "5", "stow"), "turtlebot1");
  EXPECT_EQ(robot_of(greedy, "9", "inspect"), "turtlebot1");
}

// Planned from PDDL, the experiments dispatch exactly like their hand-written action graphs.
TEST(EndToEndTest, PlannedGraphsDispatchLikeTheHandWrittenOnes) {
  for (const std::string exp : {"exp1", "exp2"}) {
    const auto planned =
        run_json("run '" + kRoot + "/problems/e2e/paper-" + exp + "-pddl.yaml' --json");
    const auto written = run_json("compare '" + kRoot + "/problems/dispatch/paper-" + exp +
                                  ".yaml' --json --no-gantt");
    for (const std::string p : {"auction", "auction-paper", "greedy", "optimal-round"}) {
      SCOPED_TRACE(exp + " " + p);
      EXPECT_DOUBLE_EQ(policy(planned, p)["total_wait"].get<double>(),
                       policy(written, p)["total_wait"].get<double>());
      EXPECT_DOUBLE_EQ(policy(planned, p)["makespan"].get<double>(),
                       policy(written, p)["makespan"].get<double>());
      EXPECT_DOUBLE_EQ(policy(planned, p)["total_travel"].get<double>(),
                       policy(written, p)["total_travel"].get<double>());
    }
  }
}

TEST(EndToEndTest, Experiment1TheWaitingTurtleBotServesTheEmergency) {
  const auto report = run_json("run '" + kRoot + "/problems/e2e/paper-exp1-pddl.yaml' --json");
  const auto& greedy = policy(report, "greedy");
  // The paper: greedy sends TurtleBot #2, the auction the waiting TurtleBot #1 ...
  EXPECT_EQ(robot_of(greedy, "2", "drive"), "turtlebot2");
  EXPECT_NEAR(greedy["total_wait"].get<double>(), 1.71, 0.01);
  for (const char* name : {"auction-paper", "auction"}) {
    SCOPED_TRACE(name);
    const auto& auction = policy(report, name);
    EXPECT_EQ(robot_of(auction, "2", "drive"), "turtlebot1");
    // ... which comes back and finishes task 1: drive and deliver are one binding group.
    EXPECT_EQ(robot_of(auction, "1", "drive"), "turtlebot1");
    EXPECT_EQ(robot_of(auction, "1", "deliver"), "turtlebot1");
    EXPECT_EQ(robot_of(auction, "1", "load"), "ur5_1");
    EXPECT_LT(auction["emergency_response"].get<double>(),
              greedy["emergency_response"].get<double>());
  }
  EXPECT_NEAR(policy(report, "auction-paper")["total_wait"].get<double>(), 1.00, 0.01);
  // The default auction gives UR5 #1 the load when it is ready: only TurtleBot #1 waits.
  EXPECT_NEAR(policy(report, "auction")["total_wait"].get<double>(), 0.29, 0.01);
}

TEST(EndToEndTest, DemoPrintsTheComparisonAndWritesTheGanttCharts) {
  const fs::path out = test_temp_dir() / "demo-out";
  const CliRun run = fleetplan("demo --output-dir '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("planning: 10 task(s) from PDDL"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("total waiting time against greedy: auction "), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find(", auction-paper -81.5%"), std::string::npos);
  EXPECT_NE(run.out.find("planning: 2 task(s) from PDDL"), std::string::npos);
  for (const char* svg : {"fleetplan-demo.svg", "fleetplan-demo-exp1.svg"}) {
    const std::string text = slurp(out / svg);
    EXPECT_NE(text.find("<svg"), std::string::npos) << svg;
    EXPECT_NE(text.find("greedy"), std::string::npos) << svg;  // one chart per policy
  }
}

TEST(EndToEndTest, UnsolvableTaskIsReportedAndTheRestCarriesOn) {
  const fs::path scenario = test_temp_dir() / "unsolvable.yaml";
  std::ofstream(scenario) << "pddl:\n  domain: " << kRoot << "/domains/service/domain.pddl\n"
                          << "  actions: {goto: {capability: move}, carry: {capability: move}}\n"
                          << "  objects: 'mobile_1 - mobile crate - item a b - location'\n"
                          << "locations: {a: [1, 0], b: [2, 0]}\n"
                          << "robots:\n  - {name: bot, capabilities: {move: 1}, position: [0, 0]}\n"
                          << "tasks:\n"
                          << "  - {id: go, release: 0, goal: '(visited a)'}\n"
                          << "  - {id: never, release: 1, goal: '(delivered crate b)'}\n"
                          << "  - {id: later, release: 2, goal: '(visited b)'}\n";
  const CliRun table = fleetplan("run '" + scenario.string() + "' --policy auction");
  EXPECT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("NOT PLANNED: unsolvable"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("task never not planned (unsolvable)"), std::string::npos) << table.out;

  const auto report = run_json("run '" + scenario.string() + "' --policy auction --json");
  EXPECT_EQ(report["planning"]["failed"], 1);
  ASSERT_EQ(report["policies"].size(), 1u);
  const auto& auction = report["policies"][0];
  // Planned at its release, the task that could not be planned stays in the run's outcomes.
  EXPECT_EQ(auction["tasks_done"], 2);
  EXPECT_EQ(auction["tasks_total"], 3);
  EXPECT_EQ(robot_of(auction, "later", "goto"), "bot");
  for (const auto& t : auction["tasks"]) {
    if (t["id"] != "never") continue;
    EXPECT_FALSE(t["done"].get<bool>());
    EXPECT_EQ(t["reason"].get<std::string>().rfind("not planned: unsolvable", 0), 0u) << t;
  }
}

// pddl.planning_latency: the actions of each task are offered that many minutes after its
// release, so the response times grow by it; the dispatch itself still runs.
TEST(EndToEndTest, PlanningLatencyDelaysTheOffers) {
  const std::string base = slurp(kRoot + "/problems/e2e/paper-exp1-pddl.yaml");
  const fs::path scenario = test_temp_dir() / "paper-exp1-pddl.yaml";
  std::string text = base;
  const std::string anchor = "  planner: {search: lama-first, time_limit: 30}\n";
  ASSERT_NE(text.find(anchor), std::string::npos);
  text.replace(text.find(anchor), anchor.size(), anchor + "  planning_latency: 0.5\n");
  const std::string domain = "../../domains/factory/domain.pddl";
  text.replace(text.find(domain), domain.size(), kRoot + "/domains/factory/domain.pddl");
  for (const std::string problem :
       {"paper-exp1/task1-carry-can.pddl", "paper-exp1/task2-errand.pddl"})
    text.replace(text.find(problem), problem.size(), kRoot + "/problems/e2e/" + problem);
  std::ofstream(scenario) << text;
  const auto slow = run_json("run '" + scenario.string() + "' --policy auction --json");
  const auto fast =
      run_json("run '" + kRoot + "/problems/e2e/paper-exp1-pddl.yaml' --policy auction --json");
  EXPECT_EQ(slow["planning"]["latency"], "0.5 min");
  for (const auto& t : slow["planning"]["tasks"])
    EXPECT_DOUBLE_EQ(t["offer_delay"].get<double>(), 0.5);
  const auto& s = slow["policies"][0];
  const auto& f = fast["policies"][0];
  EXPECT_EQ(s["tasks_done"], 2);
  for (const auto& t : s["tasks"]) {
    EXPECT_GE(t["first_start"].get<double>(), t["release"].get<double>() + 0.5 - 1e-9) << t;
  }
  EXPECT_GT(s["mean_response"].get<double>(), f["mean_response"].get<double>());
}

// Goals over generated placeholders: mobile_1 and manipulator_1 from the fleet's types, the
// mobile one starting docked at wp0 by the scenario's init template.
TEST(EndToEndTest, GoalsOverGeneratedPlaceholders) {
  const auto report =
      run_json("run '" + kRoot + "/problems/e2e/waypoints-goals.yaml' --policy auction --json");
  const auto& tasks = report["planning"]["tasks"];
  ASSERT_EQ(tasks.size(), 2u);
  EXPECT_EQ(tasks[0]["plan"][0], "(undock mobile_1 wp0)");  // from (docked mobile_1)
  EXPECT_EQ(tasks[1]["plan"][0], "(pick_object manipulator_1 box wp4)");
  EXPECT_EQ(tasks[0]["actions"][0]["group"], "mobile_1");
  const auto& auction = report["policies"][0];
  EXPECT_EQ(auction["tasks_done"], 2);
  EXPECT_EQ(robot_of(auction, "pick", "pick_object"), "arm");
  EXPECT_EQ(robot_of(auction, "patrol", "undock"), robot_of(auction, "patrol", "goto_waypoint-2"));
}

// The world (docs/world.md): the tray carried to ward A by tray-a is fetched from ward A by
// tray-b, which loads it only after tray-a's unload; every policy's run passes the execution
// check, and the text output says so.
TEST(EndToEndTest, ALaterTaskIsPlannedFromTheWorldTheEarlierOneLeft) {
  const std::string file = "'" + kRoot + "/problems/e2e/hospital-world.yaml'";
  const auto report = run_json("run " + file + " --json");
  const auto& tasks = report["planning"]["tasks"];
  ASSERT_EQ(tasks.size(), 3u);
  EXPECT_EQ(tasks[0]["plan"][1], "(load arm_1 tray pharmacy mobile_1)");
  EXPECT_EQ(tasks[1]["plan"][1], "(load arm_1 tray ward-a mobile_1)");  // not the pharmacy
  EXPECT_EQ(report["planning"]["replanned_at_release"], 0);
  for (const auto& p : report["policies"]) {
    SCOPED_TRACE(p["policy"].get<std::string>());
    EXPECT_EQ(p["tasks_done"], 3);
    EXPECT_EQ(p["execution_check"]["steps"], 12);
    EXPECT_TRUE(p["execution_check"]["violations"].empty());
    ASSERT_EQ(p["orderings_across_tasks"].size(), 1u);
    EXPECT_EQ(p["orderings_across_tasks"][0]["before_task"], "tray-a");
    EXPECT_EQ(p["orderings_across_tasks"][0]["before_action"], "unload");
    EXPECT_EQ(p["orderings_across_tasks"][0]["action"], "load");
    EXPECT_EQ(robot_of(p, "tray-b", "load"), "arm-ward-a");
  }
  const CliRun text = fleetplan("run " + file);
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("execution check (every step possible in the world it changed): "
                          "auction 12 steps, 3 goals OK"),
            std::string::npos)
      << text.out;
}

// Every bundled PDDL scenario of a classical domain passes the execution check under every
// policy (problem-file tasks in worlds of their own); the temporal one has no world yet.
TEST(EndToEndTest, EveryBundledScenarioPassesTheExecutionCheck) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(kRoot + "/problems/e2e")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const auto report = run_json("run '" + entry.path().string() + "' --json");
    const bool temporal = entry.path().filename().string().find("temporal") != std::string::npos;
    for (const auto& p : report["policies"]) {
      if (temporal) {
        EXPECT_FALSE(p.contains("execution_check"));
        continue;
      }
      ASSERT_TRUE(p.contains("execution_check"));
      EXPECT_GT(p["execution_check"]["steps"], 0);
      EXPECT_TRUE(p["execution_check"]["violations"].empty()) << p["execution_check"].dump();
      ++checked;
    }
  }
  EXPECT_GE(checked, 5 * 4);  // five classical scenarios, four policies
}

TEST(EndToEndTest, ScenarioErrorsExitWithInputError) {
  const CliRun run = fleetplan("run '" + kRoot + "/problems/dispatch/no-such-file.yaml'");
  EXPECT_EQ(run.exit_code, 2);
  const CliRun policy_error =
      fleetplan("run '" + kRoot + "/problems/e2e/paper-exp1-pddl.yaml' --policy fastest");
  EXPECT_EQ(policy_error.exit_code, 2);
  EXPECT_NE(policy_error.err.find("unknown policy"), std::string::npos);
}

}  // namespace
