#include "dispatcher/report/metrics_table.h"

#include <gtest/gtest.h>

#include <sstream>

#include "dispatcher/report/comparison.h"
#include "sample_runs.h"

namespace fleetplan::dispatcher {
namespace {

using samples::sample_run;
using samples::sample_scenario;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string line_starting(const std::string& text, const std::string& prefix) {
  for (const auto& line : lines_of(text)) {
    if (line.rfind(prefix, 0) == 0) return line;
  }
  return "";
}

TEST(TextTable, AlignsColumns) {
  TextTable table({"name", "a", "bbbb"});
  table.add_row({"x", "1.00", "2"});
  table.add_row({"longer", "10.00", "3"});
  const auto lines = lines_of(table.format());
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "name        a  bbbb");
  EXPECT_EQ(lines[1], "-------------------");
  EXPECT_EQ(lines[2], "x        1.00     2");
  EXPECT_EQ(lines[3], "longer  10.00     3");
}

TEST(MetricsTable, OnePolicyShowsItsMetricsRobotsAndUnfinishedActions) {
  const std::string text = format_metrics_table(sample_scenario(), {sample_run("auction")});
  EXPECT_NE(text.find("scenario sample: 2 robots, 2 tasks (sample.yaml)"), std::string::npos);
  EXPECT_EQ(line_starting(text, "total wait"), "total wait (min)             2.00");
  EXPECT_EQ(line_starting(text, "makespan"), "makespan (min)               7.00");
  EXPECT_EQ(line_starting(text, "emergency response"), "emergency response (min)     4.00");
  EXPECT_EQ(line_starting(text, "tasks done"), "tasks done                    1/2");
  EXPECT_EQ(line_starting(text, "deadline misses"), "deadline misses                 1");
  EXPECT_EQ(line_starting(text, "allocation rounds"), "allocation rounds               2");
  EXPECT_EQ(line_starting(text, "wait vs greedy"), "");  // nothing to compare with
  EXPECT_EQ(line_starting(text, "mover"), "mover  2.00    2.00  3.00  0.00        1");
  EXPECT_NE(text.find("task 2 action move: no robot has capability <fly>"), std::string::npos);
  // Who did what: task, action, release, robot @ start.
  EXPECT_EQ(line_starting(text, "1     pick"), "1     pick       0.00    arm @0.00");
  EXPECT_EQ(line_starting(text, "2 !"), "2 !   move       2.00     not done");
}

TEST(TextTable, LabelColumnsAreLeftAligned) {
  TextTable table({"task", "action", "robot"}, 2);
  table.add_row({"10", "pick", "ur5_1"});
  EXPECT_EQ(lines_of(table.format())[2], "10    pick    ur5_1");
}

TEST(MetricsTable, CompareHasAColumnPerPolicyAndTheChangeAgainstGreedy) {
  const std::string text = format_metrics_table(
      sample_scenario(), {sample_run("auction", 0.5), sample_run("greedy", 2.5)});
  EXPECT_EQ(line_starting(text, "metric"), "metric                    auction  greedy");
  EXPECT_EQ(line_starting(text, "total wait"), "total wait (min)             1.00    5.00");
  EXPECT_EQ(line_starting(text, "wait vs greedy"), "wait vs greedy             -80.0%       -");
  EXPECT_NE(text.find("robots under auction"), std::string::npos);
  EXPECT_NE(text.find("robots under greedy"), std::string::npos);
}

TEST(Comparison, PercentChangeAgainstGreedy) {
  const std::vector<SimulationResult> runs{sample_run("auction", 1), sample_run("greedy", 4)};
  ASSERT_TRUE(wait_change_vs_greedy(runs, "auction"));
  EXPECT_DOUBLE_EQ(*wait_change_vs_greedy(runs, "auction"), -75);
  EXPECT_FALSE(wait_change_vs_greedy({sample_run("auction")}, "auction"));
  EXPECT_FALSE(percent_change(0, 3));
  EXPECT_EQ(find_policy(runs, "greedy"), &runs[1]);
  EXPECT_EQ(find_policy(runs, "optimal-round"), nullptr);
}

}  // namespace
}  // namespace fleetplan::dispatcher
