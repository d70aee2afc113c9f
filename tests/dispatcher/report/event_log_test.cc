#include "dispatcher/report/event_log.h"

#include <gtest/gtest.h>

#include <sstream>

#include "sample_runs.h"

namespace fleetplan::dispatcher {
namespace {

TEST(EventLog, OneJsonObjectPerLine) {
  const SimulationResult run = samples::sample_run("auction");
  std::ostringstream out;
  write_event_log(out, run);
  std::istringstream in(out.str());
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), run.events.size());
  EXPECT_EQ(lines[0]["kind"], "task_released");
  EXPECT_EQ(lines[0]["task"], "1");
  EXPECT_FALSE(lines[0].contains("robot"));  // empty fields are left out
  EXPECT_EQ(lines[1]["detail"], "actions=2 bidders=2");
  EXPECT_EQ(lines[2]["kind"], "assigned");
  EXPECT_EQ(lines[2]["robot"], "arm");
  EXPECT_EQ(lines[2]["action"], "pick");
  EXPECT_DOUBLE_EQ(lines[3]["time"].get<double>(), 3);
  for (const auto& line : lines) EXPECT_EQ(line["policy"], "auction");
}

}  // namespace
}  // namespace fleetplan::dispatcher
