#include "dispatcher/report/json_report.h"

#include <gtest/gtest.h>

#include "sample_runs.h"

namespace fleetplan::dispatcher {
namespace {

using samples::sample_run;
using samples::sample_scenario;

TEST(JsonReport, PolicyItemsCarryTheIssuesFields) {
  const auto report = report_json(sample_scenario(), {sample_run("auction")});
  EXPECT_EQ(report["scenario"], "sample");
  ASSERT_TRUE(report["policies"].is_array());
  ASSERT_EQ(report["policies"].size(), 1u);
  const auto& p = report["policies"][0];
  for (const char* key :
       {"policy", "total_wait", "makespan", "mean_completion", "emergency_response",
        "deadline_misses", "busy_cv", "robots", "tasks", "unfinished"}) {
    EXPECT_TRUE(p.contains(key)) << key;
  }
  EXPECT_EQ(p["policy"], "auction");
  EXPECT_DOUBLE_EQ(p["total_wait"].get<double>(), 2);
  EXPECT_DOUBLE_EQ(p["makespan"].get<double>(), 7);
  EXPECT_DOUBLE_EQ(p["emergency_response"].get<double>(), 4);
  EXPECT_EQ(p["deadline_misses"], 1);
  EXPECT_EQ(p["rounds"], 2);
  EXPECT_FALSE(report.contains("comparison"));  // one policy: nothing to compare
}

TEST(JsonReport, PerRobotMetricsAndTaskOutcomes) {
  const auto p = report_json(sample_scenario(), {sample_run("auction")})["policies"][0];
  ASSERT_EQ(p["robots"].size(), 2u);
  EXPECT_EQ(p["robots"][0]["robot"], "mover");
  EXPECT_DOUBLE_EQ(p["robots"][0]["wait"].get<double>(), 2);
  EXPECT_EQ(p["robots"][1]["actions_done"], 1);
  ASSERT_EQ(p["tasks"].size(), 2u);
  const auto& t1 = p["tasks"][0];
  EXPECT_EQ(t1["id"], "1");
  EXPECT_TRUE(t1["deadline"].is_null());  // no deadline
  EXPECT_DOUBLE_EQ(t1["completion"].get<double>(), 5);
  ASSERT_EQ(t1["actions"].size(), 2u);
  EXPECT_EQ(t1["actions"][0]["robot"], "arm");
  const auto& t2 = p["tasks"][1];
  EXPECT_TRUE(t2["emergency"].get<bool>());
  EXPECT_TRUE(t2["first_start"].is_null());  // never started
  EXPECT_TRUE(t2["actions"][0]["robot"].is_null());
  EXPECT_EQ(t2["actions"][0]["reason"], "no robot has capability <fly>");
  ASSERT_EQ(p["unfinished"].size(), 1u);
  EXPECT_EQ(p["unfinished"][0]["task"], "2");
}

TEST(JsonReport, CompareCarriesTheWaitChange) {
  const auto report =
      report_json(sample_scenario(), {sample_run("auction", 1), sample_run("greedy", 5)});
  ASSERT_EQ(report["policies"].size(), 2u);
  EXPECT_EQ(report["policies"][1]["policy"], "greedy");
  EXPECT_DOUBLE_EQ(report["comparison"]["wait_change_auction_vs_greedy_percent"].get<double>(),
                   -80);
  // The document survives a round trip through its text.
  const auto reparsed = nlohmann::json::parse(report.dump());
  EXPECT_DOUBLE_EQ(reparsed["policies"][1]["total_wait"].get<double>(), 10);
}

TEST(JsonReport, NoEmergencyTaskMeansNullEmergencyResponse) {
  SimulationResult run = sample_run("greedy");
  for (auto& t : run.tasks) t.emergency = false;
  EXPECT_TRUE(policy_json(run)["emergency_response"].is_null());
}

}  // namespace
}  // namespace fleetplan::dispatcher
