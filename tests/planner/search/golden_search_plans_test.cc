// Golden plans on real PDDL files: parse, ground, plan with each named configuration, and check
// every plan with the project's validator on the lifted task; the optimal configurations must
// find the optimal cost Fast Downward found (golden_instances.tsv). The instances live in the
// repository (domains/, problems/), so this runs without ../shared.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "planner/ground/grounder.h"
#include "planner/pddl/front_end.h"
#include "planner/search/plan_output.h"
#include "planner/search/planner_configs.h"
#include "planner/validate/plan_reader.h"
#include "planner/validate/validator.h"

namespace fleetplan::planner {
namespace {

struct Golden {
  std::string domain, problem;
  long long optimal_cost = -1;  // -1: unknown
  bool blind = false;
  long long fd_expanded = -1;  // Fast Downward lama-first's expansions; -1: not comparable
};

void PrintTo(const Golden& g, std::ostream* os) { *os << g.domain << "/" << g.problem; }

std::vector<Golden> read_golden() {
  std::ifstream in(std::string(FLEETPLAN_SOURCE_DIR) +
                   "/tests/planner/search/golden_instances.tsv");
  std::vector<Golden> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Golden g;
    std::string cost, blind, expanded;
    fields >> g.domain >> g.problem >> cost >> blind >> expanded;
    g.optimal_cost = cost == "-" ? -1 : std::stoll(cost);
    g.blind = blind == "yes";
    g.fd_expanded = expanded.empty() || expanded == "-" ? -1 : std::stoll(expanded);
    out.push_back(g);
  }
  return out;
}

class GoldenPlans : public ::testing::TestWithParam<Golden> {
 protected:
  void SetUp() override {
    const std::string root = FLEETPLAN_SOURCE_DIR;
    const Golden& g = GetParam();
    lifted_ = pddl::load_task(root + "/domains/" + g.domain + "/domain.pddl",
                              root + "/problems/" + g.domain + "/" + g.problem + ".pddl",
                              pddl::FrontEndOptions{}, nullptr);
    task_ = ground(lifted_);
  }

  // Plans with `config`, validates the plan on the lifted task, returns its cost.
  long long plan_and_validate(const std::string& config, double time_limit = 0) {
    PlannerOptions options;
    options.config = config;
    options.time_limit_s = time_limit;
    const PlannerResult r = run_planner(task_, options);
    const std::string text = format_plan(task_, r.plan);
    const ValidationReport report = validate_plan(lifted_, read_plan(text, config + ".plan"));
    EXPECT_TRUE(report.valid) << config << ": " << report.format(lifted_) << "\n" << text;
    EXPECT_EQ(report.cost, static_cast<double>(r.cost)) << config;
    return r.cost;
  }

  LiftedTask lifted_;
  GroundTask task_;
};

TEST_P(GoldenPlans, SatisficingConfigsGiveValidPlans) {
  const long long first = plan_and_validate("lama-first");
  plan_and_validate("gbfs-ff");
  plan_and_validate("lazy-gbfs-ff");
  // Anytime LAMA proves these tiny tasks optimal long before the limit; the limit only guards
  // against a regression that would make it run on.
  const long long anytime = plan_and_validate("lama", 10);
  EXPECT_LE(anytime, first);
  if (GetParam().optimal_cost >= 0) {
    EXPECT_GE(anytime, GetParam().optimal_cost);
  }
}

TEST_P(GoldenPlans, OptimalConfigsFindTheOptimalCost) {
  const long long lmcut = plan_and_validate("astar-lmcut");
  if (GetParam().optimal_cost >= 0) {
    EXPECT_EQ(lmcut, GetParam().optimal_cost);
  }
  if (GetParam().blind) {
    EXPECT_EQ(plan_and_validate("astar-blind"), lmcut);
  }
}

// lama-first breaks ties in Fast Downward's orders (planner/ground/variable_order.h), so on these
// instances it expands exactly the states Fast Downward's lama-first does: a drift in the
// successor or exploration order shows here first.
TEST_P(GoldenPlans, LamaFirstExpandsWhatFastDownwardExpands) {
  if (GetParam().fd_expanded < 0) GTEST_SKIP() << "not comparable with Fast Downward's count";
  PlannerOptions options;
  options.config = "lama-first";
  const PlannerResult r = run_planner(task_, options);
  // We count the goal state's expansion, Fast Downward stops before it.
  EXPECT_EQ(r.statistics.expanded, GetParam().fd_expanded + 1);
}

INSTANTIATE_TEST_SUITE_P(Instances, GoldenPlans, ::testing::ValuesIn(read_golden()),
                         [](const auto& param_info) {
                           std::string n = param_info.param.domain + "_" + param_info.param.problem;
                           for (char& c : n) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace fleetplan::planner
