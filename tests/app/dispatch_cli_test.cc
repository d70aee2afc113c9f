// `fleetplan dispatch` and `fleetplan compare` end to end: the built executable on the bundled
// scenarios and on a broken one.
#include <gtest/gtest.h>

#include "tests/app/cli_run.h"
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string kProblems = std::string(FLEETPLAN_SOURCE_DIR) + "/problems/dispatch/";

using fleetplan::test::CliRun;
using fleetplan::test::fleetplan;
using fleetplan::test::slurp;
using fleetplan::test::test_temp_dir;

const nlohmann::json& policy(const nlohmann::json& report, const std::string& name) {
  for (const auto& p : report["policies"]) {
    if (p["policy"] == name) return p;
  }
  throw std::runtime_error("no policy " + name + " in the report");
}

// Who did `action` of `task` under a policy, from the JSON report.
std::string robot_of(const nlohmann::json& p, const std::string& task, const std::string& action) {
  for (const auto& t : p["tasks"]) {
    if (t["id"] != task) continue;
    for (const auto& a : t["actions"]) {
      if (a["action"] == action) return a["robot"].is_null() ? "" : a["robot"].get<std::string>();
    }
  }
  return "?";
}

TEST(CompareCommand, PaperExperiment2AsJson) {
  const fs::path svg = test_temp_dir() / "exp2.svg";
  const CliRun run =
      fleetplan("compare '" + kProblems + "paper-exp2.yaml' --json --gantt '" + svg.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["scenario"], "paper-exp2");
  ASSERT_EQ(report["policies"].size(), 4u);
  for (const char* name : {"auction", "auction-paper", "greedy", "optimal-round"}) {
    const auto& p = policy(report, name);
    for (const char* key : {"total_wait", "makespan", "mean_completion", "emergency_response",
                            "deadline_misses", "busy_cv"}) {
      EXPECT_TRUE(p.contains(key)) << name << " lacks " << key;
    }
    EXPECT_EQ(p["tasks_done"], 10) << name;
    EXPECT_EQ(p["unfinished"].size(), 0u) << name;
    EXPECT_EQ(p["robots"].size(), 5u) << name;
  }
  // The paper's claim on this experiment: the auction waits far less than greedy (both auctions).
  const double greedy = policy(report, "greedy")["total_wait"];
  EXPECT_LT(policy(report, "auction")["total_wait"].get<double>(), greedy);
  EXPECT_LT(policy(report, "auction-paper")["total_wait"].get<double>(), greedy);
  ASSERT_TRUE(report.contains("comparison"));
  EXPECT_LT(report["comparison"]["wait_change_auction_vs_greedy_percent"].get<double>(), 0);
  EXPECT_NEAR(
      report["comparison"]["wait_change_auction_paper_vs_greedy_percent"].get<double>(), -81.5,
      0.1);
  // One SVG with a chart per policy.
  const std::string chart = slurp(svg);
  EXPECT_NE(chart.find("data-policy=\"auction\""), std::string::npos);
  EXPECT_NE(chart.find("data-policy=\"greedy\""), std::string::npos);
  EXPECT_NE(chart.find("data-policy=\"optimal-round\""), std::string::npos);
}

TEST(CompareCommand, PaperExperiment1EmergencyGoesToTheWaitingTurtleBotUnderTheAuction) {
  const CliRun run = fleetplan("compare '" + kProblems + "paper-exp1.yaml' --json --no-gantt");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto report = nlohmann::json::parse(run.out);
  // The paper, section 6.1: greedy sends TurtleBot #2, the auction the waiting TurtleBot #1
  // (both auctions).
  EXPECT_EQ(robot_of(policy(report, "greedy"), "2", "go"), "turtlebot2");
  for (const char* name : {"auction", "auction-paper"}) {
    EXPECT_EQ(robot_of(policy(report, name), "2", "go"), "turtlebot1") << name;
    // ... which then comes back and finishes task 1.
    EXPECT_EQ(robot_of(policy(report, name), "1", "carry"), "turtlebot1") << name;
    EXPECT_EQ(policy(report, name)["tasks_done"], 2) << name;
  }
}

TEST(CompareCommand, TableShowsThePoliciesSideBySide) {
  const fs::path svg = test_temp_dir() / "table.svg";
  const CliRun run =
      fleetplan("compare '" + kProblems + "paper-exp2.yaml' --gantt '" + svg.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("auction  auction-paper  greedy  optimal-round"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("wait vs greedy"), std::string::npos);
  EXPECT_NE(run.out.find("total waiting time against greedy: auction "), std::string::npos);
  EXPECT_TRUE(fs::exists(svg));
}

TEST(CompareCommand, WritesTheChartsToTheDefaultFileInTheCurrentDirectory) {
  const fs::path dir = test_temp_dir();
  const std::string command = "cd '" + dir.string() + "' && '" + FLEETPLAN_BINARY + "' compare '" +
                              kProblems + "paper-exp1.yaml' --quiet >/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string chart = slurp(dir / "paper-exp1-compare.svg");
  EXPECT_NE(chart.find("data-policy=\"greedy\""), std::string::npos);
}

TEST(DispatchCommand, WritesTableGanttAndEventLog) {
  const fs::path dir = test_temp_dir();
  const CliRun run =
      fleetplan("dispatch '" + kProblems + "paper-exp2.yaml' --policy greedy --gantt '" +
                (dir / "g.svg").string() + "' --events '" + (dir / "e.jsonl").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("metric"), std::string::npos);
  EXPECT_NE(run.out.find("greedy"), std::string::npos);
  EXPECT_NE(run.out.find("total wait (min)"), std::string::npos);
  EXPECT_NE(slurp(dir / "g.svg").find("data-policy=\"greedy\""), std::string::npos);
  std::istringstream events(slurp(dir / "e.jsonl"));
  int lines = 0, releases = 0;
  for (std::string line; std::getline(events, line); ++lines) {
    const auto event = nlohmann::json::parse(line);
    if (event["kind"] == "task_released") ++releases;
  }
  EXPECT_GT(lines, 10);
  EXPECT_EQ(releases, 10);
}

TEST(DispatchCommand, JsonHasOnePolicy) {
  const CliRun run =
      fleetplan("dispatch '" + kProblems + "paper-exp1.yaml' --policy auction --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto report = nlohmann::json::parse(run.out);
  ASSERT_EQ(report["policies"].size(), 1u);
  EXPECT_EQ(report["policies"][0]["policy"], "auction");
  EXPECT_FALSE(report["policies"][0]["emergency_response"].is_null());
}

TEST(DispatchCommand, BadScenarioExitsWithInputErrorNamingTheField) {
  const fs::path bad = test_temp_dir() / "bad.yaml";
  std::ofstream(bad) << "robots:\n"
                        "  - name: r\n"
                        "    capabilities: {move: 0.5, pick: 1.5}\n"
                        "    position: [0, 0]\n"
                        "tasks:\n"
                        "  - {id: t, actions: [{capability: move, at: [1, 1], duration: 1}]}\n";
  const CliRun run = fleetplan("dispatch '" + bad.string() + "'");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("bad.yaml:3:37: error: robots[0].capabilities.pick: suitability must be "
                         "in (0, 1], got 1.5"),
            std::string::npos)
      << run.err;
}

TEST(DispatchCommand, UnknownPolicyAndMissingFileAreInputErrors) {
  const CliRun policy_run =
      fleetplan("dispatch '" + kProblems + "paper-exp1.yaml' --policy fastest");
  EXPECT_EQ(policy_run.exit_code, 2);
  EXPECT_NE(policy_run.err.find("unknown policy 'fastest'"), std::string::npos) << policy_run.err;
  const CliRun missing = fleetplan("compare /nonexistent/scenario.yaml --no-gantt");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/scenario.yaml"), std::string::npos) << missing.err;
}

}  // namespace
