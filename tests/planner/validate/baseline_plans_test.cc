// Every reference plan of ../shared/baselines/plans is valid, costs what it states, and its
// mutations are rejected at the right step. One test per domain.
#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <set>

#include "tests/planner/validate/corpus_check.h"

namespace fleetplan::planner::testing {
namespace {

const std::vector<SuiteInstance>& suite() {
  static const std::vector<SuiteInstance> instances = suite_with_plans(FLEETPLAN_SHARED_DIR);
  return instances;
}

std::vector<std::string> domains() {
  std::set<std::string> names;
  for (const auto& i : suite()) names.insert(i.domain);
  // Without ../shared there is one placeholder, so the skip shows up in the test report.
  if (names.empty()) return {"no_shared_data"};
  return {names.begin(), names.end()};
}

class BaselinePlans : public ::testing::TestWithParam<std::string> {};

TEST_P(BaselinePlans, AreValidAndMutationsAreRejected) {
  if (suite().empty()) GTEST_SKIP() << FLEETPLAN_SHARED_DIR << "/baselines is absent";
  MutationStats stats;
  int plans = 0;
  for (const SuiteInstance& i : suite()) {
    if (i.domain != GetParam()) continue;
    ++plans;
    check_plan_file(i.domain_file, i.problem_file, i.plan_file, &stats);
  }
  EXPECT_GT(plans, 0);
  spdlog::info("{}: {} plans, {} of {} removed/swapped steps or same-type arguments rejected",
               GetParam(), plans, stats.detected, stats.mutations);
}

std::string test_name(const ::testing::TestParamInfo<std::string>& param) {
  std::string s = param.param;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

INSTANTIATE_TEST_SUITE_P(Suite, BaselinePlans, ::testing::ValuesIn(domains()), test_name);

}  // namespace
}  // namespace fleetplan::planner::testing
