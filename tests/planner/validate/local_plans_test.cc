// The small triples copied into domains/ and problems/ validate without ../shared: STRIPS
// (blocks, gripper), conditional and universal effects (miconic-fulladl), action costs
// (elevators-sat08-strips), derived predicates (optical-telegraphs), and recursive derived
// predicates under negation with derived effect conditions (power-restore, psr-middle).
#include <gtest/gtest.h>

#include "tests/planner/validate/corpus_check.h"

namespace fleetplan::planner::testing {
namespace {

struct Triple {
  const char* domain;
  const char* problem;
};

class LocalPlans : public ::testing::TestWithParam<Triple> {};

TEST_P(LocalPlans, AreValidAndMutationsAreRejected) {
  const std::string root = FLEETPLAN_SOURCE_DIR;
  const Triple t = GetParam();
  const std::string problems = root + "/problems/" + t.domain + "/" + t.problem;
  MutationStats stats;
  check_plan_file(root + "/domains/" + t.domain + "/domain.pddl", problems + ".pddl",
                  problems + ".plan", &stats);
  // These plans have no redundant first step: removing it must be caught.
  EXPECT_GT(stats.detected, 0);
}

std::string test_name(const ::testing::TestParamInfo<Triple>& param) {
  std::string s = param.param.domain;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Repo, LocalPlans,
    ::testing::Values(Triple{"blocks", "probBLOCKS-4-1"}, Triple{"gripper", "prob01"},
                      Triple{"miconic-fulladl", "f5-0"}, Triple{"elevators-sat08-strips", "p01"},
                      Triple{"optical-telegraphs", "p01-opt2"}, Triple{"power-restore", "chain"},
                      Triple{"psr-middle", "p22-s74-n5-l4-f50"}),
    test_name);

}  // namespace
}  // namespace fleetplan::planner::testing
